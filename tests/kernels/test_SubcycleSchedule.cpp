// Tests: the linearised sub-cycling order of a nested hierarchy
// (kernels/refinement/SubcycleSchedule.hpp). Every level l takes 2^l own steps per level-0 step;
// the levels' clocks never run apart by more than one of their own steps; Rohde advances the
// fine level before its parent, the rescaled scheme the coarse level first, with each explosion
// right before the child step it serves; all levels end at one time.
#include <gtest/gtest.h>
#include <vector>
#include "kernels/refinement/SubcycleSchedule.hpp"

using namespace wingbeat::kernels::refinement;

namespace {

/// Walks one level-0 step with each level's clock in finest steps; checks the order the
/// scheme promises at every own step and returns the own steps per level.
std::vector<int> walk(int L, InterfaceScheme scheme) {
  const SubcycleSchedule s(L, scheme);
  std::vector<int> own(L, 0), t(L, 0);
  const auto dt = [&](int l) { return 1 << (L - 1 - l); };
  for (int i = 0; i < s.size(); ++i) {
    const SubcycleAction& a = s[i];
    if (a.kind == SubcycleAction::Explode) {
      EXPECT_LT(a.level + 1, L);
      // the child's next own step follows, after at most one restriction of the child itself
      int j = i + 1;
      if (j < s.size() && s[j].kind == SubcycleAction::Restrict) ++j;
      if (scheme == InterfaceScheme::Rescaled) {
        EXPECT_LT(j, s.size());
        if (j >= s.size()) continue;
        EXPECT_EQ(s[j].kind, SubcycleAction::Own);
        EXPECT_EQ(s[j].level, a.level + 1);
        EXPECT_EQ(s[j].sub, a.sub);
      }
      continue;
    }
    if (a.kind == SubcycleAction::Restrict) continue;
    const int l = a.level;
    t[l] += dt(l);
    ++own[l];
    if (l > 0 && scheme == InterfaceScheme::Rescaled) {
      EXPECT_LE(t[l], t[l - 1]) << "fine ahead of its parent";
    }
    if (l > 0 && scheme == InterfaceScheme::Rohde) {
      EXPECT_GT(t[l], t[l - 1]) << "Rohde: the child runs ahead of its parent";
      EXPECT_LE(t[l], t[l - 1] + dt(l - 1)) << "by at most one parent step";
    }
    if (l + 1 < L && scheme == InterfaceScheme::Rohde) {
      EXPECT_EQ(t[l + 1], t[l]) << "children first";
    }
  }
  for (int l = 0; l < L; ++l) EXPECT_EQ(t[l], 1 << (L - 1)) << "level " << l << " ends at another time";
  return own;
}

}  // namespace

TEST(SubcycleSchedule, EveryLevelStepsTwiceItsParent) {
  for (const InterfaceScheme scheme : {InterfaceScheme::Rescaled, InterfaceScheme::Rohde})
    for (int L = 1; L <= 5; ++L) {
      const std::vector<int> own = walk(L, scheme);
      for (int l = 0; l < L; ++l) EXPECT_EQ(own[l], 1 << l) << interfaceName(scheme) << ", L = " << L;
    }
}

TEST(SubcycleSchedule, LastFinestStepClosesOnlyCoarserLevels) {
  for (const InterfaceScheme scheme : {InterfaceScheme::Rescaled, InterfaceScheme::Rohde}) {
    const int L = 3;
    const SubcycleSchedule s(L, scheme);
    const int last = s.lastFinest();
    EXPECT_EQ(s[last].kind, SubcycleAction::Own);
    EXPECT_EQ(s[last].level, L - 1);
    for (int i = last + 1; i < s.size(); ++i) {
      EXPECT_EQ(s[i].kind, SubcycleAction::Own);
      EXPECT_LT(s[i].level, L - 1);
    }
    if (scheme == InterfaceScheme::Rescaled) {
      EXPECT_EQ(last, s.size() - 1);
    }
  }
}

TEST(SubcycleSchedule, RescaledLeavesOutTheFirstRestrictions) {
  // restriction of level l before each of its own steps except the first of the level-0 step
  for (int L = 2; L <= 4; ++L) {
    const SubcycleSchedule s(L, InterfaceScheme::Rescaled);
    std::vector<int> restricts(L, 0);
    for (int i = 0; i < s.size(); ++i)
      if (s[i].kind == SubcycleAction::Restrict) ++restricts[s[i].level];
    for (int l = 0; l + 1 < L; ++l) EXPECT_EQ(restricts[l], (1 << l) - 1) << "L = " << L << ", level " << l;
    EXPECT_EQ(restricts[L - 1], 0);
  }
}
