// Implements: `wingbeat validate oscillating-sphere` (VALIDATION.md B.6): a sphere of radius a
// oscillating with small amplitude A = U0/omega << a, velocity U(t) = U0 sin(omega t) along a
// direction e that is not a lattice axis (the phase origin is shifted by a quarter period
// from U0 cos(omega t) so that the sphere starts at rest: an impulsive start leaves a
// Basset-force transient decaying only as t^-1/2, a start at rest one decaying as t^-3/2).
// Reference, the unsteady-Stokes force of the fluid on the sphere in fluid at rest at infinity
// (Landau & Lifshitz, Fluid Mechanics, section 24, problem 5; Stokes 1851):
//   F = -[6 pi mu a (1 + a/delta) U + 3 pi a^2 sqrt(2 mu rho/omega) (1 + 2a/(9 delta)) dU/dt],
//   delta = sqrt(2 nu/omega).
// The dU/dt coefficient contains the added mass rho V/2 (the part 3 pi a^2 rho delta 2a/(9 delta)),
// and nothing for the fluid inside the body: UniformBodyFlow's load is the momentum exchanged on the
// links plus the momentum of covered/uncovered nodes (Wen et al. 2014), i.e. the force of the
// outside fluid only, which is what the formula gives. Measured: the first harmonic of F.e,
// fitted by least squares to c0 + c1 t + a cos(omega t) + b sin(omega t) over whole periods
// after the start-up transient; compared: its amplitude and its phase relative to U(t).
// Box: periodic, side L. Confinement: the fluid in a periodic box cannot stay at rest at
// infinity; its mean velocity is of order U phi (phi = V/L^3, solid fraction) and the periodic
// images of the potential dipole add O(phi) to the added mass, so the error from the box is
// O(phi) (phi is printed; the vorticity layer is screened beyond a few delta, and L >= 8
// delta, so the Hasimoto O(phi^1/3) correction of steady Stokes flow does not arise).
// Measured once (a = 5 cells, a/delta = 1.25, boxes 30, 40, 56, 72: phi = 1.94, 0.82, 0.30,
// 0.14 %): amplitude ratio 0.970, 0.988, 0.996, 0.999, phase -F/U 36.13, 35.57, 35.24, 35.14
// deg (exact 35.37): the box lowers the amplitude by about 1.5 phi (1.2 % at the phi = 0.82 %
// used here) and raises the phase by about 0.5 deg. Resolution at a/delta = 2, phi fixed:
// a = 4, 6, 8 cells give 1.035, 1.014, 1.004 (error ~ a^-1.5 towards ~0.987, the confined
// value). No-slip walls at the same distance would confine more: a sphere in a spherical
// shell of radius b has its added mass multiplied by (1 + 2 (a/b)^3)/(1 - (a/b)^3), +4.8 % at
// a/b = 0.25 (= a/(L/2) here), and no slip adds its own layer; hence the periodic box.
// Also reported: the per-step noise of F.e about the fitted harmonic (covered/uncovered
// nodes), rms over the amplitude, bounded by 5 % (our criterion, not from VALIDATION.md).
// Units: lattice units mapped onto SI with dx = 1 m, dt = 1 s, rho = 1 kg/m^3 (as in the
// sphere-drag case), so every printed value is also in lattice units.
// Test: tests/validation/test_OscillatingSphere.cpp
#include <fmt/format.h>
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <complex>
#include <vector>
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;

struct OscillationSetup {
  double a = 8;              ///< sphere radius [cells]
  double aOverDelta = 2;     ///< a / delta
  double amplitude = 0.1;    ///< A / a
  double tau = 0.65;
  int box = 64;              ///< periodic box side [cells]
  double skipPeriods = 2, measurePeriods = 2;
};

struct OscillationResult {
  double amplitudeRatio = 0, phaseErrorDeg = 0, phaseMeasuredDeg = 0, phaseExactDeg = 0;
  double lateralRatio = 0;   ///< first-harmonic amplitude across e / along e
  double noiseRms = 0, noiseMax = 0;  ///< per-step F.e about the fit, rms and max, / amplitude
  double phi = 0, omega = 0, u0 = 0, period = 0, delta = 0;
  std::int64_t steps = 0;
  double mlups = 0;
};

