// Tests: src/flow/MovingBodies.hpp through src/flow/UniformBodyFlow.hpp in a periodic 24^3 box
// (dx = 1 mm, dt = 0.1 ms, rho0 = 1000 kg/m^3, tau = 0.8), against exact invariants. The
// co-moving cases use BGK: its fixed point is the second-order equilibrium, whose bounce-back
// f_i - 6 w_i rho c_i.u_w is exactly f_eq,ibar; the cumulant operator relaxes towards the
// product-form equilibrium, whose odd part differs from 6 w_i rho c_i.u by O(u^3), so there the
// invariants hold only to that order.
//  - a sphere (R = 5 cells) and a plate (10 x 8 cells, generic pose), at rest in fluid at rest:
//    zero loads over 5 cumulant steps, in float. Tolerance: links x 1e-8 in lattice force units, the
//    float round-off (6e-8) of the 2 w_i ~ 0.1 population scale summed over the links;
//  - a plate translating at a generic velocity (it crosses lattice nodes: side changes occur)
//    in a uniform fluid moving with it, double, 40 steps: the bounce-back returns the
//    equilibrium, the two links of each crossing carry opposite momentum exchanges at the same
//    cut point, and a rebuilt node takes j_old - rho u_w = 0, so force and moment vanish to
//    round-off (1e-12 lattice units) and the fluid stays uniform (1e-12);
//  - a sphere translating with its fluid, double, 40 steps: the link part of the force
//    (force - swept part) vanishes to round-off (links come in entry/exit pairs on every
//    lattice line, their values odd in c_i); the swept part is the momentum rho0 V of the net
//    count of covered minus uncovered nodes, spread over PlateTreatment::sweptSpreadSteps steps:
//    (N_k - N_(k-S)) V / S with N_k the solid nodes at step k (1e-12); the fluid stays uniform.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include "src/flow/UniformBodyFlow.hpp"

using namespace wingbeat;
using geometry::Point2;

namespace {

constexpr int kN = 24;
constexpr double kDx = 1e-3, kDt = 1e-4, kRho0 = 1000.0, kTau = 0.8;
const double kForceScale = kRho0 * std::pow(kDx, 4) / (kDt * kDt);  // N per lattice force unit

geometry::LatticeFrame boxFrame() {
  geometry::LatticeFrame f;
  f.dx_m = kDx;
  f.dt_s = kDt;
  f.box = kernels::Box{kN, kN, kN};
  return f;
}

BodySpec translating(const geometry::Shape& s, const geometry::Pose& p0, const Eigen::Vector3d& V_mps) {
  return BodySpec{s, [p0, V_mps](double t) {
                    geometry::Pose p = p0;
                    p.translation_m += V_mps * t;
                    return geometry::RigidMotion(p, V_mps);
                  }};
}

geometry::Shape sphere() { return geometry::Shape::sphere(Eigen::Vector3d::Zero(), 5.0 * kDx); }
geometry::Shape plate() {
  const double a = 5 * kDx, b = 4 * kDx;
  return geometry::Shape::plate(std::vector<Point2>{{-a, -b}, {a, -b}, {a, b}, {-a, b}});
}
geometry::Pose centred(double phi, double theta, double psi) {
  return geometry::Pose::fromEulerZYX(phi, theta, psi, Eigen::Vector3d(11.63, 12.21, 11.87) * kDx);
}

/// Largest |u - u_expect| over the fluid cells (solid mask clear), lattice units.
template <class T, class Exec>
double fluidVelocityError(UniformBodyFlow<T, Exec>& flow, const double uExpect[3]) {
  const auto& box = flow.frame().box;
  kernels::MacroFields<typename Exec::memory_space> m(box.cells(), false);
  const double zero[3] = {0, 0, 0};
  kernels::computeMacro<T>(flow.lattice().space(), flow.lattice().state(), m, zero);
  flow.lattice().fence();
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.u);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.rho);
  auto mask = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, flow.solidMask());
  double worst = 0;
  for (int c = 0; c < box.cells(); ++c) {
    if (mask(c) & geometry::kSolid) continue;
    worst = std::max(worst, std::abs(rho(c) - 1.0));
    for (int d = 0; d < 3; ++d) worst = std::max(worst, std::abs(u(c, d) - uExpect[d]));
  }
  return worst;
}

