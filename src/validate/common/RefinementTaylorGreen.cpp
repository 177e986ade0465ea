// Implements: src/validate/common/RefinementTaylorGreen.hpp.
#include "src/validate/common/RefinementTaylorGreen.hpp"
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>
#include "kernels/refinement/GridHierarchy.hpp"
#include "src/validate/common/LeastSquares.hpp"

namespace wingbeat::validate {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;
namespace kr = kernels::refinement;

struct Exact {
  double k, u0, td;
  // velocity (x, y) and gradient at coarse position (x, y), coarse time t
  void at(double x, double y, double t, double u[2], double g[4]) const {
    const double d = std::exp(-t / td);
    u[0] = -u0 * std::cos(k * x) * std::sin(k * y) * d;
    u[1] = u0 * std::sin(k * x) * std::cos(k * y) * d;
    g[0] = u0 * k * std::sin(k * x) * std::sin(k * y) * d;   // du/dx
    g[1] = -u0 * k * std::cos(k * x) * std::cos(k * y) * d;  // du/dy
    g[2] = u0 * k * std::cos(k * x) * std::cos(k * y) * d;   // dv/dx
    g[3] = -u0 * k * std::sin(k * x) * std::sin(k * y) * d;  // dv/dy
  }
};

/// The decay, the refined patch and the grid scale of a setup (coarse lattice units).
struct Problem {
  Exact ex;
  double nu;
  std::int64_t steps;
  int o[3], nc[3];  ///< patch (covered region) in coarse cells: [o, o + nc) per axis
  double h;         ///< level-0 cell in coarse cells
  int sub;          ///< level-0 steps per coarse step

  /// Coarse-cell coordinate of a level-0 cell coordinate.
  double toCoarse(double p) const { return (p + 0.5) * h - 0.5; }

  /// Distance (Chebyshev, coarse cells) from a point to the patch boundary surface.
  double bandDistance(const double x[3]) const {
    double inside = 1e30, outside = 0;
    for (int a = 0; a < 3; ++a) {
      const double e0 = o[a] - 0.5, e1 = o[a] + nc[a] - 0.5;
      inside = std::min(inside, std::min(x[a] - e0, e1 - x[a]));
      outside = std::max(outside, std::max(e0 - x[a], x[a] - e1));
    }
    return outside > 0 ? outside : std::max(inside, 0.0);
  }
};

Problem makeProblem(const RefinedTaylorGreenSetup& s) {
  using Grid = RefinedTaylorGreenSetup::Grid;
  const double pi = 3.14159265358979323846;
  const double nu = (s.tau0 - 0.5) / 3.0;
  Exact ex{2 * pi / s.n, s.u0, 0};
  ex.td = 1.0 / (2 * nu * ex.k * ex.k);
  const std::int64_t steps = s.coarseSteps > 0 ? s.coarseSteps : std::int64_t(std::llround(0.5 * ex.td));
  const bool fine = s.grid == Grid::UniformFine;
  return Problem{ex, nu, steps, {s.n / 4, s.n / 4, 2}, {s.n / 2, s.n / 2, s.nz - 4}, fine ? 0.5 : 1.0, fine ? 2 : 1};
}

/// Level 0 covers the box (twice as fine for the uniform-fine grid); the refined grid adds the
/// patch as level 1.
kr::HierarchySpec hierarchySpec(const RefinedTaylorGreenSetup& s, const Problem& pr) {
  using Grid = RefinedTaylorGreenSetup::Grid;
  kr::HierarchySpec spec;
  spec.collision = s.collision;
  spec.interface = s.interface;
  spec.linearExplosion = s.linearExplosion;
  spec.collideInnerGhosts = s.collideInnerGhosts;
  spec.tau0 = s.grid == Grid::UniformFine ? kr::tauForLevel(s.tau0, 1) : s.tau0;
  kr::LevelBox l0;
  l0.n[0] = l0.n[1] = s.n * pr.sub;
  l0.n[2] = s.nz * pr.sub;
  spec.levels.push_back(l0);
  if (s.grid == Grid::Refined) {
    kr::LevelBox l1;
    for (int a = 0; a < 3; ++a) {
      l1.origin[a] = pr.o[a];
      l1.n[a] = 2 * pr.nc[a];
    }
    spec.levels.push_back(l1);
  }
  return spec;
}

/// The exact solution at t = 0 (pressure p -> rho = 1 + 3 p; gradients in level-0 cells).
template <class T>
void initialise(kr::GridHierarchy<T, Exec>& g, const RefinedTaylorGreenSetup& s, const Problem& pr) {
  const double h = pr.h;
  g.initialise([&](const double pos[3], double& rho, double u[3], double grad[9]) {
    const double x = pr.toCoarse(pos[0]), y = pr.toCoarse(pos[1]);
    double uu[2], gg[4];
    pr.ex.at(x, y, 0.0, uu, gg);
    const double p = -(s.u0 * s.u0 / 4.0) * (std::cos(2 * pr.ex.k * x) + std::cos(2 * pr.ex.k * y));
    rho = 1.0 + 3.0 * p;
    u[0] = uu[0];
    u[1] = uu[1];
    u[2] = 0;
    grad[0] = gg[0] * h;
    grad[1] = gg[1] * h;
    grad[3] = gg[2] * h;
    grad[4] = gg[3] * h;
  });
}

/// Volume-weighted sums over the own (uncovered) cells of every level: |u|^2, and with errors
/// the squared error against the exact solution and its reference, whole domain and interface band.
struct Sums {
  double e = 0, num = 0, den = 0, numB = 0, denB = 0;
};

template <class T>
Sums composite(kr::GridHierarchy<T, Exec>& g, std::vector<kernels::MacroFields<Mem>>& macro, const Problem& pr,
               double t, bool errors) {
  const double zeroF[3] = {0, 0, 0};
  Sums r;
  for (int l = 0; l < g.levels(); ++l) {
    kernels::computeMacro<T>(g.space(), g.state(l), macro[l], zeroF);
    auto uH = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, macro[l].u);
    const auto& lb = g.levelBox(l);
    const double w = std::ldexp(1.0, -3 * l);
    const int p = g.pad(l);
    for (int z = 0; z < lb.n[2]; ++z)
      for (int y = 0; y < lb.n[1]; ++y)
        for (int x = 0; x < lb.n[0]; ++x) {
          if (g.covered(l, x, y, z)) continue;
          const int c = g.block(l).index(x + p, y + p, z + p);
          const double ux = uH(c, 0), uy = uH(c, 1), uz = uH(c, 2);
          r.e += w * (ux * ux + uy * uy + uz * uz);
          if (!errors) continue;
          double pos[3];
          g.cellCentre(l, x + p, y + p, z + p, pos);
          for (double& q : pos) q = pr.toCoarse(q);
          double ue[2], ge[4];
          pr.ex.at(pos[0], pos[1], t, ue, ge);
          const double e2 = (ux - ue[0]) * (ux - ue[0]) + (uy - ue[1]) * (uy - ue[1]) + uz * uz;
          const double d2 = ue[0] * ue[0] + ue[1] * ue[1];
          r.num += w * e2;
          r.den += w * d2;
          if (pr.bandDistance(pos) <= 2.0) {
            r.numB += w * e2;
            r.denB += w * d2;
          }
        }
  }
  return r;
}

