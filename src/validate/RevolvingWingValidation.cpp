// Implements: `wingbeat validate revolving-wing` (VALIDATION.md C.8): the Eristalis-like
// planform as a zero-thickness plate revolving about the vertical axis through its root at
// fixed angle of attack (Robofly-type, Re = U(r2) c̄ / nu = 150), after a smooth start over
// one chord of travel. Coefficients from the speed at r2 = r̂2 R and the planform area, as
// Dickinson, Lehmann & Sane (1999), averaged over 2.5-5 chords of travel at r2, against
//   C_L = 0.225 + 1.58 sin(2.13 a - 7.20 deg),  C_D = 1.92 - 1.55 cos(2.04 a - 9.82 deg).
// Frames as MODEL.md: Z down, lift = -F_Z, pose R = Rz(phi) Ry(theta), theta = 90 deg - a
// (trailing edge trailing for phi' > 0). Also reports the force spikes of the plate crossing
// the lattice: max |F_L - its running mean over one chord of travel| / mean F_L, the angle
// between the span and the nearest lattice axis at that step, and, over the steps where the
// span is at least 5 deg from every lattice axis, the largest step of the force vector
// |F - its running mean| / |mean F| (the spikes come from side changes synchronised along
// the span while it lies along a lattice axis;
// `wingbeat validate plate-crossing` measures both poses on a translating plate).
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include "geometry/Planform.hpp"
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"
#include "src/validate/common/SmoothStart.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;
/// Spikes away from lattice alignment: the side changes along the span stop being synchronised
/// once the span is tilted by more than about one cell over its length (~2 deg at c̄ = 8).
constexpr double kOffAxisDeg = 5.0;

struct RevolvingResult {
  double cl = 0, cd = 0, spike = 0, spikeAcoustic = 0, mlups = 0;
  double spikeAxisDeg = 0;  ///< angle between the span and the nearest lattice axis at the worst step
  /// the worst step of the force vector, |F - its 1-chord running mean| / |mean F|, while the span
  /// is >= kOffAxisDeg from every lattice axis
  double spikeOffAxis = 0;
  std::int64_t steps = 0, cells = 0;
  int nx = 0, ny = 0, nz = 0;
};

/// Box clearances in mean chords: beyond the tip radially, below and above O; the absorbing
/// layer inside it (0: none, every face a zero-gradient outflow).
struct RevolvingBox {
  double radialChords = 2.5, belowChords = 4.0, aboveChords = 3.0, spongeChords = 0.0;
};

/// Scales and box of one run: speed uSI = 1 m/s at r2 (0.05 in lattice units), dx = c̄ /
/// cellsPerChord, rotation about O at omega = uSI / r2 after a ramp of one chord of travel.
struct RevolvingScale {
  geometry::PlanformProperties props;
  double cbar, r2, dt, tau, omega, theta, tRamp;
  geometry::LatticeFrame frame;
  Eigen::Vector3d O;
  static constexpr double uSI = 1.0;
};

RevolvingScale revolvingScale(const geometry::Planform& planform, double alphaDeg, int cellsPerChord, double re,
                              RevolvingBox boxChords) {
  RevolvingScale sc;
  sc.props = planform.properties();
  const double cbar = sc.props.meanChord_m, R = sc.props.span_m;
  sc.cbar = cbar;
  sc.r2 = sc.props.r2hat * R;
  const double dx = cbar / cellsPerChord;
  const double uSI = RevolvingScale::uSI, uLU = 0.05;  // speed at r2
  sc.dt = uLU * dx / uSI;
  const double nu = uSI * cbar / re;
  sc.tau = 3 * nu * sc.dt / (dx * dx) + 0.5;
  sc.omega = uSI / sc.r2;
  sc.theta = (90.0 - alphaDeg) * kPi / 180.0;
  sc.frame.dx_m = dx;
  sc.frame.dt_s = sc.dt;
  const double halfXY = R + boxChords.radialChords * cbar;
  const int nxy = int(std::ceil(2 * halfXY / dx)),
            nz = int(std::ceil((boxChords.aboveChords + boxChords.belowChords) * cbar / dx));
  sc.frame.box = kernels::Box{nxy, nxy, nz};
  sc.O = Eigen::Vector3d(nxy / 2.0 * dx + 0.31 * dx, nxy / 2.0 * dx - 0.17 * dx, boxChords.aboveChords * cbar);
  sc.tRamp = cbar / uSI;  // one chord of travel at r2
  return sc;
}

/// Per-step lift, stroke angle and force (SI) over the averaging window, with their sums.
struct RevolvingSamples {
  std::vector<double> lift, phis, force[3];
  double sumL = 0, sumD = 0;
  Eigen::Vector3d sumF = Eigen::Vector3d::Zero();
};

