// Tests: src/parallel/SlabSplit — the slabs tile the planes in order, one slab per rank; a
// uniform block is split as evenly as whole planes allow (8 planes on 3 ranks: 3, 2, 3);
// planes of a finer level (cost 2^l per cell) are balanced by cost, not by count; more ranks
// than planes and zero ranks are refused with the largest allowed rank count named; with a
// granule the cuts fall on whole groups of planes and more ranks than groups are refused.
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include "src/parallel/SlabSplit.hpp"

using namespace wingbeat::parallel;

namespace {

void expectTiling(const std::vector<Slab>& s, int planes) {
  int next = 0;
  for (const auto& slab : s) {
    EXPECT_EQ(slab.first, next);
    EXPECT_GE(slab.planes, 1);
    next += slab.planes;
  }
  EXPECT_EQ(next, planes);
}

}  // namespace

TEST(SlabSplit, UniformBlockAsEvenAsPlanesAllow) {
  for (int planes : {1, 2, 7, 8, 9, 96})
    for (int ranks = 1; ranks <= std::min(planes, 5); ++ranks) {
      const auto s = costBalancedSlabs(uniformPlaneCost(planes, 4, 3), ranks);
      ASSERT_EQ(int(s.size()), ranks);
      expectTiling(s, planes);
      for (const auto& slab : s) {
        EXPECT_GE(slab.planes, planes / ranks) << planes << " on " << ranks;
        EXPECT_LE(slab.planes, (planes + ranks - 1) / ranks) << planes << " on " << ranks;
        EXPECT_DOUBLE_EQ(slab.cost, 12.0 * slab.planes);
      }
    }
  const auto s = costBalancedSlabs(uniformPlaneCost(8, 4, 4), 3);
  EXPECT_EQ(s[0].planes, 3);
  EXPECT_EQ(s[1].planes, 2);
  EXPECT_EQ(s[2].planes, 3);
}

TEST(SlabSplit, FinerPlanesWeighByCost) {
  // four level-0 planes then four level-1 planes (each cell updated twice per level-0 step)
  std::vector<double> cost = uniformPlaneCost(4, 2, 2, 0);
  const auto fine = uniformPlaneCost(4, 2, 2, 1);
  cost.insert(cost.end(), fine.begin(), fine.end());
  const auto s = costBalancedSlabs(cost, 2);
  expectTiling(s, 8);
  EXPECT_EQ(s[0].planes, 5);  // 4 x 4 + 8 = 24 of the 48 updates
  EXPECT_EQ(s[1].planes, 3);
  EXPECT_DOUBLE_EQ(s[0].cost, s[1].cost);
  EXPECT_NE(describeSlabs(s).find("50.0 %"), std::string::npos) << describeSlabs(s);
}

TEST(SlabSplit, MoreRanksThanPlanesRefused) {
  try {
    (void)costBalancedSlabs(uniformPlaneCost(8, 4, 4), 9);
    FAIL() << "9 ranks on 8 planes accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 8 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)costBalancedSlabs(uniformPlaneCost(8, 4, 4), 0), std::invalid_argument);
  EXPECT_THROW((void)costBalancedSlabs({1.0, 0.0, 1.0}, 2), std::invalid_argument);
}

TEST(SlabSplit, GranuleCutsOnWholeGroups) {
  // 10 planes in groups of 2 over 3 ranks: cuts on even planes only, the slabs tile the block
  for (int planes : {10, 11, 38}) {
    for (int ranks = 1; ranks <= (planes + 1) / 2; ++ranks) {
      const auto s = costBalancedSlabs(uniformPlaneCost(planes, 4, 3), ranks, 2);
      ASSERT_EQ(int(s.size()), ranks);
      expectTiling(s, planes);
      for (const auto& slab : s) EXPECT_EQ(slab.first % 2, 0) << planes << " planes, " << ranks << " ranks";
    }
  }
  // as even as whole groups allow: 12 planes in groups of 3 over 2 ranks -> 6 + 6
  const auto even = costBalancedSlabs(uniformPlaneCost(12, 4, 4), 2, 3);
  EXPECT_EQ(even[0].planes, 6);
  EXPECT_EQ(even[1].planes, 6);
  // granule 1 is the plain split
  const auto plain = costBalancedSlabs(uniformPlaneCost(8, 4, 4), 3), one = costBalancedSlabs(uniformPlaneCost(8, 4, 4), 3, 1);
  for (int r = 0; r < 3; ++r) EXPECT_EQ(plain[r].planes, one[r].planes);
}

TEST(SlabSplit, MoreRanksThanGranulesRefused) {
  try {
    (void)costBalancedSlabs(uniformPlaneCost(10, 4, 4), 4, 3);  // 4 groups: 3, 3, 3, 1 -> fits
    (void)costBalancedSlabs(uniformPlaneCost(10, 4, 4), 5, 3);
    FAIL() << "5 ranks on 4 groups accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 4 ranks"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)costBalancedSlabs(uniformPlaneCost(8, 4, 4), 2, 0), std::invalid_argument);
}
