// Tests: kernels/refinement/LevelScaling.hpp, RohdeInterface.hpp, LagravaInterface.hpp,
// GridHierarchy.hpp — tau rescaling keeps the physical viscosity; explosion and coalescence
// conserve mass exactly; Rohde hierarchy steps (2 and 3 levels, random non-equilibrium
// states) conserve mass and momentum to round-off; the rescaled transfers are exact for
// quadratic fields and the Hermite rescaling keeps mass and momentum; a uniform flow stays uniform across the interfaces; one level is
// bitwise the UniformLattice; hooks fire 2^(L-1) finest steps per coarse step; bad nesting
// is refused.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cmath>
#include <random>
#include "tests/kernels/NestOf.hpp"
#include <stdexcept>
#include "kernels/stream/UniformLattice.hpp"
#include "kernels/refinement/GridHierarchy.hpp"

using namespace wingbeat::kernels;
using namespace wingbeat::kernels::refinement;

namespace {

/// Identity "collision": a step is pure transport.
struct Identity {
  static constexpr const char* name = "identity";
  template <class S, class V>
  KOKKOS_INLINE_FUNCTION static void collide(V*, const CollisionParams<S>&) {}
};

HierarchySpec nestedSpec(int levels, double tau0) {
  HierarchySpec s;
  s.tau0 = tau0;
  LevelBox l0;
  l0.n[0] = 12; l0.n[1] = 10; l0.n[2] = 9;
  s.levels.push_back(l0);
  if (levels > 1) {
    LevelBox l1;
    l1.origin[0] = 2; l1.origin[1] = 3; l1.origin[2] = 2;
    l1.n[0] = 14; l1.n[1] = 8; l1.n[2] = 10;  // covers 7 x 4 x 5 coarse cells
    s.levels.push_back(l1);
  }
  if (levels > 2) {
    LevelBox l2;
    l2.origin[0] = 3; l2.origin[1] = 2; l2.origin[2] = 2;
    l2.n[0] = 6; l2.n[1] = 4; l2.n[2] = 8;
    s.levels.push_back(l2);
  }
  return s;
}

template <class T, class Exec>
void randomise(GridHierarchy<T, Exec>& g, double amp, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-amp, amp);
  for (int l = 0; l < g.levels(); ++l) {
    auto h = Kokkos::create_mirror_view(g.state(l).storage);
    Kokkos::deep_copy(h, g.state(l).storage);
    auto f = g.state(l);
    for (std::int64_t c = 0; c < f.box.cells(); ++c)
      for (int n = 0; n < 27; ++n) h(PdfField<T, typename Exec::memory_space>::guard + n * f.stride + c) += T(d(gen) * D3Q27::w(n));
    Kokkos::deep_copy(g.state(l).storage, h);
  }
}

/// Composite momentum (level-0 volume units) over own cells.
template <class T, class Exec>
void compositeMomentum(GridHierarchy<T, Exec>& g, double j[3]) {
  j[0] = j[1] = j[2] = 0;
  for (int l = 0; l < g.levels(); ++l) {
    auto f = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, g.state(l).storage);
    const auto& st = g.state(l);
    const auto& lb = g.levelBox(l);
    const int p = g.pad(l);
    const double w = std::ldexp(1.0, -3 * l);
    for (int z = 0; z < lb.n[2]; ++z)
      for (int y = 0; y < lb.n[1]; ++y)
        for (int x = 0; x < lb.n[0]; ++x) {
          if (g.covered(l, x, y, z)) continue;
          const int c = g.block(l).index(x + p, y + p, z + p);
          for (int n = 0; n < 27; ++n) {
            const double v = f(PdfField<T, typename Exec::memory_space>::guard + n * st.stride + c);
            j[0] += w * D3Q27::cx(n) * v;
            j[1] += w * D3Q27::cy(n) * v;
            j[2] += w * D3Q27::cz(n) * v;
          }
        }
  }
}

