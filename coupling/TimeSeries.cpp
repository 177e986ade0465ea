// Implements: coupling/TimeSeries.hpp.
#include "coupling/TimeSeries.hpp"

namespace wingbeat::coupling {

void TimeSeries::append(const WingState& s, const AeroLoads& l, const DerivedQuantities& d) {
  t_s.push_back(s.t_s);
  phi_rad.push_back(s.phi_rad);
  phiDot_rad_s.push_back(s.phiDot_rad_s);
  phiDDot_rad_s2.push_back(s.phiDDot_rad_s2);
  theta_rad.push_back(s.theta_rad);
  thetaDot_rad_s.push_back(s.thetaDot_rad_s);
  thetaDDot_rad_s2.push_back(s.thetaDDot_rad_s2);
  forceX_N.push_back(l.force_F0_N.x());
  forceY_N.push_back(l.force_F0_N.y());
  forceZ_N.push_back(l.force_F0_N.z());
  lift_N.push_back(d.lift_N);
  momentX_Nm.push_back(l.moment_Fb_Nm.x());
  momentY_Nm.push_back(l.moment_Fb_Nm.y());
  momentZ_Nm.push_back(l.moment_Fb_Nm.z());
  momentZInertial_Nm.push_back(d.momentZ_Nm);
  drivingTorque_Nm.push_back(d.drivingTorque_Nm);
  sensorForce_N.push_back(d.sensorForce_N);
  yCpHat.push_back(d.yCpHat);
  zCpHat.push_back(d.zCpHat);
  normalForce_N.push_back(l.pressureForce_Fb_N.x());
  powerAeroZ_W.push_back(d.powerAeroZ_W);
  powerAeroY_W.push_back(d.powerAeroY_W);
  powerInertial_W.push_back(d.powerInertial_W);
  powerHinge_W.push_back(d.powerHinge_W);
  kineticEnergy_J.push_back(d.kineticEnergy_J);
  potentialEnergy_J.push_back(d.potentialEnergy_J);
}

const std::vector<std::pair<const char*, TimeSeries::Column>>& TimeSeries::columns() {
  static const std::vector<std::pair<const char*, Column>> c{
      {"t_s", &TimeSeries::t_s},
      {"phi_rad", &TimeSeries::phi_rad},
      {"phiDot_rad_s", &TimeSeries::phiDot_rad_s},
      {"phiDDot_rad_s2", &TimeSeries::phiDDot_rad_s2},
      {"theta_rad", &TimeSeries::theta_rad},
      {"thetaDot_rad_s", &TimeSeries::thetaDot_rad_s},
      {"thetaDDot_rad_s2", &TimeSeries::thetaDDot_rad_s2},
      {"forceX_N", &TimeSeries::forceX_N},
      {"forceY_N", &TimeSeries::forceY_N},
      {"forceZ_N", &TimeSeries::forceZ_N},
      {"lift_N", &TimeSeries::lift_N},
      {"momentX_Nm", &TimeSeries::momentX_Nm},
      {"momentY_Nm", &TimeSeries::momentY_Nm},
      {"momentZ_Nm", &TimeSeries::momentZ_Nm},
      {"momentZInertial_Nm", &TimeSeries::momentZInertial_Nm},
      {"drivingTorque_Nm", &TimeSeries::drivingTorque_Nm},
      {"sensorForce_N", &TimeSeries::sensorForce_N},
      {"yCpHat", &TimeSeries::yCpHat},
      {"zCpHat", &TimeSeries::zCpHat},
      {"normalForce_N", &TimeSeries::normalForce_N},
      {"powerAeroZ_W", &TimeSeries::powerAeroZ_W},
      {"powerAeroY_W", &TimeSeries::powerAeroY_W},
      {"powerInertial_W", &TimeSeries::powerInertial_W},
      {"powerHinge_W", &TimeSeries::powerHinge_W},
      {"kineticEnergy_J", &TimeSeries::kineticEnergy_J},
      {"potentialEnergy_J", &TimeSeries::potentialEnergy_J},
  };
  return c;
}

}  // namespace wingbeat::coupling
