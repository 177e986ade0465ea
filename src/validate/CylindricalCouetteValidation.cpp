// Implements: `wingbeat validate cylindrical-couette` (VALIDATION.md A.3): the flow between
// an inner cylinder of radius R1 = 0.25 m rotating at omega = 1 rad/s and a fixed outer
// cylinder of radius R2 = 0.5 m, quasi-2-D (one cell along the axis, periodic). Exact:
//   u_theta(r) = A r + B / r,  A = -omega R1^2 / (R2^2 - R1^2),  B = omega R1^2 R2^2 / (R2^2 - R1^2),
// torque on the inner cylinder per unit length M_z = -4 pi mu B (Landau & Lifshitz, Fluid
// Mechanics, section 18). Both walls are curved boundaries with interpolated bounce-back
// (Bouzidi et al. 2001) through UniformBodyFlow: the inner one a rotating closed cylinder (its surface
// does not move: no covered/uncovered nodes), the outer one an inverted cylinder (fluid inside,
// geometry/Shape.hpp). The axis is off the lattice nodes (generic q). Diffusive scaling: tau
// fixed, Re = omega R1 (R2 - R1) / nu fixed, so the lattice speed falls as 1/N. Each grid
// starts from the exact profile (equilibrium plus Chapman-Enskog part) and is marched until the
// velocity field stops changing; the L2 error of (u_x, u_y) over the fluid nodes, relative to
// the exact field, is compared between grids: the observed order between the two finest grids
// is the checked quantity (reference 2), at tau = 0.6 (near tau = 0.8 the O(dx^2) error nearly
// cancels and the observed order reads ~2.35; the full version prints it for information).
// The torque (checked within 2 %, quick 5 %) uses mu = rho_mean nu: the linear interpolated
// bounce-back is not exactly mass-conserving at curved walls, and the fluid mass drifts (the
// gain per step is printed; 6e-10 per step at R2 = 64, tau = 0.6). Units: SI at the interface (m, s, rad/s, N m);
// lattice units inside UniformBodyFlow. Test: tests/validation/test_CylindricalCouette.cpp
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <vector>
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/flow/UnitConverter.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;
constexpr double kR1_m = 0.25, kR2_m = 0.5, kOmega_radps = 1.0, kRho_kgm3 = 1.0;

struct CouetteGridResult {
  int n = 0;                 ///< cells along R2
  double l2 = 0;             ///< relative L2 velocity error over fluid nodes
  double linf = 0;           ///< max |u - u_exact| / (omega R1)
  double torqueRatio = 0;    ///< inner-cylinder torque / exact
  double outerBalance = 0;   ///< outer torque / -inner torque
  double meanRho = 1;        ///< mean density of the fluid nodes at the end (lattice)
  double massGainPerStep = 0;  ///< relative growth of the fluid mass per step (curved-wall leakage)
  double tau = 0, uWall_lu = 0;
  std::int64_t steps = 0, fluidNodes = 0;
  bool converged = false;
};

/// The exact solution u_theta(r) = A r + B / r: A [1/s], B [m^2/s].
constexpr double kGap2 = kR2_m * kR2_m - kR1_m * kR1_m;
constexpr double kA = -kOmega_radps * kR1_m * kR1_m / kGap2, kB = kOmega_radps * kR1_m * kR1_m * kR2_m * kR2_m / kGap2;

using Mem = Exec::memory_space;

/// Grid n: 2n + 6 nodes across (n cells along R2), one node thick.
geometry::LatticeFrame couetteFrame(int n, double dx, const UnitConverter& uc) {
  const int nxy = 2 * n + 6;
  geometry::LatticeFrame frame;
  frame.dx_m = dx;
  frame.dt_s = uc.dt_s;
  frame.box = kernels::Box{nxy, nxy, 1};
  return frame;
}

/// The inner cylinder rotating at kOmega_radps about the axis through `centre`, and the outer
/// one (inverted: fluid inside) at rest.
std::vector<BodySpec> couetteBodies(const Eigen::Vector3d& centre) {
  const geometry::Shape cyl = geometry::Shape::cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kR1_m);
  const geometry::Shape outer =
      geometry::Shape::cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), kR2_m).inverted();
  const geometry::Pose pose{Eigen::Matrix3d::Identity(), centre};
  const Eigen::Vector3d omega(0, 0, kOmega_radps);
  return {{cyl, [pose, omega](double) { return geometry::RigidMotion(pose, Eigen::Vector3d::Zero(), omega); }},
          {outer, [pose](double) { return geometry::RigidMotion(pose); }}};
}

