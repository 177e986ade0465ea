// Implements: `wingbeat validate schaefer-turek-3d` (VALIDATION.md B.7): the steady 3-D
// benchmark 3D-1Z of Schäfer & Turek (1996), reference values of Bayraktar, Mierka & Turek
// (2012): channel 2.5 x 0.41 x 0.41 m, cylinder D = 0.1 m centred at (x, y) = (0.5, 0.2) m with
// its axis along z spanning the channel wall to wall, inflow at x = 0
//   u_x = 16 U_m y z (H - y)(H - z) / H^4,  U_m = 0.45 m/s,  nu = 1e-3 m²/s,  rho = 1 kg/m³,
// Re = U_mean D / nu = 20 with U_mean = 4 U_m / 9 = 0.2 m/s, and the coefficients
//   c_D = 2 F_x / (rho U_mean² D H) = 6.18533,   c_L = 2 F_y / (rho U_mean² D H) = 0.009401.
// Lattice: uniform grid, ny = nz cells across H (cell centres at (j + 1/2) dx), halfway
// bounce-back walls at y, z = 0, H, the inflow profile at x = 0 as a bounce-back velocity inlet
// (a Wall face with the per-cell wall velocity of kernels/boundary/InletProfile.hpp: it fixes the mass
// flux exactly; the equilibrium VelocityInlet loses about (rho - 1)/6 of it to the pressure
// rise ahead of the channel's pressure drop, which lowered c_D by 11 % at D = 10 cells) and the
// zero-gradient outflow at x = 2.5 m. The cylinder is an interpolated
// bounce-back body (Bouzidi) given as a finite cylinder of length H whose caps lie exactly on
// the z walls, so no link of it reaches past a wall (the wall cells take the wall's halfway
// bounce-back there). Forces by momentum exchange (src/flow/UniformBodyFlow.hpp), SI. The run starts from the
// inflow profile everywhere and, after at least tMin D/U_mean, stops when the drag averaged over
// windows of D/(2 U_mean) has changed by less than a set fraction in two successive windows (or
// at a time limit, reported as not steady); the result is the last window's mean. c_L is small, 0.15 % of c_D: it comes
// from the cylinder sitting 0.005 m below the channel's mid-plane. A cylinder's lattice image
// at a general sub-cell position carries a side force of its own of that size (measured c_L
// 0.305 / 0.033 / 0.00025 at D = 6.1 / 8.05 / 14.6 cells, changing sign with the placement), so
// the grids used put y = 0.2 m on a plane between cells (ny a multiple of 41): the image is then
// mirror-symmetric about the cylinder's own centre plane and the only asymmetry left is the
// channel's. c_L is checked with an absolute tolerance.
// Test: tests/validation/test_SchaeferTurek.cpp
#include <fmt/format.h>
#include <array>
#include <chrono>
#include <cmath>
#include "kernels/boundary/InletProfile.hpp"
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;

constexpr double kH_m = 0.41, kL_m = 2.5, kD_m = 0.1, kUm_mps = 0.45, kNu_m2ps = 1e-3, kRho_kgm3 = 1.0;
constexpr double kUmean_mps = 4.0 * kUm_mps / 9.0;  // 0.2
constexpr double kRefCD = 6.18533, kRefCL = 0.009401;

double inflow_mps(double y_m, double z_m) {
  return 16.0 * kUm_mps * y_m * z_m * (kH_m - y_m) * (kH_m - z_m) / (kH_m * kH_m * kH_m * kH_m);
}

struct ChannelResult {
  double cd = 0, cl = 0, drift = 0, dCells = 0, tau = 0, mlups = 0, t_s = 0;
  std::int64_t steps = 0, cells = 0;
  int nx = 0, ny = 0, nz = 0;
  bool converged = false;
};

/// The channel box: nx = length / dx cells along x, ny = nz across, halfway walls at 0 and H.
geometry::LatticeFrame channelFrame(int ny, double length_m, double dx, double dt) {
  geometry::LatticeFrame frame;
  frame.dx_m = dx;
  frame.dt_s = dt;
  frame.box = kernels::Box{int(std::lround(length_m / dx)), ny, ny};
  for (int d = 0; d < 3; ++d) frame.origin_m[d] = 0.5 * dx;  // halfway walls at 0 and H
  return frame;
}