/// Largest deviations from the running mean over one chord of travel (`win` steps): of the
/// per-step lift (and the span's angle to the nearest lattice axis there), of the lift averaged
/// over `ac` steps, and of the force vector while the span is >= kOffAxisDeg off every axis.
void measureSpikes(const RevolvingSamples& smp, int win, int ac, RevolvingResult& r) {
  const auto& lift = smp.lift;
  const double n = double(lift.size());
  double worst = 0, worstAc = 0, worstOff = 0;
  for (int i = win / 2; i + win / 2 < int(lift.size()); ++i) {
    const double m = windowMean(lift, i, win / 2);
    const double quarter = std::fmod(std::abs(smp.phis[i]) * 180.0 / kPi, 90.0);
    const double axisDeg = std::min(quarter, 90.0 - quarter);
    if (std::abs(lift[i] - m) > worst) r.spikeAxisDeg = axisDeg;
    if (axisDeg >= kOffAxisDeg) {
      double dev2 = 0;
      for (int d = 0; d < 3; ++d) dev2 += std::pow(smp.force[d][i] - windowMean(smp.force[d], i, win / 2), 2);
      worstOff = std::max(worstOff, std::sqrt(dev2));
    }
    worst = std::max(worst, std::abs(lift[i] - m));
    worstAc = std::max(worstAc, std::abs(windowMean(lift, i, ac / 2) - m));
  }
  r.spike = worst / std::abs(smp.sumL / n);
  r.spikeAcoustic = worstAc / std::abs(smp.sumL / n);
  r.spikeOffAxis = worstOff / (smp.sumF / n).norm();
}

template <class T>
RevolvingResult revolve(double alphaDeg, int cellsPerChord, double re, double travelChords, RevolvingBox boxChords,
                        kernels::CollisionKind coll) {
  const auto planform = geometry::Planform::named("eristalis");
  const RevolvingScale sc = revolvingScale(planform, alphaDeg, cellsPerChord, re, boxChords);
  const double cbar = sc.cbar, dt = sc.dt, uSI = RevolvingScale::uSI;
  const double tRamp = sc.tRamp, omega = sc.omega, theta = sc.theta;
  const Eigen::Vector3d O = sc.O;
  auto phiOf = [=](double t, double& rate) { return smoothStart(t, tRamp, omega, rate); };
  BodySpec wing{geometry::Shape::plate(planform), [=](double t) {
                  double rate;
                  const double phi = phiOf(t, rate);
                  geometry::Pose p = geometry::Pose::fromEulerZYX(phi, theta, 0.0, O);
                  return geometry::RigidMotion(p, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, rate));
                }};
  kernels::FaceSet faces;
  for (int f = 0; f < 6; ++f) faces.kind[f] = kernels::FaceKind::Outflow;
  UniformBodyFlow<T, Exec> flow(sc.frame, faces, coll, sc.tau, 1.2, {wing});
  if (boxChords.spongeChords > 0) {
    kernels::SpongeSpec sponge;
    sponge.cells = int(std::lround(boxChords.spongeChords * cellsPerChord));
    flow.setSponge(sponge);
  }
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  const double tEnd = tRamp * 0.5 + travelChords * cbar / uSI;  // travel at r2 incl. the ramp's half chord
  const std::int64_t steps = std::int64_t(std::ceil(tEnd / dt));
  const std::int64_t avgFrom = std::int64_t(std::ceil((tRamp * 0.5 + 0.5 * travelChords * cbar / uSI) / dt));
  const double q = 0.5 * 1.2 * uSI * uSI * sc.props.area_m2;
  RevolvingSamples smp;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    const double t = flow.time_s();
    double rate;
    const double phi = phiOf(t, rate);
    flow.step();
    const Eigen::Vector3d F = flow.loads()[0].force_N;
    if (!F.allFinite()) throw std::runtime_error("revolving-wing diverged");
    const double L = -F[2];
    const double D = F[0] * std::cos(phi) + F[1] * std::sin(phi);  // F . Rz(phi) e_x: opposes the motion
    if (s >= avgFrom) {
      smp.sumL += L;
      smp.sumD += D;
      smp.lift.push_back(L);
      smp.phis.push_back(phi);
      for (int d = 0; d < 3; ++d) smp.force[d].push_back(F[d]);
      smp.sumF += F;
    }
  }
  flow.lattice().fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RevolvingResult r;
  const double n = double(smp.lift.size());
  r.cl = smp.sumL / n / q;
  r.cd = smp.sumD / n / q;
  // spikes: deviation from the running mean over one chord of travel, of the raw per-step
  // lift and of the lift averaged over one acoustic transit of the mean chord (c̄/cs steps)
  const int win = std::max(3, int(std::lround(cbar / uSI / dt)));
  const int ac = std::max(1, int(std::lround(cellsPerChord * std::sqrt(3.0))));
  measureSpikes(smp, win, ac, r);
  r.steps = steps;
  r.nx = sc.frame.box.nx;
  r.ny = sc.frame.box.ny;
  r.nz = sc.frame.box.nz;
  r.cells = sc.frame.box.cells();
  r.mlups = double(r.cells) * steps / wall / 1e6;
  return r;
}

double dickinsonCL(double a) { return 0.225 + 1.58 * std::sin((2.13 * a - 7.20) * kPi / 180); }
double dickinsonCD(double a) { return 1.92 - 1.55 * std::cos((2.04 * a - 9.82) * kPi / 180); }

}  // namespace

