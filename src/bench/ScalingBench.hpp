// Implements: `wingbeat bench --scaling`: strong scaling over host threads 1..N of the bulk
// kernel (periodic n^3 box) and of one coupled case, problem-size scaling of the bulk kernel
// (n^3 for the listed n) and of the coupled case (the listed cells per mean chord), each point
// one child `wingbeat --threads T bench ... --json` (a Kokkos process has one thread count).
// Writes OUT/scaling.json, OUT/scaling.csv (one row per point: kind, threads, size, mlups,
// share_of_bulk, parallel efficiency, seconds per phase) and the plots of
// output/plot_scaling.py (OUT/scaling_threads.png, scaling_size.png, scaling_phases.png).
// Parallel efficiency E(T) = MLUPS(T) / (T MLUPS(1)). With `ranks` (R1, R2, ...) it also runs
// the coupled case on R ranks x (N / R) threads through `launcher` (`LAUNCHER -np R wingbeat
// --threads T bench --case ...`, src/bench/CaseBench.hpp): kind "case", scan "ranks", with the
// halo bytes per rank and step and the exchange time per step (plot scaling_ranks.png).
// Units: MLUPS, seconds, bytes.
#pragma once
#include <string>
#include <vector>

namespace wingbeat::bench {

struct ScalingOptions {
  int maxThreads = 0;               ///< 0: all cores
  std::vector<int> sizes = {32, 64, 128, 192, 256};
  int threadsN = 128;               ///< bulk box side of the thread scan
  int bulkSteps = 10;
  std::string casePath = "cases/quickstart.toml";
  std::vector<std::string> set;     ///< overrides of the case
  std::vector<int> resolutions = {6, 8, 10, 12, 16};  ///< lbm.cells_per_chord of the size scan
  long caseSteps = 40;
  std::string collision = "cumulant", precision = "float";
  std::string outDir = "scaling";
  std::vector<int> ranks;           ///< empty: no ranks x threads scan
  std::string launcher = "mpirun --bind-to none";  ///< words before "-np R"
};

/// Returns 0 when every point ran (and the plots were written where Python is available).
int scalingBench(const ScalingOptions& o);

}  // namespace wingbeat::bench
