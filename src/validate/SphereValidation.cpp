// Implements: `wingbeat validate sphere-drag` (VALIDATION.md B.4: steady drag at Re = 20,
// 50, 100, 200 against the Clift-Grace-Weber correlation C_D = 24/Re (1 + 0.1935 Re^0.6305))
// and `wingbeat validate rotating-sphere` (B.5: Stokes torque T = 8 pi mu a^3 Omega).
// Uniform grid; sphere drag: velocity inlet at x-, zero-gradient outflow at x+, periodic
// sides (blockage pi D^2 / (4 W^2) reported); rotating sphere: periodic box, images add
// O((a/L)^3). Both in lattice units (rho = 1, dx = dt = 1 mapped to SI 1 m, 1 s).
// `sphere-drag --refined`: Re = 100 with the sphere inside a fine patch (factor 2,
// src/flow/NestedBodyFlow.hpp) of a coarse 10 D x 6 D x 6 D box, against the same box uniformly
// fine (D = 12): C_D of both (within 1 %), cell-update and wall-time ratios; then C_D against
// Clift (within 3 %) from a box and resolution only refinement affords here: 20 D x 12 D x
// 12 D, 3 levels, 24 cells per D on the finest. --quick: Re 20, 2 levels vs Clift only.
// `sphere-drag` (full): all four Re on that 3-level grid (D = 24 finest, blockage 0.55 %);
// --quick: Re 20 on a uniform D = 10 grid.
#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include "src/flow/UniformBodyFlow.hpp"
#include "src/flow/NestedBodyFlow.hpp"
#include "src/flow/Precision.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
constexpr double kPi = 3.14159265358979323846;

geometry::LatticeFrame unitFrame(int nx, int ny, int nz) {
  geometry::LatticeFrame f;
  f.dx_m = 1.0;
  f.dt_s = 1.0;
  f.box = kernels::Box{nx, ny, nz};
  return f;
}

/// The quick versions' run length in convective times D/U. At Re 20 the impulsively started
/// sphere's drag settles on the advective time of its near wake (e-folding in about 2 D/U; the
/// viscous time D^2/nu = Re D/U bounds only the far wake's diffusion, which the drag barely
/// feels), so the mean over the last 20 % of 6 D/U is steady: asserted by the change of that
/// mean from the 60-80 % window staying below kQuickDriftMax, a tenth of the 10 % tolerance
/// against Clift (the offset left from the steady drag is about that change).
constexpr double kQuickConvectiveTimes = 6;
constexpr double kQuickDriftMax = 0.01;

/// Clift-Grace-Weber standard drag correlation (VALIDATION.md B.4).
double cliftDrag(double re) { return 24 / re * (1 + 0.1935 * std::pow(re, 0.6305)); }

struct DragResult {
  double cd = 0, drift = 0, blockage = 0;
  std::int64_t steps = 0;
  std::int64_t cells = 0;
  double mlups = 0;
};

template <class T>
DragResult sphereDrag(double re, double d, double u, int lengthD, int widthD, double convectiveTimes,
                      kernels::CollisionKind coll) {
  const int nx = int(std::lround(lengthD * d)), ny = int(std::lround(widthD * d)), nz = ny;
  const double nu = u * d / re, tau = 3 * nu + 0.5;
  kernels::FaceSet faces;
  faces.kind[0] = kernels::FaceKind::VelocityInlet;
  faces.velocity[0][0] = u;
  faces.kind[1] = kernels::FaceKind::Outflow;
  // centre a third of the way downstream, off the lattice symmetry planes
  const Eigen::Vector3d centre(nx / 3.0 + 0.31, ny / 2.0 + 0.17, nz / 2.0 - 0.23);
  BodySpec sphere{geometry::Shape::sphere(Eigen::Vector3d::Zero(), d / 2),
                  [centre](double) { return geometry::RigidMotion(geometry::Pose{Eigen::Matrix3d::Identity(), centre}); }};
  UniformBodyFlow<T, Exec> flow(unitFrame(nx, ny, nz), faces, coll, tau, 1.0, {sphere});
  flow.initialiseUniform(Eigen::Vector3d(u, 0, 0));
  const std::int64_t steps = std::int64_t(convectiveTimes * d / u);
  const double norm = 0.5 * u * u * kPi * d * d / 4;
  double sumLate = 0, sumMid = 0;
  std::int64_t nLate = 0, nMid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    flow.step();
    const double fx = flow.loads()[0].force_N[0];
    if (!std::isfinite(fx)) throw std::runtime_error("sphere-drag diverged");
    if (s >= steps * 8 / 10) { sumLate += fx; ++nLate; }
    else if (s >= steps * 6 / 10) { sumMid += fx; ++nMid; }
  }
  flow.lattice().fence();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  DragResult r;
  r.cd = sumLate / nLate / norm;
  r.drift = (sumLate / nLate - sumMid / nMid) / (sumLate / nLate);
  r.blockage = kPi * d * d / 4 / (double(ny) * nz);
  r.steps = steps;
  r.cells = std::int64_t(nx) * ny * nz;
  r.mlups = double(r.cells) * steps / wall / 1e6;
  return r;
}