/// The exact velocity (lattice units) at every node and which nodes are fluid.
struct ExactField {
  std::vector<double> ex, ey;
  std::vector<char> fluid;
  std::int64_t fluidNodes = 0;
};

/// Initialises the lattice from the exact field (solid nodes at rest) and returns that field.
template <class T>
ExactField initialiseExact(UniformBodyFlow<T, Exec>& flow, const geometry::LatticeFrame& frame,
                           const Eigen::Vector3d& centre, const UnitConverter& uc, kernels::MacroFields<Mem>& macro) {
  const int nxy = frame.box.nx, cells = nxy * nxy;
  auto rhoH = Kokkos::create_mirror_view(macro.rho);
  auto uH = Kokkos::create_mirror_view(macro.u);
  auto gH = Kokkos::create_mirror_view(macro.gradU);
  ExactField f{std::vector<double>(cells, 0.0), std::vector<double>(cells, 0.0), std::vector<char>(cells, 0), 0};
  const auto maskH = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), flow.solidMask());
  const double toLu = uc.dt_s / frame.dx_m;
  for (int j = 0; j < nxy; ++j)
    for (int i = 0; i < nxy; ++i) {
      const int c = frame.box.index(i, j, 0);
      const Eigen::Vector3d X = frame.node_m(i, j, 0) - centre;
      const double x = X[0], y = X[1], r2 = x * x + y * y, r = std::sqrt(r2);
      rhoH(c) = 1.0;
      for (int k = 0; k < 9; ++k) gH(c, k) = 0.0;
      uH(c, 0) = uH(c, 1) = uH(c, 2) = 0.0;
      if (maskH(c) & geometry::kSolid) continue;  // solid nodes at rest
      f.fluid[c] = 1;
      ++f.fluidNodes;
      const double ut = kA * r + kB / r;
      f.ex[c] = -ut * y / r * toLu;
      f.ey[c] = ut * x / r * toLu;
      uH(c, 0) = f.ex[c];
      uH(c, 1) = f.ey[c];
      // u = (-(A + B/r^2) y, (A + B/r^2) x): gradient in lattice units (per cell, per step)
      const double g = kA + kB / r2, dg = -2 * kB / (r2 * r2);  // d g / d(x_k) = dg * x_k
      gH(c, 0) = -dg * x * y * uc.dt_s;            // du/dx
      gH(c, 1) = (-g - dg * y * y) * uc.dt_s;      // du/dy
      gH(c, 3) = (g + dg * x * x) * uc.dt_s;       // dv/dx
      gH(c, 4) = dg * x * y * uc.dt_s;             // dv/dy
    }
  Kokkos::deep_copy(macro.rho, rhoH);
  Kokkos::deep_copy(macro.u, uH);
  Kokkos::deep_copy(macro.gradU, gH);
  kernels::initFromMacro<T>(flow.lattice().space(), flow.lattice().state(), macro, uc.tau());
  return f;
}

/// Sum of the density over the fluid nodes of macro.rho as last computed (lattice units).
double storedFluidMass(const kernels::MacroFields<Mem>& macro, const std::vector<char>& fluid) {
  auto rhoH = Kokkos::create_mirror_view(macro.rho);
  Kokkos::deep_copy(rhoH, macro.rho);
  double m = 0;
  for (std::size_t c = 0; c < fluid.size(); ++c)
    if (fluid[c]) m += rhoH(c);
  return m;
}

/// z moments of the inner and outer cylinder after the last step [N m].
struct WallMoments {
  double inner = 0, outer = 0;
};