Report revolvingWing(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "revolving-wing";
  const auto coll = kernels::collisionFromName(opt.collision);
  const int n = opt.quick ? 8 : 12;
  // quick box: 2 c̄ beyond the tip and 3 c̄ below O. Every face is a zero-gradient outflow, so
  // the box does not confine the flow as walls would; it only has to hold the tip vortex and
  // the wake while the plate travels 5 chords, in which the downwash (a fraction of U) carries
  // the wake 1-2 c̄ down
  const RevolvingBox box = opt.quick ? RevolvingBox{2.0, 3.0} : RevolvingBox{};
  const std::vector<double> alphas = opt.quick ? std::vector<double>{45} : std::vector<double>{15, 30, 45, 60, 75};
  double worstSpike = 0, worstAc = 0, worstOff = 0;
  r.lines.push_back(
      fmt::format("alpha   C_L meas   C_L fit   C_D meas   C_D fit   spike(raw)  spike(acoustic avg)  span-axis angle at "
                  "worst step  force spike(span >= {:.0f} deg off the axes)",
                  kOffAxisDeg));
  for (double a : alphas) {
    const auto m = withPrecision(precisionFromName(opt.precision),
                                 [&](auto t) { return revolve<decltype(t)>(a, n, 150.0, 5.0, box, coll); });
    // the quick version (c̄ = 8 cells) is under-resolved: looser tolerance
    r.add(fmt::format("C_L@{:.0f}", a), m.cl, dickinsonCL(a), opt.quick ? 0.30 : 0.20);
    r.add(fmt::format("C_D@{:.0f}", a), m.cd, dickinsonCD(a), opt.quick ? 0.30 : 0.20);
    worstSpike = std::max(worstSpike, m.spike);
    worstAc = std::max(worstAc, m.spikeAcoustic);
    worstOff = std::max(worstOff, m.spikeOffAxis);
    r.lines.push_back(fmt::format("{:5.0f}   {:8.3f}  {:8.3f}   {:8.3f}  {:8.3f}   {:8.3f}   {:8.3f}   {:8.1f} deg   {:8.3f}   "
                                  "({}x{}x{}, {} steps, {:.1f} MLUPS)",
                                  a, m.cl, dickinsonCL(a), m.cd, dickinsonCD(a), m.spike, m.spikeAcoustic,
                                  m.spikeAxisDeg, m.spikeOffAxis, m.nx, m.ny, m.nz, m.steps, m.mlups));
  }
  r.addMaximum("lift_spike", worstSpike, 0.05, "per step: max |F_L - running mean over 1 chord| / mean F_L");
  r.addMaximum("lift_spike_acoustic_avg", worstAc, 0.15, "F_L averaged over c̄/cs steps");
  r.addMaximum("force_spike_off_axis", worstOff, 0.05,
               fmt::format("per step, |F - 1-chord mean| / |mean F| while the span is >= {:.0f} deg from every lattice axis",
                           kOffAxisDeg));
  r.grid = {{"cells_per_mean_chord", n}, {"Re", 150}, {"lattice_speed_r2", 0.05}, {"collision", opt.collision},
            {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Report revolvingWingBox(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "revolving-wing-box";
  const auto coll = kernels::collisionFromName(opt.collision);
  const std::vector<int> ns = !opt.resolutions.empty() ? opt.resolutions
                              : opt.quick             ? std::vector<int>{6}
                                                      : std::vector<int>{8, 12, 16};
  // the validation box (2.5 c̄ radially, 4 below, 3 above, zero-gradient faces), and one twice
  // as large in every clearance with a 1.5 c̄ sponge inside it
  const RevolvingBox small{}, large{5.0, 8.0, 6.0, 1.5};
  const double a = 45.0, clFit = dickinsonCL(a), cdFit = dickinsonCD(a);
  r.lines.push_back("c̄/dx  box     C_L     C_L/fit-1   C_D     C_D/fit-1   cells             steps   MLUPS");
  for (int n : ns)
    for (const auto& [name, box] : {std::pair{"small", small}, std::pair{"large", large}}) {
      const auto m = withPrecision(precisionFromName(opt.precision),
                                   [&](auto t) { return revolve<decltype(t)>(a, n, 150.0, 5.0, box, coll); });
      r.lines.push_back(fmt::format("{:4d}  {:5s}  {:7.3f}  {:+8.3f}  {:7.3f}  {:+8.3f}   {}x{}x{}  {:7d}  {:6.1f}", n, name, m.cl,
                                    m.cl / clFit - 1, m.cd, m.cd / cdFit - 1, m.nx, m.ny, m.nz, m.steps, m.mlups));
      // each run against the fit, at the tolerance of `validate revolving-wing` at its grid
      const double tol = n >= 12 ? 0.20 : 0.30;
      r.add(fmt::format("C_L@45 c{} {}", n, name), m.cl, clFit, tol);
      r.add(fmt::format("C_D@45 c{} {}", n, name), m.cd, cdFit, tol);
    }
  r.grid = {{"cells_per_mean_chord", ns}, {"Re", 150}, {"alpha_deg", a}, {"collision", opt.collision},
            {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