/// The hierarchy of sphereDragRefined: level 0 of nx x ny x nz cells with a velocity inlet
/// (u, lattice) at x- and outflow at x+; levels 1 .. L-1 around the sphere (diameter dc level-0
/// cells at `centre`, level-0 cells), tauF the finest level's relaxation time.
kernels::refinement::HierarchySpec sphereHierarchy(kernels::CollisionKind coll, double tauF, double u, int nx, int ny,
                                                   int nz, double dc, const Eigen::Vector3d& centre, int levels) {
  namespace kr = kernels::refinement;
  kr::HierarchySpec spec;
  spec.collision = coll;
  spec.tau0 = 0.5 + std::ldexp(tauF - 0.5, -(levels - 1));
  spec.faces.kind[0] = kernels::FaceKind::VelocityInlet;
  spec.faces.velocity[0][0] = u;
  spec.faces.kind[1] = kernels::FaceKind::Outflow;
  kr::LevelBox l0;
  l0.n[0] = nx;
  l0.n[1] = ny;
  l0.n[2] = nz;
  spec.levels.push_back(l0);
  // level l (1 .. L-1) box in level-0 cells: the finest box grown by 0.75 D per level above it,
  // aligned to whole cells of its parent
  double parentLo[3] = {0, 0, 0};        // level-0 position of the parent's active corner
  for (int l = 1; l < levels; ++l) {
    const double grow = 0.75 * dc * (levels - 1 - l);
    const double lo[3] = {centre[0] - 1.5 * dc - grow, centre[1] - 1.25 * dc - grow, centre[2] - 1.25 * dc - grow};
    const double hi[3] = {centre[0] + 2.5 * dc + grow, centre[1] + 1.25 * dc + grow, centre[2] + 1.25 * dc + grow};
    const double h = std::ldexp(1.0, -(l - 1));  // parent cell in level-0 cells
    kr::LevelBox b;
    for (int a = 0; a < 3; ++a) {
      // parent cell i spans [parentLo + (i - 1/2) h, parentLo + (i + 1/2) h] (level-0 cell i centred at i)
      b.origin[a] = int(std::floor((lo[a] - parentLo[a]) / h + 0.5));
      const int end = int(std::ceil((hi[a] - parentLo[a]) / h + 0.5));
      b.n[a] = 2 * (end - b.origin[a]);
      parentLo[a] += (b.origin[a] - 0.25) * h;  // centre of this level's active cell 0
    }
    spec.levels.push_back(b);
  }
  return spec;
}