/// Steps in blocks of 200 until the velocity changes by less than tolerance * uWall over a
/// block (after the first) or maxSteps; sets res.steps, l2, linf and converged.
template <class T>
WallMoments marchToSteady(UniformBodyFlow<T, Exec>& flow, kernels::MacroFields<Mem>& macro, const ExactField& f,
                          double uWall, double tolerance, std::int64_t maxSteps, CouetteGridResult& res) {
  const double zero[3] = {0, 0, 0};
  const int cells = int(f.fluid.size());
  auto uH = Kokkos::create_mirror_view(macro.u);
  std::vector<double> prevX(cells, 0.0), prevY(cells, 0.0);
  WallMoments m;
  const int block = 200;
  while (res.steps < maxSteps) {
    for (int k = 0; k < block; ++k) {
      flow.step();
      if (k == block - 1) {
        m.inner = flow.loads()[0].moment_Nm[2];
        m.outer = flow.loads()[1].moment_Nm[2];
      }
    }
    res.steps += block;
    kernels::computeMacro<T>(flow.lattice().space(), flow.lattice().state(), macro, zero);
    Kokkos::deep_copy(uH, macro.u);
    double change = 0, e2 = 0, n2 = 0, einf = 0;
    for (int c = 0; c < cells; ++c) {
      if (!f.fluid[c]) continue;
      if (!std::isfinite(uH(c, 0))) throw std::runtime_error("cylindrical-couette diverged");
      change = std::max(change, std::max(std::abs(uH(c, 0) - prevX[c]), std::abs(uH(c, 1) - prevY[c])));
      prevX[c] = uH(c, 0);
      prevY[c] = uH(c, 1);
      const double ddx = uH(c, 0) - f.ex[c], ddy = uH(c, 1) - f.ey[c];
      e2 += ddx * ddx + ddy * ddy;
      n2 += f.ex[c] * f.ex[c] + f.ey[c] * f.ey[c];
      einf = std::max(einf, std::sqrt(ddx * ddx + ddy * ddy));
    }
    res.l2 = std::sqrt(e2 / n2);
    res.linf = einf / uWall;
    if (res.steps > block && change < tolerance * uWall) {
      res.converged = true;
      break;
    }
  }
  return m;
}

template <class T>
CouetteGridResult runGrid(int n, double tau, double re, kernels::CollisionKind coll, double tolerance,
                          std::int64_t maxSteps) {
  const double dx = kR2_m / n;
  const double nu = kOmega_radps * kR1_m * (kR2_m - kR1_m) / re;
  const UnitConverter uc = UnitConverter::fromTau(dx, tau, kOmega_radps * kR1_m, kR2_m - kR1_m, nu, kRho_kgm3);
  uc.check(0.1);
  const geometry::LatticeFrame frame = couetteFrame(n, dx, uc);
  // axis off the nodes: centre at node (n + 3) + (0.31, 0.17) cells
  const Eigen::Vector3d centre = frame.node_m(n + 3, n + 3, 0) + dx * Eigen::Vector3d(0.31, 0.17, 0.0);
  UniformBodyFlow<T, Exec> flow(frame, kernels::FaceSet{}, coll, uc.tau(), kRho_kgm3, couetteBodies(centre));

  kernels::MacroFields<Mem> macro(frame.box.nx * frame.box.ny, true);
  const ExactField f = initialiseExact(flow, frame, centre, uc, macro);
  CouetteGridResult res;
  res.fluidNodes = f.fluidNodes;
  const double zero[3] = {0, 0, 0};
  kernels::computeMacro<T>(flow.lattice().space(), flow.lattice().state(), macro, zero);
  const double mass0 = storedFluidMass(macro, f.fluid);
  const double uWall = kOmega_radps * kR1_m * uc.dt_s / dx;
  const WallMoments m = marchToSteady(flow, macro, f, uWall, tolerance, maxSteps, res);
  const double mass = storedFluidMass(macro, f.fluid);
  res.meanRho = mass / double(res.fluidNodes);
  res.massGainPerStep = (mass / mass0 - 1) / double(res.steps);
  // the interpolated bounce-back does not conserve mass exactly at curved walls, so the fluid
  // density drifts; the stress scales with it: mu = rho_mean nu
  const double mu = kRho_kgm3 * res.meanRho * nu, length = dx * frame.box.nz;
  const double exactInner = -4 * kPi * mu * kB * length;  // the fluid brakes the rotation
  res.torqueRatio = m.inner / exactInner;
  res.outerBalance = -m.outer / m.inner;
  res.n = n;
  res.tau = uc.tau();
  res.uWall_lu = uWall;
  return res;
}

}  // namespace