/// Walls on y and z, zero-gradient outflow at x = L, and a bounce-back velocity inlet at x = 0
/// with the benchmark profile (toLattice = dt / dx).
kernels::FaceSet channelFaces(const geometry::LatticeFrame& frame, double toLattice) {
  const double dx = frame.dx_m;
  kernels::FaceSet faces;
  for (int f = 2; f < 6; ++f) faces.kind[f] = kernels::FaceKind::Wall;
  faces.kind[1] = kernels::FaceKind::Outflow;
  // x face: (a, b) = (y, z)
  kernels::setFaceProfile(faces, frame.box, 0, kernels::FaceKind::Wall, [&](int j, int k) {
    return std::array<double, 3>{inflow_mps((j + 0.5) * dx, (k + 0.5) * dx) * toLattice, 0.0, 0.0};
  });
  return faces;
}

/// Equilibrium of the inflow profile at every node.
template <class T>
void startFromInflow(UniformBodyFlow<T, Exec>& flow, const geometry::LatticeFrame& frame, double toLattice,
                     double tau) {
  const double dx = frame.dx_m;
  kernels::MacroFields<typename Exec::memory_space> m(frame.box.cells(), false);
  auto hr = Kokkos::create_mirror_view(m.rho);
  auto hu = Kokkos::create_mirror_view(m.u);
  for (int k = 0; k < frame.box.nz; ++k)
    for (int j = 0; j < frame.box.ny; ++j)
      for (int i = 0; i < frame.box.nx; ++i) {
        const int c = frame.box.index(i, j, k);
        hr(c) = 1.0;
        hu(c, 0) = inflow_mps((j + 0.5) * dx, (k + 0.5) * dx) * toLattice;
        hu(c, 1) = hu(c, 2) = 0.0;
      }
  Kokkos::deep_copy(m.rho, hr);
  Kokkos::deep_copy(m.u, hu);
  kernels::initFromMacro<T>(flow.lattice().space(), flow.lattice().state(), m, tau);
}

/// ny cells across H; length_m: channel length (the benchmark's kL_m, or shorter);
/// uMaxLu: U_m in lattice units; tolerance: relative change of the window-mean drag that counts
/// as steady; tMax: limit in units of D / U_mean.
template <class T>
ChannelResult channelCylinder(int ny, double length_m, double uMaxLu, double tolerance, double tMin, double tMax,
                              kernels::CollisionKind coll) {
  const double dx = kH_m / ny, dt = uMaxLu * dx / kUm_mps;
  const double tau = 3.0 * kNu_m2ps * dt / (dx * dx) + 0.5;
  const geometry::LatticeFrame frame = channelFrame(ny, length_m, dx, dt);
  const int nx = frame.box.nx, nz = frame.box.nz;
  const double toLattice = dt / dx;
  const Eigen::Vector3d centre(0.5, 0.2, 0.5 * kH_m);
  BodySpec cylinder{geometry::Shape::cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5 * kD_m, kH_m),
                    [centre](double) {
                      return geometry::RigidMotion(geometry::Pose{Eigen::Matrix3d::Identity(), centre});
                    }};
  UniformBodyFlow<T, Exec> flow(frame, channelFaces(frame, toLattice), coll, tau, kRho_kgm3, {cylinder});
  startFromInflow(flow, frame, toLattice, tau);
  const double tUnit_s = kD_m / kUmean_mps;
  const std::int64_t window = std::max<std::int64_t>(1, std::llround(0.5 * tUnit_s / dt));
  const std::int64_t maxSteps = std::llround(tMax * tUnit_s / dt), minSteps = std::llround(tMin * tUnit_s / dt);
  const double norm = 0.5 * kRho_kgm3 * kUmean_mps * kUmean_mps * kD_m * kH_m;
  double sumX = 0, sumY = 0, prevX = 0;
  bool havePrev = false;
  int calm = 0;  // successive windows below the tolerance
  ChannelResult r;
  const auto t0 = std::chrono::steady_clock::now();
  std::int64_t s = 0;
  while (s < maxSteps) {
    flow.step();
    ++s;
    const Eigen::Vector3d F = flow.loads()[0].force_N;
    if (!F.allFinite()) throw std::runtime_error("schaefer-turek-3d diverged");
    sumX += F[0];
    sumY += F[1];
    if (s % window == 0) {
      const double mx = sumX / double(window), my = sumY / double(window);
      r.cd = mx / norm;
      r.cl = my / norm;
      r.drift = havePrev ? std::abs(mx - prevX) / std::abs(mx) : 1.0;
      prevX = mx;
      havePrev = true;
      sumX = sumY = 0;
      calm = r.drift < tolerance ? calm + 1 : 0;
      if (s >= minSteps && calm >= 2) {
        r.converged = true;
        break;
      }
    }
  }
  flow.lattice().fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps = s;
  r.t_s = double(s) * dt;
  r.nx = nx;
  r.ny = ny;
  r.nz = nz;
  r.cells = frame.box.cells();
  r.dCells = kD_m / dx;
  r.tau = tau;
  r.mlups = double(r.cells) * double(s) / wall / 1e6;
  return r;
}

}  // namespace

