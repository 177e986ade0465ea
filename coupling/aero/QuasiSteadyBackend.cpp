// Implements: coupling/aero/QuasiSteadyBackend.hpp.
#include "coupling/aero/QuasiSteadyBackend.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include "coupling/Frames.hpp"

namespace wingbeat::coupling {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// primitives of z|z| and z^2|z|
double p2(double z) { return z * z * std::abs(z) / 3.0; }
double p3(double z) { return z * z * z * std::abs(z) / 4.0; }

/// Strip loads summed in Fb about O: total force and moment and their pressure parts [N, N m],
/// and the added pitch inertia [kg m^2].
struct StripSums {
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), m = Eigen::Vector3d::Zero();
  Eigen::Vector3d fp = Eigen::Vector3d::Zero(), mp = Eigen::Vector3d::Zero();
  double addedInertia = 0;

  /// Plate-normal (pressure) force fx at (0, y, z).
  void addNormal(double fx, double y, double z) {
    f.x() += fx;
    fp.x() += fx;
    m.y() += z * fx;
    m.z() -= y * fx;
    mp.y() += z * fx;
    mp.z() -= y * fx;
  }
};

/// The strip-independent translational coefficients at the angle of attack.
struct Coefficients {
  double cn, cl, cd, zHat;
};

/// Translational force of one strip at its centre of pressure: along the plate normal
/// (NormalForce) or as lift and drag against the strip velocity.
void addTranslational(StripSums& sum, const Strip& sp, const QuasiSteadyParams& params, const Coefficients& k,
                      double rho, double pd, double ct, double st) {
  const double y = sp.y_m, c = sp.chord_m, dy = sp.width_m;
  const double zLE = sp.zLE_m, zTE = zLE + c;
  const double vx = -pd * y * ct, vz = -pd * y * st;
  const double u = std::abs(pd) * y;
  if (!(u > 0)) return;
  const double q = 0.5 * rho * u * u * c * dy;
  const bool leLeads = vz <= 0;
  const double zcp = leLeads ? zLE + c * k.zHat : zTE - c * k.zHat;
  const double nSign = vx < 0 ? 1.0 : (vx > 0 ? -1.0 : 0.0);  // force along -sign(v_x) e_x
  if (params.forceModel == TranslationalForceModel::NormalForce) {
    sum.addNormal(q * k.cn * nSign, y, zcp);
    return;
  }
  const double vhx = vx / u, vhz = vz / u;
  // lift direction: +-(e_y x vhat) = +-(vhz, 0, -vhx), taken on the side of the normal force
  double lx = vhz, lz = -vhx;
  if (lx * nSign < 0) {
    lx = -lx;
    lz = -lz;
  }
  const double fx = q * (k.cl * lx - k.cd * vhx), fz = q * (k.cl * lz - k.cd * vhz);
  sum.addNormal(fx, y, zcp);
  sum.f.z() += fz;      // in-plane part: not a pressure force
  sum.m.x() += y * fz;  // r x F with r = (0, y, zcp), F = (0, 0, fz)
}

/// Rotational drag of the strip pitching about the hinge line; rotQ = (rho/2) C_rd thetaDot|thetaDot|.
void addRotationalDrag(StripSums& sum, const Strip& sp, double rotQ) {
  const double y = sp.y_m, dy = sp.width_m, zLE = sp.zLE_m, zTE = zLE + sp.chord_m;
  const double fx = -rotQ * dy * (p2(zTE) - p2(zLE));
  const double my = -rotQ * dy * (p3(zTE) - p3(zLE));
  sum.f.x() += fx;
  sum.fp.x() += fx;
  sum.m.y() += my;
  sum.mp.y() += my;
  sum.m.z() -= y * fx;
  sum.mp.z() -= y * fx;
}

