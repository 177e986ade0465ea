// Tests: src/parallel/HierarchySlices — on every level the owned ranges of the ranks tile the
// level in order, each overlap is the neighbour's owned planes (what one rank sends is what the
// other receives), each local range is its owned range widened by the overlap widths of the
// header (4, 4, 2 for three levels) and clipped to the level; every local spec passes the
// hierarchy's own checks with its cut faces periodic; the plane costs add up to the hierarchy's
// cell updates per level-0 step; the slabs are cost-balanced but at least the level-0 overlap
// thick, where a plain cost balance would cut thinner ones, with every cut inside the finest
// level (every rank owns cells of every level); one rank gets the whole spec;
// periodic z faces, the Rohde interface, a slab thinner than the level-0 overlap and a rank
// without a finer level are refused with the reason named; y slabs of the box turned (y and z
// swapped) are its z slabs, with the y faces periodic at the cuts; nestedCut takes the axis
// along which the finest level spans more level-0 planes, the other where that one cannot be
// split, and names the first axis's reason when neither can; x is never cut; cuts on whole
// output cells of a snapshot stride. The bit-for-bit check of the split itself runs under
// mpirun (wingbeat_mpi nested, tests/parallel).
#include <gtest/gtest.h>
#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include "kernels/refinement/HierarchySpec.hpp"
#include "src/parallel/HierarchySlices.hpp"

using namespace wingbeat;
using namespace wingbeat::parallel;
using kernels::refinement::HierarchySpec;

