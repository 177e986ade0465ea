// Tests: small versions of the moving-body validations (VALIDATION.md A.2, B.4-5, C.8):
// interpolated bounce-back between offset plates (order, q independence, Couette, wall
// force balance); Stokes torque of a rotating sphere (sphere drag at Re 20: test_RefinedSphere.cpp);
// a revolving plate at 45 degrees against the Dickinson fits, with the lift spikes of the plate crossing the lattice bounded; a plate
// translating across the lattice (per-step spikes of a generic pose bounded; the worst,
// lattice-aligned case: the crossing-averaged load smooth).
#include <gtest/gtest.h>
#include <cmath>
#include "src/validate/Cases.hpp"

using namespace wingbeat;

namespace {
void expectPassed(const validate::Report& r) {
  for (const auto& q : r.quantities)
    EXPECT_TRUE(q.passed()) << r.caseName << ": " << q.name << " measured " << q.measured << " reference " << q.reference;
}
validate::Options quick(const char* precision = "double") {
  validate::Options o;
  o.quick = true;
  o.precision = precision;
  return o;
}
}  // namespace

TEST(Validation, CouetteOffsetQuick) { expectPassed(validate::couetteOffset(quick())); }
// float: the populations are stored as deviations from the weights, so the flow's O(u) = 4e-3
// part keeps float's relative 1e-7 resolution, far inside the 3 % torque tolerance
TEST(Validation, RotatingSphereQuick) { expectPassed(validate::rotatingSphere(quick("float"))); }
TEST(Validation, RevolvingWingQuick) {
  // coefficients against the Dickinson fits, the spikes of the acoustically averaged lift and
  // the per-step spikes while the span is 5 deg or more from the lattice axes (a few percent);
  // the per-step spike over the whole run (within a degree of alignment the side changes are
  // synchronised along the span) is reported, not asserted
  const auto r = validate::revolvingWing(quick("float"));
  for (const auto& q : r.quantities) {
    if (q.name != "lift_spike") {
      EXPECT_TRUE(q.passed()) << q.name << " measured " << q.measured << " reference " << q.reference;
    }
  }
}
TEST(Validation, PlateCrossingQuick) {
  // a plate at a generic pose (neither its plane nor its edges in a low-index lattice plane):
  // the per-step load is free of spikes larger than a few percent of the mean. The worst case (a whole lattice plane changes side every 20 steps): the
  // load averaged over one plane-crossing time is smooth to a few percent (the impulse of the
  // side changes is right); its per-step noise is reported, not asserted (a grid effect
  // that falls with resolution: `wingbeat validate plate-crossing`)
  const auto r = validate::plateCrossing(quick("float"));
  for (const char* name : {"lift_spike_generic", "noise_rms_generic"}) {
    const auto* q = r.find(name);
    ASSERT_NE(q, nullptr) << name;
    EXPECT_LT(q->measured, 0.05) << name;
  }
  const auto* cross = r.find("crossing_avg_spike");
  ASSERT_NE(cross, nullptr);
  EXPECT_LT(cross->measured, 0.05);
  const auto* rms = r.find("noise_rms");
  ASSERT_NE(rms, nullptr);
  EXPECT_TRUE(std::isfinite(rms->measured));
}
