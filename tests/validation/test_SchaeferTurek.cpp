// Tests: the quick version of `wingbeat validate schaefer-turek-3d` (VALIDATION.md B.7),
// src/validate/SchaeferTurekValidation.cpp: the 3D-1Z channel at Re 20 on a coarse grid, cut
// to 1.5 m (outflow 10 D behind the cylinder; the loads are set within a few D of it)
// (D = 10 cells across the cylinder, the cylinder's lattice image mirror-symmetric about
// y = 0.2 m, float storage), c_D against 6.18533 within 5 % (second-order error from above,
// ~3 % at this D) and c_L against 0.009401 within 0.003 absolute (a lattice-placement side
// force, 0.01-0.3 on non-symmetric coarse images, would fail it; the full version: D = 20
// cells, 2 % and 0.002). The run must have reached its steady state (window-mean drag change
// below 1e-3 twice in a row, after at least 5 D/U_mean).
#include <gtest/gtest.h>
#include "src/validate/Cases.hpp"

using namespace wingbeat;

TEST(Validation, SchaeferTurek3dQuick) {
  validate::Options o;
  o.quick = true;
  o.precision = "float";
  const auto r = validate::schaeferTurek3d(o);
  ASSERT_EQ(r.quantities.size(), 3u);  // C_D, C_L, steady
  for (const auto& q : r.quantities)
    EXPECT_TRUE(q.passed()) << q.name << " measured " << q.measured << " reference " << q.reference << "\n" << r.text();
}
