// Tests: small versions of the moving-body validations (VALIDATION.md A.2-3, B, C):
// interpolated bounce-back between offset plates (order, q independence, Couette, wall
// force balance).
#include <gtest/gtest.h>
#include "src/validate/Cases.hpp"

using namespace wingbeat;

namespace {
void expectPassed(const validate::Report& r) {
  for (const auto& q : r.quantities)
    EXPECT_TRUE(q.passed()) << r.caseName << ": " << q.name << " measured " << q.measured << " reference " << q.reference;
}
}  // namespace

TEST(Validation, CouetteOffsetQuick) {
  validate::Options o;
  o.quick = true;
  expectPassed(validate::couetteOffset(o));
}