template <class T, class Exec>
void conservesMassAndMomentum(int levels, CollisionKind kind) {
  auto spec = nestedSpec(levels, 0.7);
  spec.collision = kind;
  spec.interface = InterfaceScheme::Rohde;  // the volumetric scheme's property (round-off)
  GridHierarchy<T, Exec> g(spec);
  g.initialise([](const double pos[3], double& rho, double u[3], double grad[9]) {
    rho = 1.0 + 0.01 * std::sin(0.5 * pos[0]) * std::cos(0.3 * pos[2]);
    u[0] = 0.03 * std::sin(0.4 * pos[1]);
    u[1] = 0.02 * std::cos(0.6 * pos[2] + pos[0]);
    u[2] = 0.01;
    for (int d = 0; d < 9; ++d) grad[d] = 0;
  });
  randomise(g, 1e-3, 7);  // random non-equilibrium on every level
  const double m0 = g.totalMass();
  double j0[3], j1[3];
  compositeMomentum(g, j0);
  for (int s = 0; s < 6; ++s) g.step();
  g.fence();
  const double m1 = g.totalMass();
  compositeMomentum(g, j1);
  EXPECT_LT(std::abs(m1 - m0) / m0, 1e-13) << "levels " << levels;
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j1[a], j0[a], 1e-12 * m0) << "levels " << levels << " axis " << a;
}

template <class Exec>
void explodeCoalesceExact() {
  using Mem = typename Exec::memory_space;
  Box coarse{10, 9, 8};
  const Nest nest = wingbeat::test::nestOf({3, 3, 2}, {4, 3, 3});
  const Box fine = nest.fineBlock();
  PdfField<double, Mem> c("c", coarse), cOut("cOut", coarse), f("f", fine);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> d(-1, 1);
  auto hc = Kokkos::create_mirror_view(c.storage);
  for (std::size_t i = 0; i < hc.extent(0); ++i) hc(i) = d(gen);
  Kokkos::deep_copy(c.storage, hc);
  auto hf = Kokkos::create_mirror_view(f.storage);
  for (std::size_t i = 0; i < hf.extent(0); ++i) hf(i) = d(gen);
  Kokkos::deep_copy(f.storage, hf);
  const auto gh = ghostCells(fine);
  const auto ring = ringCells(coarse, nest);
  Kokkos::View<int*, Mem> ghost("ghost", gh.size()), rg("ring", ring.size());
  auto hg = Kokkos::create_mirror_view(ghost);
  for (std::size_t i = 0; i < gh.size(); ++i) hg(i) = gh[i];
  Kokkos::deep_copy(ghost, hg);
  auto hr = Kokkos::create_mirror_view(rg);
  for (std::size_t i = 0; i < ring.size(); ++i) hr(i) = ring[i];
  Kokkos::deep_copy(rg, hr);
  EXPECT_EQ(std::int64_t(gh.size()), fine.cells() - std::int64_t(8) * nest.nc[0] * nest.nc[1] * nest.nc[2]);
  EXPECT_EQ(8 * ring.size(), gh.size());  // ghost cells are exactly the children of the ring

  Kokkos::parallel_for("test::explode", Kokkos::RangePolicy<Exec>(0, gh.size()),
                       Explode<double, Mem>{c.f, f.f, ghost, coarse, fine, nest});
  // coalescence of the exploded ring (with the identity collision) gives back the coarse
  // values of the directions taken from the fine block, so mass 8 V_f f = V_c f exactly
  Kokkos::parallel_for("test::coalesce", Kokkos::RangePolicy<Exec>(0, ring.size()),
                       CoalesceCollide<double, Identity, Mem>{c.f, cOut.f, f.f, rg, coarse, fine, nest, {}});
  Kokkos::fence();
  auto F = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, f.storage);
  auto C = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, c.storage);
  auto O = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, cOut.storage);
  const std::size_t G = PdfField<double, Mem>::guard;
  for (int r : ring) {
    const int x = r % coarse.nx, y = (r / coarse.nx) % coarse.ny, z = r / (coarse.nx * coarse.ny);
    for (int n = 0; n < 27; ++n) {
      double s = 0;
      for (int k = 0; k < 8; ++k)
        s += F(G + n * f.stride + fine.index(nest.firstChild(x, 0) + (k & 1), nest.firstChild(y, 1) + ((k >> 1) & 1),
                                             nest.firstChild(z, 2) + (k >> 2)));
      for (int k = 0; k < 8; ++k)  // explosion: 8 identical children (8 V_f f = V_c f)
        EXPECT_EQ(F(G + n * f.stride + fine.index(nest.firstChild(x, 0) + (k & 1), nest.firstChild(y, 1) + ((k >> 1) & 1),
                                                  nest.firstChild(z, 2) + (k >> 2))),
                  C(G + n * c.stride + r));
      const int xs = x - D3Q27::cx(n), ys = y - D3Q27::cy(n), zs = z - D3Q27::cz(n);
      const double expect = nest.inFootprint(xs, ys, zs) ? s / 8 : C(G + n * c.stride + coarse.index(xs, ys, zs));
      EXPECT_NEAR(O(G + n * cOut.stride + r), expect, 1e-15 * std::abs(expect));
    }
  }
}