/// Sphere drag with the sphere on the finest level of an L-level hierarchy: level 0 has
/// dFine / 2^(L-1) cells per diameter over the box of the uniform run of sphereDrag (in
/// diameters), the finest level covers [-1.5 D, +2.5 D] streamwise and +-1.25 D across the
/// sphere, each intermediate level that box grown by 0.75 D per level on every side.
template <class T>
DragResult sphereDragRefined(double re, double dFine, double u, int lengthD, int widthD, double convectiveTimes,
                             kernels::CollisionKind coll, std::int64_t& cellUpdates, double& wall_s, int levels = 2) {
  const double dc = std::ldexp(dFine, -(levels - 1));  // diameter in level-0 cells
  const int nx = int(std::lround(lengthD * dc)), ny = int(std::lround(widthD * dc)), nz = ny;
  const double tauF = 3 * u * dFine / re + 0.5;
  const Eigen::Vector3d centre(nx / 3.0 + 0.31 / 2, ny / 2.0 + 0.17 / 2, nz / 2.0 - 0.23 / 2);  // level-0 cells
  const auto spec = sphereHierarchy(coll, tauF, u, nx, ny, nz, dc, centre, levels);
  BodySpec sphere{geometry::Shape::sphere(Eigen::Vector3d::Zero(), dc / 2),
                  [centre](double) { return geometry::RigidMotion(geometry::Pose{Eigen::Matrix3d::Identity(), centre}); }};
  NestedBodyFlow<T, Exec> flow(spec, Eigen::Vector3d::Zero(), 1.0, 1.0, 1.0, {sphere});
  flow.initialiseUniform(Eigen::Vector3d(u, 0, 0));
  const std::int64_t steps = std::int64_t(convectiveTimes * dc / u);  // level-0 steps
  const std::int64_t fine = steps << (levels - 1);
  double sumLate = 0, sumMid = 0;
  std::int64_t nLate = 0, nMid = 0;
  bool finite = true;
  flow.onLoads = [&](std::int64_t k, const std::vector<BodyLoadsSI>& L) {
    const double fx = L[0].force_N[0];
    finite = finite && std::isfinite(fx);
    if (k >= fine * 8 / 10) { sumLate += fx; ++nLate; }
    else if (k >= fine * 6 / 10) { sumMid += fx; ++nMid; }
  };
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t s = 0; s < steps; ++s) {
    flow.step();
    if (!finite) throw std::runtime_error("sphere-drag --refined diverged");
  }
  flow.hierarchy().fence();
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double norm = 0.5 * u * u * kPi * dc * dc / 4;
  DragResult r;
  r.cd = sumLate / nLate / norm;
  r.drift = (sumLate / nLate - sumMid / nMid) / (sumLate / nLate);
  r.blockage = kPi * dc * dc / 4 / (double(ny) * nz);
  r.steps = steps;
  cellUpdates = 0;
  for (int l = 0; l < flow.hierarchy().levels(); ++l) {
    const auto st = flow.hierarchy().stats(l);
    cellUpdates += st.updatesPerCoarseStep * steps;
    r.cells += st.blockCells;
  }
  r.mlups = double(cellUpdates) / wall_s / 1e6;
  return r;
}

template <class T>
double rotatingSphereTorqueRatio(double a, int box, double uEq, double tau, double diffusionTimes,
                                 kernels::CollisionKind coll, std::int64_t& stepsOut) {
  const double omega = uEq / a, nu = (tau - 0.5) / 3;
  const Eigen::Vector3d centre(box / 2.0 + 0.21, box / 2.0 - 0.13, box / 2.0 + 0.37);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();  // not a lattice axis
  BodySpec s{geometry::Shape::sphere(Eigen::Vector3d::Zero(), a), [centre, axis, omega](double) {
               return geometry::RigidMotion(geometry::Pose{Eigen::Matrix3d::Identity(), centre}, Eigen::Vector3d::Zero(),
                                            omega * axis);
             }};
  UniformBodyFlow<T, Exec> flow(unitFrame(box, box, box), kernels::FaceSet{}, coll, tau, 1.0, {s});
  flow.initialiseUniform(Eigen::Vector3d::Zero());
  const std::int64_t steps = std::int64_t(diffusionTimes * box * box / nu);
  stepsOut = steps;
  double sum = 0;
  std::int64_t n = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    flow.step();
    if (k >= steps * 9 / 10) {
      sum += flow.loads()[0].moment_Nm.dot(axis);
      ++n;
    }
  }
  const double stokes = 8 * kPi * nu * a * a * a * omega;  // rho = 1
  return -(sum / n) / stokes;  // the fluid resists the rotation: torque on the body is -T
}

/// Against Clift: what refinement buys, a box and a resolution the uniform grid cannot afford
/// here (20 D x 12 D x 12 D, 24 cells per D on the finest of 3 levels, 6 on level 0).
void addLargeBox(Report& r, const Options& opt, double re, double u, double ct, kernels::CollisionKind coll,
                 const std::string& tag, double clift) {
  std::int64_t updBig = 0;
  double wallBig = 0;
  const auto big = withPrecision(precisionFromName(opt.precision), [&](auto t) {
    return sphereDragRefined<decltype(t)>(re, 24, u, 20, 12, ct, coll, updBig, wallBig, 3);
  });
  r.add(tag, big.cd, clift, 0.03,
        fmt::format("3 levels, D = 24 finest / 6 level-0 cells, box 20 D x 12 D x 12 D, blockage {:.2f} %, drift {:.1e}",
                    100 * big.blockage, big.drift));
  r.lines.push_back(fmt::format("large box, 3 levels: C_D={:.4f} (Clift {:.4f}), {:.3g} cell updates (uniform at D = 24: "
                                "{:.3g}), wall {:.1f} s, {:.1f} MLUPS", big.cd, clift, double(updBig),
                                std::pow(24.0, 3) * 20 * 12 * 12 * (ct * 24 / u), wallBig, big.mlups));
  r.grid["C_D_large_box_3_levels"] = big.cd;
  r.grid["wall_large_box_s"] = wallBig;
}

}  // namespace

