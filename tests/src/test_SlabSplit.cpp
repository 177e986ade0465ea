// Tests: src/parallel/SlabSplit — the slabs tile the planes in order, one slab per rank; a
// uniform block is split as evenly as whole planes allow (8 planes on 3 ranks: 3, 2, 3);
// planes of a finer level (cost 2^l per cell) are balanced by cost, not by count; more ranks
// than planes and zero ranks are refused with the largest allowed rank count named.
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
