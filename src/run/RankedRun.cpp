#include "src/run/RankedRun.hpp"
#include <fmt/format.h>
#include <cstdio>
#include <exception>
#include "src/case/CaseReader.hpp"
#include "src/parallel/Ranks.hpp"

namespace wingbeat {

void refuseOnSeveralRanks(const FlappingCase& c, int zPlanes) {
  const int n = parallel::worldSize();
  if (n == 1) return;
  const auto refuse = [&](const std::string& why) {
    throw CaseError(fmt::format("{}: {} ranks: {}", c.sourcePath, n, why));
  };
  if (c.backend != Backend::Lbm) refuse("the quasi-steady backend runs on one process; start it without mpirun");
  if (c.levels > 1)
    refuse("nested grids (lbm.levels > 1) are not decomposed over ranks yet; run them on one rank, or set "
           "lbm.levels = 1");
  if (c.checkpointEveryMinutes > 0)
    refuse("output.checkpoint_every_minutes would checkpoint the ranks at different steps; use "
           "output.checkpoint_every_periods");
  if (zPlanes < n)
    refuse(fmt::format("the grid has {} planes along z and each rank needs at least one; use at most {} ranks",
                       zPlanes, zPlanes));
}

std::filesystem::path rankDirectory(const std::filesystem::path& dir) {
  const int r = parallel::worldRank();
  return r == 0 ? dir : dir / "ranks" / std::to_string(r);
}

void openOnRootFirst(const std::function<void()>& open) {
  std::exception_ptr err;
  const auto attempt = [&] {
    try {
      open();
    } catch (...) {
      err = std::current_exception();
    }
  };
  if (parallel::rootRank()) attempt();
  const int rootFailed = parallel::maxOverRanks(err ? 1 : 0);
  if (!rootFailed && !parallel::rootRank()) attempt();
  const int anyFailed = rootFailed ? 1 : parallel::maxOverRanks(err ? 1 : 0);
  if (!anyFailed) return;
  if (err && parallel::rootRank()) std::rethrow_exception(err);
  if (err) {  // only rank 0 prints the errors that end a run: this rank's own reason goes first
    try {
      std::rethrow_exception(err);
    } catch (const std::exception& e) {
      fmt::print(stderr, "rank {}: {}\n", parallel::worldRank(), e.what());
    }
  }
  throw CaseError("a rank other than 0 refused its output folder (its message above)");
}

int agreedStopSignal(int localSignal) { return parallel::maxOverRanks(localSignal); }

}  // namespace wingbeat
