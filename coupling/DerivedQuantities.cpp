// Implements: coupling/DerivedQuantities.hpp ([E4], [E5], [E7]-[E14]).
#include "coupling/DerivedQuantities.hpp"
#include <cmath>
#include "coupling/Frames.hpp"

namespace wingbeat::coupling {

double kineticEnergy_J(const WingState& s, const MassProperties& m) {
  const double st = std::sin(s.theta_rad), ct = std::cos(s.theta_rad);
  const double pd = s.phiDot_rad_s, td = s.thetaDot_rad_s;
  return 0.5 * (pd * pd * st * st + td * td) * m.Jy_kgm2 + pd * td * ct * m.Jyz_kgm2 + 0.5 * pd * pd * m.Jz_kgm2;
}

double inertialPower_W(const WingState& s, const MassProperties& m) {
  const double st = std::sin(s.theta_rad), ct = std::cos(s.theta_rad), s2t = std::sin(2 * s.theta_rad);
  const double pd = s.phiDot_rad_s, pdd = s.phiDDot_rad_s2, td = s.thetaDot_rad_s, tdd = s.thetaDDot_rad_s2;
  return (pd * pdd * st * st + 0.5 * pd * pd * td * s2t + td * tdd) * m.Jy_kgm2 +
         (pdd * td * ct + pd * (tdd * ct - td * td * st)) * m.Jyz_kgm2 + pd * pdd * m.Jz_kgm2;
}

double drivingTorque_Nm(const WingState& s, const MassProperties& m, double momentZ_Nm) {
  const double st = std::sin(s.theta_rad), ct = std::cos(s.theta_rad), s2t = std::sin(2 * s.theta_rad);
  const double pd = s.phiDot_rad_s, pdd = s.phiDDot_rad_s2, td = s.thetaDot_rad_s, tdd = s.thetaDDot_rad_s2;
  return pdd * (m.Jy_kgm2 * st * st + m.Jz_kgm2) + m.Jy_kgm2 * pd * td * s2t + m.Jyz_kgm2 * (tdd * ct - td * td * st) -
         momentZ_Nm;
}

DerivedQuantities computeDerived(const WingState& s, const AeroLoads& loads, const MassProperties& m,
                                 const Hinge& hinge, const CopReference& ref, double gravity_m_s2) {
  DerivedQuantities d;
  const Eigen::Matrix3d r = bodyToInertial(s.phi_rad, s.theta_rad);
  const Eigen::Vector3d momentF0 = r * loads.moment_Fb_Nm;
  d.lift_N = -loads.force_F0_N.z();
  d.momentZ_Nm = momentF0.z();
  d.drivingTorque_Nm = drivingTorque_Nm(s, m, d.momentZ_Nm);

  const double st = std::sin(s.theta_rad), ct = std::cos(s.theta_rad);
  const double td = s.thetaDot_rad_s, tdd = s.thetaDDot_rad_s2;
  d.comAccelZ_m_s2 = -m.xc_m * (tdd * ct - td * td * st) - m.zc_m * (td * td * ct + tdd * st);
  d.sensorForce_N = d.lift_N + m.mass_kg * d.comAccelZ_m_s2 - m.mass_kg * gravity_m_s2;

  const double fpx = loads.pressureForce_Fb_N.x();
  const double fSat = (fpx < 0 ? -1.0 : 1.0) * std::max(std::abs(fpx), kCopMinNormalForce_N);
  d.yCp_m = -loads.pressureMoment_Fb_Nm.z() / fSat;
  d.zCp_m = loads.pressureMoment_Fb_Nm.y() / fSat;
  d.yCpHat = ref.span_m > 0 ? d.yCp_m / ref.span_m : 0.0;
  d.zCpHat = ref.maxChord_m > 0 ? d.zCp_m / ref.maxChord_m : 0.0;

  d.powerAeroZ_W = -d.momentZ_Nm * s.phiDot_rad_s;
  d.powerAeroY_W = -loads.moment_Fb_Nm.y() * s.thetaDot_rad_s;
  d.powerAero_W = d.powerAeroZ_W + d.powerAeroY_W;
  d.powerInertial_W = inertialPower_W(s, m);
  d.powerHinge_W = -hinge.moment_Nm(s.theta_rad, s.t_s) * s.thetaDot_rad_s;
  d.kineticEnergy_J = kineticEnergy_J(s, m);
  d.potentialEnergy_J = hinge.potentialEnergy_J(s.theta_rad, s.t_s);
  return d;
}

}  // namespace wingbeat::coupling
