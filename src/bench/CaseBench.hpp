// Implements: `wingbeat bench --case CASE.toml --steps N`: the coupled run of a flapping case
// (src/run/FlappingRun.hpp) for N coupling steps (= finest-level steps on nested grids), its
// MLUPS (cell updates of all levels per wall second of the step loop), the wall time per
// phase (kernels/lattice/PhaseTimer.hpp), and, in the same process at the same collision, precision
// and thread count, the bulk kernel's MLUPS (src/bench/LatticeBench.hpp) with the coupled
// run's share of it. `set` holds case overrides "key=value" (src/cli/TomlOverride.hpp), e.g.
// lbm.cells_per_chord=8. Flow-field (VTK) output and plots are switched off.
// On several MPI ranks (`mpirun -np R wingbeat --threads T bench --case ...`, a uniform grid):
// the coupled run is the decomposed one (src/parallel/mpi/SlabBodyFlow.hpp); the bulk reference
// is the same kernel run on every rank at once, T threads each, its MLUPS summed over the ranks
// (the machine's bulk rate at R x T); the result adds the halo bytes per rank and step, the
// exchange time per step (slowest rank) and every rank's phase times. Rank 0 reports.
// Units: MLUPS = 1e6 cell updates per second; seconds; bytes.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wingbeat::bench {

struct CaseBenchOptions {
  std::string casePath;
  std::vector<std::string> set;  ///< "key=value" overrides of the case
  long steps = 200;
  int bulkN = 128;               ///< cells per side of the periodic bulk box
  int bulkSteps = 10;
};

struct CaseBenchResult {
  double mlups = 0, bulkMlups = 0, shareOfBulk = 0, loopWall_s = 0;
  double cellUpdatesPerStep = 0;
  long steps = 0;
  int threads = 0;               ///< per rank
  int ranks = 1;
  double haloBytesPerRankStep = 0, haloMsPerStep = 0;  ///< several ranks: rank 0's bytes, slowest rank's time
  std::string collision, precision;
  nlohmann::json grid, timing, timingPerRank;  ///< timing: rank 0's
  nlohmann::json json() const;
  /// The breakdown line(s) bench prints.
  std::string text() const;
};

/// Throws CaseError / std::invalid_argument for a case or override that cannot run.
CaseBenchResult caseBench(const CaseBenchOptions& o);

}  // namespace wingbeat::bench