namespace {

/// Three levels in a walled 12 x ny x nz box, each finer level 4 parent cells inside on z,
/// 3 on x and y.
HierarchySpec threeLevels(int nz = 24, int ny = 12) {
  HierarchySpec s;
  s.levels.resize(3);
  s.levels[0].n[0] = 12;
  s.levels[0].n[1] = ny;
  s.levels[0].n[2] = nz;
  for (int l = 1; l < 3; ++l) {
    const auto& p = s.levels[l - 1];
    auto& b = s.levels[l];
    for (int a = 0; a < 2; ++a) b.origin[a] = 3, b.n[a] = 2 * (p.n[a] - 6);
    b.origin[2] = 4;
    b.n[2] = 2 * (p.n[2] - 8);
  }
  for (auto& k : s.faces.kind) k = kernels::FaceKind::Wall;
  s.tau0 = 0.8;
  return s;
}

/// The same box turned: y and z swapped.
HierarchySpec turned(HierarchySpec s) {
  for (auto& b : s.levels) {
    std::swap(b.n[1], b.n[2]);
    std::swap(b.origin[1], b.origin[2]);
  }
  return s;
}

std::vector<HierarchySlice> split(const HierarchySpec& s, int ranks) {
  return sliceHierarchy(s, nestedSlabs(s, ranks));
}

std::string refusal(const HierarchySpec& s, const std::vector<Slab>& slabs) {
  try {
    (void)sliceHierarchy(s, slabs);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(HierarchySlices, OwnedRangesTileEveryLevelAndOverlapsMatchTheNeighbours) {
  const auto spec = threeLevels();
  for (int ranks : {2, 3}) {
    const auto all = split(spec, ranks);
    ASSERT_EQ(int(all.size()), ranks);
    for (int l = 0; l < 3; ++l) {
      const int n = spec.levels[l].n[2], o = overlapPlanes(l, 2);
      int next = 0;
      for (int r = 0; r < ranks; ++r) {
        const auto& v = all[r].levels[l];
        EXPECT_EQ(v.ownLo, next) << "level " << l << " rank " << r;
        next = v.ownHi;
        EXPECT_EQ(v.lo, r == 0 ? 0 : std::max(0, v.ownLo - o));
        EXPECT_EQ(v.hi, r == ranks - 1 ? n : std::min(n, v.ownHi + o));
        if (r + 1 < ranks) {
          EXPECT_EQ(v.toUpper, all[r + 1].levels[l].fromLower());
          EXPECT_EQ(all[r + 1].levels[l].toLower, v.fromUpper());
          EXPECT_LE(v.hi, all[r + 1].levels[l].ownHi);  // the overlap is the neighbour's own cells
        }
      }
      EXPECT_EQ(next, n) << "level " << l;
    }
  }
  EXPECT_EQ(overlapPlanes(0, 2), 4);
  EXPECT_EQ(overlapPlanes(1, 2), 4);
  EXPECT_EQ(overlapPlanes(2, 2), 2);
}

TEST(HierarchySlices, LocalSpecsPassTheHierarchyChecksWithPeriodicCutFaces) {
  const auto spec = threeLevels();
  const auto all = split(spec, 3);
  for (int r = 0; r < 3; ++r) {
    const auto& s = all[r].spec;
    EXPECT_NO_THROW(kernels::refinement::checkHierarchySpec(s));
    EXPECT_EQ(s.faces.kind[4] == kernels::FaceKind::Periodic, r > 0);
    EXPECT_EQ(s.faces.kind[5] == kernels::FaceKind::Periodic, r < 2);
    for (int l = 0; l < 3; ++l) {
      EXPECT_EQ(s.levels[l].n[2], all[r].levels[l].hi - all[r].levels[l].lo);
      EXPECT_EQ(s.levels[l].n[0], spec.levels[l].n[0]);
    }
    // level l's first local cell sits where it sits in the whole level, in level-0 units
    for (int l = 1; l < 3; ++l) {
      double whole = 0, local = all[r].levels[0].lo;
      for (int k = 1; k <= l; ++k) {
        whole += std::ldexp(spec.levels[k].origin[2], -(k - 1));
        local += std::ldexp(s.levels[k].origin[2], -(k - 1));
      }
      EXPECT_DOUBLE_EQ(local, whole + std::ldexp(all[r].levels[l].lo, -l)) << "rank " << r << " level " << l;
    }
  }
}

TEST(HierarchySlices, PlaneCostsAddUpToTheCellUpdatesOfALevelZeroStep) {
  const auto spec = threeLevels();
  const auto cost = nestedPlaneCost(spec);
  ASSERT_EQ(int(cost.size()), 24);
  double expected = 12.0 * 12 * 24;  // level 0, no ring
  expected += 2.0 * (12 + 4) * (12 + 4) * (32 + 4) + 4.0 * (12 + 4) * (12 + 4) * (48 + 4);
  EXPECT_DOUBLE_EQ(std::accumulate(cost.begin(), cost.end(), 0.0), expected);
  EXPECT_GT(cost[12], 20 * cost[0]);  // the finest level's planes dominate
}

TEST(HierarchySlices, SlabsAreAtLeastTheLevelZeroOverlapThick) {
  // the finest planes cost 20x and more: a plain cost balance on 6 ranks cuts slabs thinner
  // than 4 planes in the middle, which the overlaps of 4 planes cannot serve
  const auto spec = threeLevels(32);
  const auto plain = costBalancedSlabs(nestedPlaneCost(spec), 6);
  int thinnest = 32;
  for (const auto& s : plain) thinnest = std::min(thinnest, s.planes);
  EXPECT_LT(thinnest, 4);
  const auto slabs = nestedSlabs(spec, 6);
  int next = 0;
  for (const auto& s : slabs) {
    EXPECT_EQ(s.first, next);
    EXPECT_GE(s.planes, 4);
    next += s.planes;
  }
  EXPECT_EQ(next, 32);
  EXPECT_NO_THROW((void)sliceHierarchy(spec, slabs));
  EXPECT_EQ(nestedSlabs(spec, 1).at(0).planes, 32);
  // every cut inside the finest level (level-0 planes 6 .. 25), so every rank owns cells of
  // every level; 6 cuts of 4 planes fit no more there
  for (std::size_t r = 1; r < slabs.size(); ++r) {
    EXPECT_GE(slabs[r].first, 7);
    EXPECT_LE(slabs[r].first, 25);
  }
  for (const auto& s : sliceHierarchy(spec, slabs))
    for (const auto& v : s.levels) EXPECT_GT(v.ownHi, v.ownLo);
  try {
    (void)nestedSlabs(spec, 7);
    ADD_FAILURE() << "7 slabs with cuts 4 planes apart in planes 7 .. 25";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("inside the finest level"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at most 6 ranks"), std::string::npos) << e.what();
  }
}

TEST(HierarchySlices, OneRankGetsTheWholeSpec) {
  const auto spec = threeLevels();
  const auto one = split(spec, 1);
  ASSERT_EQ(one.size(), 1u);
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(one[0].levels[l].lo, 0);
    EXPECT_EQ(one[0].levels[l].hi, spec.levels[l].n[2]);
    EXPECT_EQ(one[0].spec.levels[l].origin[2], spec.levels[l].origin[2]);
    EXPECT_EQ(one[0].levels[l].toLower + one[0].levels[l].toUpper, 0);
  }
  EXPECT_EQ(one[0].lower, -1);
  EXPECT_EQ(one[0].upper, -1);
}

TEST(HierarchySlices, WhatCannotBeSplitIsRefusedWithTheReason) {
  auto spec = threeLevels();
  const std::vector<Slab> even{{0, 12}, {12, 12}};
  EXPECT_EQ(refusal(spec, even), "");
  auto periodic = spec;
  periodic.faces.kind[4] = periodic.faces.kind[5] = kernels::FaceKind::Periodic;
  EXPECT_NE(refusal(periodic, even).find("periodic z faces"), std::string::npos);
  auto rohde = spec;
  rohde.interface = kernels::refinement::InterfaceScheme::Rohde;
  EXPECT_NE(refusal(rohde, even).find("Rohde"), std::string::npos);
  // a middle slab of 3 level-0 planes is thinner than the level-0 overlap of 4
  const std::string thin = refusal(spec, {{0, 10}, {10, 3}, {13, 11}});
  EXPECT_NE(thin.find("reaches past"), std::string::npos) << thin;
  EXPECT_NE(thin.find("at least 4 level-0 planes"), std::string::npos) << thin;
  // the finer levels lie in level-0 planes 4 .. 19 and 6 .. 17: a rank on planes 0 .. 1 has
  // no part of them, even with its overlap
  const std::string none = refusal(spec, {{0, 1}, {1, 23}});
  EXPECT_NE(none.find("rank 0"), std::string::npos) << none;
}

TEST(HierarchySlices, YSlabsOfTheTurnedBoxAreItsZSlabs) {
  const auto spec = threeLevels(), side = turned(spec);
  for (int ranks : {2, 3}) {
    EXPECT_EQ(nestedPlaneCost(side, 1), nestedPlaneCost(spec, 2));
    const auto z = sliceHierarchy(spec, nestedSlabs(spec, ranks, 2), 2);
    const auto y = sliceHierarchy(side, nestedSlabs(side, ranks, 1), 1);
    ASSERT_EQ(y.size(), z.size());
    for (int r = 0; r < ranks; ++r) {
      EXPECT_EQ(y[r].axis, 1);
      EXPECT_EQ(y[r].slab.first, z[r].slab.first);
      EXPECT_EQ(y[r].slab.planes, z[r].slab.planes);
      EXPECT_EQ(y[r].spec.faces.kind[2] == kernels::FaceKind::Periodic, r > 0);
      EXPECT_EQ(y[r].spec.faces.kind[3] == kernels::FaceKind::Periodic, r + 1 < ranks);
      EXPECT_NE(y[r].spec.faces.kind[4], kernels::FaceKind::Periodic);
      for (int l = 0; l < 3; ++l) {
        const auto &a = y[r].levels[l], &b = z[r].levels[l];
        EXPECT_EQ(a.lo, b.lo);
        EXPECT_EQ(a.hi, b.hi);
        EXPECT_EQ(a.ownLo, b.ownLo);
        EXPECT_EQ(a.ownHi, b.ownHi);
        EXPECT_EQ(a.toLower, b.toLower);
        EXPECT_EQ(a.toUpper, b.toUpper);
        EXPECT_EQ(y[r].spec.levels[l].n[1], z[r].spec.levels[l].n[2]);
        EXPECT_EQ(y[r].spec.levels[l].origin[1], z[r].spec.levels[l].origin[2]);
        EXPECT_EQ(y[r].spec.levels[l].n[2], spec.levels[l].n[1]);
      }
    }
  }
}

TEST(HierarchySlices, TheCutGoesAlongTheLongerFinestLevel) {
  // finest level: 48 cells in 12 level-0 planes along z, 12 cells in 4 planes along y
  EXPECT_EQ(nestedCut(threeLevels(), 2).axis, 2);
  EXPECT_EQ(nestedCut(turned(threeLevels()), 2).axis, 1);
  // 12 x 24 x 24: the finest level spans 15 level-0 planes along y, 12 along z
  auto wide = threeLevels(24, 24);
  const auto cut = nestedCut(wide, 3);
  EXPECT_EQ(cut.axis, 1);
  EXPECT_EQ(int(cut.slabs.size()), 3);
  EXPECT_EQ(nestedCut(wide, 3, 2).axis, 2);  // asked for
  // periodic y faces: y cannot be cut, z can
  wide.faces.kind[2] = wide.faces.kind[3] = kernels::FaceKind::Periodic;
  EXPECT_EQ(nestedCut(wide, 3).axis, 2);
  EXPECT_THROW((void)nestedCut(wide, 3, 1), std::invalid_argument);
  EXPECT_THROW((void)nestedCut(wide, 3, 0), std::invalid_argument);  // x: the rows' axis
  // neither on 3 ranks: the reason along z, which has room for more cuts (2 ranks fit along y)
  auto periodic = threeLevels();
  periodic.faces.kind[4] = periodic.faces.kind[5] = kernels::FaceKind::Periodic;
  EXPECT_EQ(nestedCut(periodic, 2).axis, 1);
  try {
    (void)nestedCut(periodic, 3);
    ADD_FAILURE() << "periodic z faces, and 3 slabs along y with cuts 4 planes apart in planes 5 .. 7";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("periodic z faces"), std::string::npos) << e.what();
  }
}

TEST(HierarchySlices, CutsOnWholeOutputCellsOfTheSnapshots) {
  // stride 2 or 3: every cut on a multiple of it, still inside the finest level (planes 6 .. 25
  // of threeLevels(32)) and at least the level-0 overlap apart
  const auto spec = threeLevels(32);
  for (int stride : {2, 3})
    for (int ranks : {2, 3, 4}) {
      const auto slabs = nestedSlabs(spec, ranks, 2, stride);
      ASSERT_EQ(int(slabs.size()), ranks);
      for (std::size_t r = 1; r < slabs.size(); ++r) {
        EXPECT_EQ(slabs[r].first % stride, 0) << "stride " << stride << " rank " << r;
        EXPECT_GE(slabs[r].first, 7);
        EXPECT_LE(slabs[r].first, 25);
      }
      for (const auto& s : slabs) EXPECT_GE(s.planes, 4);
      EXPECT_NO_THROW((void)sliceHierarchy(spec, slabs));
    }
  // 6 ranks fit with cuts 4 apart in planes 7 .. 25, not on multiples of 3: the cuts then lie
  // on 9, 12, .. 24, 6 apart (two groups of 3 hold the overlap of 4), room for 4 ranks
  EXPECT_NO_THROW((void)nestedSlabs(spec, 6, 2, 1));
  EXPECT_THROW((void)nestedSlabs(spec, 6, 2, 3), std::invalid_argument);
}
