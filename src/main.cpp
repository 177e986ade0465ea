// wingbeat: command-line entry point (CLI11). Subcommands: run, validate, bench, plot, sweep, converge, keys.
// Exit codes: 0 success / passed; 1 a runtime failure (validation out of tolerance, diverged or
// failed run); 2 bad input (any command-line error, a refused case file), before anything runs;
// 128 + signal for a run stopped by SIGINT (130) or SIGTERM (143) after its partial outputs.
// Under an MPI launcher (`mpirun -np N wingbeat run CASE`, src/parallel/Ranks.hpp) only `run`
// and `bench --case` work on several ranks; rank 0 prints. A refusal is found by every rank alike and ends them
// all with 2; a runtime failure on several ranks aborts the job (MPI_Abort), since the other
// ranks may be waiting in a collective.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>
#include <string>
#include "src/case/CaseReader.hpp"
#include "src/cli/BenchCommand.hpp"
#include "src/cli/HostThreads.hpp"
#include "src/cli/KeysCommand.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/cli/RunCommand.hpp"
#include "src/cli/StudyCommands.hpp"
#include "src/cli/ValidateCommand.hpp"
#include "src/parallel/Ranks.hpp"

namespace cli = wingbeat::cli;
namespace parallel = wingbeat::parallel;

namespace {

/// MPI (when launched by mpirun) for the lifetime of main.
struct RankSession {
  RankSession(int& argc, char**& argv) { parallel::initialiseRanks(argc, argv); }
  ~RankSession() { parallel::finaliseRanks(); }
};

int refused(const std::exception& e) {
  if (parallel::rootRank()) std::cerr << "error: " << e.what() << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  RankSession ranks(argc, argv);
  CLI::App app{"wingbeat: lattice-Boltzmann simulator of passively pitching flapping wings"};
  app.require_subcommand(1);
  int threads = -1;
  app.add_option("--threads", threads, "host threads, 1 ... hardware threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Validator(cli::checkThreads, "1..hardware threads"));

  cli::RunCommandOptions ropt;
  auto* run = cli::addRunCommand(app, ropt);
  cli::ValidateCommandOptions vopt;
  auto* val = cli::addValidateCommand(app, vopt);
  auto* bench = app.add_subcommand("bench", "bulk kernel MLUPS and roofline; --case: a coupled run against it; --scaling");
  cli::BenchCommandOptions bopt;
  cli::addBenchOptions(*bench, bopt);
  cli::PlotCommandOptions popt;
  auto* plot = cli::addPlotCommand(app, popt);
  cli::SweepCommandOptions sopt;
  auto* sweep = cli::addSweepCommand(app, sopt);
  cli::ConvergeCommandOptions copt;
  auto* conv = cli::addConvergeCommand(app, copt);
  cli::KeysOptions kopt;
  auto* keys = cli::addKeysCommand(app, kopt);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help: 0; every command-line error: 2
  }

  try {
    const bool caseBench = *bench && !bopt.casePath.empty() && !bopt.scaling;
    if (parallel::worldSize() > 1 && !*run && !caseBench)
      throw std::invalid_argument(
          "only `wingbeat run` and `wingbeat bench --case` run on several MPI ranks; start this command without mpirun");
    if (*run) return cli::runCommand(ropt, threads);
    if (*val) return cli::validateCommand(vopt, threads);
    if (*plot) return cli::plotRun(popt.dir, popt.compareDir);
    if (*keys) return cli::keysCommand(kopt);
    if (*sweep) return cli::sweepCommand(sopt, threads);
    if (*conv) return cli::convergeCommand(copt, threads);
    if (*bench) {
      cli::KokkosSession k(threads);
      return cli::benchCommand(bopt);
    }
  } catch (const wingbeat::CaseError& e) {
    return refused(e);
  } catch (const std::invalid_argument& e) {
    return refused(e);
  } catch (const std::exception& e) {
    std::cerr << (parallel::worldSize() > 1 ? fmt::format("rank {}: ", parallel::worldRank()) : "") << "error: "
              << e.what() << "\n";
    parallel::abortRanks(1);
    return 1;  // a runtime failure, not the input
  }
  return 0;
}
