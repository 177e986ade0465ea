// Tests: src/flow/layout/NestedLayout.hpp — automatic boxes nest with the required gap, are
// aligned to their parent's cells, contain the body plus margin and the far field, have block
// rows of whole aligned rows (kernels::kAlignedRowCells), and build a GridHierarchy; explicit
// boxes override and bad ones are refused.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cmath>
#include <stdexcept>
#include "src/flow/layout/NestedLayout.hpp"

using namespace wingbeat::flow;

namespace {
bool isMultiple(double v, double s) { return std::abs(v / s - std::round(v / s)) < 1e-6; }
/// A plate-like body box (10.4 x 7 x 0.8 mm) on 3 levels, finest 0.2 mm, far field 1 body length.
LayoutRequest threeLevelRequest() {
  LayoutRequest r;
  r.body.min_m = {0.0103, -0.0021, -0.0004};
  r.body.max_m = {0.0207, 0.0049, 0.0004};
  r.finestDx_m = 2e-4;
  r.levels = 3;
  r.marginCells = 3;
  r.farField_bodyLengths = 1.0;
  return r;
}
}  // namespace

TEST(RefinementLayout, AutomaticBoxesNestAndAlign) {
  LayoutRequest r = threeLevelRequest();
  const Layout l = placeNestedBoxes(r);
  ASSERT_EQ(l.levels.size(), 3u);
  EXPECT_NEAR(l.dx_m[0], 8e-4, 1e-15);
  const double bodyLength = 0.0207 - 0.0103;
  for (int a = 0; a < 3; ++a) {
    // finest: body + margin
    EXPECT_LE(l.boxes[2].min_m[a], r.body.min_m[a] - r.marginCells * r.finestDx_m + 1e-12);
    EXPECT_GE(l.boxes[2].max_m[a], r.body.max_m[a] + r.marginCells * r.finestDx_m - 1e-12);
    // far field on level 0
    EXPECT_LE(l.boxes[0].min_m[a], r.body.min_m[a] - bodyLength + 1e-12);
    EXPECT_GE(l.boxes[0].max_m[a], r.body.max_m[a] + bodyLength - 1e-12);
    for (int lv = 0; lv < 3; ++lv) {
      const double s = lv == 0 ? l.dx_m[0] : l.dx_m[lv - 1];
      if (a == 0) {
        EXPECT_EQ((l.levels[lv].n[0] + (lv > 0 ? 4 : 0)) % wingbeat::kernels::kAlignedRowCells, 0) << lv;
      }
      EXPECT_TRUE(isMultiple(l.boxes[lv].min_m[a], s)) << lv << " " << a;
      EXPECT_TRUE(isMultiple(l.boxes[lv].max_m[a], s)) << lv << " " << a;
      EXPECT_NEAR(l.levels[lv].n[a] * l.dx_m[lv], l.boxes[lv].max_m[a] - l.boxes[lv].min_m[a], 1e-12);
      if (lv > 0) {
        const double gap = (1 + r.marginCells) * l.dx_m[lv - 1] - 1e-12;
        EXPECT_GE(l.boxes[lv].min_m[a] - l.boxes[lv - 1].min_m[a], gap);
        EXPECT_GE(l.boxes[lv - 1].max_m[a] - l.boxes[lv].max_m[a], gap);
        EXPECT_NEAR(l.levels[lv].origin[a] * l.dx_m[lv - 1], l.boxes[lv].min_m[a] - l.boxes[lv - 1].min_m[a], 1e-12);
      }
    }
  }
  wingbeat::kernels::refinement::HierarchySpec spec;
  spec.levels = l.levels;
  EXPECT_NO_THROW((wingbeat::kernels::refinement::GridHierarchy<float, Kokkos::DefaultExecutionSpace>(spec)));
}

TEST(RefinementLayout, RowGrowthOnlyWidensAlongX) {
  LayoutRequest r = threeLevelRequest();
  r.rowMultiple = 1;
  const Layout plain = placeNestedBoxes(r);
  r.rowMultiple = 8;
  const Layout grown = placeNestedBoxes(r);
  for (int lv = 0; lv < 3; ++lv) {
    // x grows by less than one row multiple (the parent's growth includes its child's), y and z do not
    const double below = plain.boxes[lv].min_m[0] - grown.boxes[lv].min_m[0];
    const double above = grown.boxes[lv].max_m[0] - plain.boxes[lv].max_m[0];
    EXPECT_GE(below, -1e-12) << lv;
    EXPECT_GE(above, -1e-12) << lv;
    for (int a = 1; a < 3; ++a) EXPECT_EQ(grown.levels[lv].n[a], plain.levels[lv].n[a]) << lv;
  }
  const int finestGrowth = grown.levels[2].n[0] - plain.levels[2].n[0];
  EXPECT_GE(finestGrowth, 0);
  EXPECT_LT(finestGrowth, 8);
  r.rowMultiple = 3;
  EXPECT_THROW(placeNestedBoxes(r), std::invalid_argument);
}

TEST(RefinementLayout, ExplicitBoxesOverride) {
  LayoutRequest r;
  r.body.min_m = {0, 0, 0};
  r.body.max_m = {1, 1, 1};
  r.finestDx_m = 0.25;
  r.levels = 2;
  r.explicitBoxes.resize(2);
  r.explicitBoxes[0].min_m = {-4, -4, -3};
  r.explicitBoxes[0].max_m = {5, 5, 4};
  r.explicitBoxes[1].min_m = {-0.9, -0.9, -0.9};  // rounded out to the parent's 0.5 m cells
  r.explicitBoxes[1].max_m = {1.6, 1.6, 1.6};
  const Layout l = placeNestedBoxes(r);
  EXPECT_DOUBLE_EQ(l.boxes[0].min_m[2], -3.0);
  EXPECT_DOUBLE_EQ(l.boxes[1].min_m[0], -1.0);
  EXPECT_DOUBLE_EQ(l.boxes[1].max_m[0], 2.0);
  EXPECT_EQ(l.levels[1].n[0], 12);
  EXPECT_EQ(l.levels[1].origin[0], 6);
  r.explicitBoxes[1].min_m = {-3.4, -0.9, -0.9};  // one parent cell from the parent's edge
  EXPECT_THROW(placeNestedBoxes(r), std::invalid_argument);
  r.explicitBoxes.resize(1);
  EXPECT_THROW(placeNestedBoxes(r), std::invalid_argument);
}
