// Implements: src/cli/StudyCommands.hpp.
#include "src/cli/StudyCommands.hpp"
#include <CLI/CLI.hpp>

namespace wingbeat::cli {

CLI::App* addSweepCommand(CLI::App& app, SweepCommandOptions& o) {
  auto* sweep = app.add_subcommand("sweep", "parameter sweep of a case file (sweep.csv + plots)");
  sweep->add_option("case", o.sweep.casePath, "base case file (TOML), may hold a [sweep] table")
      ->required()->check(CLI::ExistingFile);
  sweep->add_option("--set", o.sweep.set, "key=v1,v2,... (repeat --set per key), e.g. hinge.k_h=1e-6,2e-6")
      ->allow_extra_args(false);
  sweep->add_option("--jobs", o.sweep.jobs, "cases run at a time (default: [sweep] jobs, else 1)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--out", o.sweep.outDir, "sweep directory (default sweep_<case name>)");
  sweep->add_flag("--no-plot", o.noPlot, "skip the sweep plots");
  addSweepClusterOptions(*sweep, o.cluster);
  return sweep;
}

int sweepCommand(const SweepCommandOptions& o, int threads) {
  if (wantsClusterMode(o.cluster)) return sweepClusterCommand(o.sweep, o.cluster, threads, !o.noPlot);
  return sweepCommand(o.sweep, threads, !o.noPlot);
}

CLI::App* addConvergeCommand(CLI::App& app, ConvergeCommandOptions& o) {
  auto& c = o.converge;
  auto* conv = app.add_subcommand("converge", "convergence study over a ladder of one key (convergence.csv/json + plots)");
  conv->add_option("case", c.casePath, "base case file (TOML)")->required()->check(CLI::ExistingFile);
  conv->add_option("--set", c.set, "key=v1,v2,... (repeat); the first is the ladder, e.g. lbm.cells_per_chord=8,12,16")
      ->allow_extra_args(false);
  conv->add_option("--ladder", c.ladderKey, "the ladder key (default: the first --set)");
  conv->add_option("--measure", c.measure, "h = 1/value (inverse) or value (direct); auto infers it from the key")
      ->check(CLI::IsMember({"auto", "inverse", "direct"}));
  conv->add_option("--order", c.formalOrder, "formal order of the error in h (default 2)")->check(CLI::PositiveNumber);
  conv->add_option("--jobs", c.jobs, "members run at a time (default 1)")->check(CLI::Range(1, 1024));
  conv->add_option("--out", c.outDir, "directory (default converge_<case name>)");
  conv->add_flag("--no-plot", o.noPlot, "skip the convergence plots");
  return conv;
}

int convergeCommand(const ConvergeCommandOptions& o, int threads) {
  return convergeCommand(o.converge, threads, !o.noPlot);
}

}  // namespace wingbeat::cli
