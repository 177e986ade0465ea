// Implements: the non-equilibrium-rescaled coarse-fine interface of static nested grids
// (factor 2 in space and time), cell-centred form of Dupuis & Chopard (2003), "Theory and
// applications of an alternative lattice Boltzmann grid refinement algorithm", Phys. Rev. E
// 67:066707, with the rescaling applied to the regularised (second-order Hermite)
// non-equilibrium as in Lagrava, Malaspinas, Latt & Chopard (2012), J. Comput. Phys. 231:4808.
//
// Why rescale: a post-collision population is f* = f^eq + f*^neq with, to first order
// (Chapman-Enskog), f*^neq = -(tau - 1) dt (d_t + c . grad) f^eq in each level's own units.
// With dt_c = 2 dt_f (acoustic scaling, tau_f - 1/2 = 2 (tau_c - 1/2)) the same physical state
// has f*^neq_f / f*^neq_c = (tau_f - 1) / (2 (tau_c - 1)) =: s_cf. Handing populations across
// unchanged (Rohde et al. 2006, RohdeInterface.hpp) gives every crossing packet an error of
// order dt D f^eq, which is what spoils a smooth field at the interface.
//
// Layout as in RohdeInterface.hpp (fine ghost ring of 2 fine cells = coarse ring R, covered
// coarse cells under the fine active region F). Order of one coarse step t -> t+1 (coarse first):
//  1. Restrict: every covered coarse cell gets the mean of its 8 children (fine post-collision
//     state at t) with the Hermite non-equilibrium scaled by 1 / s_cf (Restrict), then the
//     point-value correction mean - (1/32) lap f (RestrictPoint; third order: the mean of
//     children at +-1/4 is the centre value plus (1/32) lap f), so the coarse ring cells
//     stream from a coarse-consistent state.
//  2. Coarse step t -> t+1 over the whole coarse block (ring cells are ordinary cells).
//  3. Two fine steps; before each, every fine ghost cell is rebuilt from the coarse post-
//     collision states at t (first sub-step) or (f(t) + f(t+1)) / 2 (second sub-step: linear
//     interpolation in time, second order), in space by the quadratic Taylor profile about
//     the parent (central first and second differences incl. the mixed ones, third order),
//     then the Hermite non-equilibrium scaled by s_cf (ExplodeRescaled).
// Both spatial operators must be of the same (point-value) kind and applied to coarse-
// consistent data: pairing a linear explosion or a plain-mean restriction with the other kind
// raises the refined Taylor-Green error several-fold (`validate refinement-taylor-green`).
// The rescaling keeps each cell's mass and momentum (the Hermite term has neither), but the
// packets that cross the interface are not the ones that left, so global mass is conserved
// only to the truncation error of the interpolation (measured in `validate
// refinement-taylor-green`), not to round-off as with Rohde's volumetric scheme. s_cf is
// singular where tau_c = 1 (a coarse BGK/cumulant step with omega = 1 erases f^neq) and zero
// where tau_f = 1: GridHierarchy refuses levels with |tau - 1| < 0.02 on either side.
// Units: lattice. Test: tests/kernels/test_RefinementKernels.cpp, tests/kernels/test_InterfaceLanes.cpp,
// tests/validation/test_RefinementTaylorGreen.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <type_traits>
#include <vector>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/lattice/SimdPack.hpp"
#include "kernels/lattice/Unroll.hpp"
#include "kernels/refinement/HermiteLanes.hpp"
#include "kernels/refinement/QuadraticChildren.hpp"
#include "kernels/refinement/RohdeInterface.hpp"

