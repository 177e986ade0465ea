// Tests: src/parallel/Ranks.hpp and src/run/RankedRun.hpp on one process (the test binaries are
// not started by an MPI launcher): the process is the only rank, the collectives return their
// argument, rank 0's folder is the run folder itself, nothing a run on one rank does is
// refused, and a failure in openOnRootFirst reaches the caller. The several-rank behaviour runs
// under mpirun in tests/parallel (label mpi).
#include <gtest/gtest.h>
#include <stdexcept>
#include "src/case/CaseReader.hpp"
#include "src/parallel/Ranks.hpp"
#include "src/run/RankedRun.hpp"

using namespace wingbeat;

TEST(Ranks, OneProcessIsTheOnlyRank) {
  if (parallel::launchedByMpi()) GTEST_SKIP() << "started by an MPI launcher";
  EXPECT_EQ(parallel::worldSize(), 1);
  EXPECT_EQ(parallel::worldRank(), 0);
  EXPECT_TRUE(parallel::rootRank());
  EXPECT_EQ(parallel::maxOverRanks(7), 7);
  double lo = 0, hi = 0;
  parallel::minMaxOverRanks(2.5, lo, hi);
  EXPECT_EQ(lo, 2.5);
  EXPECT_EQ(hi, 2.5);
  EXPECT_EQ(parallel::sumOverRanks(1.5), 1.5);
  EXPECT_EQ(parallel::fromRoot(42), 42);
  EXPECT_EQ(parallel::gatherOnRoot({1.0, 2.0}), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(agreedStopSignal(15), 15);
}

TEST(Ranks, OneRankKeepsTheRunFolderAndRefusesNothing) {
  EXPECT_EQ(rankDirectory("runs/x"), std::filesystem::path("runs/x"));
  FlappingCase c;
  c.levels = 3;
  c.checkpointEveryMinutes = 5;
  EXPECT_NO_THROW(refuseOnSeveralRanks(c, 1, nullptr));
}

TEST(Ranks, OpenOnRootFirstPassesTheFailureOn) {
  int calls = 0;
  openOnRootFirst([&] { ++calls; });
  EXPECT_EQ(calls, 1);
  EXPECT_THROW(openOnRootFirst([] { throw CaseError("refused"); }), CaseError);
}
