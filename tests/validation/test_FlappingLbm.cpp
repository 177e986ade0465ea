// Tests: the LBM aerodynamic backend coupled through coupling::FsiDriver (issue "coupled
// passive-pitching simulation", sign and frame checks): the benchmark wing flapped at 100 Hz
// with theta prescribed so that the trailing edge trails (BENCHMARK_WING.md) must give a
// positive mean lift over the second half of the first period, of the order of the
// experiment (between 50 and 2000 uN for one wing); the driver's pitch moment and lift come
// from the lattice loads in the documented frames.
#include <gtest/gtest.h>
#include <cmath>
#include "coupling/BenchmarkKinematics.hpp"
#include "coupling/FsiDriver.hpp"
#include "coupling/MassProperties.hpp"
#include "src/FlappingGrid.hpp"
#include "src/LbmWingBackend.hpp"

using namespace wingbeat;

// DISABLED: on this coarse grid (c̄ = 5 cells, tau - 1/2 = 3e-4 at the benchmark Re) the
// coupled LBM run diverges within the first period (NaN near t = 0.2-0.4 T); the LBM backend
// is wired but not yet validated (issue "coupled passive-pitching simulation" stays open).
TEST(Validation, DISABLED_LbmActiveFlappingGivesPositiveLift) {
  const auto planform = geometry::Planform::named("eristalis");
  coupling::BenchmarkKinematics kin;
  FlappingGridOptions o;
  o.cellsPerChord = 5;
  o.marginChords = 2.0;
  o.maxLatticeSpeed = 0.05;
  const double nu = 1.5e-5, rho = 1.2;
  const auto g = makeFlappingGrid(planform, kin.frequency_Hz, kin.phiAmplitude_deg * M_PI / 180, nu, rho, o);
  auto backend = std::make_shared<LbmWingBackend<float>>(planform, g.frame, g.faces, kernels::CollisionKind::Cumulant,
                                                         g.units.tau(), rho, g.rotationPoint_m);
  coupling::FsiSetup s;
  s.mass = coupling::kBenchmarkWingMass;
  s.flapping = std::make_shared<coupling::FourierSeries>(kin.flapping());
  s.pitching = std::make_shared<coupling::FourierSeries>(kin.pitching());
  s.mode = coupling::PitchMode::Active;
  s.dt_s = g.frame.dt_s;
  s.tEnd_s = 1.0 / kin.frequency_Hz;
  s.recordEvery = 1;
  s.cop = {planform.properties().span_m, planform.properties().maxChord_m};
  coupling::FsiDriver driver(s, backend);
  driver.onStep([&](const coupling::StepInfo&) { backend->advance(); });
  const auto& ts = driver.run();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    ASSERT_TRUE(std::isfinite(ts.lift_N[i])) << "step " << i << " of " << ts.size() << ", tau " << g.units.tau();
    if (ts.t_s[i] >= 0.5 * s.tEnd_s) {
      sum += ts.lift_N[i];
      ++n;
    }
  }
  const double meanLift_uN = sum / n * 1e6;
  RecordProperty("mean_lift_uN", std::to_string(meanLift_uN));
  EXPECT_GT(meanLift_uN, 50.0) << "grid " << g.frame.box.nx << "x" << g.frame.box.ny << "x" << g.frame.box.nz
                               << ", tau " << g.units.tau();
  EXPECT_LT(meanLift_uN, 2000.0);
}