namespace wingbeat::kernels::refinement {

/// Factor f*^neq_fine / f*^neq_coarse for one coarse/fine pair (header).
inline double neqScaleCoarseToFine(double tauCoarse, double tauFine) {
  return (tauFine - 1.0) / (2.0 * (tauCoarse - 1.0));
}

/// f~ <- f~ + (scale - 1) f^(1), f^(1)_n = w_n 9/2 (c_n c_n - I/3) : Pi^neq, the regularised
/// non-equilibrium of the deviation populations f~ = f - w (Latt & Chopard 2006):
/// Pi^neq = sum f~ c c - drho/3 I - j j / rho. Mass and momentum unchanged.
template <class T>
KOKKOS_INLINE_FUNCTION void scaleHermiteNonEquilibrium(T f[27], T scale) {
  T drho = 0, j[3] = {0, 0, 0}, P[6] = {0, 0, 0, 0, 0, 0};  // xx yy zz xy xz yz
  WINGBEAT_UNROLL
  for (int n = 0; n < 27; ++n) {
    const T cx = T(D3Q27::cx(n)), cy = T(D3Q27::cy(n)), cz = T(D3Q27::cz(n)), v = f[n];
    drho += v;
    j[0] += v * cx;
    j[1] += v * cy;
    j[2] += v * cz;
    P[0] += v * cx * cx;
    P[1] += v * cy * cy;
    P[2] += v * cz * cz;
    P[3] += v * cx * cy;
    P[4] += v * cx * cz;
    P[5] += v * cy * cz;
  }
  const T rinv = T(1) / (T(1) + drho), third = T(1) / T(3);
  T N[6];  // Pi^neq
  N[0] = P[0] - drho * third - j[0] * j[0] * rinv;
  N[1] = P[1] - drho * third - j[1] * j[1] * rinv;
  N[2] = P[2] - drho * third - j[2] * j[2] * rinv;
  N[3] = P[3] - j[0] * j[1] * rinv;
  N[4] = P[4] - j[0] * j[2] * rinv;
  N[5] = P[5] - j[1] * j[2] * rinv;
  const T k = T(4.5) * (scale - T(1));
  const T tr = (N[0] + N[1] + N[2]) * third;
  WINGBEAT_UNROLL
  for (int n = 0; n < 27; ++n) {
    const T cx = T(D3Q27::cx(n)), cy = T(D3Q27::cy(n)), cz = T(D3Q27::cz(n));
    const T q = cx * cx * N[0] + cy * cy * N[1] + cz * cz * N[2] + T(2) * (cx * cy * N[3] + cx * cz * N[4] + cy * cz * N[5]) - tr;
    f[n] += k * T(D3Q27::w(n)) * q;
  }
}

/// Cells per work item of ExplodeRescaled and RestrictLanes: on CPUs up to 16 consecutive ones
/// with AVX-512 (one 512-bit register of floats per direction and stencil point), else 8 (one
/// 256-bit register); on GPUs one per thread.
template <class MemSpace>
inline constexpr int interfaceLanes = std::is_same_v<MemSpace, Kokkos::HostSpace> ? (kSimdBytes >= 64 ? 16 : 8) : 1;

/// Step 1, first pass (and Rohde's output): covered coarse cell = mean of its 8 children,
/// Hermite non-equilibrium scaled by `scale` (1 / s_cf: coarse-consistent; 1: plain mean).
template <class T, class MemSpace>
struct Restrict {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type fine, coarse;
  Box coarseBox, fineBox;
  Nest nest;
  T scale = 1;
  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int z) const {
    const int bx = nest.firstChild(x, 0), by = nest.firstChild(y, 1), bz = nest.firstChild(z, 2);
    const int c = coarseBox.index(x, y, z);
    T f[27];
    for (int n = 0; n < 27; ++n) {
      T s = T(0);
      for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) s += fine(fineBox.index(bx + dx, by + dy, bz + dz), n);
      f[n] = T(0.125) * s;
    }
    if (scale != T(1)) scaleHermiteNonEquilibrium(f, scale);
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) coarse(c, n) = f[n];
  }
};

/// Work item (chunk, y, z) of the restriction's lane kernels: up to W consecutive covered
/// cells x0 ... x0 + count - 1 of the x-row (y, z).
template <int W>
struct CoveredRowChunk {
  int x0, count;
  KOKKOS_INLINE_FUNCTION CoveredRowChunk(const Nest& nest, int chunk)
      : x0(nest.lo[0] + W * chunk), count(nest.lo[0] + nest.nc[0] - x0 < W ? nest.lo[0] + nest.nc[0] - x0 : W) {}
  /// Work items along x: ceil(nc[0] / W).
  static int chunks(const Nest& nest) { return (nest.nc[0] + W - 1) / W; }
};

