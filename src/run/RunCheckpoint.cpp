// Implements: src/run/RunCheckpoint.hpp.
#include "src/run/RunCheckpoint.hpp"
#include <Kokkos_Core.hpp>
#include <unistd.h>
#include <cstdio>
#include <fmt/format.h>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <toml++/toml.h>
#include "output/AtomicFile.hpp"
#include "src/case/CaseReader.hpp"

namespace wingbeat {
namespace fs = std::filesystem;
namespace {

std::string hashHex(const std::string& s) { return fmt::format("{:016x}", fnv1a(s.data(), s.size())); }

bool littleEndian() {
  const std::uint16_t one = 1;
  return *reinterpret_cast<const unsigned char*>(&one) == 1;
}

nlohmann::json headerOf(const CheckpointIdentity& id, long step, double t_s) {
  nlohmann::json grid = nlohmann::json::array();
  for (const auto& n : id.grid) grid.push_back({n[0], n[1], n[2]});
  return {{"format", kCheckpointFormat}, {"byte_order", littleEndian() ? "little" : "big"},
          {"build", id.build},           {"precision", id.precision},
          {"grid", grid},                {"case_hash", hashHex(id.caseToml)},
          {"case", id.caseToml},         {"step", step},
          {"t_s", t_s}};
}

/// Dotted key -> value text of every leaf of a TOML document.
void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten(*sub, key, out);
    } else {
      std::ostringstream s;
      v.visit([&s](const auto& x) { s << x; });
      out[key] = s.str();
    }
  }
}

/// The keys whose values differ between two resolved cases, as "key = a (checkpoint), b (now)".
std::string caseDifferences(const std::string& was, const std::string& now) {
  std::map<std::string, std::string> a, b;
  try {
    flatten(toml::parse(was), "", a);
    flatten(toml::parse(now), "", b);
  } catch (const std::exception&) {
    return "the resolved case text differs";
  }
  std::vector<std::string> diff;
  for (const auto& [k, v] : b) {
    const auto it = a.find(k);
    if (it == a.end()) diff.push_back(fmt::format("{} = {} now, absent in the checkpoint", k, v));
    else if (it->second != v) diff.push_back(fmt::format("{} = {} in the checkpoint, {} now", k, it->second, v));
  }
  for (const auto& [k, v] : a)
    if (!b.count(k)) diff.push_back(fmt::format("{} = {} in the checkpoint, absent now", k, v));
  std::string s;
  for (std::size_t i = 0; i < diff.size() && i < 6; ++i) s += (i ? "; " : "") + diff[i];
  if (diff.size() > 6) s += fmt::format("; and {} more", diff.size() - 6);
  return s.empty() ? "the resolved case text differs" : s;
}

std::string gridText(const nlohmann::json& g) {
  if (g.empty()) return "none (quasi-steady)";
  std::string s;
  for (std::size_t l = 0; l < g.size(); ++l)
    s += fmt::format("{}level {}: {} x {} x {}", l ? ", " : "", l, g[l][0].get<int>(), g[l][1].get<int>(),
                     g[l][2].get<int>());
  return s;
}

/// What differs between a checkpoint's header and this run (empty: nothing).
std::vector<std::string> mismatches(const nlohmann::json& h, const CheckpointIdentity& id) {
  std::vector<std::string> why;
  const nlohmann::json mine = headerOf(id, 0, 0);
  if (h.value("format", 0) != kCheckpointFormat)
    return {fmt::format("format version {} (this build reads {})", h.value("format", 0), kCheckpointFormat)};
  if (h.value("byte_order", "") != mine["byte_order"])
    why.push_back(fmt::format("byte order {} (this machine: {})", h.value("byte_order", ""), mine["byte_order"].get<std::string>()));
  if (h.value("build", "") != id.build)
    why.push_back(fmt::format("build: written by '{}', this is '{}'", h.value("build", ""), id.build));
  if (h.value("precision", "") != id.precision)
    why.push_back(fmt::format("precision (lbm.precision): {} in the checkpoint, {} now", h.value("precision", ""), id.precision));
  if (h.value("grid", nlohmann::json::array()) != mine["grid"])
    why.push_back(fmt::format("grid: {} in the checkpoint, {} now", gridText(h.value("grid", nlohmann::json::array())),
                              gridText(mine["grid"])));
  if (h.value("case_hash", "") != mine["case_hash"])
    why.push_back("case: " + caseDifferences(h.value("case", ""), id.caseToml));
  return why;
}

