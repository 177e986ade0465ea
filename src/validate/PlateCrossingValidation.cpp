// Implements: `wingbeat validate plate-crossing`: the per-step force noise of a zero-thickness
// plate moving across the lattice (the criterion: force time
// series free of spikes larger than a few percent of the mean). A rectangular plate (chord c = 8 S
// cells, span 3 c) at 45 deg incidence translates at U (lattice 0.05) through fluid at rest,
// Re = U c / nu = 20, span normal to the motion. Two poses of the same problem:
//   aligned: motion along -x, span along y, chord in the x-z plane: the plate's plane is
//     parallel to the lattice planes x - z = const and its edges to y, so a whole plane of
//     nodes changes side at once every Δt_cross = 1/U steps (the worst case; the load is
//     periodic in Δt_cross on top of its physical evolution);
//   generic: the whole problem turned by 20 deg about z (motion along -Rz(20) e_x, pose
//     Rz(20) Ry(45)): neither the plane nor the edges lie in a low-index lattice plane and the
//     displacement is never a lattice vector, so the side changes are spread evenly in time,
//     as on a wing at a generic pose. Its C_L must be that of the aligned plate up to the
//     discretisation error (isotropy: C_L ratio within 3 % at c = 16, 5 % at c = 8).
// Outflow faces (a sponge layer here would confine the flow: 7 % blockage). Measured over
// 2.5-5.5 chords of travel, e_U the direction opposite to the motion:
//   C_L = -F_z / (½ ρ U² c b), C_D = F . e_U / (½ ρ U² c b)   (lift up = -z)
//   noise_rms  = rms(F_L - running mean over Δt_cross) / mean F_L       (per step)
//   lift_spike = max |F_L - running mean over one chord of travel| / mean F_L (per step)
//   crossing_avg_spike: the same for F_L averaged over Δt_cross
// The full version runs S = 1 and 2 (Re fixed, so nu in lattice units doubles) and reports
// noise_ratio = noise_rms(S=2) / noise_rms(S=1) of the aligned plate: the artefact is a grid
// effect that scales with the cell Péclet number U Δx / nu of the wall-normal motion (the
// nodes move through the wall layer faster than momentum diffuses across a cell), so it
// must fall with resolution (criterion: by at least 1/3 on doubling).
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <vector>
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"
#include "src/validate/common/SmoothStart.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;

struct CrossingResult {
  double cl = 0, cd = 0, rms = 0, spike = 0, spikeCrossing = 0, mlups = 0;
  std::int64_t steps = 0;
  int nx = 0, ny = 0, nz = 0, crossing = 0;
};

/// Lift noise relative to |mean lift|: rms about the running mean over one plane crossing (2 hc
/// + 1 steps), and the largest deviations of the per-step and the crossing-averaged lift from
/// the running mean over one chord of travel (2 hw + 1 steps).
void measureNoise(const std::vector<double>& lift, double meanL, int hc, int hw, CrossingResult& r) {
  double sq = 0, worst = 0, worstCross = 0;
  int count = 0;
  for (int i = hw; i + hw < int(lift.size()); ++i) {
    const double chordMean = windowMean(lift, i, hw), crossingMean = windowMean(lift, i, hc);
    const double d = lift[i] - crossingMean;
    sq += d * d;
    ++count;
    worst = std::max(worst, std::abs(lift[i] - chordMean));
    worstCross = std::max(worstCross, std::abs(crossingMean - chordMean));
  }
  r.rms = std::sqrt(sq / count) / std::abs(meanL);
  r.spike = worst / std::abs(meanL);
  r.spikeCrossing = worstCross / std::abs(meanL);
}

/// The plate of `outline` at pose R = Rz(yaw) Ry(45 deg) (body x, the plate normal, at 45 deg
/// in the x-z plane before the turn), started smoothly over tRamp_s from `start_m` and moving
/// at uSI along -Rz(yaw) e_x.
BodySpec translatingPlate(const std::vector<geometry::Point2>& outline, double yaw, const Eigen::Vector3d& start_m,
                          double tRamp_s, double uSI) {
  const Eigen::Vector3d eU(std::cos(yaw), std::sin(yaw), 0.0);
  return BodySpec{geometry::Shape::plate(outline), [=](double t) {
                    double v = 0;
                    const double x = smoothStart(t, tRamp_s, -uSI, v);
                    const geometry::Pose p = geometry::Pose::fromEulerZYX(yaw, 0.25 * kPi, 0.0, start_m + x * eU);
                    return geometry::RigidMotion(p, v * eU, Eigen::Vector3d::Zero());
                  }};
}