/// Step 1, first pass of the rescaled scheme: Restrict on up to W consecutive covered cells of
/// one x-row per work item (operator()(chunk, y, z)), lane l = cell lo[0] + W chunk + l, W =
/// interfaceLanes (16 or 8 on CPUs, 1 on GPUs). Per direction the 8 children of all lanes are 4 fine
/// row pieces of 2 W cells, summed in pairs (pairSums: vector loads and a de-interleave); the
/// Hermite rescaling then runs over the W lanes (scaleHermiteNonEquilibriumLanes). Lanes past
/// the row's end read the fine cells that follow (inside the fine block) and are not written.
/// Equal to Restrict to round-off (test: tests/kernels/test_InterfaceLanes.cpp).
template <class T, class MemSpace>
struct RestrictLanes {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  static constexpr int W = interfaceLanes<MemSpace>;
  using V = typename Lanes<T, W>::type;
  view_type fine, coarse;
  Box coarseBox, fineBox;
  Nest nest;
  T scale = 1;
  static int chunks(const Nest& nest) { return CoveredRowChunk<W>::chunks(nest); }
  KOKKOS_INLINE_FUNCTION void operator()(int chunk, int y, int z) const {
    const auto [x0, count] = CoveredRowChunk<W>(nest, chunk);
    const int by = nest.firstChild(y, 1), bz = nest.firstChild(z, 2);
    const int child = fineBox.index(nest.firstChild(x0, 0), by, bz);
    const int sy = fineBox.nx, sz = fineBox.nx * fineBox.ny;
    T f[27][W];
    for (int n = 0; n < 27; ++n) {
      const T* p = &fine(child, n);
      const V s = pairSums<T, W>(p) + pairSums<T, W>(p + sy) + pairSums<T, W>(p + sz) + pairSums<T, W>(p + sy + sz);
      lanesStore<T, W>(f[n], T(0.125) * s);
    }
    if (scale != T(1)) scaleHermiteNonEquilibriumLanes<T, W>(f, scale);
    const int c0 = coarseBox.index(x0, y, z);
    for (int n = 0; n < 27; ++n) {
      if (count == W) {
        lanesStore<T, W>(&coarse(c0, n), lanesLoad<T, W>(f[n]));  // one vector move
        continue;
      }
      for (int l = 0; l < count; ++l) coarse(c0 + l, n) = f[n][l];
    }
  }
};

/// Step 1, second pass: covered coarse cell X as a point value, f(X) = mean(X) - (1/32)
/// sum_a (f(X+e_a) - 2 mean(X) + f(X-e_a)) (the mean of 8 children at +-1/4 is the centre
/// value plus (1/32) lap f, third-order correction), neighbours from `mean` (first pass,
/// already coarse-consistent) where covered and from `coarse` (state at the same time)
/// elsewhere, where the stencil sees (1 - k/32) lap f for k uncovered neighbours: exact for
/// quadratic fields (test: RescaledTransfersAreExactForQuadraticFields). Next to the ring
/// this matters: without the 1/(1 - k/32) the refined Taylor-Green error is 3x larger (a
/// bias of k/1024 lap f that accumulates). Writes the covered cells of `coarse`.
template <class T, class MemSpace>
struct RestrictPoint {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type mean, coarse;
  Box coarseBox;
  Nest nest;
  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int z) const {
    const int c = coarseBox.index(x, y, z);
    int nb[6];
    bool cov[6];
    for (int a = 0; a < 3; ++a)
      for (int s = 0; s < 2; ++s) {
        const int d = s ? 1 : -1;
        const int q[3] = {x + (a == 0 ? d : 0), y + (a == 1 ? d : 0), z + (a == 2 ? d : 0)};
        nb[2 * a + s] = coarseBox.index(q[0], q[1], q[2]);
        cov[2 * a + s] = nest.covered(q[0], q[1], q[2]);
      }
    // an uncovered neighbour is a point value, not a mean: with k of them the stencil gives
    // (1 - k/32) lap f, so divide by that (exact for quadratic fields)
    int k = 0;
    for (int j = 0; j < 6; ++j) k += cov[j] ? 0 : 1;
    const T w = T(1) / T(32 - k);
    for (int n = 0; n < 27; ++n) {
      const T m = mean(c, n);
      T lap = T(-6) * m;
      for (int j = 0; j < 6; ++j) lap += cov[j] ? mean(nb[j], n) : coarse(nb[j], n);
      coarse(c, n) = m - lap * w;
    }
  }
};

