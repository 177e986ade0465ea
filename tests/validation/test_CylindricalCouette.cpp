// Tests: the small version of `wingbeat validate cylindrical-couette` (VALIDATION.md A.3,
// src/validate/CylindricalCouetteValidation.cpp): the annulus between a rotating inner
// cylinder (R1 = 0.25 m, omega = 1 rad/s) and a fixed inverted outer cylinder (R2 = 0.5 m),
// quasi-2-D, on R2 = 16, 32 cells, against u_theta = A r + B/r. Tolerances (looser than
// the full case, R2 = 16, 32, 64): observed L2 order between R2 = 16 and 32 within 25 % of 2
// (full: 15 %), inner torque within 5 % of 4 pi mu B per unit length (full: 2 %), and the
// finest grid steady (velocity change below 1e-7 omega R1 per 200 steps; full: 1e-9).
#include <gtest/gtest.h>
#include "src/validate/Cases.hpp"

using namespace wingbeat;

TEST(Validation, CylindricalCouetteQuick) {
  validate::Options o;
  o.quick = true;
  const auto r = validate::cylindricalCouette(o);
  for (const auto& q : r.quantities)
    EXPECT_TRUE(q.passed()) << q.name << " measured " << q.measured << " reference " << q.reference;
  EXPECT_TRUE(r.passed());
}