/// aheadCells: clear length ahead of the plate at the end of its travel (scale 1 cells).
template <class T>
CrossingResult translate(int scale, double yawDeg, int aheadCells, kernels::CollisionKind coll) {
  const double uLU = 0.05, uSI = 1.0, re = 20.0;
  const double dx = 1e-3 / scale, dt = uLU * dx / uSI;
  const double chord = 8e-3, span = 3 * chord;
  const double nu = uSI * chord / re, tau = 3 * nu * dt / (dx * dx) + 0.5;
  geometry::LatticeFrame frame;
  frame.dx_m = dx;
  frame.dt_s = dt;
  const double yaw = yawDeg * kPi / 180.0;
  // 64 cells wide: room for the turned case's sideways drift of 5 c sin(yaw); the same box for both;
  // along x: 48 cells behind the start, 44 of travel, aheadCells ahead at the end
  const int nx = (92 + aheadCells) * scale, ny = 64 * scale, nz = 40 * scale;
  frame.box = kernels::Box{nx, ny, nz};
  const std::vector<geometry::Point2> outline{
      {-span / 2, -chord / 2}, {span / 2, -chord / 2}, {span / 2, chord / 2}, {-span / 2, chord / 2}};
  // centre half a cell off the nodes in y and z, 6 chords from the +x face (the start vortex
  // stays behind; closer to the face it reaches the outflow face and the run diverges)
  const Eigen::Vector3d start((nx - 48.0 * scale) * dx, (ny / 2 + 0.5) * dx + 2.5 * chord * std::sin(yaw),
                              (nz / 2 + 0.5) * dx);
  // the whole problem turned by yaw about z: motion along -Rz(yaw) e_x
  const Eigen::Vector3d eU(std::cos(yaw), std::sin(yaw), 0.0);  // drag direction (opposes the motion)
  const Eigen::Vector3d eL(0, 0, -1);                             // lift up
  const BodySpec plate = translatingPlate(outline, yaw, start, chord / uSI, uSI);
  kernels::FaceSet faces;
  for (int f = 0; f < 6; ++f) faces.kind[f] = kernels::FaceKind::Outflow;
  UniformBodyFlow<T, Exec> flow(frame, faces, coll, tau, 1.2, {plate});
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  const double chordSteps = chord / uSI / dt;
  const std::int64_t steps = std::llround(5.5 * chordSteps), avgFrom = std::llround(2.5 * chordSteps);
  const double q = 0.5 * 1.2 * uSI * uSI * chord * span;
  std::vector<double> lift;
  double sumL = 0, sumD = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    flow.step();
    const Eigen::Vector3d F = flow.loads()[0].force_N;
    if (!F.allFinite()) throw std::runtime_error("plate-crossing diverged");
    if (s >= avgFrom) {
      lift.push_back(F.dot(eL));
      sumL += F.dot(eL);
      sumD += F.dot(eU);
    }
  }
  flow.lattice().fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CrossingResult r;
  const double n = double(lift.size()), meanL = sumL / n;
  r.cl = meanL / q;
  r.cd = sumD / n / q;
  r.crossing = int(std::lround(1.0 / uLU));  // steps between two lattice planes crossing
  measureNoise(lift, meanL, r.crossing / 2, int(std::lround(chordSteps)) / 2, r);
  r.steps = steps;
  r.nx = nx;
  r.ny = ny;
  r.nz = nz;
  r.mlups = double(frame.box.cells()) * double(steps) / wall / 1e6;
  return r;
}

}  // namespace

Report plateCrossing(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "plate-crossing";
  const auto coll = kernels::collisionFromName(opt.collision);
  const std::vector<int> scales = opt.quick ? std::vector<int>{1} : std::vector<int>{1, 2};
  // clearance ahead at the end: full 68 cells (8.5 c); quick 36 cells (4.5 c), the plate's
  // clearance sideways (ny / 2 = 4 c): every check compares loads in one box (spikes and noise
  // against their own mean, the two poses' C_L against each other), so the box's blockage
  // drops out of them
  const int ahead = opt.quick ? 36 : 68;
  constexpr double kGenericYawDeg = 20.0;
  r.lines.push_back("plate     c/dx   C_L      C_D      noise rms   spike(raw)   spike(crossing avg)");
  std::vector<CrossingResult> aligned, generic;
  for (int s : scales) {
    for (const double yaw : {0.0, kGenericYawDeg}) {
      auto& list = yaw == 0.0 ? aligned : generic;
      list.push_back(withPrecision(precisionFromName(opt.precision),
                                   [&](auto t) { return translate<decltype(t)>(s, yaw, ahead, coll); }));
      const auto& m = list.back();
      r.lines.push_back(fmt::format("{:<8}  {:4d}   {:6.3f}   {:6.3f}   {:8.4f}    {:8.3f}     {:8.4f}      ({}x{}x{}, {} steps, "
                                    "{} steps per plane crossing, {:.1f} MLUPS)",
                                    yaw == 0.0 ? "aligned" : "generic", 8 * s, m.cl, m.cd, m.rms, m.spike,
                                    m.spikeCrossing, m.nx, m.ny, m.nz, m.steps, m.crossing, m.mlups));
    }
  }
  // the spike criterion, on a plate at a generic pose
  const auto& gen = generic.back();
  r.addMaximum("lift_spike_generic", gen.spike, 0.05, "generic pose, per step: max |F_L - 1-chord mean| / mean F_L");
  r.addMaximum("noise_rms_generic", gen.rms, 0.05, "generic pose, per-step rms about the plane-crossing mean");
  // the worst case: a whole lattice plane changes side at once
  const auto& fine = aligned.back();
  r.addMaximum("lift_spike", fine.spike, 0.05, "aligned, per step: max |F_L - running mean over 1 chord| / mean F_L");
  r.addMaximum("crossing_avg_spike", fine.spikeCrossing, 0.02, "aligned, F_L averaged over one plane-crossing time");
  r.addMaximum("noise_rms", fine.rms, 0.05, "aligned, per-step rms about the plane-crossing mean / mean F_L");
  r.add("C_L_generic/C_L_aligned", gen.cl / fine.cl, 1.0, opt.quick ? 0.05 : 0.03,
        "the same problem turned by 20 deg about z: the load must not depend on the lattice's orientation");
  if (aligned.size() > 1)
    r.addMaximum("noise_ratio", aligned[1].rms / aligned[0].rms, 0.67, "aligned, noise_rms(c/dx = 16) / noise_rms(c/dx = 8)");
  r.grid = {{"cells_per_chord", 8 * scales.back()}, {"Re", 20}, {"incidence_deg", 45}, {"generic_yaw_deg", kGenericYawDeg},
            {"lattice_speed", 0.05}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
