// Implements: the frames and angles of MODEL.md §2: body-to-inertial rotation
// R = Rz(phi) Ry(theta) Rx(psi) (Z-Y-X Euler angles), the wing angular velocity [E1] in the
// inertial frame F0 and in the body frame Fb, its body-frame rate, and vector transforms.
// Conventions: F0 = {O, X, Y, Z} with Z pointing vertically DOWN (lift is along -Z);
// Fb = {O, x, y, z} with y along the hinge line (root to tip), x normal to the wing plane,
// z along the chord from leading to trailing edge (pointing down when theta = 0).
// Units: radians, rad/s, rad/s^2. Test: tests/coupling/test_Frames.cpp
#pragma once
#include <Eigen/Dense>

namespace wingbeat::coupling {

/// Elementary right-handed rotations (active, column vectors).
Eigen::Matrix3d rotationX(double angle_rad);
Eigen::Matrix3d rotationY(double angle_rad);
Eigen::Matrix3d rotationZ(double angle_rad);

/// R = Rz(phi) Ry(theta) Rx(psi): maps body-frame components to inertial components, v_F0 = R v_Fb.
Eigen::Matrix3d bodyToInertial(double phi_rad, double theta_rad, double psi_rad = 0.0);

/// Angular velocity of Fb relative to F0, components in F0:
///   omega = phiDot e_Z + thetaDot e_y' + psiDot e_x   (e_y' = Rz(phi) e_Y, e_x = R e_x).
Eigen::Vector3d angularVelocityInertial(double phi_rad, double theta_rad, double phiDot_rad_s,
                                        double thetaDot_rad_s, double psi_rad = 0.0,
                                        double psiDot_rad_s = 0.0);

/// The same angular velocity in Fb components. For psi = 0 this is [E1]:
///   omega_b = (-phiDot sin(theta), thetaDot, phiDot cos(theta)).
Eigen::Vector3d angularVelocityBody(double phi_rad, double theta_rad, double phiDot_rad_s,
                                    double thetaDot_rad_s, double psi_rad = 0.0,
                                    double psiDot_rad_s = 0.0);

/// Time derivative of the body components of omega for psi = 0 (equal to the angular
/// acceleration resolved in Fb, since omega x omega = 0):
///   (-phiDDot sin(theta) - phiDot thetaDot cos(theta), thetaDDot, phiDDot cos(theta) - phiDot thetaDot sin(theta)).
Eigen::Vector3d angularAccelerationBody(double theta_rad, double phiDot_rad_s, double phiDDot_rad_s,
                                        double thetaDot_rad_s, double thetaDDot_rad_s);

/// v_F0 = R v_Fb and v_Fb = R^T v_F0.
inline Eigen::Vector3d toInertial(const Eigen::Matrix3d& bodyToInertialR, const Eigen::Vector3d& v_body) {
  return bodyToInertialR * v_body;
}
inline Eigen::Vector3d toBody(const Eigen::Matrix3d& bodyToInertialR, const Eigen::Vector3d& v_inertial) {
  return bodyToInertialR.transpose() * v_inertial;
}

}  // namespace wingbeat::coupling