template <class T, class Exec>
void uniformFlowStaysUniform(int levels) {
  auto spec = nestedSpec(levels, 0.6);
  GridHierarchy<T, Exec> g(spec);
  const double U[3] = {0.05, -0.03, 0.02};
  g.initialise([&](const double*, double& rho, double u[3], double grad[9]) {
    rho = 1.0;
    for (int d = 0; d < 3; ++d) u[d] = U[d];
    for (int d = 0; d < 9; ++d) grad[d] = 0;
  });
    // the second-order equilibrium is not the cumulant operator's fixed point: start from the
  // post-collision state of one cell (identical in every cell of every level), otherwise the
  // older exploded packets differ from the freshly collided fine ones during the first step
  {
    UniformLattice<T, Exec> one(Box{1, 1, 1}, FaceSet{}, spec.collision);
    auto h = Kokkos::create_mirror_view(one.state().storage);
    const std::size_t G = PdfField<T, typename Exec::memory_space>::guard;
    Kokkos::deep_copy(h, one.state().storage);
    auto st0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, g.state(0).storage);
    for (int n = 0; n < 27; ++n) h(G + n * one.state().stride) = st0(G + n * g.state(0).stride);
    Kokkos::deep_copy(one.state().storage, h);
    one.step(g.params(0));
    Kokkos::deep_copy(h, one.state().storage);
    for (int l = 0; l < g.levels(); ++l) {
      auto st = Kokkos::create_mirror_view(g.state(l).storage);
      for (std::int64_t c = 0; c < g.block(l).cells(); ++c)
        for (int n = 0; n < 27; ++n) st(G + n * g.state(l).stride + c) = h(G + n * one.state().stride);
      Kokkos::deep_copy(g.state(l).storage, st);
    }
  }
  for (int s = 0; s < 4; ++s) g.step();
  for (int l = 0; l < g.levels(); ++l) {
    MacroFields<typename Exec::memory_space> m(g.block(l).cells(), false);
    const double zero[3] = {0, 0, 0};
    computeMacro<T>(Exec{}, g.state(l), m, zero);
    auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.u);
    auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.rho);
    const int p = g.pad(l);
    const auto& lb = g.levelBox(l);
    double err = 0;
    for (int z = 0; z < lb.n[2]; ++z)
      for (int y = 0; y < lb.n[1]; ++y)
        for (int x = 0; x < lb.n[0]; ++x) {
          const int c = g.block(l).index(x + p, y + p, z + p);
          err = std::max(err, std::abs(rho(c) - 1.0));
          for (int d = 0; d < 3; ++d) err = std::max(err, std::abs(u(c, d) - U[d]));
        }
    EXPECT_LT(err, 1e-14) << "level " << l;
  }
}

