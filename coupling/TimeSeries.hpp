// Implements: the recorded time series of a coupled run (FsiDriver.hpp), one entry per
// recorded step, as a struct of vectors (no I/O here; output/ writes it). Columns and units:
// t [s]; phi, theta [rad]; phiDot, thetaDot [rad/s]; phiDDot, thetaDDot [rad/s^2];
// force F_ae in F0 (X, Y, Z) [N]; lift F_L = -F_Z [N]; moment about O in Fb (x, y, z) [N m];
// M_ae,Z (inertial Z) [N m]; driving torque M_drv [E7] [N m]; sensor force F_Z [E9] [N];
// yHat_cp, zHat_cp [E8] [-]; pressure (normal) force F_p,x (Fb) [N]; powers P_ae,Z = -M_ae,Z phiDot, P_ae,y = -M_ae,y thetaDot, P_in, P_hg [W];
// energies K [E4], V [E5] [J]. Test: tests/coupling/test_FsiDriver.cpp
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>
#include "coupling/aero/AeroLoads.hpp"
#include "coupling/DerivedQuantities.hpp"
#include "coupling/WingState.hpp"

namespace wingbeat::coupling {

struct TimeSeries {
  std::vector<double> t_s;
  std::vector<double> phi_rad, phiDot_rad_s, phiDDot_rad_s2;
  std::vector<double> theta_rad, thetaDot_rad_s, thetaDDot_rad_s2;
  std::vector<double> forceX_N, forceY_N, forceZ_N;        ///< F_ae in F0
  std::vector<double> lift_N;
  std::vector<double> momentX_Nm, momentY_Nm, momentZ_Nm;  ///< M_ae about O in Fb
  std::vector<double> momentZInertial_Nm;                  ///< M_ae,Z
  std::vector<double> drivingTorque_Nm;
  std::vector<double> sensorForce_N;
  std::vector<double> yCpHat, zCpHat;
  std::vector<double> normalForce_N;                       ///< F_p,x (Fb), unsaturated
  std::vector<double> powerAeroZ_W, powerAeroY_W, powerInertial_W, powerHinge_W;
  std::vector<double> kineticEnergy_J, potentialEnergy_J;

  std::size_t size() const { return t_s.size(); }
  void append(const WingState& s, const AeroLoads& l, const DerivedQuantities& d);

  /// Every column, with a name.
  using Column = std::vector<double> TimeSeries::*;
  static const std::vector<std::pair<const char*, Column>>& columns();
  /// Saves or loads every column (archive of src/run/Checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    for (const auto& [name, col] : columns()) ar.sequence(std::string("series.") + name, this->*col);
  }
};

}  // namespace wingbeat::coupling