/// RestrictPoint on up to W consecutive covered cells of one x-row per work item
/// (operator()(chunk, y, z), as RestrictLanes): per direction the centre, y and z neighbours
/// are vector loads of `mean` or `coarse` rows (a y or z neighbour row is covered for all lanes
/// or none), the x neighbours vector loads of `mean` with the row's two end lanes taken from
/// `coarse` where the covered block ends. Same sums in the same order as RestrictPoint, so
/// equal to it to round-off (test: tests/kernels/test_InterfaceLanes.cpp). Reads `coarse`
/// only at uncovered cells, so work items do not race with the covered cells they write.
template <class T, class MemSpace>
struct RestrictPointLanes {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  static constexpr int W = interfaceLanes<MemSpace>;
  using V = typename Lanes<T, W>::type;
  view_type mean, coarse;
  Box coarseBox;
  Nest nest;
  static int chunks(const Nest& nest) { return CoveredRowChunk<W>::chunks(nest); }
  KOKKOS_INLINE_FUNCTION void operator()(int chunk, int y, int z) const {
    const auto [x0, count] = CoveredRowChunk<W>(nest, chunk);
    const int c0 = coarseBox.index(x0, y, z), sy = coarseBox.nx, sz = coarseBox.nx * coarseBox.ny;
    const bool ym = nest.covered(x0, y - 1, z), yp = nest.covered(x0, y + 1, z);
    const bool zm = nest.covered(x0, y, z - 1), zp = nest.covered(x0, y, z + 1);
    const bool xm0 = nest.covered(x0 - 1, y, z), xpEnd = nest.covered(x0 + count, y, z);
    V w;  // 1 / (32 - k), k uncovered neighbours (see RestrictPoint)
    for (int l = 0; l < W; ++l) {
      const int k = !ym + !yp + !zm + !zp + (l == 0 && !xm0) + (l == count - 1 && !xpEnd);
      setLane(w, l, T(1) / T(32 - k));
    }
    for (int n = 0; n < 27; ++n) {
      const T* pm = &mean(c0, n);
      const T* pc = &coarse(c0, n);
      const V m = lanesLoad<T, W>(pm);
      V xl = lanesLoad<T, W>(pm - 1), xr = lanesLoad<T, W>(pm + 1);
      if (!xm0) setLane(xl, 0, pc[-1]);
      if (!xpEnd) setLane(xr, count - 1, pc[count]);
      V lap = T(-6) * m;
      lap += xl;
      lap += xr;
      lap += lanesLoad<T, W>((ym ? pm : pc) - sy);
      lap += lanesLoad<T, W>((yp ? pm : pc) + sy);
      lap += lanesLoad<T, W>((zm ? pm : pc) - sz);
      lap += lanesLoad<T, W>((zp ? pm : pc) + sz);
      const V out = m - lap * w;
      T* dst = &coarse(c0, n);
      if (count == W) {
        lanesStore<T, W>(dst, out);
        continue;
      }
      for (int l = 0; l < count; ++l) dst[l] = getLane(out, l);
    }
  }
};

/// The ring parents (ringCells) as the work items of ExplodeRescaled, flattened triples
/// (first coarse index, length, step): first the cells that stand alone in their x-row (the x
/// faces, two per row) as runs of up to W cells along y (step nx), then runs along x (step 1)
/// where the ring covers a row segment of two or more cells (the z and y faces). The x-face
/// runs come first because each costs several times a run along x (a strided gather of its
/// stencil, scattered stores): with a dynamic schedule the short x-runs at the end then even
/// out the threads.
inline std::vector<int> ringRuns(const Box& coarse, const Nest& nest, int W) {
  const std::vector<int> ring = ringCells(coarse, nest);
  std::vector<char> in(std::size_t(coarse.cells()), 0);
  for (const int c : ring) in[std::size_t(c)] = 1;
  const auto alone = [&](int c) {
    const int x = c % coarse.nx;
    return !(x > 0 && in[std::size_t(c - 1)]) && !(x + 1 < coarse.nx && in[std::size_t(c + 1)]);
  };
  // append c to the last run if it continues it by `step`, else start a run
  const auto append = [&](std::vector<int>& out, int c, int step, bool sameLine) {
    const std::size_t m = out.size();
    if (m > 0 && sameLine && out[m - 1] == step && out[m - 2] < W && out[m - 3] + out[m - 2] * step == c)
      ++out[m - 2];
    else
      out.insert(out.end(), {c, 1, step});
  };
  std::vector<int> walls, rows, out;
  for (const int c : ring) {
    if (alone(c))
      walls.push_back(c);
    else
      append(rows, c, 1, c % coarse.nx != 0);
  }
  const auto yKey = [&](int c) {  // z, then x, then y
    const long x = c % coarse.nx, y = (c / coarse.nx) % coarse.ny, z = c / (long(coarse.nx) * coarse.ny);
    return (z * coarse.nx + x) * coarse.ny + y;
  };
  std::sort(walls.begin(), walls.end(), [&](int a, int b) { return yKey(a) < yKey(b); });
  for (const int c : walls) append(out, c, coarse.nx, (c / coarse.nx) % coarse.ny != 0);
  out.insert(out.end(), rows.begin(), rows.end());
  return out;
}

