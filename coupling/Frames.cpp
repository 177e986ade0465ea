// Implements: coupling/Frames.hpp (MODEL.md §2, [E1]).
#include "coupling/Frames.hpp"
#include <cmath>

namespace wingbeat::coupling {

Eigen::Matrix3d rotationX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

Eigen::Matrix3d rotationY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}

Eigen::Matrix3d rotationZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Eigen::Matrix3d bodyToInertial(double phi_rad, double theta_rad, double psi_rad) {
  return rotationZ(phi_rad) * rotationY(theta_rad) * rotationX(psi_rad);
}

Eigen::Vector3d angularVelocityInertial(double phi_rad, double theta_rad, double phiDot_rad_s,
                                        double thetaDot_rad_s, double psi_rad, double psiDot_rad_s) {
  const Eigen::Matrix3d rz = rotationZ(phi_rad);
  const Eigen::Matrix3d r = bodyToInertial(phi_rad, theta_rad, psi_rad);
  return phiDot_rad_s * Eigen::Vector3d::UnitZ() + thetaDot_rad_s * (rz * Eigen::Vector3d::UnitY()) +
         psiDot_rad_s * (r * Eigen::Vector3d::UnitX());
}

Eigen::Vector3d angularVelocityBody(double phi_rad, double theta_rad, double phiDot_rad_s,
                                    double thetaDot_rad_s, double psi_rad, double psiDot_rad_s) {
  const Eigen::Matrix3d r = bodyToInertial(phi_rad, theta_rad, psi_rad);
  return r.transpose() *
         angularVelocityInertial(phi_rad, theta_rad, phiDot_rad_s, thetaDot_rad_s, psi_rad, psiDot_rad_s);
}

Eigen::Vector3d angularAccelerationBody(double theta_rad, double phiDot_rad_s, double phiDDot_rad_s,
                                        double thetaDot_rad_s, double thetaDDot_rad_s) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  return {-phiDDot_rad_s * s - phiDot_rad_s * thetaDot_rad_s * c, thetaDDot_rad_s,
          phiDDot_rad_s * c - phiDot_rad_s * thetaDot_rad_s * s};
}

}  // namespace wingbeat::coupling