/// The run-loop state of RunState: a waiting snapshot and the snapshot series.
template <class Ar>
void visitLoopState(Ar& ar, const RunState& s) {
  ar.value("run.snapshotDue", *s.snapshotDue);
  nlohmann::json v;
  std::string text;
  if constexpr (!Ar::loading) {
    if (s.vtk) {
      v = {{"count", s.vtk->snapshots()}, {"bytes", s.vtk->totalBytes()}, {"flow", nlohmann::json::array()},
           {"wing", nlohmann::json::array()}};
      for (const auto& e : s.vtk->flowSeries().entries()) v["flow"].push_back({e.time_s, e.file});
      for (const auto& e : s.vtk->wingSeries().entries()) v["wing"].push_back({e.time_s, e.file});
    }
    text = v.dump();
  }
  ar.text("run.snapshots", text);
  if constexpr (Ar::loading) {
    v = nlohmann::json::parse(text);
    if (!s.vtk || v.is_null()) return;
    std::vector<output::PvdSeries::Entry> flow, wing;
    for (const auto& e : v["flow"]) flow.push_back({e[0].get<double>(), e[1].get<std::string>()});
    for (const auto& e : v["wing"]) wing.push_back({e[0].get<double>(), e[1].get<std::string>()});
    s.vtk->resume(v["count"].get<int>(), v["bytes"].get<std::uintmax_t>(), std::move(flow), std::move(wing));
  }
}

template <class Ar>
void visitRunState(Ar& ar, const RunState& s) {
  s.driver->checkpoint(ar);
  visitLoopState(ar, s);
  bool flow = bool(s.saveFlow);
  ar.value("run.hasFlow", flow);
  if constexpr (Ar::loading) {
    if (flow != bool(s.loadFlow)) throw std::runtime_error("checkpoint: flow state present in one of run and file only");
    if (flow) s.loadFlow(ar);
  } else {
    if (flow) s.saveFlow(ar);
  }
}

}  // namespace

std::string restartInvariantToml(const FlappingCase& c) {
  FlappingCase k = c;
  k.periods = 0;
  k.averageFirst = k.averageLast = 0;
  k.plots = false;
  k.checkpointEveryPeriods = k.checkpointEveryMinutes = 0;
  return k.resolvedToml();
}

std::string buildId() {
#ifdef __VERSION__
  const std::string compiler = __VERSION__;
#else
  const std::string compiler = "unknown compiler";
#endif
  return fmt::format("compiler {}, Kokkos {}.{}.{}, {}", compiler, KOKKOS_VERSION / 10000, KOKKOS_VERSION / 100 % 100,
                     KOKKOS_VERSION % 100, Kokkos::DefaultExecutionSpace::name());
}

bool CheckpointSchedule::due(long step) const {
  if (!enabled()) return false;
  if (step >= total_) return true;
  if (steps_ > 0 && step % steps_ == 0) return true;
  return minutes_ > 0 &&
         std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= 60 * minutes_;
}

