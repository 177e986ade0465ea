// Implements: `wingbeat validate wbd-ellipse` (VALIDATION.md C.9): the hovering wing of Wang,
// Birch & Dickinson (2004, J. Exp. Biol. 207, 449-460), quasi-2-D (periodic in span):
//   x(t) = (A0/2) cos(2 pi f t),   alpha(t) = alpha0 + beta sin(2 pi f t + phi),
//   alpha0 = 90 deg, beta = 45 deg, A0/c = 2.8, Re = u_max c / nu = 75, u_max = pi A0 f,
// alpha the chord's angle from the stroke direction +x, rotation about mid-chord, lift along +y.
// Wing: a zero-thickness rectangular plate (geometry::Shape::plate) spanning the periodic z
// direction (its outline reaches past both z faces, so every spanwise link wraps
// consistently), instead of their thin ellipse: the plate reuses the tested moving-plate path of
// the revolving-wing case (Bouzidi links from both sides, refill of swept nodes), while an
// elliptic cylinder would need a new closed shape kind. A thin ellipse differs from the plate
// by its finite thickness and rounded edges; that difference is not measured here.
// Coefficients: the cycle means of lift F_y and of the drag -F_x sign(x') (opposing the
// motion) over whole periods after the first, normalised by the peak quasi-steady dynamic
// pressure, (1/2) rho u_max^2 c s (s: span), as VALIDATION.md C.9 states ("normalised by the
// peak quasi-steady force"; this reading is not checked against the paper's text). The values
// normalised with u_rms = u_max / sqrt 2 instead (twice as large) are printed too. With u_max,
// the quasi-steady model they fit (C_L = 1.2 sin 2a, C_D = 1.4 - cos 2a) gives cycle means
// 0.563 / 0.811 (phi = 0) and 0.418 / 0.936 (phi = 45 deg). References (their 2-D
// computation): mean C_L = 0.82, mean C_D = 1.44 for symmetric rotation (phi = 0; experiment
// 0.86 / 1.34); advanced rotation (phi = +45 deg) raises C_L to about 0.93. Target: mean C_L
// within 25 %.
// Measured coefficients, with their grid and box convergence: docs/RESULTS.md.
// Outer faces: zero-gradient outflow on x and y behind an absorbing layer 2 c thick
// (kernels/boundary/Sponge.hpp through UniformBodyFlow::setSponge; without it the wake leaving
// through the outflow faces destabilises the run within three periods); domain 13.5 c x 15 c
// around the stroke (more room below, where the jet goes). Units: SI at the interface
// (c = 1 cm, u_max = 0.1 m/s, rho = 1.2 kg/m³).
// Test: tests/validation/test_WbdEllipse.cpp
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include "kernels/boundary/Sponge.hpp"
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;

struct HoverResult {
  double cl = 0, cd = 0, tau = 0, mlups = 0, clFirst = 0;
  std::int64_t steps = 0, stepsPerPeriod = 0, cells = 0;
  int nx = 0, ny = 0, nz = 0;
};

/// The kinematics of Wang, Birch & Dickinson [m, rad/s, rad]: x = (A0/2) cos(w t),
/// alpha = alpha0 + beta sin(w t + phi).
struct HoverKinematics {
  double A0, w, alpha0, beta, phi;
};

/// The plate of chord c [m], reaching halfSpan [m] either side of the stroke centre O along z.
BodySpec hoveringPlate(const HoverKinematics& k, double c, double halfSpan, const Eigen::Vector3d& O) {
  std::vector<geometry::Point2> outline = {{-0.5 * c, -halfSpan}, {0.5 * c, -halfSpan}, {0.5 * c, halfSpan},
                                           {-0.5 * c, halfSpan}};
  const double A0 = k.A0, w = k.w, alpha0 = k.alpha0, beta = k.beta, phi = k.phi;
  return BodySpec{geometry::Shape::plate(outline), [=](double t) {
                    const double x = 0.5 * A0 * std::cos(w * t), xdot = -0.5 * A0 * w * std::sin(w * t);
                    const double a = alpha0 + beta * std::sin(w * t + phi), adot = beta * w * std::cos(w * t + phi);
                    // chord (body y) at angle a from +x: R = Rz(a - 90 deg)
                    const geometry::Pose p =
                        geometry::Pose::fromEulerZYX(a - 0.5 * kPi, 0.0, 0.0, O + Eigen::Vector3d(x, 0, 0));
                    return geometry::RigidMotion(p, Eigen::Vector3d(xdot, 0, 0), Eigen::Vector3d(0, 0, adot));
                  }};
}

/// Sums of lift F_y and drag -F_x sign(x') [N]: over the first period, and over the others
/// with their count; wall time of the march [s].
struct HoverSums {
  double sumL = 0, sumD = 0, sumLFirst = 0, wall_s = 0;
  std::int64_t n = 0;
};

template <class T>
HoverSums march(UniformBodyFlow<T, Exec>& flow, const HoverKinematics& k, std::int64_t steps, std::int64_t perPeriod) {
  const double A0 = k.A0, w = k.w;
  HoverSums m;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    const double t = flow.time_s();
    flow.step();  // loads at t
    const Eigen::Vector3d F = flow.loads()[0].force_N;
    if (!F.allFinite()) throw std::runtime_error("wbd-ellipse diverged");
    const double xdot = -0.5 * A0 * w * std::sin(w * t);
    const double L = F[1], D = xdot > 0 ? -F[0] : (xdot < 0 ? F[0] : 0.0);
    if (s < perPeriod) {
      m.sumLFirst += L;
    } else {
      m.sumL += L;
      m.sumD += D;
      ++m.n;
    }
  }
  flow.lattice().fence();
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

