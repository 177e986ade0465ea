// Implements: `wingbeat run CASE.toml [--out DIR] [--quiet] [--overwrite | --restart DIR]`: reads
// the case file, refuses bad input before Kokkos starts, then runs a flapping case
// (src/run/FlappingRun.hpp) or a Taylor-Green case (src/case/TaylorGreenCase.hpp).
#pragma once
#include <string>
#include "src/run/FlappingRun.hpp"

namespace CLI {
class App;
}

namespace wingbeat::cli {

struct RunCommandOptions {
  std::string casePath;
  RunOptions run;
};
/// Adds the `run` subcommand to `app`; returns it (true when given).
CLI::App* addRunCommand(CLI::App& app, RunCommandOptions& o);
/// Runs the case with `threads` host threads (-1: default); returns the exit code: 0 finished,
/// 1 failed or diverged, 128 + signal when stopped by a signal. Throws CaseError on bad input.
int runCommand(RunCommandOptions& o, int threads);

}  // namespace wingbeat::cli