Report schaeferTurek3d(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "schaefer-turek-3d";
  const auto coll = kernels::collisionFromName(opt.collision);
  // quick: D = 10 cells (ny = 41); full: D = 20 cells (ny = 82); both mirror-symmetric images
  // (see the header). Measured c_D: +9.7 % at D = 6.1, +5.4 % at 8.05, +2.8 % at 10, +1.25 % at
  // 14.6 (from above, the last three at second order).
  const int ny = opt.quick ? 41 : 82;
  const double uMaxLu = 0.1;
  const double tolerance = opt.quick ? 1e-3 : 2e-4;
  // shortest run: the start from the inflow profile leaves only the cylinder's own near wake to
  // develop, an advective time of a few D/U_mean; the window test then decides (both versions
  // assert that it did, "steady")
  const double tMin = opt.quick ? 5.0 : 10.0;
  // quick: the channel cut to 1.5 m, the outflow 10 D behind the cylinder instead of 20 D. At
  // Re 20 the steady recirculation ends within 1 D behind the cylinder; further on the wake's
  // velocity defect varies only over the channel's viscous length U_mean H^2 / nu (metres), so
  // the zero-gradient outflow holds as well at 10 D as at 20 D and the cylinder's loads, set by
  // the flow within a few D of it, keep the benchmark's reference values
  const double length = opt.quick ? 1.5 : kL_m;
  const auto m = withPrecision(precisionFromName(opt.precision), [&](auto t) {
    return channelCylinder<decltype(t)>(ny, length, uMaxLu, tolerance, tMin, opt.quick ? 30.0 : 60.0, coll);
  });
  const double cdTol = opt.quick ? 0.05 : 0.02;
  const double clAbsTol = opt.quick ? 0.003 : 0.002;
  r.add("C_D", m.cd, kRefCD, cdTol, fmt::format("D = {:.1f} cells", m.dCells));
  r.add("C_L", m.cl, kRefCL, clAbsTol / kRefCL, fmt::format("absolute tolerance {:.3g}", clAbsTol));
  r.addMaximum("steady", m.converged ? 0.0 : 1.0, 0.5,
               fmt::format("window-mean drag changed by less than {:.0e} twice in a row (0 = yes)", tolerance));
  r.lines.push_back(fmt::format("grid {}x{}x{} (dx = H/{}), D = {:.2f} cells, U_m = {:.3f} lattice (Ma {:.3f}), tau = {:.4f}",
                                m.nx, m.ny, m.nz, m.ny, m.dCells, uMaxLu, uMaxLu * std::sqrt(3.0), m.tau));
  r.lines.push_back(fmt::format("{} steps ({:.2f} s simulated = {:.1f} D/U_mean), {}, window drift {:.2e} (stop below {:.1e}), "
                                "{:.2f} MLUPS",
                                m.steps, m.t_s, m.t_s * kUmean_mps / kD_m, m.converged ? "converged" : "time limit reached",
                                m.drift, tolerance, m.mlups));
  r.lines.push_back(fmt::format("C_D = {:.5f} (ref {:.5f}, {:+.2f} %), C_L = {:.5f} (ref {:.6f})", m.cd, kRefCD,
                                100 * (m.cd / kRefCD - 1), m.cl, kRefCL));
  r.grid = {{"nx", m.nx}, {"ny", m.ny}, {"nz", m.nz}, {"D_cells", m.dCells}, {"U_m_lattice", uMaxLu},
            {"tau", m.tau}, {"steps", m.steps}, {"collision", opt.collision}, {"precision", opt.precision},
            {"uniform", true}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