/// Step 3: rebuild every fine ghost cell from the coarse post-collision states `now` (t) and
/// `next` (t+1), blended (1 - theta) now + theta next (linear in time), the quadratic profile
/// in space (third order), then the Hermite non-equilibrium scaled by `scale` = s_cf.
/// One work item per run of up to W ring parents (ringRuns), the parents on W lanes: per
/// direction, each stencil point is one W-wide load (and one blend), and the 8 children come
/// from quadraticChildren (QuadraticChildren.hpp) on the lanes (the profile is linear, so
/// blending the stencil equals blending the two profiles); then the Hermite rescaling of each
/// child over the lanes (scaleHermiteNonEquilibriumLanes).
/// Why lanes over parents rather than over the 8 children: a stencil value of one parent feeds
/// 8 children, so lanes over children broadcast it and gather the 19 points of 54 SoA planes
/// per parent; lanes over an x-run read each plane's row with one vector load. A run along y
/// (an x face) gathers its 9 distinct stencil columns (dx, dz) once, W + 2 values each, into a
/// buffer and loads the points dy = -1, 0, +1 from it at three offsets; the next direction's
/// columns are gathered before this one's are read, so the vector loads do not wait on the
/// scalar stores just made. Lanes past a short run are computed and not written. On GPUs
/// (W = 1) a thread handles one parent.
/// Equal to the per-child evaluation of the profile to round-off (test: tests/kernels/test_InterfaceLanes.cpp).
template <class T, class MemSpace, int W = interfaceLanes<MemSpace>>
struct ExplodeRescaled {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  static constexpr int S = QuadraticStencilPoints::count, K = 8;
  static constexpr int kColumns = 9, kColumnLength = W + 2;  ///< runs along y: (dx, dz) columns, lanes -1 .. W
  using V = typename Lanes<T, W>::type;
  using Column = T[kColumns][kColumnLength];
  view_type now, next, fine;
  Kokkos::View<const int*, MemSpace> runs;  ///< ringRuns(coarseBox, nest, W): (first, count, step)
  Box coarseBox, fineBox;
  Nest nest;
  T theta = 0, scale = 1;
  /// Work items: one per run.
  static int items(const Kokkos::View<const int*, MemSpace>& runs) { return int(runs.extent(0) / 3); }
  KOKKOS_INLINE_FUNCTION void operator()(int r) const {
    const int first = runs(3 * r), count = runs(3 * r + 1), step = runs(3 * r + 2);
    T f[K][27][W];
    if (step == 1)
      rowChildren(first, f);
    else
      columnChildren(first, count, step, f);
    for (int k = 0; k < K; ++k) scaleHermiteNonEquilibriumLanes<T, W>(f[k], scale);
    store(first, count, step == 1 ? 1 : fineBox.nx, f);
  }
  /// The 8 children of the x-run at `first`, f[k][n][lane], before the rescaling.
  KOKKOS_INLINE_FUNCTION void rowChildren(int first, T f[K][27][W]) const {
    int off[S];
    for (int s = 0; s < S; ++s) {
      int d[3];
      QuadraticStencilPoints::offset(s, d);
      off[s] = d[0] + coarseBox.nx * (d[1] + coarseBox.ny * d[2]);
    }
    for (int n = 0; n < 27; ++n) {
      V v[S];
      loadRow(first, off, n, v);
      childrenOf(v, n, f);
    }
  }
  /// As rowChildren for a run along y (cells `step` apart), the stencil from column buffers.
  KOKKOS_INLINE_FUNCTION void columnChildren(int first, int count, int step, T f[K][27][W]) const {
    Column col[2];
    gatherColumns(first, count, step, 0, col[0]);
    for (int n = 0; n < 27; ++n) {
      if (n + 1 < 27) gatherColumns(first, count, step, n + 1, col[(n + 1) & 1]);
      V v[S];
      WINGBEAT_UNROLL
      for (int s = 0; s < S; ++s) {
        int d[3];
        QuadraticStencilPoints::offset(s, d);
        v[s] = lanesLoad<T, W>(&col[n & 1][(d[0] + 1) + 3 * (d[2] + 1)][1 + d[1]]);
      }
      childrenOf(v, n, f);
    }
  }
  KOKKOS_INLINE_FUNCTION static void childrenOf(const V v[S], int n, T f[K][27][W]) {
    V children[K];
    quadraticChildren<T>(v, children);
    for (int k = 0; k < K; ++k) lanesStore<T, W>(f[k][n], children[k]);
  }
  /// v[s]: direction n at stencil point s on the lanes of an x-run, blended in time. Lanes past
  /// a short run read the cells that follow it: inside the block's storage (the ring's stencil
  /// lies inside the block; PdfField keeps a guard after the last plane), never written.
  KOKKOS_INLINE_FUNCTION void loadRow(int first, const int off[S], int n, V v[S]) const {
    WINGBEAT_UNROLL
    for (int s = 0; s < S; ++s) v[s] = lanesLoad<T, W>(&now(first + off[s], n));
    if (theta == T(0)) return;
    WINGBEAT_UNROLL
    for (int s = 0; s < S; ++s) v[s] += theta * (lanesLoad<T, W>(&next(first + off[s], n)) - v[s]);
  }
  /// col[(dx + 1) + 3 (dz + 1)][e]: direction n, blended in time, at the run's cell e - 1 (e = 0:
  /// the cell before its first, lanes past the run: the cell after its last) shifted by (dx, dz).
  KOKKOS_INLINE_FUNCTION void gatherColumns(int first, int count, int step, int n, Column col) const {
    const int plane = coarseBox.nx * coarseBox.ny;
    for (int c = 0; c < kColumns; ++c) {
      const int at = first + (c % 3 - 1) + plane * (c / 3 - 1);
      const T* a = &now(at, n);
      const T* b = &next(at, n);
      WINGBEAT_UNROLL
      for (int e = 0; e < kColumnLength; ++e) {
        const std::ptrdiff_t y = std::ptrdiff_t(step) * (e - 1 < count ? e - 1 : count);
        col[c][e] = theta == T(0) ? a[y] : a[y] + theta * (b[y] - a[y]);
      }
    }
  }
  /// The children of lane l: 2 l fine cells of `fineStep` (x-run: 1, y-run: fine nx) on from
  /// the run's first child, child k at + (k & 1) along x, + (k >> 1 & 1) y, + (k >> 2 & 1) z.
  KOKKOS_INLINE_FUNCTION void store(int first, int count, int fineStep, const T f[K][27][W]) const {
    const int px = first % coarseBox.nx, py = (first / coarseBox.nx) % coarseBox.ny, pz = first / (coarseBox.nx * coarseBox.ny);
    const int child = fineBox.index(nest.firstChild(px, 0), nest.firstChild(py, 1), nest.firstChild(pz, 2));
    const int sy = fineBox.nx, sz = fineBox.nx * fineBox.ny;
    for (int k = 0; k < K; k += 2)
      for (int n = 0; n < 27; ++n) {
        const int g = child + ((k >> 1) & 1) * sy + ((k >> 2) & 1) * sz;
        if (fineStep == 1 && count == W) {
          interleaveStore<T, W>(&fine(g, n), lanesLoad<T, W>(f[k][n]), lanesLoad<T, W>(f[k + 1][n]));
          continue;
        }
        for (int l = 0; l < count; ++l) {
          fine(g + 2 * l * fineStep, n) = f[k][n][l];
          fine(g + 2 * l * fineStep + 1, n) = f[k + 1][n][l];
        }
      }
  }
};

}  // namespace wingbeat::kernels::refinement
