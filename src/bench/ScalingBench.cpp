// Implements: src/bench/ScalingBench.hpp.
#include "src/bench/ScalingBench.hpp"
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>
#include "output/AtomicFile.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/cli/Subprocess.hpp"
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat::bench {
namespace fs = std::filesystem;

namespace {

struct Point {
  std::string kind;  ///< "bulk" or "case"
  std::string scan;  ///< "threads" or "size"
  int threads = 1;
  int size = 0;      ///< bulk: n; case: cells per mean chord
  nlohmann::json result;
  int ranks = 1;
};

/// The words of the launcher and "-np R" for a child on R ranks; nothing for a plain child.
std::vector<std::string> launchWords(const std::string& launcher, int ranks) {
  std::vector<std::string> w;
  if (ranks == 0) return w;
  std::istringstream in(launcher);
  for (std::string word; in >> word;) w.push_back(word);
  if (w.empty()) throw std::invalid_argument("bench --scaling --ranks: --launcher is empty");
  w.insert(w.end(), {"-np", std::to_string(ranks)});
  return w;
}

/// One child bench (on `ranks` ranks through the launcher, or a plain process for 0); its
/// --json file parsed.
nlohmann::json runChild(const std::vector<std::string>& args, int threads, const fs::path& json,
                        const std::string& launcher = "", int ranks = 0) {
  const std::string exe = cli::selfExecutable();
  if (exe.empty()) throw std::runtime_error("bench --scaling: cannot find this executable (/proc/self/exe)");
  std::vector<std::string> argv = launchWords(launcher, ranks);
  argv.insert(argv.end(), {exe, "--threads", std::to_string(threads), "bench"});
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--json", json.string()});
  fmt::print("  {}\n", fmt::join(argv.begin() + (ranks ? 0 : 1), argv.end(), " "));
  std::fflush(stdout);
  const int rc = cli::runProcess(argv, (json.string() + ".log"));
  if (rc != 0) throw std::runtime_error(fmt::format("bench --scaling: child exited with {} (log {}.log)", rc, json.string()));
  std::ifstream in(json);
  return nlohmann::json::parse(in);
}

std::vector<std::string> bulkArgs(const ScalingOptions& o, int n) {
  return {"--n", std::to_string(n), "--steps", std::to_string(o.bulkSteps), "--collision", o.collision,
          "--precision", o.precision, "--no-stream"};
}

std::vector<std::string> caseArgs(const ScalingOptions& o, int cellsPerChord) {
  std::vector<std::string> a = {"--case", o.casePath, "--steps", std::to_string(o.caseSteps), "--n",
                                std::to_string(o.threadsN)};
  for (const auto& s : o.set) a.insert(a.end(), {"--set", s});
  if (cellsPerChord > 0) a.insert(a.end(), {"--set", fmt::format("lbm.cells_per_chord={}", cellsPerChord)});
  return a;
}

std::string csvRow(const Point& p, double mlups1) {
  const auto& r = p.result;
  const double m = r.at("mlups").get<double>();
  const double eff = p.scan == "threads" && mlups1 > 0 ? m / (p.threads * mlups1) : 0.0;
  std::string row = fmt::format("{},{},{},{},{:.4f},{:.4f},{:.4f}", p.kind, p.scan, p.threads, p.size, m,
                                r.value("share_of_bulk", 0.0), eff);
  for (int k = 0; k <= kernels::kPhaseCount; ++k) {
    const std::string key = k < kernels::kPhaseCount ? kernels::phaseKey(kernels::Phase(k)) : "other";
    row += fmt::format(",{:.5g}", r.contains("timing") ? r["timing"].value(key, 0.0) : 0.0);
  }
  return row + fmt::format(",{},{:.0f},{:.4g}", p.ranks, r.value("halo_bytes_per_rank_step", 0.0),
                           r.value("halo_ms_per_step", 0.0));
}

void writeOutputs(const ScalingOptions& o, const std::vector<Point>& pts) {
  nlohmann::json j = nlohmann::json::array();
  std::string csv = "kind,scan,threads,size,mlups,share_of_bulk,parallel_efficiency";
  for (int k = 0; k <= kernels::kPhaseCount; ++k)
    csv += std::string(",") + (k < kernels::kPhaseCount ? kernels::phaseKey(kernels::Phase(k)) : "other") + "_s";
  csv += ",ranks,halo_bytes_per_rank_step,halo_ms_per_step\n";
  for (const auto& p : pts) {
    double m1 = 0;
    for (const auto& q : pts)
      if (q.kind == p.kind && q.scan == "threads" && q.threads == 1) m1 = q.result.at("mlups").get<double>();
    csv += csvRow(p, m1) + "\n";
    j.push_back({{"kind", p.kind},
                 {"scan", p.scan},
                 {"threads", p.threads},
                 {"ranks", p.ranks},
                 {"size", p.size},
                 {"result", p.result}});
  }
  output::writeFileAtomically((fs::path(o.outDir) / "scaling.json").string(), j.dump(2) + "\n");
  output::writeFileAtomically((fs::path(o.outDir) / "scaling.csv").string(), csv);
}

}  // namespace

int scalingBench(const ScalingOptions& o) {
  if (!o.ranks.empty()) (void)launchWords(o.launcher, 1);  // a bad launcher is refused before any point runs
  fs::create_directories(o.outDir);
  const int nMax = o.maxThreads > 0 ? o.maxThreads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Point> pts;
  const fs::path d(o.outDir);
  auto add = [&](const std::string& kind, const std::string& scan, int t, int size, const std::vector<std::string>& a,
                 int ranks = 0) {
    Point p{kind, scan, t, size, {}, std::max(1, ranks)};
    const auto json = d / fmt::format("{}_{}_r{}_t{}_s{}.json", kind, scan, p.ranks, t, size);
    p.result = runChild(a, t, json, o.launcher, ranks);
    fmt::print("    -> {:.2f} MLUPS\n", p.result.at("mlups").get<double>());
    pts.push_back(p);
    writeOutputs(o, pts);  // partial results survive an interrupted scan
  };
  fmt::print("strong scaling, threads 1..{}:\n", nMax);
  for (int t = 1; t <= nMax; ++t) add("bulk", "threads", t, o.threadsN, bulkArgs(o, o.threadsN));
  for (int t = 1; t <= nMax; ++t) add("case", "threads", t, 0, caseArgs(o, 0));
  if (!o.ranks.empty()) fmt::print("ranks x threads on {} cores ({}):\n", nMax, o.launcher);
  for (int r : o.ranks) add("case", "ranks", std::max(1, nMax / r), 0, caseArgs(o, 0), r);
  fmt::print("problem size, {} threads:\n", nMax);
  for (int n : o.sizes) add("bulk", "size", nMax, n, bulkArgs(o, n));
  for (int r : o.resolutions) add("case", "size", nMax, r, caseArgs(o, r));
  fmt::print("wrote {}/scaling.json, scaling.csv\n", o.outDir);
  std::string why;
  if (!cli::plottingAvailable(&why)) {
    fmt::print("note: no plots ({})\n", why);
    return 0;
  }
  return cli::runProcess({cli::plotPython(), cli::plotScript("plot_scaling.py"), o.outDir});
}

}  // namespace wingbeat::bench