CheckpointWritten writeCheckpoint(const fs::path& dir, const CheckpointIdentity& id, long step, double t_s,
                                  const RunState& s) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path path = dir / kCheckpointName, prev = dir / kPreviousCheckpointName;
  CheckpointWritten w;
  w.path = path.string();
  w.bytes = output::writeAtomically(path.string(), [&](const std::string& tmp) {
    CheckpointWriter out(tmp);
    out.text("header", headerOf(id, step, t_s).dump(1));
    visitRunState(out, s);
    out.finish();
    // the complete new file is on disk: the current one becomes the previous
    std::error_code ec;
    if (fs::exists(path, ec)) fs::rename(path, prev);
  });
  w.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return w;
}

FoundCheckpoint findRestartCheckpoint(const fs::path& dir, const CheckpointIdentity& id) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw CaseError(fmt::format("--restart {}: no such folder (give the output folder of the run to continue)",
                                dir.string()));
  std::string skipped;
  for (const char* name : {kCheckpointName, kPreviousCheckpointName}) {
    const fs::path path = dir / name;
    if (!fs::exists(path, ec)) continue;
    if (const std::string bad = CheckpointReader::verify(path.string()); !bad.empty()) {
      skipped += fmt::format("{}{}: {}", skipped.empty() ? "" : "; ", path.string(), bad);
      continue;
    }
    const auto h = nlohmann::json::parse(CheckpointReader::headerText(path.string()));
    if (const auto why = mismatches(h, id); !why.empty()) {
      std::string list;
      for (const auto& w : why) list += "\n  - " + w;
      throw CaseError(fmt::format("--restart {}: {} was written by another case, build or grid and cannot continue "
                                  "this one:{}\n  continue with the case (and build) that wrote it, or start afresh "
                                  "with --out {} --overwrite",
                                  dir.string(), path.string(), list, dir.string()));
    }
    FoundCheckpoint f{path.string(), h.at("step").get<long>(), h.at("t_s").get<double>()};
    if (f.step > id.totalSteps)
      throw CaseError(fmt::format("--restart {}: {} is at step {}, beyond the {} steps of this case; raise "
                                  "case.periods to continue it",
                                  dir.string(), path.string(), f.step, id.totalSteps));
    if (!skipped.empty()) fmt::print(stderr, "warning: skipped {}; continuing from {}\n", skipped, path.string());
    return f;
  }
  throw CaseError(fmt::format("--restart {}: no intact checkpoint to continue from ({}); a run writes {} with "
                              "output.checkpoint_every_periods or _minutes, and when stopped by SIGINT/SIGTERM",
                              dir.string(), skipped.empty() ? std::string("none there") : skipped, kCheckpointName));
}

void loadCheckpoint(const FoundCheckpoint& f, const RunState& s) {
  CheckpointReader in(f.path);
  std::string header;
  in.text("header", header);
  visitRunState(in, s);
  std::uint64_t sum = 0;
  in.value("end", sum);  // verified by findRestartCheckpoint
}

nlohmann::json RunCheckpoints::write(long step, double t_s) {
  const auto w = writeCheckpoint(dir_, id_, step, t_s, state_);
  schedule_.written();
  if (!quiet_ && !isatty(fileno(stdout)))
    fmt::print("  checkpoint at step {}: {} ({:.1f} MB in {:.2f} s)\n", step, w.path, double(w.bytes) / 1e6, w.seconds);
  return {{"path", w.path}, {"step", step}, {"bytes", w.bytes}, {"write_s", w.seconds}};
}

nlohmann::json RunCheckpoints::writeOnStop(long step, double t_s) {
  try {
    return write(step, t_s);
  } catch (const std::exception& e) {
    fmt::print(stderr, "warning: no checkpoint written: {}\n", e.what());
    return nullptr;
  }
}

void RunCheckpoints::load(const FoundCheckpoint& f, double period_s) {
  const auto t0 = std::chrono::steady_clock::now();
  loadCheckpoint(f, state_);
  if (!quiet_)
    fmt::print("continuing from {} at step {} (t = {:.4g} ms, period {:.2f}; loaded in {:.2f} s)\n", f.path, f.step,
               f.t_s * 1e3, f.t_s / period_s,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace wingbeat