template <class T, class Exec>
void oneLevelIsUniformLattice() {
  HierarchySpec spec = nestedSpec(1, 0.9);
  spec.faces.kind[2] = FaceKind::Wall;
  spec.faces.kind[3] = FaceKind::Wall;
  spec.faces.velocity[3][0] = 0.04;
  GridHierarchy<T, Exec> g(spec);
  UniformLattice<T, Exec> u(g.block(0), spec.faces, spec.collision);
  g.initialise([](const double pos[3], double& rho, double uu[3], double grad[9]) {
    rho = 1.0 + 0.001 * std::cos(pos[0]);
    uu[0] = 0.01 * std::sin(pos[1]);
    uu[1] = uu[2] = 0;
    for (int d = 0; d < 9; ++d) grad[d] = 0;
  });
  Kokkos::deep_copy(u.state().storage, g.state(0).storage);
  for (int s = 0; s < 5; ++s) {
    g.step();
    u.step(g.params(0));
  }
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, g.state(0).storage);
  auto b = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, u.state().storage);
  for (std::size_t i = 0; i < a.extent(0); ++i) ASSERT_EQ(a(i), b(i)) << i;
}

template <class Exec>
void hookCounts(int levels) {
  auto spec = nestedSpec(levels, 0.8);
  GridHierarchy<double, Exec> g(spec);
  g.initialise([](const double*, double& rho, double u[3], double grad[9]) {
    rho = 1;
    for (int d = 0; d < 3; ++d) u[d] = 0;
    for (int d = 0; d < 9; ++d) grad[d] = 0;
  });
  std::int64_t fine = 0, coarse = 0, lastFine = 0;
  g.afterFinestStep = [&](std::int64_t k) { ++fine; lastFine = k; };
  g.afterCoarseStep = [&](std::int64_t k) {
    ++coarse;
    EXPECT_EQ(lastFine, k << (levels - 1));  // all levels at the same time
  };
  for (int s = 0; s < 3; ++s) g.step();
  EXPECT_EQ(coarse, 3);
  EXPECT_EQ(fine, 3 * (std::int64_t(1) << (levels - 1)));
  EXPECT_EQ(g.finestSteps(), fine);
  // work per coarse step: 2^l block cells (plus re-collided cells) on level l; rescaled, l > 0:
  // less the rows of the ghost ring
  for (int l = 0; l < levels; ++l) {
    const auto st = g.stats(l);
    const Box& b = g.block(l);
    const int skip = l > 0 && spec.interface != InterfaceScheme::Rohde ? 2 * Nest::ghost : 0;
    EXPECT_GE(st.updatesPerCoarseStep, (std::int64_t(1) << l) * b.nx * (b.ny - skip) * (b.nz - skip));
    EXPECT_GE(st.bytes, 2 * 27 * std::int64_t(sizeof(double)) * st.blockCells);
    EXPECT_NEAR(st.tau, tauForLevel(0.8, l), 1e-15);
  }
}

/// Moments (drho, j, Pi^neq) of a deviation population set, as in scaleHermiteNonEquilibrium.
void momentsOf(const double f[27], double& drho, double j[3], double neq[9]) {
  drho = 0;
  double P[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  j[0] = j[1] = j[2] = 0;
  for (int n = 0; n < 27; ++n) {
    const int c[3] = {D3Q27::cx(n), D3Q27::cy(n), D3Q27::cz(n)};
    drho += f[n];
    for (int a = 0; a < 3; ++a) {
      j[a] += c[a] * f[n];
      for (int b = 0; b < 3; ++b) P[3 * a + b] += c[a] * c[b] * f[n];
    }
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) neq[3 * a + b] = P[3 * a + b] - (a == b ? drho / 3 : 0.0) - j[a] * j[b] / (1 + drho);
}

/// A quadratic polynomial per direction n of the coarse position (coarse cell units).
struct Quadratic {
  double a[27], b[27][3], c[27][6];
  explicit Quadratic(unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> d(-1e-3, 1e-3);
    for (int n = 0; n < 27; ++n) {
      a[n] = d(gen);
      for (double& v : b[n]) v = d(gen);
      for (double& v : c[n]) v = 0.1 * d(gen);
    }
  }
  double operator()(int n, double x, double y, double z) const {
    return a[n] + b[n][0] * x + b[n][1] * y + b[n][2] * z + c[n][0] * x * x + c[n][1] * y * y + c[n][2] * z * z +
           c[n][3] * x * y + c[n][4] * x * z + c[n][5] * y * z;
  }
};

}  // namespace

