// Implements: the kinematic state of the wing at one instant (MODEL.md §2, psi = 0): flapping
// angle phi about inertial Z and pitching angle theta about body y, with first and second
// time derivatives. Units: t [s], angles [rad], rates [rad/s], accelerations [rad/s^2].
// Test: tests/coupling/test_DerivedQuantities.cpp
#pragma once

namespace wingbeat::coupling {

struct WingState {
  double t_s = 0;
  double phi_rad = 0, phiDot_rad_s = 0, phiDDot_rad_s2 = 0;
  double theta_rad = 0, thetaDot_rad_s = 0, thetaDDot_rad_s2 = 0;
};

}  // namespace wingbeat::coupling