/// Least-squares fit of y(t) = c0 + c1 t + ca cos(w t) + cb sin(w t) (the linear term takes
/// up a slow drift of the mean); `residual` (optional) receives y - fit.
Eigen::Vector2d firstHarmonic(const std::vector<double>& t, const std::vector<double>& y, double w,
                              std::vector<double>* residual = nullptr) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  const double tm = 0.5 * (t.front() + t.back());
  auto basis = [&](double tk) { return Eigen::Vector4d(1.0, tk - tm, std::cos(w * tk), std::sin(w * tk)); };
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Vector4d b = basis(t[k]);
    m += b * b.transpose();
    rhs += b * y[k];
  }
  const Eigen::Vector4d c = m.ldlt().solve(rhs);
  if (residual) {
    residual->resize(t.size());
    for (std::size_t k = 0; k < t.size(); ++k) (*residual)[k] = y[k] - basis(t[k]).dot(c);
  }
  return Eigen::Vector2d(c[2], c[3]);
}

/// First harmonics of the force along e (fe) and across it (fl) sampled at steps t, against
/// Stokes' oscillating-sphere force F = -(c1 + i w c2) U (rho = 1, lattice units): amplitude
/// ratio, phase, lateral ratio and the noise about the fit.
void compareWithStokes(const std::vector<double>& t, const std::vector<double>& fe, const std::vector<double>& fl,
                       const OscillationSetup& s, OscillationResult& r) {
  const double nu = (s.tau - 0.5) / 3, a = s.a;
  const double w = r.omega, u0 = r.u0;
  // phasors: y = Re[Y e^{i w t}] with Y = ca - i cb; U = U0 sin = Re[-i U0 e^{i w t}]
  std::vector<double> res;
  const Eigen::Vector2d h = firstHarmonic(t, fe, w, &res), hl = firstHarmonic(t, fl, w);
  double sq = 0, mx = 0;
  for (double v : res) {
    sq += v * v;
    mx = std::max(mx, std::abs(v));
  }
  r.noiseRms = std::sqrt(sq / double(res.size())) / h.norm();
  r.noiseMax = mx / h.norm();
  const std::complex<double> F(h[0], -h[1]), U(0.0, -u0);
  const double mu = nu;  // rho = 1
  const double c1 = 6 * kPi * mu * a * (1 + s.aOverDelta);
  const double c2 = 3 * kPi * a * a * std::sqrt(2 * mu / w) * (1 + 2 * s.aOverDelta / 9);
  const std::complex<double> exact = -(c1 + std::complex<double>(0.0, w * c2)) * U;
  r.amplitudeRatio = std::abs(F) / std::abs(exact);
  r.phaseMeasuredDeg = std::arg(-F / U) * 180 / kPi;
  r.phaseExactDeg = std::arg(-exact / U) * 180 / kPi;
  r.phaseErrorDeg = r.phaseMeasuredDeg - r.phaseExactDeg;
  r.lateralRatio = hl.norm() / h.norm();
}

template <class T>
OscillationResult oscillate(const OscillationSetup& s, kernels::CollisionKind coll) {
  OscillationResult r;
  const double nu = (s.tau - 0.5) / 3, a = s.a;
  r.delta = a / s.aOverDelta;
  r.omega = 2 * nu / (r.delta * r.delta);
  r.u0 = s.amplitude * a * r.omega;
  r.period = 2 * kPi / r.omega;
  r.phi = 4.0 / 3.0 * kPi * a * a * a / std::pow(double(s.box), 3);
  const double w = r.omega, u0 = r.u0, amp = s.amplitude * a;
  const Eigen::Vector3d e = Eigen::Vector3d(2.0, 1.0, 0.5).normalized();  // not a lattice axis
  const Eigen::Vector3d centre(s.box / 2.0 + 0.23, s.box / 2.0 - 0.31, s.box / 2.0 + 0.13);
  // X(t) = centre - A cos(w t) e, U(t) = U0 sin(w t) e
  BodySpec sphere{geometry::Shape::sphere(Eigen::Vector3d::Zero(), a), [=](double t) {
                    return geometry::RigidMotion(geometry::Pose{Eigen::Matrix3d::Identity(), centre - amp * std::cos(w * t) * e},
                                                 u0 * std::sin(w * t) * e);
                  }};
  geometry::LatticeFrame frame;
  frame.box = kernels::Box{s.box, s.box, s.box};
  UniformBodyFlow<T, Exec> flow(frame, kernels::FaceSet{}, coll, s.tau, 1.0, {sphere});
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  const std::int64_t skip = std::int64_t(std::ceil(s.skipPeriods * r.period));
  const std::int64_t measure = std::int64_t(std::floor(s.measurePeriods * r.period));  // whole periods (to < 1 step)
  std::vector<double> t, fe, fl;
  t.reserve(measure);
  fe.reserve(measure);
  fl.reserve(measure);
  // a lateral unit vector for the force across e
  const Eigen::Vector3d l = e.cross(Eigen::Vector3d::UnitZ()).normalized();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < skip + measure; ++k) {
    flow.prepare();  // loads at t_k with the body at its pose and velocity of t_k
    const Eigen::Vector3d f = flow.loads()[0].force_N;
    if (!f.allFinite()) throw std::runtime_error("oscillating-sphere diverged");
    if (k >= skip) {
      t.push_back(double(k));
      fe.push_back(f.dot(e));
      fl.push_back(f.dot(l));
    }
    flow.advance();
  }
  flow.lattice().fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = skip + measure;
  r.mlups = double(frame.box.cells()) * double(r.steps) / wall / 1e6;

  compareWithStokes(t, fe, fl, s, r);
  return r;
}

}  // namespace

