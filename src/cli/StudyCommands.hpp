// Implements: the set-up and dispatch of the two study commands, which run `wingbeat run` once per
// member: `wingbeat sweep` (cartesian product of case settings, locally or on a cluster;
// src/cli/Sweep.hpp, src/cli/SweepCluster.hpp) and `wingbeat converge` (a ladder of one key:
// observed order, Richardson, GCI; src/cli/Converge.hpp).
#pragma once
#include "src/cli/Converge.hpp"
#include "src/cli/Sweep.hpp"
#include "src/cli/SweepCluster.hpp"

namespace CLI {
class App;
}

namespace wingbeat::cli {

struct SweepCommandOptions {
  SweepOptions sweep;
  SweepClusterOptions cluster;
  bool noPlot = false;
};
/// Adds the `sweep` subcommand to `app`; returns it (true when given).
CLI::App* addSweepCommand(CLI::App& app, SweepCommandOptions& o);
/// Runs the sweep on the cluster when its options ask for it, else locally; returns the exit code.
int sweepCommand(const SweepCommandOptions& o, int threads);

struct ConvergeCommandOptions {
  ConvergeOptions converge;
  bool noPlot = false;
};
/// Adds the `converge` subcommand to `app`; returns it (true when given).
CLI::App* addConvergeCommand(CLI::App& app, ConvergeCommandOptions& o);
/// Runs the convergence study; returns the exit code.
int convergeCommand(const ConvergeCommandOptions& o, int threads);

}  // namespace wingbeat::cli