// The Hermite rescaling (LagravaInterface.hpp) changes only Pi^neq, by the factor asked.
TEST(RefinementKernels, HermiteRescalingKeepsMassMomentumAndScalesStress) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> d(-1e-2, 1e-2);
  double f[27], g[27];
  for (int n = 0; n < 27; ++n) f[n] = g[n] = D3Q27::w(n) * d(gen);
  const double s = 0.37;
  scaleHermiteNonEquilibrium(g, s);
  double r0, r1, j0[3], j1[3], n0[9], n1[9];
  momentsOf(f, r0, j0, n0);
  momentsOf(g, r1, j1, n1);
  EXPECT_NEAR(r1, r0, 1e-16);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(j1[a], j0[a], 1e-16);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(n1[k], s * n0[k], 1e-15) << k;
  EXPECT_NEAR(neqScaleCoarseToFine(0.55, tauForLevel(0.55, 1)), 0.4 / 0.9, 1e-15);
}

// Quadratic explosion (time blend included) and point-value restriction reproduce any
// quadratic field exactly: the transfers are third order in space.
TEST(RefinementKernels, RescaledTransfersAreExactForQuadraticFields) {
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  const Box coarse{11, 10, 9};
  const Nest nest = wingbeat::test::nestOf({3, 3, 3}, {4, 3, 2});
  const Box fine = nest.fineBlock();
  const Quadratic q(5);
  PdfField<double, Mem> now("now", coarse), next("next", coarse), mean("mean", coarse), f("f", fine);
  auto hn = Kokkos::create_mirror_view(now.storage);
  auto hx = Kokkos::create_mirror_view(next.storage);
  auto hf = Kokkos::create_mirror_view(f.storage);
  using Field = PdfField<double, Mem>;
  for (int z = 0; z < coarse.nz; ++z)
    for (int y = 0; y < coarse.ny; ++y)
      for (int x = 0; x < coarse.nx; ++x)
        for (int n = 0; n < 27; ++n) {
          hn(Field::guard + n * now.stride + coarse.index(x, y, z)) = q(n, x, y, z);
          hx(Field::guard + n * next.stride + coarse.index(x, y, z)) = 3 * q(n, x, y, z);
        }
  const auto pos = [&](int b, int axis) { return nest.lo[axis] - 1.25 + 0.5 * b; };  // fine centre, coarse units
  for (int z = 0; z < fine.nz; ++z)
    for (int y = 0; y < fine.ny; ++y)
      for (int x = 0; x < fine.nx; ++x)
        for (int n = 0; n < 27; ++n) hf(Field::guard + n * f.stride + fine.index(x, y, z)) = q(n, pos(x, 0), pos(y, 1), pos(z, 2));
  Kokkos::deep_copy(now.storage, hn);
  Kokkos::deep_copy(next.storage, hx);
  Kokkos::deep_copy(f.storage, hf);
  const auto gh = ghostCells(fine);
  Kokkos::View<int*, Mem> ghost("ghost", gh.size());
  auto hg = Kokkos::create_mirror_view(ghost);
  for (std::size_t i = 0; i < gh.size(); ++i) hg(i) = gh[i];
  Kokkos::deep_copy(ghost, hg);
  // explode at t + 1/2 (blend of q and 3 q = 2 q), no rescaling
  PdfField<double, Mem> out("out", fine);
  const auto rp = ringCells(coarse, nest);
  ASSERT_EQ(8 * rp.size(), gh.size());  // every ghost cell is a child of one ring parent
  using Rescaled = ExplodeRescaled<double, Mem>;
  const auto runs = wingbeat::kernels::toDevice<Mem>("runs", ringRuns(coarse, nest, interfaceLanes<Mem>));
  Kokkos::parallel_for("test::explodeRescaled", Kokkos::RangePolicy<Exec>(0, Rescaled::items(runs)),
                       Rescaled{now.f, next.f, out.f, runs, coarse, fine, nest, 0.5, 1.0});
  // restrict: plain means into `mean`, point values into `now` (covered cells)
  const auto covered = Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>(
      {nest.lo[0], nest.lo[1], nest.lo[2]}, {nest.lo[0] + nest.nc[0], nest.lo[1] + nest.nc[1], nest.lo[2] + nest.nc[2]});
  PdfField<double, Mem> point("point", coarse);
  Kokkos::deep_copy(point.storage, now.storage);
  Kokkos::parallel_for("test::restrict", covered, Restrict<double, Mem>{f.f, mean.f, coarse, fine, nest, 1.0});
  Kokkos::parallel_for("test::restrictPoint", covered, RestrictPoint<double, Mem>{mean.f, point.f, coarse, nest});
  Kokkos::fence();
  auto ho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, out.storage);
  auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, point.storage);
  auto hm = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, mean.storage);
  double errG = 0, errP = 0, errM = 0;
  for (int g : gh) {
    const int x = g % fine.nx, y = (g / fine.nx) % fine.ny, z = g / (fine.nx * fine.ny);
    for (int n = 0; n < 27; ++n)
      errG = std::max(errG, std::abs(ho(Field::guard + n * out.stride + g) - 2 * q(n, pos(x, 0), pos(y, 1), pos(z, 2))));
  }
  for (int z = nest.lo[2]; z < nest.lo[2] + nest.nc[2]; ++z)
    for (int y = nest.lo[1]; y < nest.lo[1] + nest.nc[1]; ++y)
      for (int x = nest.lo[0]; x < nest.lo[0] + nest.nc[0]; ++x) {
        for (int n = 0; n < 27; ++n) {
          const int c = coarse.index(x, y, z);
          errP = std::max(errP, std::abs(hp(Field::guard + n * point.stride + c) - q(n, x, y, z)));
          errM = std::max(errM, std::abs(hm(Field::guard + n * mean.stride + c) - q(n, x, y, z)));
        }
      }
  EXPECT_LT(errG, 1e-15);
  EXPECT_LT(errP, 1e-15);  // also next to the ring (uncovered neighbours are point values)
  EXPECT_GT(errM, 1e-6);   // the plain mean is only second order (lap q / 32 off)
}