Report oscillatingSphere(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "oscillating-sphere";
  const auto coll = kernels::collisionFromName(opt.collision);
  // a = 8 cells in a 64^3 box (solid fraction 0.82 %) at a/delta = 1, 2, 3; tau sets omega
  // (omega = 2 nu / delta^2): 0.8 for the thick layer keeps its period at 2000 steps
  std::vector<OscillationSetup> setups(3);
  setups[0].aOverDelta = 1;
  setups[0].tau = 0.8;
  setups[1].aOverDelta = 2;
  setups[2].aOverDelta = 3;
  if (opt.quick) {
    OscillationSetup q;
    q.a = 5;
    q.box = 40;
    q.aOverDelta = 1.25;
    q.tau = 0.8;
    q.skipPeriods = 1.5;
    q.measurePeriods = 1;
    setups = {q};
  }
  double worstAmp = 1, worstPhase = 0, worstNoise = 0;
  std::vector<double> ampRatios, phaseErrors;
  std::string ampNote, phaseNote;
  for (const auto& s : setups) {
    const auto m = withPrecision(precisionFromName(opt.precision), [&](auto t) { return oscillate<decltype(t)>(s, coll); });
    r.lines.push_back(fmt::format("a/delta = {:.2f}: a = {:.0f} cells, delta = {:.2f} cells, A/a = {:.2f}, box {}^3 periodic "
                                  "(solid fraction {:.2f} %), tau = {:.3f}, omega = {:.5f}, period {:.1f} steps, U0 = {:.5f}, "
                                  "omega a / c_s = {:.3f}",
                                  s.aOverDelta, s.a, m.delta, s.amplitude, s.box, 100 * m.phi, s.tau, m.omega, m.period,
                                  m.u0, m.omega * s.a * std::sqrt(3.0)));
    r.lines.push_back(fmt::format("  first harmonic over {:.1f} periods after {:.1f}: |F| / unsteady Stokes = {:.4f}, phase of "
                                  "-F/U {:.2f} deg (exact {:.2f}, error {:+.2f}), lateral / axial {:.1e}; per-step noise "
                                  "about the fit: rms {:.2e}, max {:.2e} of the amplitude; {} steps, {:.1f} MLUPS",
                                  s.measurePeriods, s.skipPeriods, m.amplitudeRatio, m.phaseMeasuredDeg, m.phaseExactDeg,
                                  m.phaseErrorDeg, m.lateralRatio, m.noiseRms, m.noiseMax, m.steps, m.mlups));
    if (std::abs(m.amplitudeRatio - 1) >= std::abs(worstAmp - 1)) {
      worstAmp = m.amplitudeRatio;
      ampNote = fmt::format("{}a/delta {:.2f}, a {:.0f} cells, solid fraction {:.2f} %",
                            setups.size() > 1 ? "worst over the cases, at " : "", s.aOverDelta, s.a, 100 * m.phi);
    }
    if (std::abs(m.phaseErrorDeg) >= std::abs(worstPhase)) {
      worstPhase = m.phaseErrorDeg;
      phaseNote = fmt::format("|measured - exact|{} a/delta {:.2f}: {:+.2f} deg", setups.size() > 1 ? ", worst at" : ", at",
                              s.aOverDelta, m.phaseErrorDeg);
    }
    worstNoise = std::max(worstNoise, m.noiseRms);
    ampRatios.push_back(m.amplitudeRatio);
    phaseErrors.push_back(m.phaseErrorDeg);
  }
  r.add("force_amplitude_ratio", worstAmp, 1.0, opt.quick ? 0.10 : 0.05, ampNote);
  r.addMaximum("phase_error_deg", std::abs(worstPhase), opt.quick ? 8.0 : 5.0, phaseNote);
  r.addMaximum("force_noise_rms", worstNoise, 0.05, "per-step F.e about the fitted harmonic, rms / amplitude");
  std::vector<double> ad;
  for (const auto& s : setups) ad.push_back(s.aOverDelta);
  r.grid = {{"a_cells", setups[0].a}, {"a_over_delta", ad}, {"amplitude_ratio", ampRatios},
            {"phase_error_deg", phaseErrors}, {"box", setups[0].box}, {"amplitude_over_a", setups[0].amplitude},
            {"periodic", true}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