Report sphereDragRefined(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "sphere-drag --refined";
  const auto coll = kernels::collisionFromName(opt.collision);
  // quick (test suite): Re 20 and no uniform fine run (its cost is counted, not spent), run for
  // kQuickConvectiveTimes and checked steady (see sphereDrag)
  const double re = opt.quick ? 20 : 100, dFine = opt.quick ? 10 : 12, u = 0.05;
  const int lengthD = 10, widthD = 6;
  const double ct = opt.quick ? kQuickConvectiveTimes : 30;
  std::int64_t updRef = 0;
  double wallRef = 0;
  const auto m = withPrecision(precisionFromName(opt.precision), [&](auto t) {
    return sphereDragRefined<decltype(t)>(re, dFine, u, lengthD, widthD, ct, coll, updRef, wallRef);
  });
  const double clift = cliftDrag(re);
  const int nxF = int(std::lround(lengthD * dFine)), nyF = int(std::lround(widthD * dFine));
  const std::int64_t updFine = std::int64_t(nxF) * nyF * nyF * std::int64_t(ct * dFine / u);
  const std::string tag = fmt::format("C_D@Re{:.0f}", re);
  if (opt.quick) {
    r.add(tag, m.cd, clift, 0.10,
          fmt::format("refined: D = {:.0f} fine / {:.0f} coarse cells, blockage {:.2f} %, drift {:.1e}", dFine, dFine / 2,
                      100 * m.blockage, m.drift));
    r.addMaximum("drift", std::abs(m.drift), kQuickDriftMax, "late-average C_D change, 60-80 % vs 80-100 % of the run");
  }
  r.lines.push_back(fmt::format("refined: C_D={:.4f} (Clift {:.4f}), level 0 {}x{}x{}, {} coarse steps, {:.3g} cell updates, "
                                "wall {:.1f} s, {:.1f} MLUPS", m.cd, clift, lengthD * int(dFine / 2), widthD * int(dFine / 2),
                                widthD * int(dFine / 2), m.steps, double(updRef), wallRef, m.mlups));
  r.addMaximum("cost_ratio", double(updRef) / double(updFine), 0.5, "cell updates refined / uniform fine");
  r.grid = {{"D_fine_cells", dFine}, {"D_coarse_cells", dFine / 2}, {"length_D", lengthD}, {"width_D", widthD},
            {"collision", opt.collision}, {"precision", opt.precision}, {"refined", true},
            {"cell_updates_refined", updRef}, {"cell_updates_uniform_fine", updFine}, {"wall_refined_s", wallRef}};
  if (!opt.quick) {
    const auto t1 = std::chrono::steady_clock::now();
    const auto f = withPrecision(precisionFromName(opt.precision), [&](auto t) {
      return sphereDrag<decltype(t)>(re, dFine, u, lengthD, widthD, ct, coll);
    });
    const double wallFine = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    r.add("C_D_refined_vs_uniform_fine", m.cd, f.cd, 0.01, fmt::format("uniform fine C_D {:.4f}, drift {:.1e}", f.cd, f.drift));
    r.lines.push_back(fmt::format("uniform fine: C_D={:.4f}, grid {}x{}x{}, {} steps, wall {:.1f} s, {:.1f} MLUPS", f.cd, nxF, nyF,
                                  nyF, f.steps, wallFine, f.mlups));
    r.lines.push_back(fmt::format("wall-time ratio refined / uniform fine = {:.3f}", wallRef / wallFine));
    r.grid["wall_uniform_fine_s"] = wallFine;
    r.grid["C_D_uniform_fine"] = f.cd;
    addLargeBox(r, opt, re, u, ct, coll, tag, clift);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Report sphereDrag(const Options& opt) {
  if (opt.refined) return sphereDragRefined(opt);
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "sphere-drag";
  const auto coll = kernels::collisionFromName(opt.collision);
  const double u = 0.05;
  if (opt.quick) {  // test suite: Re 20 on a uniform D = 10 grid, 10 D x 6 D x 6 D (blockage 2.2 %)
    const double d = 10, re = 20;
    const int lengthD = 10, widthD = 6;
    const auto m = withPrecision(precisionFromName(opt.precision), [&](auto t) {
      return sphereDrag<decltype(t)>(re, d, u, lengthD, widthD, kQuickConvectiveTimes, coll);
    });
    r.add("C_D@Re20", m.cd, cliftDrag(re), 0.10,
          fmt::format("D={:.0f} cells, blockage {:.2f} %, drift {:.1e}", d, 100 * m.blockage, m.drift));
    r.addMaximum("drift", std::abs(m.drift), kQuickDriftMax, "late-average C_D change, 60-80 % vs 80-100 % of the run");
    r.lines.push_back(fmt::format("Re={:3.0f}: C_D={:.4f} (Clift {:.4f}), uniform grid {}x{}x{}, {} steps, tau={:.4f}, "
                                  "late-average drift {:.2e}, {:.1f} MLUPS",
                                  re, m.cd, cliftDrag(re), int(lengthD * d), int(widthD * d), int(widthD * d), m.steps,
                                  3 * u * d / re + 0.5, m.drift, m.mlups));
    r.grid = {{"D_cells", d}, {"length_D", lengthD}, {"width_D", widthD}, {"collision", opt.collision},
              {"precision", opt.precision}, {"uniform", true}};
  } else {
    // VALIDATION.md B.4's target: within 3 % with D >= 24 cells on the finest level and
    // blockage below 1 %. A uniform grid of that (20 D x 12 D x 12 D at D = 24: 4.0e7 cells)
    // is out of reach on a workstation, so the sphere sits on the finest of 3 nested levels
    // (D = 24 / 12 / 6 cells, the box of sphere-drag --refined, blockage 0.55 %).
    const int lengthD = 20, widthD = 12, levels = 3;
    const double dFine = 24;
    for (double re : {20.0, 50.0, 100.0, 200.0}) {
      const double ct = re <= 50 ? 25 : (re <= 100 ? 30 : 35);  // convective times D/U run
      std::int64_t upd = 0;
      double wall = 0;
      const auto m = withPrecision(precisionFromName(opt.precision), [&](auto t) {
        return sphereDragRefined<decltype(t)>(re, dFine, u, lengthD, widthD, ct, coll, upd, wall, levels);
      });
      r.add(fmt::format("C_D@Re{:.0f}", re), m.cd, cliftDrag(re), 0.03,
            fmt::format("D={:.0f} finest cells, blockage {:.2f} %, drift {:.1e}", dFine, 100 * m.blockage, m.drift));
      r.lines.push_back(fmt::format("Re={:3.0f}: C_D={:.4f} (Clift {:.4f}, {:+.2f} %), {} level-0 steps ({:.0f} D/U), "
                                    "tau finest {:.4f}, late-average drift {:.2e}, {:.3g} cell updates, {:.0f} s, {:.1f} MLUPS",
                                    re, m.cd, cliftDrag(re), 100 * (m.cd / cliftDrag(re) - 1), m.steps, ct,
                                    3 * u * dFine / re + 0.5, m.drift, double(upd), wall, m.mlups));
    }
    r.grid = {{"D_cells_finest", dFine}, {"levels", levels}, {"length_D", lengthD}, {"width_D", widthD},
              {"collision", opt.collision}, {"precision", opt.precision}, {"uniform", false}};
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

Report rotatingSphere(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "rotating-sphere";
  const auto coll = kernels::collisionFromName(opt.collision);
  const double a = opt.quick ? 6 : 10;
  const int box = opt.quick ? 40 : 64;
  std::int64_t steps = 0;
  const double ratio = withPrecision(precisionFromName(opt.precision), [&](auto t) {
    return rotatingSphereTorqueRatio<decltype(t)>(a, box, 0.004, 0.8, opt.quick ? 0.2 : 0.3, coll, steps);
  });
  r.add("torque_ratio", ratio, 1.0, 0.03, fmt::format("a={:.0f} cells, box {}^3, Re=Omega a^2/nu={:.3f}", a, box,
                                                     0.004 * a / ((0.8 - 0.5) / 3)));
  r.lines.push_back(fmt::format("measured torque / Stokes 8 pi mu a^3 Omega = {:.4f} after {} steps", ratio, steps));
  r.grid = {{"a_cells", a}, {"box", box}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