TEST(RefinementKernels, RescaledInterfaceRefusesTauNearOne) {
  auto spec = nestedSpec(2, 0.75);  // tau_1 = 1: a rate-1 fine step erases f^neq
  EXPECT_THROW((GridHierarchy<double, Kokkos::DefaultExecutionSpace>(spec)), std::invalid_argument);
  spec.interface = InterfaceScheme::Rohde;
  EXPECT_NO_THROW((GridHierarchy<double, Kokkos::DefaultExecutionSpace>(spec)));
}

TEST(RefinementKernels, TauRescalingKeepsPhysicalViscosity) {
  for (double tau0 : {0.5001, 0.51, 0.8, 1.3}) {
    EXPECT_NEAR(tauForLevel(tau0, 0), tau0, 1e-15);
    for (int l = 1; l < 6; ++l) {
      EXPECT_NEAR(tauForLevel(tau0, l) - 0.5, 2 * (tauForLevel(tau0, l - 1) - 0.5), 1e-12);
      // nu_phys = nu_lu dx^2 / dt with dx = 2^-l, dt = 2^-l: the same on every level
      EXPECT_NEAR(nuForLevel(tau0, l) * std::ldexp(1.0, -l), nuForLevel(tau0, 0), 1e-14);
      EXPECT_NEAR(omegaForLevel(1 / tau0, l), 1 / tauForLevel(tau0, l), 1e-15);
    }
  }
  EXPECT_DOUBLE_EQ(forceForLevel(0.8, 2), 0.2);
}

TEST(RefinementKernels, ExplodeCoalesceConserveMassExactly) { explodeCoalesceExact<Kokkos::DefaultExecutionSpace>(); }

