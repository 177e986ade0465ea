// Tests: coupling/Frames.hpp — rotation R = Rz Ry Rx (MODEL.md §2) and angular velocity [E1].
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <numbers>
#include "coupling/Frames.hpp"

namespace wc = wingbeat::coupling;

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}
}  // namespace

TEST(CouplingFrames, RotationIsProperAndMatchesConventions) {
  const Eigen::Matrix3d r = wc::bodyToInertial(0.7, -0.4, 0.2);
  EXPECT_LT((r * r.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  // phi = 0: chord axis z_b = Ry(theta) e_z = (sin theta, 0, cos theta); theta = 0 -> chord along +Z (down)
  const double th = 0.3;
  const Eigen::Vector3d zb = wc::bodyToInertial(0.0, th) * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(zb.x(), std::sin(th), 1e-15);
  EXPECT_NEAR(zb.z(), std::cos(th), 1e-15);
  EXPECT_LT((wc::bodyToInertial(0, 0) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  // flapping phi about Z rotates the span (body y) in the horizontal plane
  const Eigen::Vector3d yb = wc::bodyToInertial(0.5, th) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(yb.z(), 0.0, 1e-15);
  EXPECT_NEAR(yb.x(), -std::sin(0.5), 1e-15);
}

TEST(CouplingFrames, AngularVelocityIsE1) {
  const double phi = 0.4, th = 0.9, pd = 300.0, td = -150.0;
  const Eigen::Vector3d wb = wc::angularVelocityBody(phi, th, pd, td);
  EXPECT_NEAR(wb.x(), -pd * std::sin(th), 1e-11);
  EXPECT_NEAR(wb.y(), td, 1e-11);
  EXPECT_NEAR(wb.z(), pd * std::cos(th), 1e-11);
  const Eigen::Vector3d w0 = wc::angularVelocityInertial(phi, th, pd, td);
  EXPECT_LT((wc::toInertial(wc::bodyToInertial(phi, th), wb) - w0).norm(), 1e-11);
  EXPECT_NEAR(w0.z(), pd, 1e-11);  // theta rotates about the horizontal hinge line: no Z part
}

TEST(CouplingFrames, RotationRateGivesAngularVelocity) {
  // dR/dt R^T = [omega]_x in F0, checked by central differences along a smooth motion (psi != 0 too)
  auto phi = [](double t) { return 0.8 * std::sin(2 * t); };
  auto th = [](double t) { return 0.5 * std::cos(3 * t); };
  auto psi = [](double t) { return 0.2 * std::sin(t); };
  const double t = 0.37, h = 1e-6;
  const Eigen::Matrix3d rdot = (wc::bodyToInertial(phi(t + h), th(t + h), psi(t + h)) -
                                wc::bodyToInertial(phi(t - h), th(t - h), psi(t - h))) / (2 * h);
  const Eigen::Matrix3d w = rdot * wc::bodyToInertial(phi(t), th(t), psi(t)).transpose();
  const Eigen::Vector3d w0 = wc::angularVelocityInertial(phi(t), th(t), 1.6 * std::cos(2 * t), -1.5 * std::sin(3 * t),
                                                         psi(t), 0.2 * std::cos(t));
  EXPECT_LT((w - skew(w0)).norm(), 1e-8);
}

TEST(CouplingFrames, AngularAccelerationIsRateOfBodyComponents) {
  auto state = [](double t) {  // phi, theta and derivatives of a smooth motion
    return std::array<double, 6>{0.8 * std::sin(2 * t), 1.6 * std::cos(2 * t), -3.2 * std::sin(2 * t),
                                 0.5 * std::cos(3 * t), -1.5 * std::sin(3 * t), -4.5 * std::cos(3 * t)};
  };
  const double t = 0.21, h = 1e-6;
  const auto sp = state(t + h), sm = state(t - h), s = state(t);
  const Eigen::Vector3d fd = (wc::angularVelocityBody(sp[0], sp[3], sp[1], sp[4]) -
                              wc::angularVelocityBody(sm[0], sm[3], sm[1], sm[4])) / (2 * h);
  EXPECT_LT((wc::angularAccelerationBody(s[3], s[1], s[2], s[4], s[5]) - fd).norm(), 1e-7);
}
