// Implements: src/cli/RunCommand.hpp.
#include "src/cli/RunCommand.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include "src/case/CaseReader.hpp"
#include "src/case/FlappingCase.hpp"
#include "src/case/TaylorGreenCase.hpp"
#include "src/cli/HostThreads.hpp"
#include "src/flow/Precision.hpp"
#include "src/run/MemoryEstimate.hpp"

namespace wingbeat::cli {
namespace {

/// A Taylor-Green box beyond the available memory is refused before Kokkos allocates it.
void checkTaylorGreenMemory(const TaylorGreenCase& c, const std::string& path) {
  MemoryEstimate m;
  const double cells = double(c.cells) * c.cells * c.thicknessCells;
  addLatticeLevel(m, "", cells, c.precision == Precision::Double ? 8 : 4);
  refuseBeyondAvailable(m, availableMemoryBytes(), path, "fewer domain.cells or domain.thickness_cells reduce it");
}

int runFlapping(CaseReader& reader, RunCommandOptions& o, int threads) {
  auto fc = FlappingCase::read(reader, o.casePath);
  reader.finish();
  KokkosSession k(threads);
  o.run.threads = concurrency();
  if (!o.run.quiet)
    fmt::print("wingbeat run {} ({} execution space, {} threads)\n", o.casePath, execSpaceName(), concurrency());
  const auto r = runFlappingCase(fc, o.run);
  if (r.status == "interrupted") return 128 + r.signal;
  return r.status == "finished" ? 0 : 1;
}

int runTaylorGreen(CaseReader& reader, const RunCommandOptions& o, int threads) {
  auto c = TaylorGreenCase::read(reader);
  reader.finish();
  (void)c.setup();  // unit checks before anything runs
  checkTaylorGreenMemory(c, o.casePath);
  KokkosSession k(threads);
  fmt::print("wingbeat run {} ({} execution space, {} threads)\n", o.casePath, execSpaceName(), concurrency());
  return runTaylorGreenCase(c);
}

}  // namespace

CLI::App* addRunCommand(CLI::App& app, RunCommandOptions& o) {
  auto* run = app.add_subcommand("run", "run a case file");
  run->add_option("case", o.casePath, "case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", o.run.outDir, "output directory (default runs/<case name>)");
  run->add_flag("--quiet", o.run.quiet, "no progress or result lines (errors only)");
  auto* overwrite =
      run->add_flag("--overwrite", o.run.overwrite, "replace another run's outputs in the output directory");
  run->add_option("--restart", o.run.restartDir, "continue the run in this output folder from its newest checkpoint")
      ->excludes(overwrite);
  return run;
}

int runCommand(RunCommandOptions& o, int threads) {
  auto reader = CaseReader::fromFile(o.casePath);
  const std::string kind = reader.string("case.kind", std::nullopt, {"flapping", "taylor-green"});
  if (kind == "flapping") return runFlapping(reader, o, threads);
  return runTaylorGreen(reader, o, threads);
}

}  // namespace wingbeat::cli
