#include "src/run/RankedRun.hpp"
#include <fmt/format.h>
#include <cstdio>
#include <exception>
#include "src/case/CaseReader.hpp"
#include "kernels/lattice/PhaseTimer.hpp"
#include "src/parallel/HierarchySlices.hpp"
#include "src/parallel/Ranks.hpp"

namespace wingbeat {

int slabGranule(const FlappingCase& c) {
  const bool snapshots = c.backend == Backend::Lbm && (c.vtkEveryPeriods > 0 || !c.vtkPhases.empty());
  return snapshots ? c.vtkStride : 1;
}

int nestedCutAxis(const FlappingCase& c) {
  return c.cutAxis == CutAxis::Y ? 1 : c.cutAxis == CutAxis::Z ? 2 : -1;
}

namespace {

/// Nested grids on several ranks: the hierarchy must split (src/parallel/HierarchySlices.hpp),
/// with the cuts on whole output cells of the flow snapshots.
template <class Refuse>
void refuseNestedSplit(const FlappingCase& c, const kernels::refinement::HierarchySpec& spec, int ranks,
                       const Refuse& refuse) {
  try {
    (void)parallel::nestedCut(spec, ranks, nestedCutAxis(c), slabGranule(c));
  } catch (const std::invalid_argument& e) {
    refuse(fmt::format("the nested grids cannot be split: {}", e.what()));
  }
}

}  // namespace

void refuseOnRanks(const FlappingCase& c, int n, int zPlanes, const kernels::refinement::HierarchySpec* nested) {
  if (n == 1) return;
  const auto refuse = [&](const std::string& why) {
    throw CaseError(fmt::format("{}: {} ranks: {}", c.sourcePath, n, why));
  };
  if (c.backend != Backend::Lbm) refuse("the quasi-steady backend runs on one process; start it without mpirun");
  if (c.checkpointEveryMinutes > 0)
    refuse("output.checkpoint_every_minutes would checkpoint the ranks at different steps; use "
           "output.checkpoint_every_periods");
  if (nested) return refuseNestedSplit(c, *nested, n, refuse);
  if (c.cutAxis == CutAxis::Y)
    refuse("lbm.cut_axis = \"y\" applies to nested grids (lbm.levels > 1); one uniform grid is cut along z");
  const int granule = slabGranule(c), groups = (zPlanes + granule - 1) / granule;
  if (zPlanes < n)
    refuse(fmt::format("the grid has {} planes along z and each rank needs at least one; use at most {} ranks",
                       zPlanes, zPlanes));
  if (groups < n)
    refuse(fmt::format("the grid has {} planes along z, cut on whole output cells of output.vtk_stride = {} planes: "
                       "at most {} ranks; use fewer ranks or a smaller output.vtk_stride",
                       zPlanes, granule, groups));
}

std::filesystem::path rankDirectory(const std::filesystem::path& dir) {
  const int r = parallel::worldRank();
  return r == 0 ? dir : dir / "ranks" / std::to_string(r);
}

void openOnRootFirst(const std::function<void()>& open) {
  std::exception_ptr err;
  const auto attempt = [&] {
    try {
      open();
    } catch (...) {
      err = std::current_exception();
    }
  };
  if (parallel::rootRank()) attempt();
  const int rootFailed = parallel::maxOverRanks(err ? 1 : 0);
  if (!rootFailed && !parallel::rootRank()) attempt();
  const int anyFailed = rootFailed ? 1 : parallel::maxOverRanks(err ? 1 : 0);
  if (!anyFailed) return;
  if (err && parallel::rootRank()) std::rethrow_exception(err);
  if (err) {  // only rank 0 prints the errors that end a run: this rank's own reason goes first
    try {
      std::rethrow_exception(err);
    } catch (const std::exception& e) {
      fmt::print(stderr, "rank {}: {}\n", parallel::worldRank(), e.what());
    }
  }
  throw CaseError("a rank other than 0 refused its output folder (its message above)");
}

void addRankTimings(nlohmann::json& j, bool quiet) {
  if (parallel::worldSize() == 1) return;
  using kernels::Phase;
  const auto& t = kernels::phaseTimer();
  std::vector<double> mine{t.total_s(), t.other_s()};
  for (int p = 0; p < kernels::kPhaseCount; ++p) mine.push_back(t.seconds(Phase(p)));
  const auto all = parallel::gatherOnRoot(mine);
  if (!parallel::rootRank()) return;
  if (!quiet) fmt::print("phase times per rank:\n");
  const std::size_t n = mine.size();
  nlohmann::json per = nlohmann::json::array();
  for (int r = 0; r < parallel::worldSize(); ++r) {
    const double* v = all.data() + n * std::size_t(r);
    nlohmann::json one{{"total_s", v[0]}, {"other", v[1]}};
    std::string line = fmt::format("  rank {}: {:.3g} s:", r, v[0]);
    for (int p = 0; p < kernels::kPhaseCount; ++p) {
      one[kernels::phaseKey(Phase(p))] = v[2 + p];
      if (v[2 + p] > 0.01 * v[0])
        line += fmt::format(" {} {:.1f} %,", kernels::phaseKey(Phase(p)), 100.0 * v[2 + p] / v[0]);
    }
    per.push_back(one);
    if (!quiet) fmt::print("{}\n", line.substr(0, line.size() - (line.back() == ',' ? 1 : 0)));
  }
  j["timing_per_rank"] = per;
}

int agreedStopSignal(int localSignal) { return parallel::maxOverRanks(localSignal); }

}  // namespace wingbeat
