// Implements: `wingbeat plot DIR [--compare OTHER]` and the plot step of `wingbeat sweep`: runs
// the Python plot scripts of output/ (plot_run.py: θ, φ, F_L, F_Z, M_ae,y, M_drv, the power
// terms [E11]-[E14] and the centre of pressure [E8] of one run directory; plot_sweep.py: θ_max
// and mean F_L against k_h from sweep.csv). Interpreter: $WINGBEAT_PYTHON, else /usr/bin/python3;
// scripts: $WINGBEAT_PLOT_SCRIPTS, else the source tree's output/ (compile definition
// WINGBEAT_SOURCE_DIR). Units: none here (the scripts plot SI data in µN, µN·m, mW, ms or t/T).
// Test: tests/output/test_Plots.cpp
#pragma once
#include <string>

namespace CLI {
class App;
}

namespace wingbeat::cli {

/// Exit codes of the plot functions besides the script's own.
inline constexpr int kPlotBadInput = 2;  ///< the directory or its data file is missing
inline constexpr int kPlotNoPython = 3;  ///< no python3, or it lacks numpy/matplotlib

/// The interpreter used ($WINGBEAT_PYTHON or /usr/bin/python3).
std::string plotPython();
/// Full path of a script in the plot-script folder.
std::string plotScript(const std::string& name);
/// True when the interpreter starts and imports numpy and matplotlib; otherwise `why` says what
/// is missing and how to install it.
bool plottingAvailable(std::string* why = nullptr);

/// Writes DIR/plots/{pitch,lift,moment,power,cop}.png from DIR/timeseries.csv (and summary.json);
/// with `compareDir` the second run is overlaid (dashed) and the PNGs go to DIR/plots/ with a
/// `compare_` prefix. Returns 0 on success, kPlotBadInput, kPlotNoPython, or the script's code.
int plotRun(const std::string& dir, const std::string& compareDir = "");
/// Writes the sweep plots (theta_max_vs_kh.png, lift_vs_kh.png) from SWEEPDIR/sweep.csv.
int plotSweep(const std::string& sweepDir);
/// output/plot_convergence.py DIR (DIR/convergence.json of `wingbeat converge`): DIR/plots/convergence_*.png.
int plotConvergence(const std::string& convergeDir);

struct PlotCommandOptions {
  std::string dir, compareDir;
};
/// Adds the `plot` subcommand to `app`; returns it (true when given).
CLI::App* addPlotCommand(CLI::App& app, PlotCommandOptions& o);

}  // namespace wingbeat::cli
