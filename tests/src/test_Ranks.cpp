// Tests: src/parallel/Ranks.hpp and src/run/RankedRun.hpp on one process (the test binaries are
// not started by an MPI launcher): the process is the only rank, the collectives return their
// argument, rank 0's folder is the run folder itself, nothing a run on one rank does is
// refused, and a failure in openOnRootFirst reaches the caller; for a run on several ranks,
// what they cannot do is refused with the reason named (wall-clock checkpoints, more ranks than
// planes, a y cut of a uniform grid, nested grids whose slabs would be thinner than the
// overlaps, or whose cuts on whole output cells of a snapshot stride do not fit); a stride
// whose cuts fit is not refused. The several-rank runs themselves run under mpirun in
// tests/parallel (label mpi).
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include "kernels/refinement/HierarchySpec.hpp"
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
  EXPECT_NO_THROW(refuseOnRanks(c, 1, 1, nullptr));
}

TEST(Ranks, OpenOnRootFirstPassesTheFailureOn) {
  int calls = 0;
  openOnRootFirst([&] { ++calls; });
  EXPECT_EQ(calls, 1);
  EXPECT_THROW(openOnRootFirst([] { throw CaseError("refused"); }), CaseError);
}

namespace {

/// Why refuseOnRanks refuses ("" when it does not).
std::string refusal(const FlappingCase& c, int ranks, int zPlanes, const kernels::refinement::HierarchySpec* nested) {
  try {
    refuseOnRanks(c, ranks, zPlanes, nested);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

/// Two levels in a walled 12 x 12 x 24 box, the finer 4 parent cells inside on z.
kernels::refinement::HierarchySpec twoLevels() {
  kernels::refinement::HierarchySpec s;
  s.levels.resize(2);
  s.levels[0].n[0] = s.levels[0].n[1] = 12;
  s.levels[0].n[2] = 24;
  s.levels[1].origin[0] = s.levels[1].origin[1] = 3;
  s.levels[1].origin[2] = 4;
  s.levels[1].n[0] = s.levels[1].n[1] = 12;
  s.levels[1].n[2] = 32;
  for (auto& k : s.faces.kind) k = kernels::FaceKind::Wall;
  return s;
}

}  // namespace

TEST(Ranks, SeveralRanksRefuseWhatTheyCannotDoWithTheReason) {
  FlappingCase c;
  c.sourcePath = "case.toml";
  EXPECT_EQ(refusal(c, 2, 10, nullptr), "");
  EXPECT_NE(refusal(c, 11, 10, nullptr).find("at most 10 ranks"), std::string::npos);
  c.cutAxis = CutAxis::Y;  // a uniform grid is cut along z
  EXPECT_NE(refusal(c, 2, 10, nullptr).find("applies to nested grids"), std::string::npos);
  c.cutAxis = CutAxis::Z;
  EXPECT_EQ(refusal(c, 2, 10, nullptr), "");
  c.cutAxis = CutAxis::Auto;
  c.checkpointEveryMinutes = 5;
  EXPECT_NE(refusal(c, 2, 10, nullptr).find("checkpoint_every_minutes"), std::string::npos);
  c.checkpointEveryMinutes = 0;
  const auto spec = twoLevels();
  EXPECT_EQ(refusal(c, 2, 0, &spec), "");
  EXPECT_EQ(refusal(c, 3, 0, &spec), "");
  EXPECT_NE(refusal(c, 7, 0, &spec).find("cannot be split"), std::string::npos) << refusal(c, 7, 0, &spec);
  c.vtkEveryPeriods = 0.5;
  EXPECT_EQ(refusal(c, 2, 0, &spec), "");
  c.vtkStride = 2;  // the cuts on whole output cells: planes 8, 12 or 16 of the finest level's 4 .. 19
  EXPECT_EQ(refusal(c, 2, 0, &spec), "");
  c.vtkStride = 8;  // cuts at 8 and 16 only
  EXPECT_EQ(refusal(c, 3, 0, &spec), "");
  EXPECT_NE(refusal(c, 4, 0, &spec).find("whole groups of 8 planes"), std::string::npos) << refusal(c, 4, 0, &spec);
  EXPECT_EQ(refusal(c, 1, 0, &spec), "");
}
