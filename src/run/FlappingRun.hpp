// Implements: `wingbeat run` of a flapping case (src/case/FlappingCase.hpp): builds the
// kinematics (coupling/FourierSeries, SampledSignal, RampedSignal), the hinge, the mass
// properties and the aerodynamic backend (LBM: src/flow/LbmWingBackend.hpp on the grid of
// src/flow/layout/FlappingGrid.hpp; quasi-steady: coupling/aero/QuasiSteadyBackend.hpp), marches the coupled
// problem with coupling::FsiDriver (MODEL.md §11), and writes into the run directory
//   case.toml        the resolved case,
//   timeseries.csv   t, phi, theta and rates, F_ae (F0), F_L, M_ae (Fb), M_ae,Z, M_drv, F_Z,
//                    yHat_cp, zHat_cp, P_ae,Z, P_ae,y, P_in, P_hg (SI; header names carry units),
//   summary.json     cycle averages over the averaged periods + run metadata; status
//                    "running" (republished at each finished period), then "finished",
//                    "diverged", "interrupted" (SIGINT/SIGTERM) or "failed",
//   vtk/             flow fields and wing surface (.pvd series) when asked for,
//   checkpoint.bin   the last checkpoint (and checkpoint.prev.bin the one before) when
//                    output.checkpoint_every_* asks for them, and on SIGINT/SIGTERM
//                    (src/run/RunCheckpoint.hpp); RunOptions::restartDir continues from one,
//   plots/           PNG plots (output/plot_run.py),
// and prints the headline results. Every input check (file contents, inertia, tau, memory) runs
// before the run directory is touched; the directory is locked while the run lives
// (src/run/RunDirectory.hpp). Progress: one updating line on a terminal, plain log lines
// otherwise, nothing with quiet. Units: SI. Test: tests/src/test_FlappingRun.cpp
#pragma once
#include <string>
#include "src/case/FlappingCase.hpp"

namespace wingbeat {

struct RunOptions {
  std::string outDir;  ///< empty: runs/<case name>
  bool quiet = false;
  bool overwrite = false;  ///< replace another run's outputs in outDir (else refused)
  std::string restartDir{};  ///< continue the run in this folder from its newest checkpoint
  int threads = 1;         ///< host threads (for the run-time estimate)
  /// > 0: stop after this many coupling steps, no cycle averages (status "stopped"; bench).
  long maxSteps = 0;
  /// > 0: check the case as if it ran on this many MPI ranks (sweep --ranks-per-case);
  /// 0: the ranks this process runs with.
  int ranks = 0;
};

/// Headline numbers of a finished run (also in summary.json).
struct RunResult {
  std::string status;  ///< "finished", "diverged", "interrupted", "failed" or "stopped" (RunOptions::maxSteps)
  double meanLift_uN = 0, thetaMax_deg = 0, meanPower_mW = 0, wall_s = 0, mlups = 0;
  std::string outDir;
  int signal = 0;  ///< SIGINT/SIGTERM that stopped the run ("interrupted"), else 0
};

/// Every check of runFlappingCase that needs no output folder (planform and CSV contents,
/// inertia, hinge table, tau, memory, and the split over `ranks` MPI ranks when > 0, else
/// over the ranks of this process); throws CaseError. Used by `wingbeat sweep` before it runs
/// any case.
void checkFlappingCase(const FlappingCase& c, int threads, int ranks = 0);

/// Throws CaseError for inputs that cannot run, before anything is written.
RunResult runFlappingCase(const FlappingCase& c, const RunOptions& opt);

}  // namespace wingbeat
