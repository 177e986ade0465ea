// Implements: host (Eigen) rigid pose and motion of a body relative to the lattice frame:
//   X = R x_b + T,   v(X) = V + omega × (X - x_O),
// with the Z-Y-X Euler construction of MODEL.md §2, R = Rz(phi) Ry(theta) Rx(psi), and
// conversion to the device POD (RigidMotionPod). Units: SI (m, m/s, rad, rad/s).
// Test: tests/geometry/test_Pose.cpp
#pragma once
#include <Eigen/Dense>
#include "geometry/RigidMotionPod.hpp"

namespace wingbeat::geometry {

struct Pose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();   ///< body -> lattice frame
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();  ///< O in the lattice frame

  /// R = Rz(phi) Ry(theta) Rx(psi) (MODEL.md §2), angles in radians.
  static Pose fromEulerZYX(double phi_rad, double theta_rad, double psi_rad,
                           const Eigen::Vector3d& translation_m = Eigen::Vector3d::Zero()) {
    Pose p;
    p.rotation = (Eigen::AngleAxisd(phi_rad, Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(psi_rad, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    p.translation_m = translation_m;
    return p;
  }
  Eigen::Vector3d toLattice(const Eigen::Vector3d& xb_m) const { return rotation * xb_m + translation_m; }
  Eigen::Vector3d toBody(const Eigen::Vector3d& X_m) const { return rotation.transpose() * (X_m - translation_m); }
  /// Composition: (a * b).toLattice(x) = a.toLattice(b.toLattice(x)).
  friend Pose operator*(const Pose& a, const Pose& b) {
    Pose p;
    p.rotation = a.rotation * b.rotation;
    p.translation_m = a.rotation * b.translation_m + a.translation_m;
    return p;
  }
};

struct RigidMotion {
  Pose pose;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  ///< V, velocity of reference_m
  Eigen::Vector3d omega_radps = Eigen::Vector3d::Zero();   ///< lattice frame
  Eigen::Vector3d reference_m = Eigen::Vector3d::Zero();   ///< x_O, lattice frame

  RigidMotion() = default;
  /// Reference point x_O = the body origin O (pose translation).
  RigidMotion(const Pose& p, const Eigen::Vector3d& V_mps = Eigen::Vector3d::Zero(),
              const Eigen::Vector3d& omega = Eigen::Vector3d::Zero())
      : pose(p), velocity_mps(V_mps), omega_radps(omega), reference_m(p.translation_m) {}

  Eigen::Vector3d velocityAt(const Eigen::Vector3d& X_m) const {
    return velocity_mps + omega_radps.cross(X_m - reference_m);
  }
  RigidMotionPod pod() const {
    RigidMotionPod m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m.R[r][c] = pose.rotation(r, c);
      m.T[r] = pose.translation_m[r];
      m.V[r] = velocity_mps[r];
      m.omega[r] = omega_radps[r];
      m.xO[r] = reference_m[r];
    }
    return m;
  }
};

}  // namespace wingbeat::geometry