TEST(RefinementKernels, TwoLevelsConserveMassAndMomentum) {
  conservesMassAndMomentum<double, Kokkos::DefaultExecutionSpace>(2, CollisionKind::Cumulant);
  conservesMassAndMomentum<double, Kokkos::DefaultExecutionSpace>(2, CollisionKind::Bgk);
}

TEST(RefinementKernels, ThreeLevelsConserveMassAndMomentum) {
  conservesMassAndMomentum<double, Kokkos::DefaultExecutionSpace>(3, CollisionKind::Cumulant);
}

TEST(RefinementKernels, UniformFlowStaysUniform) {
  for (int levels = 1; levels <= 3; ++levels) uniformFlowStaysUniform<double, Kokkos::DefaultExecutionSpace>(levels);
}

TEST(RefinementKernels, OneLevelIsUniformLattice) {
  oneLevelIsUniformLattice<double, Kokkos::DefaultExecutionSpace>();
  oneLevelIsUniformLattice<float, Kokkos::DefaultExecutionSpace>();
}

TEST(RefinementKernels, HookCountsPerCoarseStep) {
  for (int levels = 1; levels <= 3; ++levels) hookCounts<Kokkos::DefaultExecutionSpace>(levels);
}

TEST(RefinementKernels, RefusesBadNesting) {
  auto spec = nestedSpec(2, 0.8);
  spec.levels[1].origin[0] = 1;  // gap of 1 parent cell: too close
  EXPECT_THROW((GridHierarchy<double, Kokkos::DefaultExecutionSpace>(spec)), std::invalid_argument);
  spec = nestedSpec(2, 0.8);
  spec.levels[1].n[1] = 7;  // odd
  EXPECT_THROW((GridHierarchy<double, Kokkos::DefaultExecutionSpace>(spec)), std::invalid_argument);
  spec = nestedSpec(1, 0.8);
  for (int l = 1; l < 7; ++l) spec.levels.push_back(spec.levels[0]);
  EXPECT_THROW((GridHierarchy<double, Kokkos::DefaultExecutionSpace>(spec)), std::invalid_argument);
}


// stepFinest: exactly one finest step per call (its hook once, on the finest state), the
// level-0 hook after every 2^(L-1)-th call, and the same state as step() (same schedule).
TEST(RefinementKernels, StepFinestIsOneFinestStepOfTheRecursiveOrder) {
  using E = Kokkos::DefaultExecutionSpace;
  for (int levels = 1; levels <= 3; ++levels) {
    auto spec = nestedSpec(levels, 0.7);
    GridHierarchy<double, E> a(spec), b(spec);
    auto init = [](const double* p, double& rho, double u[3], double grad[9]) {
      rho = 1 + 1e-3 * std::sin(0.7 * p[0] + 0.3 * p[1]);
      u[0] = 0.01 * std::cos(0.5 * p[2]);
      u[1] = 0.02 * std::sin(0.4 * p[0]);
      u[2] = 0;
      for (int d = 0; d < 9; ++d) grad[d] = 0;
    };
    a.initialise(init);
    b.initialise(init);
    std::int64_t coarse = 0;
    b.afterCoarseStep = [&](std::int64_t) { ++coarse; };
    const int per = 1 << (levels - 1);
    for (int k = 1; k <= 2 * per; ++k) {
      int calls = 0;
      b.stepFinest([&](GridHierarchy<double, E>::field_type& f) {
        ++calls;
        EXPECT_EQ(f.box.cells(), b.block(b.finest()).cells());
      });
      EXPECT_EQ(calls, 1);
      EXPECT_EQ(b.finestSteps(), k);
      EXPECT_EQ(coarse, k / per);
    }
    a.step();
    a.step();
    a.fence();
    b.fence();
    for (int l = 0; l < levels; ++l) {
      auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, a.state(l).storage);
      auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, b.state(l).storage);
      for (std::size_t i = 0; i < ha.extent(0); ++i) ASSERT_EQ(ha(i), hb(i)) << "level " << l << " entry " << i;
    }
  }
}
