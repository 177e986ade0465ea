// Tests: the LBM aerodynamic backend coupled through coupling::FsiDriver (sign and frame
// checks): the benchmark wing flapped at 100 Hz
// with theta prescribed so that the trailing edge trails (BENCHMARK_WING.md) must give a
// positive mean lift over the second half of the first period, of the order of the
// experiment (between 50 and 2000 uN for one wing); the driver's pitch moment and lift come
// from the lattice loads in the documented frames. Mirroring the motion (phi -> -phi,
// theta -> -theta) mirrors the flow and keeps the lift (to the lattice's asymmetry: O sits off
// the nodes, so the mirrored wing meets the lattice at other fractions q; 10 % allowed).
// Coarse grid: c̄ = 5 cells, far field at rest behind the absorbing layer (src/flow/layout/FlappingGrid.hpp).
// Nested grids: the same motion with the wing on the finest of 2 levels
// (src/flow/layout/FlappingHierarchy.hpp, src/flow/NestedBodyFlow.hpp), c̄ = 5 finest cells, must give the
// uniform grid's mean lift within 10 % (at this coarse grid and small margin the two levels
// cost about as much as the uniform grid; the saving grows with resolution and far field).
#include <gtest/gtest.h>
#include <cmath>
#include <functional>
#include <memory>
#include "coupling/kinematics/BenchmarkKinematics.hpp"
#include "coupling/FsiDriver.hpp"
#include "coupling/pitch/MassProperties.hpp"
#include "src/flow/layout/FlappingGrid.hpp"
#include "src/flow/layout/FlappingHierarchy.hpp"
#include "src/flow/NestedBodyFlow.hpp"
#include "src/flow/LbmWingBackend.hpp"

using namespace wingbeat;

namespace {

/// Lattice speed of the peak tip speed (sets dt). Each check compares runs at the same lattice
/// speed (mirrored, nested) or against a band 40x wide, so the compressibility error, O(Ma^2)
/// = 3 u^2 (12 % at the tip at 0.2, a quarter of that at mid-span), cancels from the
/// comparisons; it only sets the step count.
constexpr double kPeakLatticeSpeed = 0.2;

struct LiftRun {
  double lift_uN = 0;
  double updatesPerStep = 0;  ///< cell updates per (finest) time step
};

LiftRun meanLiftSecondHalf(bool mirrored, int levels = 1) {
  const auto planform = geometry::Planform::named("eristalis");
  coupling::BenchmarkKinematics kin;
  FlappingGridOptions o;
  o.cellsPerChord = 5;
  o.marginChords = 2.0;
  o.maxLatticeSpeed = kPeakLatticeSpeed;
  const double nu = 1.5e-5, rho = 1.2;
  std::shared_ptr<coupling::AerodynamicBackend> backend;
  std::function<void()> advance;
  double dt = 0, tau = 0;
  LiftRun out;
  if (levels == 1) {
    const auto g = makeFlappingGrid(planform, kin.frequency_Hz, kin.phiAmplitude_deg * M_PI / 180, nu, rho, o);
    auto b = std::make_shared<LbmWingBackend<float>>(planform, g.frame, g.faces, kernels::CollisionKind::Cumulant,
                                                     g.units.tau(), rho, g.rotationPoint_m);
    b->flow().setSponge(g.sponge);
    backend = b;
    advance = [b] { b->advance(); };
    dt = g.frame.dt_s;
    tau = g.units.tau();
    out.updatesPerStep = double(g.frame.box.cells());
  } else {
    auto g = makeFlappingHierarchy(planform, kin.frequency_Hz, kin.phiAmplitude_deg * M_PI / 180, nu, rho, o, levels, 6);
    g.spec.tau0 = 0.5 + std::ldexp(g.units.tau() - 0.5, -(levels - 1));
    using Flow = NestedBodyFlow<float>;
    auto b = std::make_shared<LbmWingBackend<float, Flow>>(planform, g.rotationPoint_m, [&](BodySpec wing) {
      return std::make_unique<Flow>(g.spec, g.origin0_m, g.dx0_m, g.dt0_s, rho, std::vector<BodySpec>{wing});
    });
    backend = b;
    advance = [b] { b->advance(); };
    dt = g.units.dt_s;
    tau = g.units.tau();
    for (int l = 0; l < levels; ++l) out.updatesPerStep += double(b->flow().hierarchy().stats(l).updatesPerCoarseStep);
    out.updatesPerStep /= std::ldexp(1.0, levels - 1);
  }
  coupling::FsiSetup s;
  s.mass = coupling::kBenchmarkWingMass;
  s.flapping = std::make_shared<coupling::FourierSeries>(mirrored ? kin.flapping().negated() : kin.flapping());
  s.pitching = std::make_shared<coupling::FourierSeries>(mirrored ? kin.pitching().negated() : kin.pitching());
  s.mode = coupling::PitchMode::Active;
  s.dt_s = dt;
  s.tEnd_s = 1.0 / kin.frequency_Hz;
  s.recordEvery = 1;
  s.cop = {planform.properties().span_m, planform.properties().maxChord_m};
  coupling::FsiDriver driver(s, backend);
  driver.onStep([&](const coupling::StepInfo&) { advance(); });
  const auto& ts = driver.run();
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    if (!std::isfinite(ts.lift_N[i])) {
      ADD_FAILURE() << "diverged at step " << i << " of " << ts.size() << ", tau " << tau;
      out.lift_uN = std::nan("");
      return out;
    }
    if (ts.t_s[i] >= 0.5 * s.tEnd_s) {
      sum += ts.lift_N[i];
      ++n;
    }
  }
  out.lift_uN = sum / n * 1e6;
  return out;
}

}  // namespace

// One test, so that the uniform run both checks share is computed once (ctest runs each test
// in a process of its own).
TEST(Validation, LbmActiveFlappingLiftMirrorAndNestedGrid) {
  const auto uniform = meanLiftSecondHalf(false, 1);
  const double lift = uniform.lift_uN;
  RecordProperty("mean_lift_uN", std::to_string(lift));
  EXPECT_GT(lift, 50.0);
  EXPECT_LT(lift, 2000.0);
  const double mirrored = meanLiftSecondHalf(true).lift_uN;
  RecordProperty("mirrored_mean_lift_uN", std::to_string(mirrored));
  EXPECT_NEAR(mirrored, lift, 0.10 * lift);
  const auto nested = meanLiftSecondHalf(false, 2);
  RecordProperty("nested_mean_lift_uN", std::to_string(nested.lift_uN));
  EXPECT_NEAR(nested.lift_uN, lift, 0.10 * lift);
  std::cout << "mean lift (second half of period 1): uniform " << lift << " uN, mirrored " << mirrored
            << " uN, 2 levels " << nested.lift_uN << " uN; cell updates per finest step " << uniform.updatesPerStep
            << " vs " << nested.updatesPerStep << "\n";
}
