#include "src/cli/PlotCommand.hpp"
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>
#include "src/cli/Subprocess.hpp"

#ifndef WINGBEAT_SOURCE_DIR
#define WINGBEAT_SOURCE_DIR "."
#endif

namespace fs = std::filesystem;

namespace wingbeat::cli {

std::string plotPython() {
  const char* p = std::getenv("WINGBEAT_PYTHON");
  return (p && *p) ? std::string(p) : std::string("/usr/bin/python3");
}

std::string plotScript(const std::string& name) {
  const char* d = std::getenv("WINGBEAT_PLOT_SCRIPTS");
  const fs::path dir = (d && *d) ? fs::path(d) : fs::path(WINGBEAT_SOURCE_DIR) / "output";
  return (dir / name).string();
}

bool plottingAvailable(std::string* why) {
  const std::string py = plotPython();
  const int rc = runProcess({py, "-c", "import numpy, matplotlib; matplotlib.use('Agg'); import matplotlib.pyplot"},
                            "", true);
  if (rc == 0) return true;
  if (why) {
    if (rc == kSpawnFailed)
      *why = "cannot start the Python interpreter '" + py +
             "' (install python3, or set WINGBEAT_PYTHON to a python3 with numpy and matplotlib)";
    else
      *why = "'" + py +
             "' cannot import numpy and matplotlib (Debian: apt-get install python3-numpy python3-matplotlib; "
             "or set WINGBEAT_PYTHON to a python3 that has them)";
  }
  return false;
}

namespace {
int runScript(const std::string& script, const std::vector<std::string>& args) {
  if (!fs::exists(script)) {
    std::cerr << "error: plot script not found: " << script
              << " (set WINGBEAT_PLOT_SCRIPTS to the folder holding plot_run.py and plot_sweep.py)\n";
    return kPlotBadInput;
  }
  std::string why;
  if (!plottingAvailable(&why)) {
    std::cerr << "error: plotting needs Python 3 with numpy and matplotlib: " << why << "\n";
    return kPlotNoPython;
  }
  std::vector<std::string> argv{plotPython(), script};
  argv.insert(argv.end(), args.begin(), args.end());
  const int rc = runProcess(argv);
  if (rc != 0) std::cerr << "error: " << script << " exited with code " << rc << "\n";
  return rc;
}

bool hasFile(const std::string& dir, const char* file, const char* what) {
  if (fs::is_regular_file(fs::path(dir) / file)) return true;
  std::cerr << "error: " << (fs::path(dir) / file).string() << " not found (" << what << ")\n";
  return false;
}
}  // namespace

int plotRun(const std::string& dir, const std::string& compareDir) {
  if (!hasFile(dir, "timeseries.csv", "not a run directory of `wingbeat run`")) return kPlotBadInput;
  std::vector<std::string> args{dir};
  if (!compareDir.empty()) {
    if (!hasFile(compareDir, "timeseries.csv", "the --compare directory is not a run directory")) return kPlotBadInput;
    args.insert(args.end(), {"--compare", compareDir});
  }
  return runScript(plotScript("plot_run.py"), args);
}

int plotSweep(const std::string& sweepDir) {
  if (!hasFile(sweepDir, "sweep.csv", "not a sweep directory of `wingbeat sweep`")) return kPlotBadInput;
  return runScript(plotScript("plot_sweep.py"), {sweepDir});
}

int plotConvergence(const std::string& convergeDir) {
  if (!hasFile(convergeDir, "convergence.json", "not a directory of `wingbeat converge`")) return kPlotBadInput;
  return runScript(plotScript("plot_convergence.py"), {convergeDir});
}

CLI::App* addPlotCommand(CLI::App& app, PlotCommandOptions& o) {
  auto* plot = app.add_subcommand("plot", "plot a run directory (DIR/plots/*.png) with output/plot_run.py");
  plot->add_option("dir", o.dir, "run directory of `wingbeat run --out DIR`")->required()->check(CLI::ExistingDirectory);
  plot->add_option("--compare", o.compareDir, "second run directory, overlaid")->check(CLI::ExistingDirectory);
  return plot;
}

}  // namespace wingbeat::cli
