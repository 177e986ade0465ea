// Tests: geometry/Pose.hpp, geometry/RigidMotionPod.hpp, geometry/LatticeTransform.hpp:
// the Z-Y-X Euler construction of MODEL.md §2 (analytic columns), round trips, the rigid
// velocity field against a finite difference of the motion, and the POD/lattice-unit forms
// against the Eigen ones (1e-15 relative).
#include <gtest/gtest.h>
#include <cmath>
#include "geometry/LatticeTransform.hpp"
#include "geometry/Pose.hpp"

using namespace wingbeat::geometry;

TEST(GeometryPose, EulerZYXMatchesModel) {
  const double phi = 0.4, theta = -0.7;
  const Pose p = Pose::fromEulerZYX(phi, theta, 0.0);
  // ψ = 0: the body y axis (hinge) is Rz(φ) e_y; the body z axis is Rz(φ) Ry(θ) e_z
  const Eigen::Vector3d ey(-std::sin(phi), std::cos(phi), 0.0);
  const Eigen::Vector3d ez(std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta));
  EXPECT_LT((p.rotation.col(1) - ey).norm(), 1e-15);
  EXPECT_LT((p.rotation.col(2) - ez).norm(), 1e-15);
  EXPECT_NEAR(p.rotation.determinant(), 1.0, 1e-15);
  // θ = 0: the chord (z) is along Z, the wing plane vertical
  EXPECT_LT((Pose::fromEulerZYX(1.0, 0, 0).rotation.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(GeometryPose, RoundTripAndComposition) {
  const Pose a = Pose::fromEulerZYX(0.3, 0.2, -0.1, Eigen::Vector3d(1, 2, 3));
  const Pose b = Pose::fromEulerZYX(-1.1, 0.5, 0.7, Eigen::Vector3d(-0.5, 0.25, 4));
  const Eigen::Vector3d x(0.1, -0.2, 0.3);
  EXPECT_LT((a.toBody(a.toLattice(x)) - x).norm(), 1e-15);
  EXPECT_LT(((a * b).toLattice(x) - a.toLattice(b.toLattice(x))).norm(), 1e-14);
}

TEST(GeometryPose, RigidVelocityFieldIsTheMotionsDerivative) {
  // body rotating about a fixed axis through x_O = T: X(t) = Rot(ω t) R x_b + T + V t
  const Eigen::Vector3d omega(3.0, -2.0, 5.0), V(0.1, 0.2, -0.3), T(0.5, -0.25, 1.0);
  const Pose p0 = Pose::fromEulerZYX(0.2, 0.9, 0.1, T);
  const RigidMotion m(p0, V, omega);
  const Eigen::Vector3d xb(0.01, 0.02, -0.005);
  auto X = [&](double t) {
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(omega.norm() * t, omega.normalized()).toRotationMatrix();
    return Eigen::Vector3d(rot * p0.rotation * xb + T + V * t);
  };
  const double h = 1e-6;
  const Eigen::Vector3d fd = (X(h) - X(-h)) / (2 * h);
  EXPECT_LT((m.velocityAt(p0.toLattice(xb)) - fd).norm(), 1e-8);
}

TEST(GeometryPose, PodAndLatticeTransformAgreeWithEigen) {
  const RigidMotion m(Pose::fromEulerZYX(0.3, -1.2, 0.4, Eigen::Vector3d(1e-3, 2e-3, -3e-3)),
                      Eigen::Vector3d(0.5, -1.0, 2.0), Eigen::Vector3d(100, -50, 25));
  const RigidMotionPod pod = m.pod();
  static_assert(std::is_trivially_copyable_v<RigidMotionPod>);
  const Eigen::Vector3d xb(1e-3, 4e-3, 0.5e-3);
  double x[3] = {xb.x(), xb.y(), xb.z()}, X[3], back[3], v[3];
  pod.toLattice(x, X);
  pod.toBody(X, back);
  pod.velocityAt(X, v);
  const Eigen::Vector3d XE = m.pose.toLattice(xb), vE = m.velocityAt(XE);
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(X[d], XE[d], 1e-18);
    EXPECT_NEAR(back[d], xb[d], 1e-18);
    EXPECT_NEAR(v[d], vE[d], 1e-14);
  }
  LatticeFrame f;
  f.origin_m[0] = -2e-3;
  f.origin_m[1] = 1e-3;
  f.origin_m[2] = 0.5e-3;
  f.dx_m = 1e-4;
  f.dt_s = 2e-6;
  const LatticeTransform t = LatticeTransform::make(pod, f);
  const int i = 7, j = -3, k = 11;
  const Eigen::Vector3d Xn = f.node_m(i, j, k);
  double xbn[3], u[3];
  t.toBody(i, j, k, xbn);
  const double p[3] = {double(i), double(j), double(k)};
  t.wallVelocity(p, u);
  const Eigen::Vector3d xbE = m.pose.toBody(Xn), uE = m.velocityAt(Xn) * f.dt_s / f.dx_m;
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(xbn[d], xbE[d], 1e-18);
    EXPECT_NEAR(u[d], uE[d], 1e-15);
  }
}
