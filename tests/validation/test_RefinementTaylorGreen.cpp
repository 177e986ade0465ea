// Tests: the quick version of `wingbeat validate refinement-taylor-green`
// (src/refinement/RefinementValidation.cpp): two-level Taylor-Green with the vortex field
// crossing the coarse-fine interfaces; mass conserved to round-off, viscosity within 2 %,
// refined error not above the uniform coarse one (whole domain and interface band) and
// below it by a real margin, refined work a fraction of the uniform fine grid's.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cmath>
#include "src/refinement/RefinementTaylorGreen.hpp"
#include "src/refinement/RefinementValidation.hpp"

using namespace wingbeat;

TEST(RefinementValidation, TaylorGreenQuick) {
  validate::Options opt;
  opt.quick = true;
  const auto r = validate::refinementTaylorGreen(opt);
  for (const auto& q : r.quantities)
    EXPECT_TRUE(q.passed()) << q.name << " measured " << q.measured << " reference " << q.reference << "\n" << r.text();
  EXPECT_TRUE(r.passed()) << r.text();
  // the patch covers 1/4 of the volume; the refined error must lie between the uniform fine
  // and the uniform coarse ones, and the work must stay well below the uniform fine grid's
  const double c = r.grid["l2_uniform_coarse"], f = r.grid["l2_uniform_fine"], ref = r.grid["l2_refined"];
  EXPECT_LT(ref, c);
  EXPECT_GT(ref, 0.5 * f);
  EXPECT_LT(double(r.grid["cost_ratio_refined_over_fine"]), 0.6);
}

TEST(RefinementValidation, TaylorGreenFloatMassDrift) {
  refinement::RefinedTaylorGreenSetup s;
  s.n = 16;
  s.precision = Precision::Float;
  s.coarseSteps = 40;
  const auto res = refinement::runRefinedTaylorGreen(s);
  EXPECT_LT(std::abs(res.massDrift), 1e-5);
  EXPECT_TRUE(std::isfinite(res.l2Error));
}
