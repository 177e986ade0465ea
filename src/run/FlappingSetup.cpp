// Implements: src/run/FlappingSetup.hpp.
#include "src/run/FlappingSetup.hpp"
#include <cmath>
#include <fmt/format.h>
#include "coupling/kinematics/FourierSeries.hpp"
#include "coupling/hinge/LinearHinge.hpp"
#include "coupling/hinge/PeriodicHinge.hpp"
#include "coupling/kinematics/RampedSignal.hpp"
#include "coupling/kinematics/SampledSignal.hpp"
#include "coupling/hinge/TabulatedHinge.hpp"
#include "geometry/Polygon.hpp"
#include "src/case/CaseReader.hpp"

namespace wingbeat {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Runs `build`; any exception becomes a CaseError "<case>: key '<key>' = <value>: <why>; <fix>".
template <class F>
auto refuseAs(const FlappingCase& c, const std::string& key, const std::string& value, const std::string& fix, F build) {
  try {
    return build();
  } catch (const CaseError&) {
    throw;
  } catch (const std::exception& e) {
    throw CaseError(fmt::format("{}: key '{}' = {}: {}{}{}", c.sourcePath, key, value, e.what(), fix.empty() ? "" : "; ",
                                fix));
  }
}

coupling::AngleSignalPtr makeSignal(const FlappingCase& c, const AngleSpec& a, const std::string& prefix) {
  const double f = c.frequency_Hz;
  coupling::AngleSignalPtr s;
  if (a.type == AngleForm::Sine)
    s = std::make_shared<coupling::FourierSeries>(
        coupling::FourierSeries::sine(f, a.amplitude_deg * kDeg, a.phase_deg * kDeg, a.mean_deg * kDeg));
  else if (a.type == AngleForm::Cosine)
    s = std::make_shared<coupling::FourierSeries>(
        coupling::FourierSeries::cosine(f, a.amplitude_deg * kDeg, a.phase_deg * kDeg, a.mean_deg * kDeg));
  else if (a.type == AngleForm::Fourier) {
    std::vector<double> cs, sn;
    for (double v : a.cos_deg) cs.push_back(v * kDeg);
    for (double v : a.sin_deg) sn.push_back(v * kDeg);
    s = std::make_shared<coupling::FourierSeries>(f, a.mean_deg * kDeg, cs, sn);
  } else {
    coupling::Smoothing sm;
    if (a.smoothing == CsvSmoothing::Fourier) sm = coupling::FourierFitSmoothing{f, a.harmonics};
    else sm = coupling::LowPassSmoothing{a.cutoff_Hz, 4};
    s = refuseAs(c, prefix + "_csv", "'" + a.csvPath + "'", "give a file of (t [s], angle) rows, t increasing",
                 [&] { return std::make_shared<coupling::SampledSignal>(coupling::SampledSignal::fromCsv(a.csvPath, a.csvUnit, sm)); });
  }
  if (c.rampPeriods > 0) s = std::make_shared<coupling::RampedSignal>(s, c.rampPeriods / f);
  return s;
}

/// The table checks in the units of the case file (degrees), before TabulatedHinge sees radians.
void checkHingeTable(const FlappingCase& c) {
  const auto& th = c.tableTheta_deg;
  for (std::size_t i = 1; i < th.size(); ++i)
    if (!(th[i] > th[i - 1]))
      throw CaseError(fmt::format("{}: key 'hinge.theta_deg': must increase strictly; entry {} ({} deg) follows {} deg",
                                  c.sourcePath, i + 1, th[i], th[i - 1]));
  if (!(th.front() <= 0 && th.back() >= 0))
    throw CaseError(fmt::format("{}: key 'hinge.theta_deg': the table [{}, {}] deg must contain theta = 0 deg; "
                                "add rows on both sides of 0", c.sourcePath, th.front(), th.back()));
}

coupling::HingePtr makeHinge(const FlappingCase& c) {
  if (c.hingeType == HingeType::Linear) return std::make_shared<coupling::LinearHinge>(c.kh_Nm_rad);
  if (c.hingeType == HingeType::Flexure) {
    coupling::FlexureGeometry g{c.flexureE_Pa, c.flexureWidth_m, c.flexureThickness_m, c.flexureLength_m};
    return std::make_shared<coupling::LinearHinge>(coupling::LinearHinge::fromFlexure(g));
  }
  if (c.hingeType == HingeType::Table) {
    checkHingeTable(c);
    std::vector<double> th;
    for (double v : c.tableTheta_deg) th.push_back(v * kDeg);
    return std::make_shared<coupling::TabulatedHinge>(th, c.tableMoment_Nm);
  }
  return std::make_shared<coupling::PeriodicHinge>(c.kh_Nm_rad, c.periodicEpsilon, c.frequency_Hz,
                                                   c.periodicPhase_deg * kDeg);
}

coupling::MassProperties massOf(const FlappingCase& c, const geometry::PlanformProperties& pp) {
  coupling::MassProperties m{c.Jx_kgm2, c.Jy_kgm2, c.Jz_kgm2, c.Jyz_kgm2, c.mass_kg, 0.0, c.yc_m, c.zc_m};
  refuseAs(c, "wing.J_yz", fmt::format("{} kg m^2", c.Jyz_kgm2),
           "J_yz^2 must stay below J_y J_z (wing.J_y, wing.J_z); check the units (kg m^2)", [&] {
             m.check();
             return 0;
           });
  // the centre of mass lies on the wing: within the planform's span and chord extent (10 % slack)
  const double ext = 1.1 * std::max(pp.span_m, pp.maxChord_m);
  for (auto [key, v] : {std::pair{"wing.center_of_mass_y", c.yc_m}, std::pair{"wing.center_of_mass_z", c.zc_m}})
    if (!(std::abs(v) <= ext))
      throw CaseError(fmt::format("{}: key '{}' = {} m lies off the wing (span {:.4g} m, max chord {:.4g} m); give "
                                  "the centre of mass in metres from the hinge origin",
                                  c.sourcePath, key, v, pp.span_m, pp.maxChord_m));
  return m;
}

}  // namespace

