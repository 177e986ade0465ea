// Implements: src/bench/CaseBench.hpp.
#include "src/bench/CaseBench.hpp"
#include <Kokkos_Core.hpp>
#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <toml++/toml.h>
#include "src/case/CaseReader.hpp"
#include "src/flow/Precision.hpp"
#include "src/bench/LatticeBench.hpp"
#include "src/cli/TomlOverride.hpp"
#include "kernels/lattice/PhaseTimer.hpp"
#include "src/case/FlappingCase.hpp"
#include "src/parallel/Ranks.hpp"
#include "src/run/FlappingRun.hpp"

namespace wingbeat::bench {
namespace fs = std::filesystem;

namespace {

FlappingCase readCase(const CaseBenchOptions& o) {
  toml::table t = toml::parse_file(o.casePath);
  for (const auto& s : o.set) {
    const auto st = cli::parseSetting(s);
    if (st.values.size() != 1) throw std::invalid_argument("bench --set " + s + ": give one value per key");
    cli::assignAtPath(t, st.key, st.values[0]);
  }
  auto reader = CaseReader::fromString(cli::toTomlText(t), o.casePath);
  auto c = FlappingCase::read(reader, o.casePath);
  reader.finish();
  if (c.backend != Backend::Lbm)
    throw std::invalid_argument("bench --case: " + o.casePath + " has backend = " + caseName(c.backend) +
                                "; the benchmark needs backend = \"lbm\"");
  return c;
}

/// What rank 0 reads back from the run's summary.json (the other ranks have none).
void readSummary(const fs::path& dir, CaseBenchResult& b) {
  std::ifstream in(dir / "summary.json");
  const auto s = nlohmann::json::parse(in);
  b.timing = s.at("timing");
  b.grid = s.at("grid");
  b.loopWall_s = b.timing.at("total_s").get<double>();
  b.cellUpdatesPerStep = b.grid.contains("cell_updates_per_finest_step")
                             ? b.grid["cell_updates_per_finest_step"].get<double>()
                             : b.grid["cell_count"].get<double>();
  if (!s.contains("timing_per_rank")) return;
  b.timingPerRank = s["timing_per_rank"];
  b.haloBytesPerRankStep = s.value("halo_bytes_sent_per_step", 0.0);
  for (const auto& r : b.timingPerRank)
    b.haloMsPerStep = std::max(b.haloMsPerStep, 1e3 * r.value("halo", 0.0) / double(b.steps));
}

}  // namespace

CaseBenchResult caseBench(const CaseBenchOptions& o) {
  FlappingCase c = readCase(o);
  c.plots = false;
  c.vtkPhases.clear();  // the solver is timed, not the flow-field output
  c.vtkEveryPeriods = 0;
  // one folder for all ranks: rank 0's process id (rank r writes in its ranks/<r>/)
  const fs::path dir = fs::temp_directory_path() / fmt::format("wingbeat_bench_{}", parallel::fromRoot(::getpid()));
  RunOptions ro;
  ro.outDir = dir.string();
  ro.quiet = true;
  ro.maxSteps = o.steps;
  const RunResult r = runFlappingCase(c, ro);
  CaseBenchResult b;
  b.steps = o.steps;
  b.ranks = parallel::worldSize();
  if (parallel::rootRank()) readSummary(dir, b);
  if (r.status == "diverged") throw std::runtime_error("bench --case: the run diverged");
  b.mlups = r.mlups;
  b.collision = caseName(c.collision);
  b.precision = caseName(c.precision);
  b.threads = Kokkos::DefaultExecutionSpace::concurrency();
  LatticeBenchOptions lo;
  lo.n = o.bulkN;
  lo.steps = o.bulkSteps;
  lo.precision = c.precision;
  lo.collision = c.collision;
  b.bulkMlups = parallel::sumOverRanks(latticeBench(lo).mlups);  // every rank at once: the machine's rate
  b.shareOfBulk = b.bulkMlups > 0 ? b.mlups / b.bulkMlups : 0;
  if (parallel::rootRank()) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return b;
}

nlohmann::json CaseBenchResult::json() const {
  return {{"mlups", mlups},           {"bulk_mlups", bulkMlups}, {"share_of_bulk", shareOfBulk},
          {"steps", steps},           {"loop_wall_s", loopWall_s}, {"cell_updates_per_step", cellUpdatesPerStep},
          {"threads", threads},       {"collision", collision},  {"precision", precision},
          {"grid", grid},             {"timing", timing},        {"ranks", ranks},
          {"halo_bytes_per_rank_step", haloBytesPerRankStep},      {"halo_ms_per_step", haloMsPerStep},
          {"timing_per_rank", timingPerRank}};
}

std::string CaseBenchResult::text() const {
  std::string out = fmt::format("  {} steps, {:.3g} M cell updates per step, {:.2f} s: {:.2f} MLUPS\n", steps,
                                cellUpdatesPerStep / 1e6, loopWall_s, mlups);
  if (ranks > 1)
    out += fmt::format("  {} ranks x {} threads: halo {:.0f} B per rank and step, exchange {:.3f} ms per step "
                       "(slowest rank)\n",
                       ranks, threads, haloBytesPerRankStep, haloMsPerStep);
  out += fmt::format("  bulk kernel ({} / {}, {}): {:.2f} MLUPS; share of bulk {:.3f}\n", collision, precision,
                     ranks > 1 ? fmt::format("{} ranks x {} threads at once, summed", ranks, threads) : "same threads",
                     bulkMlups, shareOfBulk);
  const double total = timing.at("total_s").get<double>();
  out += "  timing:";
  for (int p = 0; p <= kernels::kPhaseCount; ++p) {
    const std::string k = p < kernels::kPhaseCount ? kernels::phaseKey(kernels::Phase(p)) : "other";
    const double s = timing.at(k).get<double>();
    out += fmt::format(" {} {:.1f} %{}", k, total > 0 ? 100 * s / total : 0.0, p < kernels::kPhaseCount ? "," : "\n");
  }
  return out;
}

}  // namespace wingbeat::bench