Report cylindricalCouette(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "cylindrical-couette";
  const auto coll = kernels::collisionFromName(opt.collision);
  const auto prec = precisionFromName(opt.precision);
  // the checked order is the one between the two finest grids
  const std::vector<int> grids = opt.quick ? std::vector<int>{16, 32} : std::vector<int>{16, 32, 64};
  // tau = 0.6: at tau near 0.8 the leading O(dx^2) error of the cumulant operator with linear
  // interpolated bounce-back nearly cancels and the observed order rises to ~2.35 (printed
  // below for information in the full version)
  const double tau = 0.6, re = 4.0;
  // steady when the velocity changes by less than tol * omega R1 over 200 steps. The start
  // from the exact profile leaves a transient of the size of the discretisation error that
  // decays as exp(-t / T), T = gap^2 / (pi^2 nu) = 0.76 N^2 steps, so what remains when the
  // change per 200 steps is tol is about tol T / 200: for the quick grids (N <= 32, T <= 4
  // blocks) tol = 1e-7 leaves 4e-7 omega R1, three orders below their O(dx^2) L2 errors
  // (1e-3 and more), i.e. a shift of the observed order below 1e-3
  const double tol = prec == Precision::Double ? (opt.quick ? 1e-7 : 1e-9) : 1e-6;  // float: round-off floor
  auto orderOf = [](const CouetteGridResult& a, const CouetteGridResult& b) {
    return std::log(a.l2 / b.l2) / std::log(double(b.n) / a.n);
  };
  auto sweep = [&](const std::vector<int>& ns, double tauSweep) {
    std::vector<CouetteGridResult> out;
    for (int n : ns) {
      const auto t1 = std::chrono::steady_clock::now();
      out.push_back(withPrecision(prec, [&](auto t) {
        return runGrid<decltype(t)>(n, tauSweep, re, coll, tol, std::int64_t(40) * n * n);
      }));
      const auto& g = out.back();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      r.lines.push_back(fmt::format("R2 = {:3d} cells (R1 = {:2d}), {:5d} fluid nodes, tau {:.2f}, u_wall {:.5f} (lattice), "
                                    "{:6d} steps{}: L2 error {:.4e}, max error {:.3e} omega R1, torque / exact {:.5f}, "
                                    "outer/inner torque {:.5f}, fluid mass gain {:.2e} per step, {:.1f} s",
                                    g.n, g.n / 2, g.fluidNodes, g.tau, g.uWall_lu, g.steps,
                                    g.converged ? "" : " (NOT steady)", g.l2, g.linf, g.torqueRatio, g.outerBalance,
                                    g.massGainPerStep, wall));
    }
    for (std::size_t i = 1; i < out.size(); ++i)
      r.lines.push_back(fmt::format("observed order R2 = {} -> {} (tau {:.2f}): {:.3f}", out[i - 1].n, out[i].n,
                                    tauSweep, orderOf(out[i - 1], out[i])));
    return out;
  };
  const std::vector<CouetteGridResult> res = sweep(grids, tau);
  const std::size_t m = res.size() - 1;
  const double order = orderOf(res[m - 1], res[m]);
  if (!opt.quick) {  // for information: the order near the cancellation at tau = 0.8
    const auto info = sweep({grids[m - 1], grids[m]}, 0.8);
    r.lines.push_back(fmt::format("for information, tau 0.80: order {:.3f}, finest error {:.2f}x that at tau {:.2f} "
                                  "(its O(dx^2) part nearly cancels); not checked",
                                  orderOf(info[0], info[1]), info[1].l2 / res[m].l2, tau));
  }
  r.add("order", order, 2.0, opt.quick ? 0.25 : 0.15,
        fmt::format("L2 error of u, R2 = {} -> {} cells", res[m - 1].n, res[m].n));
  r.add("torque_ratio", res[m].torqueRatio, 1.0, opt.quick ? 0.05 : 0.02,
        fmt::format("inner-cylinder torque / 4 pi rho_mean nu B L, R2 = {} cells", res[m].n));
  r.addMaximum("steady", res[m].converged ? 0.0 : 1.0, 0.5, "finest grid reached its steady state (0 = yes)");
  std::vector<double> l2;
  for (const auto& g : res) l2.push_back(g.l2);
  r.grid = {{"R2_cells", grids}, {"l2_error", l2}, {"R1_over_R2", kR1_m / kR2_m}, {"tau", tau}, {"Re", re},
            {"axis_cells", 1}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