geometry::Planform loadCasePlanform(const FlappingCase& c) {
  return refuseAs(c, "wing.planform", "'" + c.planform + "'",
                  "give a flat outline: CSV of (y, z) rows in wing.planform_unit, or a flat STL/OBJ plate in x = 0",
                  [&] { return geometry::Planform::load(c.planform, c.planformUnit_m); });
}

coupling::FsiSetup buildFsiSetup(const FlappingCase& c, const geometry::PlanformProperties& pp) {
  const double T = 1.0 / c.frequency_Hz;
  coupling::FsiSetup s;
  s.mass = massOf(c, pp);
  if (c.mode != coupling::PitchMode::Active)
    s.hinge = refuseAs(c, "hinge.type", "\"" + caseName(c.hingeType) + "\"", "", [&] { return makeHinge(c); });
  s.flapping = makeSignal(c, c.phi, "kinematics.phi");
  if (c.mode == coupling::PitchMode::Active) s.pitching = makeSignal(c, c.theta, "kinematics.theta");
  s.scheme = c.scheme;
  s.mode = c.mode;
  s.theta0_rad = c.thetaInitial_deg * kDeg;
  s.thetaDot0_rad_s = c.thetaRateInitial_deg_s * kDeg;
  s.tEnd_s = c.periods * T;
  s.cop = {pp.span_m, pp.maxChord_m};
  return s;
}

double peakFlappingRate(const coupling::AngleSignal& phi, double period_s) {
  double m = 0;
  for (int i = 0; i < 2000; ++i) m = std::max(m, std::abs(phi.evaluate(i * period_s / 2000).rate_rad_s));
  return m;
}

std::vector<std::string> caseWarnings(const FlappingCase& c) {
  std::vector<std::string> w;
  if (c.hingeType == HingeType::Table && c.mode != coupling::PitchMode::Active) {
    // M_h is the restoring moment (M_h = -k_h theta for a linear hinge): a rising M_h is a negative stiffness
    const auto& th = c.tableTheta_deg;
    const auto& m = c.tableMoment_Nm;
    for (std::size_t i = 1; i < th.size(); ++i)
      if (m[i] > m[i - 1])
        w.push_back(fmt::format("hinge.moment rises from {} to {} N m between theta = {} and {} deg (rows {}-{}): a "
                                "negative stiffness there (M_h is the restoring moment, M_h = -k_h theta for a linear "
                                "hinge, so it normally falls as theta grows)",
                                m[i - 1], m[i], th[i - 1], th[i], i, i + 1));
  }
  return w;
}

coupling::StripPlanform stripsOf(const geometry::Planform& p, int n) {
  const auto& outline = p.outline();
  if (p.chordLaw()) {
    const auto law = *p.chordLaw();
    return coupling::StripPlanform::fromChordFunction(
        law.span_m, [law](double y) { return law.chord(y); }, [law](double) { return law.zLeadingEdge_m; }, n);
  }
  return coupling::StripPlanform::fromChordFunction(
      p.properties().span_m, [&](double y) { return p.chordAt(y); },
      [&](double y) {
        const double z = geometry::leadingEdgeAt(outline, y);
        return std::isfinite(z) ? z : 0.0;
      },
      n);
}

coupling::QuasiSteadyParams qsParams(const FlappingCase& c) {
  coupling::QuasiSteadyParams q;
  q.airDensity_kg_m3 = c.density_kgm3;
  q.cl0 = c.clFit[0], q.cl1 = c.clFit[1], q.cl2 = c.clFit[2], q.cl3_deg = c.clFit[3];
  q.cd0 = c.cdFit[0], q.cd1 = c.cdFit[1], q.cd2 = c.cdFit[2], q.cd3_deg = c.cdFit[3];
  q.forceModel = c.forceModel;
  q.normalForm = c.normalForm;
  q.copSlope = c.copSlope;
  q.copOffset = c.copOffset;
  q.rotationalDrag = c.rotationalDrag;
  if (c.rotationalDragCoefficient > 0) q.rotationalDragCoefficient = c.rotationalDragCoefficient;
  q.addedMass = c.addedMass;
  q.addedRotationalInertia = c.addedRotationalInertia;
  return q;
}

}  // namespace wingbeat
