// Tests: the quick version of `wingbeat validate sphere-drag --refined`
// (src/validate/SphereValidation.cpp, src/flow/NestedBodyFlow.hpp): a sphere at Re = 20 on the
// fine level of a two-level hierarchy against the same box uniformly fine (the quick
// `sphere-drag` case, D = 10 cells). Asserted: refined C_D within 1 % of the uniform
// fine one and within 10 % of Clift-Grace-Weber at this coarse resolution, at under half the
// uniform fine grid's cell updates; both runs steady (late-average drift below 1 %, 6 D/U). The
// uniform fine run is itself the quick `sphere-drag` case (D = 10, Re 20, float), so its own
// check against Clift (10 %) is asserted here too and the sphere is computed once.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cmath>
#include "src/validate/Cases.hpp"

using namespace wingbeat;


TEST(RefinementValidation, SphereInRefinedPatchMatchesUniformFine) {
  validate::Options opt;
  opt.quick = true;
  opt.precision = "float";
  const auto uniform = validate::sphereDrag(opt);
  opt.refined = true;
  const auto refined = validate::sphereDrag(opt);
  const auto* cu = uniform.find("C_D@Re20");
  const auto* cr = refined.find("C_D@Re20");
  const auto* cost = refined.find("cost_ratio");
  ASSERT_TRUE(cu && cr && cost && uniform.find("drift") && refined.find("drift"));
  for (const auto* rep : {&uniform, &refined})
    for (const auto& q : rep->quantities) EXPECT_TRUE(q.passed()) << q.name << "\n" << rep->text();
  EXPECT_NEAR(cr->measured / cu->measured, 1.0, 0.01) << "refined " << cr->measured << " uniform fine " << cu->measured;
  EXPECT_LT(cost->measured, 0.5);
  std::cout << refined.text() << uniform.text();
}
