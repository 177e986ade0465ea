// wingbeat: command-line entry point (CLI11). Subcommands: run, validate, bench, plot, sweep, converge, keys.
// Exit codes: 0 success / passed; 1 a runtime failure (validation out of tolerance, diverged or
// failed run); 2 bad input (any command-line error, a refused case file), before anything runs;
// 128 + signal for a run stopped by SIGINT (130) or SIGTERM (143) after its partial outputs.
#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>
#include <fmt/format.h>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>
#include "src/case/CaseReader.hpp"
#include "src/run/MemoryEstimate.hpp"
#include "src/flow/Precision.hpp"
#include "src/case/TaylorGreenCase.hpp"
#include "src/run/FlappingRun.hpp"
#include "src/cli/BenchCommand.hpp"
#include "src/cli/Converge.hpp"
#include "src/cli/KeysCommand.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/cli/Sweep.hpp"
#include "src/cli/SweepCluster.hpp"
#include "src/validate/Cases.hpp"

namespace {

struct KokkosSession {
  explicit KokkosSession(int threads) {
    // libgomp already read OMP_PROC_BIND at load time; unset means "false" (no binding).
    // Saying so silences Kokkos' advice; set OMP_PROC_BIND=spread OMP_PLACES=threads to bind.
    setenv("OMP_PROC_BIND", "false", 0);
    Kokkos::InitArguments args;
    args.num_threads = threads;
    Kokkos::initialize(args);
  }
  ~KokkosSession() { Kokkos::finalize(); }
};

std::string execSpaceName() { return Kokkos::DefaultExecutionSpace::name(); }
int concurrency() { return Kokkos::DefaultExecutionSpace::concurrency(); }

/// --threads: 1 ... the hardware's threads (Kokkos' OpenMP pool cannot grow beyond what it was
/// sized for, and 0 would silently mean "default").
std::string checkThreads(const std::string& s) {
  const unsigned hw = std::thread::hardware_concurrency();
  int n = 0;
  try {
    std::size_t pos = 0;
    n = std::stoi(s, &pos);
    if (pos != s.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    return "--threads " + s + ": not an integer";
  }
  if (n < 1) return "--threads " + s + ": must be at least 1";
  if (hw > 0 && unsigned(n) > hw)
    return fmt::format("--threads {}: this machine has {} hardware threads; give at most {}", n, hw, hw);
  return {};
}

/// A Taylor-Green box beyond the available memory is refused before Kokkos allocates it.
void checkTaylorGreenMemory(const wingbeat::TaylorGreenCase& c, const std::string& path) {
  wingbeat::MemoryEstimate m;
  const double cells = double(c.cells) * c.cells * c.thicknessCells;
  wingbeat::addLatticeLevel(m, "", cells, c.precision == wingbeat::Precision::Double ? 8 : 4);
  wingbeat::refuseBeyondAvailable(m, wingbeat::availableMemoryBytes(), path,
                                  "fewer domain.cells or domain.thickness_cells reduce it");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wingbeat: lattice-Boltzmann simulator of passively pitching flapping wings"};
  app.require_subcommand(1);
  int threads = -1;
  app.add_option("--threads", threads, "host threads, 1 ... hardware threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Validator(checkThreads, "1..hardware threads"));

  // run
  auto* run = app.add_subcommand("run", "run a case file");
  std::string casePath;
  wingbeat::RunOptions ropt;
  run->add_option("case", casePath, "case file (TOML)")->required()->check(CLI::ExistingFile);
  run->add_option("--out", ropt.outDir, "output directory (default runs/<case name>)");
  run->add_flag("--quiet", ropt.quiet, "no progress or result lines (errors only)");
  auto* overwrite = run->add_flag("--overwrite", ropt.overwrite, "replace another run's outputs in the output directory");
  run->add_option("--restart", ropt.restartDir, "continue the run in this output folder from its newest checkpoint")
      ->excludes(overwrite);

  // validate
  auto* val = app.add_subcommand("validate", "run a verification case of VALIDATION.md");
  std::string valName, jsonPath;
  wingbeat::validate::Options vopt;
  val->add_option("case", valName, "case name")->required()->check(CLI::IsMember(wingbeat::validate::caseNames()));
  val->add_option("--json", jsonPath, "also write the result as JSON to this file");
  val->add_option("--collision", vopt.collision, "collision operator")->check(CLI::IsMember({"cumulant", "bgk"}));
  val->add_option("--precision", vopt.precision, "storage precision")->check(CLI::IsMember({"float", "double"}));
  val->add_flag("--quick", vopt.quick, "the small version used by the test suite");
  val->add_flag("--refined", vopt.refined, "sphere-drag: sphere inside a refined patch vs the uniform fine grid");

  // bench
  auto* bench = app.add_subcommand("bench", "bulk kernel MLUPS and roofline; --case: a coupled run against it; --scaling");
  wingbeat::cli::BenchCommandOptions bopt;
  wingbeat::cli::addBenchOptions(*bench, bopt);

  // plot: Python/matplotlib plots of a run directory
  auto* plot = app.add_subcommand("plot", "plot a run directory (DIR/plots/*.png) with output/plot_run.py");
  std::string plotDir, plotCompare;
  plot->add_option("dir", plotDir, "run directory of `wingbeat run --out DIR`")->required()->check(CLI::ExistingDirectory);
  plot->add_option("--compare", plotCompare, "second run directory, overlaid")->check(CLI::ExistingDirectory);

  // sweep: cartesian product of case settings, one `wingbeat run` per case
  auto* sweep = app.add_subcommand("sweep", "parameter sweep of a case file (sweep.csv + plots)");
  wingbeat::cli::SweepOptions sopt;
  bool sweepNoPlot = false;
  sweep->add_option("case", sopt.casePath, "base case file (TOML), may hold a [sweep] table")
      ->required()->check(CLI::ExistingFile);
  sweep->add_option("--set", sopt.set, "key=v1,v2,... (repeat --set per key), e.g. hinge.k_h=1e-6,2e-6")
      ->allow_extra_args(false);
  sweep->add_option("--jobs", sopt.jobs, "cases run at a time (default: [sweep] jobs, else 1)")->check(CLI::Range(1, 1024));
  sweep->add_option("--out", sopt.outDir, "sweep directory (default sweep_<case name>)");
  sweep->add_flag("--no-plot", sweepNoPlot, "skip the sweep plots");
  wingbeat::cli::SweepClusterOptions sweepCluster;
  wingbeat::cli::addSweepClusterOptions(*sweep, sweepCluster);

  // converge: a ladder of one key through the sweep, observed order, Richardson, GCI
  auto* conv = app.add_subcommand("converge", "convergence study over a ladder of one key (convergence.csv/json + plots)");
  wingbeat::cli::ConvergeOptions copt;
  bool convNoPlot = false;
  conv->add_option("case", copt.casePath, "base case file (TOML)")->required()->check(CLI::ExistingFile);
  conv->add_option("--set", copt.set, "key=v1,v2,... (repeat); the first is the ladder, e.g. lbm.cells_per_chord=8,12,16")
      ->allow_extra_args(false);
  conv->add_option("--ladder", copt.ladderKey, "the ladder key (default: the first --set)");
  conv->add_option("--measure", copt.measure, "h = 1/value (inverse) or value (direct); auto infers it from the key")
      ->check(CLI::IsMember({"auto", "inverse", "direct"}));
  conv->add_option("--order", copt.formalOrder, "formal order of the error in h (default 2)")->check(CLI::PositiveNumber);
  conv->add_option("--jobs", copt.jobs, "members run at a time (default 1)")->check(CLI::Range(1, 1024));
  conv->add_option("--out", copt.outDir, "directory (default converge_<case name>)");
  conv->add_flag("--no-plot", convNoPlot, "skip the convergence plots");

  // keys: the case-file key table
  wingbeat::cli::KeysOptions kopt;
  auto* keys = wingbeat::cli::addKeysCommand(app, kopt);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; every command-line error: 2
  }

  try {
    if (*run) {
      auto reader = wingbeat::CaseReader::fromFile(casePath);
      const std::string kind = reader.string("case.kind", std::nullopt, {"flapping", "taylor-green"});
      if (kind == "flapping") {
        auto fc = wingbeat::FlappingCase::read(reader, casePath);
        reader.finish();
        KokkosSession k(threads);
        ropt.threads = concurrency();
        if (!ropt.quiet)
          fmt::print("wingbeat run {} ({} execution space, {} threads)\n", casePath, execSpaceName(), concurrency());
        const auto r = wingbeat::runFlappingCase(fc, ropt);
        if (r.status == "interrupted") return 128 + r.signal;
        return r.status == "finished" ? 0 : 1;
      }
      auto c = wingbeat::TaylorGreenCase::read(reader);
      reader.finish();
      (void)c.setup();  // unit checks before anything runs
      checkTaylorGreenMemory(c, casePath);
      KokkosSession k(threads);
      fmt::print("wingbeat run {} ({} execution space, {} threads)\n", casePath, execSpaceName(), concurrency());
      return wingbeat::runTaylorGreenCase(c);
    }
    if (*val) {
      KokkosSession k(threads);
      fmt::print("wingbeat validate {} ({} execution space, {} threads)\n", valName, execSpaceName(), concurrency());
      const auto rep = wingbeat::validate::run(valName, vopt);
      fmt::print("{}", rep.text());
      if (!jsonPath.empty()) rep.writeJson(jsonPath);
      return rep.passed() ? 0 : 1;
    }
    if (*plot) return wingbeat::cli::plotRun(plotDir, plotCompare);
    if (*keys) return wingbeat::cli::keysCommand(kopt);
    if (*sweep && wingbeat::cli::wantsClusterMode(sweepCluster))
      return wingbeat::cli::sweepClusterCommand(sopt, sweepCluster, threads, !sweepNoPlot);
    if (*sweep) return wingbeat::cli::sweepCommand(sopt, threads, !sweepNoPlot);
    if (*conv) return wingbeat::cli::convergeCommand(copt, threads, !convNoPlot);
    if (*bench) {
      KokkosSession k(threads);
      return wingbeat::cli::benchCommand(bopt);
    }
  } catch (const wingbeat::CaseError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;  // a runtime failure, not the input
  }
  return 0;
}