/// chordCells: c / dx; uMaxLu: u_max in lattice units; phiDeg: rotation phase; periods run,
/// the first one not averaged.
template <class T>
HoverResult hover(int chordCells, int spanCells, double uMaxLu, double phiDeg, int periods,
                  kernels::CollisionKind coll) {
  const double c = 0.01, uMax = 0.1, rho = 1.2, re = 75.0;
  const double A0 = 2.8 * c, f = uMax / (kPi * A0), nu = uMax * c / re;
  const double alpha0 = 0.5 * kPi, beta = 0.25 * kPi, phi = phiDeg * kPi / 180.0;
  const double dx = c / chordCells;
  // dt divides the period: a whole number of steps per period
  const double dt0 = uMaxLu * dx / uMax;
  const std::int64_t perPeriod = std::llround(1.0 / f / dt0);
  const double dt = 1.0 / f / double(perPeriod);
  const double tau = 3.0 * nu * dt / (dx * dx) + 0.5;
  geometry::LatticeFrame frame;
  frame.dx_m = dx;
  frame.dt_s = dt;
  const int nx = int(std::ceil((A0 + 10.7 * c) / dx)), ny = int(std::ceil(15.0 * c / dx));
  frame.box = kernels::Box{nx, ny, spanCells};
  // stroke centre: mid-box in x, 6.25 c below the top (y+) face; off the lattice nodes
  const Eigen::Vector3d O(0.5 * nx * dx + 0.23 * dx, (ny - 6.25 * chordCells) * dx + 0.37 * dx,
                          0.5 * (spanCells - 1) * dx);
  const double halfSpan = 0.5 * spanCells * dx + 2.0 * dx;  // past both periodic faces
  const double w = 2.0 * kPi * f;
  const HoverKinematics kin{A0, w, alpha0, beta, phi};
  const BodySpec wing = hoveringPlate(kin, c, halfSpan, O);
  kernels::FaceSet faces;
  for (int fc = 0; fc < 4; ++fc) faces.kind[fc] = kernels::FaceKind::Outflow;
  UniformBodyFlow<T, Exec> flow(frame, faces, coll, tau, rho, {wing});
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  kernels::SpongeSpec sponge;
  sponge.cells = 2 * chordCells;
  sponge.strength = 0.1;
  flow.setSponge(sponge);
  const double span = spanCells * dx;
  const double q = 0.5 * rho * uMax * uMax * c * span;  // (1/2) rho u_max^2 c s
  const std::int64_t steps = perPeriod * periods;
  const HoverSums m = march(flow, kin, steps, perPeriod);
  HoverResult r;
  r.cl = m.sumL / double(m.n) / q;
  r.cd = m.sumD / double(m.n) / q;
  r.clFirst = m.sumLFirst / double(perPeriod) / q;
  r.tau = tau;
  r.steps = steps;
  r.stepsPerPeriod = perPeriod;
  r.nx = nx;
  r.ny = ny;
  r.nz = spanCells;
  r.cells = frame.box.cells();
  r.mlups = double(r.cells) * double(steps) / m.wall_s / 1e6;
  return r;
}

}  // namespace

Report wbdEllipse(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "wbd-ellipse";
  const auto coll = kernels::collisionFromName(opt.collision);
  const int chord = opt.quick ? 10 : 20, span = 2, periods = opt.quick ? 3 : 4;
  const double uMaxLu = opt.quick ? 0.1 : 0.08;
  const auto run = [&](double phiDeg) {
    return withPrecision(precisionFromName(opt.precision), [&](auto t) {
      return hover<decltype(t)>(chord, span, uMaxLu, phiDeg, periods, coll);
    });
  };
  const auto line = [&](const char* name, const HoverResult& m) {
    r.lines.push_back(fmt::format("{}: mean C_L = {:.3f}, mean C_D = {:.3f} (with u_rms = u_max/sqrt2: {:.3f} / {:.3f}); "
                                  "first-period mean C_L {:.3f}",
                                  name, m.cl, m.cd, 2 * m.cl, 2 * m.cd, m.clFirst));
    r.lines.push_back(fmt::format("  grid {}x{}x{}, c = {} cells, u_max = {:.3f} lattice, tau = {:.4f}, {} steps/period, "
                                  "{} steps, {:.2f} MLUPS",
                                  m.nx, m.ny, m.nz, chord, uMaxLu, m.tau, m.stepsPerPeriod, m.steps, m.mlups));
  };
  const auto sym = run(0.0);
  line("symmetric (phi = 0)", sym);
  // the quick version (c = 10 cells) is under-resolved (its mean lift is about 6 % below the
  // c = 20 one): 30 % on C_L, 35 % on C_D
  r.add("mean_C_L", sym.cl, 0.82, opt.quick ? 0.30 : 0.25, "their 2-D CFD; experiment 0.86");
  r.add("mean_C_D", sym.cd, 1.44, opt.quick ? 0.35 : 0.25, "their 2-D CFD; experiment 1.34");
  if (!opt.quick) {
    const auto adv = run(45.0);
    line("advanced (phi = +45 deg)", adv);
    r.add("mean_C_L_advanced", adv.cl, 0.93, 0.25, "phi = +45 deg, their 2-D CFD");
    r.addMinimum("C_L_advanced_minus_sym", adv.cl - sym.cl, 0.0, "advanced rotation raises the mean lift");
  }
  r.lines.push_back("quasi-steady model (C_L = 1.2 sin 2a, C_D = 1.4 - cos 2a), same normalisation: 0.563 / 0.811 "
                    "(phi = 0), 0.418 / 0.936 (phi = 45 deg)");
  r.grid = {{"chord_cells", chord}, {"span_cells", span}, {"periods", periods}, {"u_max_lattice", uMaxLu},
            {"Re", 75}, {"wing", "zero-thickness plate"}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
