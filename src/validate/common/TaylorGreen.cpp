// Implements: src/validate/common/TaylorGreen.hpp.
#include "src/validate/common/TaylorGreen.hpp"
#include <algorithm>
#include <Kokkos_Core.hpp>
#include <chrono>
#include <cmath>
#include <vector>
#include "kernels/stream/UniformLattice.hpp"
#include "src/validate/common/LeastSquares.hpp"

namespace wingbeat {
namespace {

using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;

struct Mode {
  double ka, kb, amp, td;
  int axA, axB;
};

// exact velocity (in-plane components) and its gradient at lattice point (a, b), time t
void exact(const Mode& m, double a, double b, double t, double u[2], double g[2][2]) {
  const double dec = std::exp(-t / m.td);
  const double sa = std::sqrt(m.kb / m.ka), sb = std::sqrt(m.ka / m.kb);
  u[0] = -m.amp * sa * std::cos(m.ka * a) * std::sin(m.kb * b) * dec;
  u[1] = m.amp * sb * std::sin(m.ka * a) * std::cos(m.kb * b) * dec;
  g[0][0] = m.amp * sa * m.ka * std::sin(m.ka * a) * std::sin(m.kb * b) * dec;
  g[0][1] = -m.amp * sa * m.kb * std::cos(m.ka * a) * std::cos(m.kb * b) * dec;
  g[1][0] = m.amp * sb * m.ka * std::cos(m.ka * a) * std::cos(m.kb * b) * dec;
  g[1][1] = -m.amp * sb * m.kb * std::sin(m.ka * a) * std::sin(m.kb * b) * dec;
}

/// The periodic box, the mode and the number of steps of a setup (lattice units).
struct Problem {
  kernels::Box box;
  Mode m;
  double nu;
  std::int64_t steps;
};

Problem makeProblem(const TaylorGreenSetup& s) {
  Problem pr;
  int dims[3];
  const int axA = (s.normalAxis + 1) % 3, axB = (s.normalAxis + 2) % 3;
  dims[s.normalAxis] = s.thickness;
  dims[axA] = s.n;
  dims[axB] = s.n;
  pr.box.nx = dims[0];
  pr.box.ny = dims[1];
  pr.box.nz = dims[2];
  pr.nu = (s.tau - 0.5) / 3.0;
  const double pi = 3.14159265358979323846;
  pr.m = Mode{2 * pi * s.modeA / s.n, 2 * pi * s.modeB / s.n, s.u0, 0, axA, axB};
  pr.m.td = 1.0 / (pr.nu * (pr.m.ka * pr.m.ka + pr.m.kb * pr.m.kb));
  pr.steps = s.steps > 0 ? std::int64_t(std::llround(s.steps)) : std::int64_t(std::llround(0.5 * pr.m.td));
  return pr;
}

/// rho, u and grad u of the exact solution at t = 0 (pressure p -> rho = 1 + 3 p) into `macro`.
void setInitialMacro(const Problem& pr, const TaylorGreenSetup& s, kernels::MacroFields<Mem>& macro) {
  const auto& box = pr.box;
  const auto& m = pr.m;
  const int axA = m.axA, axB = m.axB;
  auto rhoH = Kokkos::create_mirror_view(macro.rho);
  auto uH = Kokkos::create_mirror_view(macro.u);
  auto gH = Kokkos::create_mirror_view(macro.gradU);
  for (int z = 0; z < box.nz; ++z)
    for (int y = 0; y < box.ny; ++y)
      for (int x = 0; x < box.nx; ++x) {
        const int c = box.index(x, y, z);
        const int xyz[3] = {x, y, z};
        double u[2], g[2][2];
        exact(m, xyz[axA], xyz[axB], 0.0, u, g);
        const double p = -(s.u0 * s.u0 / 4.0) * ((m.kb / m.ka) * std::cos(2 * m.ka * xyz[axA]) +
                                                  (m.ka / m.kb) * std::cos(2 * m.kb * xyz[axB]));
        rhoH(c) = 1.0 + 3.0 * p;
        for (int d = 0; d < 3; ++d) uH(c, d) = 0.0;
        for (int d = 0; d < 9; ++d) gH(c, d) = 0.0;
        uH(c, axA) = u[0];
        uH(c, axB) = u[1];
        gH(c, 3 * axA + axA) = g[0][0];
        gH(c, 3 * axA + axB) = g[0][1];
        gH(c, 3 * axB + axA) = g[1][0];
        gH(c, 3 * axB + axB) = g[1][1];
      }
  Kokkos::deep_copy(macro.rho, rhoH);
  Kokkos::deep_copy(macro.u, uH);
  Kokkos::deep_copy(macro.gradU, gH);
}

/// Sum of |u|^2 over the box (twice the kinetic energy per unit density, lattice units).
template <class T>
double energy(kernels::UniformLattice<T, Exec>& lat, kernels::MacroFields<Mem>& macro, std::int64_t cells) {
  const double zeroF[3] = {0, 0, 0};
  kernels::computeMacro<T>(lat.space(), lat.state(), macro, zeroF);
  double e = 0;
  auto u = macro.u;
  Kokkos::parallel_reduce(
      "wingbeat::TaylorGreenEnergy", Kokkos::RangePolicy<Exec>(0, cells),
      KOKKOS_LAMBDA(int c, double& acc) { acc += u(c, 0) * u(c, 0) + u(c, 1) * u(c, 1) + u(c, 2) * u(c, 2); }, e);
  return e;
}

/// ln E sampled during the march, and the wall time of the steps alone.
struct Decay {
  std::vector<double> ts, lnE;
  double wall_s = 0;
};

/// Marches `steps` steps, sampling ln E at evenly spaced steps after the first 10 % (initial
/// layer excluded).
template <class T>
Decay march(kernels::UniformLattice<T, Exec>& lat, kernels::MacroFields<Mem>& macro, const Problem& pr,
            const TaylorGreenSetup& s) {
  kernels::CollisionParams<T> p;
  p.omega = T(1.0 / s.tau);
  p.omegaBulk = T(1);
  const std::int64_t steps = pr.steps;
  Decay d;
  const int nSamples = std::max(4, s.samples);
  std::vector<std::int64_t> sampleAt;
  for (int i = 0; i < nSamples; ++i)
    sampleAt.push_back(std::int64_t(std::llround(steps * (0.1 + 0.9 * double(i) / (nSamples - 1)))));
  std::size_t next = 0;
  for (std::int64_t t = 0; t <= steps; ++t) {
    while (next < sampleAt.size() && sampleAt[next] == t) {
      d.ts.push_back(double(t));
      d.lnE.push_back(std::log(energy(lat, macro, pr.box.cells())));
      ++next;
    }
    if (t == steps) break;
    lat.fence();
    const auto t0 = std::chrono::steady_clock::now();
    lat.step(p);
    lat.fence();
    d.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return d;
}

/// Relative L2 velocity error at the final time against the exact solution (decay with the set
/// viscosity); the normal component counts as error.
template <class T>
double finalL2Error(kernels::UniformLattice<T, Exec>& lat, kernels::MacroFields<Mem>& macro, const Problem& pr,
                    const TaylorGreenSetup& s) {
  const double zeroF[3] = {0, 0, 0};
  const auto& box = pr.box;
  const int axA = pr.m.axA, axB = pr.m.axB;
  kernels::computeMacro<T>(lat.space(), lat.state(), macro, zeroF);
  auto uH = Kokkos::create_mirror_view(macro.u);
  Kokkos::deep_copy(uH, macro.u);
  double num = 0, den = 0;
  for (int z = 0; z < box.nz; ++z)
    for (int y = 0; y < box.ny; ++y)
      for (int x = 0; x < box.nx; ++x) {
        const int c = box.index(x, y, z);
        const int xyz[3] = {x, y, z};
        double u[2], g[2][2];
        exact(pr.m, xyz[axA], xyz[axB], double(pr.steps), u, g);
        const double ea = uH(c, axA) - u[0], eb = uH(c, axB) - u[1], en = uH(c, s.normalAxis);
        num += ea * ea + eb * eb + en * en;
        den += u[0] * u[0] + u[1] * u[1];
      }
  return std::sqrt(num / den);
}

template <class T>
TaylorGreenResult run(const TaylorGreenSetup& s) {
  const Problem pr = makeProblem(s);
  const auto& box = pr.box;
  kernels::UniformLattice<T, Exec> lat(box, kernels::FaceSet{}, s.collision);
  kernels::MacroFields<Mem> macro(box.cells(), true);
  setInitialMacro(pr, s, macro);
  kernels::initFromMacro<T>(lat.space(), lat.state(), macro, s.tau);
  const double mass0 = kernels::totals<T>(lat.space(), lat.state()).drho + double(box.cells());

  const Decay d = march(lat, macro, pr, s);
  // least-squares slope of ln E(t) = c - 2 nu k^2 t
  const double slope = leastSquaresSlope(d.ts, d.lnE);

  TaylorGreenResult r;
  r.nuSet = pr.nu;
  r.nuMeasured = -slope / (2.0 * (pr.m.ka * pr.m.ka + pr.m.kb * pr.m.kb));
  r.l2Error = finalL2Error(lat, macro, pr, s);
  const double mass1 = kernels::totals<T>(lat.space(), lat.state()).drho + double(box.cells());
  r.massDrift = (mass1 - mass0) / mass0;
  r.steps = pr.steps;
  r.cells = box.cells();
  r.wall_s = d.wall_s;
  r.mlups = d.wall_s > 0 ? double(box.cells()) * double(pr.steps) / d.wall_s / 1e6 : 0;
  return r;
}

}  // namespace

TaylorGreenResult runTaylorGreen(const TaylorGreenSetup& s) {
  return withPrecision(s.precision, [&](auto t) { return run<decltype(t)>(s); });
}

}  // namespace wingbeat