/// Added mass normal to the plate, at mid-chord, plus the rotational added inertia.
void addAddedMass(StripSums& sum, const Strip& sp, const QuasiSteadyParams& params, const WingState& s, double rho,
                  double ct, double st) {
  const double y = sp.y_m, c = sp.chord_m, dy = sp.width_m;
  const double pd = s.phiDot_rad_s, pdd = s.phiDDot_rad_s2, td = s.thetaDot_rad_s, tdd = s.thetaDDot_rad_s2;
  const double zm = sp.zLE_m + 0.5 * c;
  const double ma = 0.25 * kPi * rho * c * c * dy;
  const double an = tdd * zm - pdd * y * ct + pd * td * y * st;
  sum.addNormal(-ma * an, y, zm);
  sum.addedInertia += ma * zm * zm;
  if (params.addedRotationalInertia) {
    const double ir = kPi * rho * c * c * c * c * dy / 128.0;
    sum.m.y() -= ir * tdd;
    sum.mp.y() -= ir * tdd;
    sum.addedInertia += ir;
  }
}

}  // namespace

QuasiSteadyBackend::QuasiSteadyBackend(StripPlanform planform, QuasiSteadyParams params)
    : planform_(std::move(planform)), params_(params) {
  if (planform_.strips.empty()) throw std::invalid_argument("quasi-steady backend: planform has no strips");
  if (!(params_.airDensity_kg_m3 > 0))
    throw std::invalid_argument(fmt::format("quasi-steady backend: air density {} kg/m^3", params_.airDensity_kg_m3));
  crd_ = params_.rotationalDragCoefficient.value_or(normalCoefficient(0.5 * kPi));
}

double QuasiSteadyBackend::liftCoefficient(double alpha_rad) const {
  const double a = alpha_rad / kDeg;
  return params_.cl0 + params_.cl1 * std::sin((params_.cl2 * a - params_.cl3_deg) * kDeg);
}

double QuasiSteadyBackend::dragCoefficient(double alpha_rad) const {
  const double a = alpha_rad / kDeg;
  return params_.cd0 - params_.cd1 * std::cos((params_.cd2 * a - params_.cd3_deg) * kDeg);
}

double QuasiSteadyBackend::normalCoefficient(double alpha_rad) const {
  const double cl = liftCoefficient(alpha_rad), cd = dragCoefficient(alpha_rad);
  if (params_.normalForm == NormalCoefficientForm::Magnitude) return std::hypot(cl, cd);
  return cl * std::cos(alpha_rad) + cd * std::sin(alpha_rad);
}

double QuasiSteadyBackend::centreOfPressureFraction(double alpha_rad) const {
  return params_.copSlope * std::abs(alpha_rad) / kPi + params_.copOffset;
}

AeroLoads QuasiSteadyBackend::loads(double /*t_s*/, const WingState& s) {
  const double rho = params_.airDensity_kg_m3;
  const double ct = std::cos(s.theta_rad), st = std::sin(s.theta_rad);
  const double td = s.thetaDot_rad_s;
  // translational angle of attack and coefficients are the same for every strip
  const double alpha = std::asin(std::min(1.0, std::abs(ct)));
  const Coefficients k{normalCoefficient(alpha), liftCoefficient(alpha), dragCoefficient(alpha),
                       centreOfPressureFraction(alpha)};
  const double rotQ = 0.5 * rho * crd_ * td * std::abs(td);

  StripSums sum;
  for (const Strip& sp : planform_.strips) {
    if (!(sp.chord_m > 0)) continue;
    addTranslational(sum, sp, params_, k, rho, s.phiDot_rad_s, ct, st);
    if (params_.rotationalDrag && td != 0) addRotationalDrag(sum, sp, rotQ);
    if (params_.addedMass) addAddedMass(sum, sp, params_, s, rho, ct, st);
  }

  AeroLoads out;
  out.force_F0_N = bodyToInertial(s.phi_rad, s.theta_rad) * sum.f;
  out.moment_Fb_Nm = sum.m;
  out.pressureForce_Fb_N = sum.fp;
  out.pressureMoment_Fb_Nm = sum.mp;
  out.pitchAddedInertia_kgm2 = sum.addedInertia;
  return out;
}

std::string QuasiSteadyBackend::name() const {
  return fmt::format("quasi-steady blade element ({} strips, {}, C_rd = {:.3g}{}{})", planform_.strips.size(),
                     params_.forceModel == TranslationalForceModel::NormalForce ? "normal force" : "lift/drag", crd_,
                     params_.addedMass ? ", added mass" : "", params_.rotationalDrag ? ", rotational drag" : "");
}

}  // namespace wingbeat::coupling