/// ln E sampled during the march, and the wall time of the steps alone.
struct Decay {
  std::vector<double> ts, lnE;
  double wall_s = 0;
};

/// Marches pr.steps coarse steps, sampling ln E at evenly spaced steps after the first 10 %.
template <class T>
Decay march(kr::GridHierarchy<T, Exec>& g, std::vector<kernels::MacroFields<Mem>>& macro, const Problem& pr,
            const RefinedTaylorGreenSetup& s) {
  const std::int64_t steps = pr.steps;
  Decay d;
  const int nS = std::max(4, s.samples);
  std::vector<std::int64_t> at;
  for (int i = 0; i < nS; ++i) at.push_back(std::int64_t(std::llround(steps * (0.1 + 0.9 * double(i) / (nS - 1)))));
  std::size_t next = 0;
  for (std::int64_t t = 0; t <= steps; ++t) {
    while (next < at.size() && at[next] == t) {
      d.ts.push_back(double(t));
      d.lnE.push_back(std::log(composite(g, macro, pr, double(t), false).e));
      ++next;
    }
    if (t == steps) break;
    g.fence();
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < pr.sub; ++k) g.step();
    g.fence();
    d.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return d;
}

template <class T>
RefinedTaylorGreenResult run(const RefinedTaylorGreenSetup& s) {
  const Problem pr = makeProblem(s);
  kr::GridHierarchy<T, Exec> g(hierarchySpec(s, pr));
  initialise(g, s, pr);
  std::vector<kernels::MacroFields<Mem>> macro;
  for (int l = 0; l < g.levels(); ++l) macro.emplace_back(g.block(l).cells(), false);

  const double mass0 = g.totalMass();
  const Decay d = march(g, macro, pr, s);
  const Sums fin = composite(g, macro, pr, double(pr.steps), true);
  RefinedTaylorGreenResult r;
  r.nuSet = pr.nu;
  r.nuMeasured = -leastSquaresSlope(d.ts, d.lnE) / (4.0 * pr.ex.k * pr.ex.k);
  r.l2Error = std::sqrt(fin.num / fin.den);
  r.l2ErrorInterface = std::sqrt(fin.numB / fin.denB);
  r.massDrift = (g.totalMass() - mass0) / mass0;
  r.coarseSteps = pr.steps;
  for (int l = 0; l < g.levels(); ++l) {
    const auto st = g.stats(l);
    r.cellUpdates += st.updatesPerCoarseStep * pr.steps * pr.sub;
    r.bytes += st.bytes;
  }
  r.wall_s = d.wall_s;
  return r;
}

}  // namespace

RefinedTaylorGreenResult runRefinedTaylorGreen(const RefinedTaylorGreenSetup& s) {
  return withPrecision(s.precision, [&](auto t) { return run<decltype(t)>(s); });
}

}  // namespace wingbeat::validate