template <class T, class Exec>
void restIsLoadFree(const geometry::Shape& shape, const geometry::Pose& pose) {
  UniformBodyFlow<T, Exec> flow(boxFrame(), kernels::FaceSet{}, kernels::CollisionKind::Cumulant, kTau, kRho0,
                                {translating(shape, pose, Eigen::Vector3d::Zero())});
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  for (int s = 0; s < 5; ++s) {
    flow.step();
    ASSERT_GT(flow.linkCount(), 500);
    const double tol = flow.linkCount() * 1e-8;
    const auto& L = flow.loads()[0];
    EXPECT_LT(L.force_N.norm() / kForceScale, tol) << "step " << s;
    EXPECT_LT(L.moment_Nm.norm() / (kForceScale * kDx), 10 * tol) << "step " << s;  // lever arms < 10 cells
  }
}

template <class Exec>
void comovingPlateIsLoadFree() {
  const Eigen::Vector3d V = Eigen::Vector3d(0.03, 0.02, -0.015) * kDx / kDt;  // lattice (0.03, 0.02, -0.015)
  const double uL[3] = {0.03, 0.02, -0.015};
  const geometry::Pose p0 = centred(0.5, 0.35, -0.25);
  // the plate's normal velocity: it must cross lattice nodes within the run
  ASSERT_GT(std::abs(p0.rotation.col(0).dot(V * kDt / kDx)) * 40, 0.5);
  UniformBodyFlow<double, Exec> flow(boxFrame(), kernels::FaceSet{}, kernels::CollisionKind::Bgk, kTau, kRho0,
                                     {translating(plate(), p0, V)});
  flow.initialiseUniform(V);
  for (int s = 0; s < 40; ++s) {
    flow.step();
    const auto& L = flow.loads()[0];
    EXPECT_LT(L.force_N.norm() / kForceScale, 1e-12) << "step " << s;
    EXPECT_LT(L.moment_Nm.norm() / (kForceScale * kDx), 1e-11) << "step " << s;
    EXPECT_LT(std::abs(L.normalForce_N) / kForceScale, 1e-12) << "step " << s;
  }
  EXPECT_LT(fluidVelocityError(flow, uL), 1e-12);
}

template <class Exec>
void comovingSphereLinkForceVanishes() {
  const double uL[3] = {0.04, -0.025, 0.015};
  const Eigen::Vector3d V = Eigen::Vector3d(uL[0], uL[1], uL[2]) * kDx / kDt;
  UniformBodyFlow<double, Exec> flow(boxFrame(), kernels::FaceSet{}, kernels::CollisionKind::Bgk, kTau, kRho0,
                                     {translating(sphere(), centred(0, 0, 0), V)});
  flow.initialiseUniform(V);
  constexpr int S = PlateTreatment{}.sweptSpreadSteps;
  std::vector<int> solid;
  int changes = 0;
  for (int k = 0; k < 40; ++k) {
    flow.prepare();
    auto mask = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, flow.solidMask());
    int n = 0;
    for (std::size_t c = 0; c < mask.extent(0); ++c) n += (mask(c) & geometry::kSolid) ? 1 : 0;
    solid.push_back(n);
    if (k > 0 && solid[k] != solid[k - 1]) ++changes;
    const auto& L = flow.loads()[0];
    const Eigen::Vector3d link = (L.force_N - L.sweptForce_N) / kForceScale;
    EXPECT_LT(link.norm(), 1e-12) << "step " << k;
    const double dN = solid[k] - solid[std::max(0, k - S)];
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(L.sweptForce_N[d] / kForceScale, dN * uL[d] / S, 1e-12) << "step " << k << " d " << d;
    flow.advance();
  }
  EXPECT_GT(changes, 0);  // the motion did cover and uncover nodes
  EXPECT_LT(fluidVelocityError(flow, uL), 1e-12);
}

}  // namespace

using Exec = Kokkos::DefaultExecutionSpace;
TEST(MovingBodies, SphereAtRestInFluidAtRestIsLoadFree) { restIsLoadFree<float, Exec>(sphere(), centred(0, 0, 0)); }
TEST(MovingBodies, PlateAtRestInFluidAtRestIsLoadFree) {
  restIsLoadFree<float, Exec>(plate(), centred(0.4, -0.3, 0.2));
}
TEST(MovingBodies, CoMovingPlateIsLoadFree) { comovingPlateIsLoadFree<Exec>(); }
TEST(MovingBodies, CoMovingSphereLinkForceVanishes) { comovingSphereLinkForceVanishes<Exec>(); }
