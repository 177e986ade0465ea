// Implements: the coarse-fine interface of static nested grids (factor 2 in space and time),
// in the volumetric, mass-conservative form of Rohde, Kandhai, Derksen & van den Akker (2006),
// "A generic, mass conservative local grid refinement technique for lattice-Boltzmann
// schemes", Int. J. Numer. Meth. Fluids 51:439-468: a population f_i of a cell is the mass
// moving with c_i in that cell's volume; a coarse cell is the union of its 8 children.
//
// Geometry (per coarse/fine pair): the fine level's active region F is a box of whole coarse
// cells; the fine block adds a ghost ring G of 2 fine cells (= one coarse cell) around F.
// The coarse cells under G form the coarse ring R; those under F are "covered".
// One coarse step t -> t+1 (populations exchanged as populations, no moment rescaling):
//  1. Explode: every ghost cell g gets the post-collision populations of its coarse parent P
//     at t: Rohde's uniform distribution f_i(g) = f_i(P) (mass f_i V_c = 8 f_i V_f), or (our
//     addition, the default) the linear profile f_i(g) = f_i(P) + (x_g - x_P) . grad f_i(P),
//     grad by central differences of the coarse neighbours, x_g - x_P = (+-1/4)^3 coarse cells;
//     the corrections of the 8 children sum to zero, so it is just as mass conservative, and
//     it removes the zero-mean first-order error of the uniform distribution (the refined
//     Taylor-Green L2 error drops about 3x, see src/validate/RefinementValidation.cpp).
//  2. Two fine steps: F cells stream and collide as usual; G cells only stream (GhostStream),
//     so an exploded packet flies uncollided for one coarse step (2 fine steps, 2 fine cells)
//     and enters F at the fine time it reaches it; fine packets leaving F are carried in G.
//     Our change: in the first of the two fine steps the inner ghost layer (1 cell from F),
//     whose pull is complete then, is also collided with the fine rate, so the packets that
//     enter F in the second fine step are post-collision values of t + dt_f, as on a uniform
//     fine grid, instead of pre-collision ones (an O(dx grad u) error in every such packet).
//  3. Coalesce: a coarse ring cell Y gathers direction i from X = Y - c_i: if X lies in F u R
//     (the fine block's footprint) the packet was transported on the fine level and
//     f_i(Y) = 1/8 sum_{children y of Y} f_i(y, t+1) (coalescence); otherwise the coarse value
//     f_i(X, t). Then Y is collided with the coarse rate (CoalesceCollide).
// Every packet is transported on exactly one level, so total mass sum_C f V_c + sum_F f V_f is
// conserved to round-off (tests/kernels/test_RefinementKernels.cpp checks it). Covered coarse
// cells are never read by the scheme; Restrict (LagravaInterface.hpp, scale 1) overwrites them
// with the mean of their children for output only. Required gap: F dilated by 2 coarse cells lies in the coarse active region.
// Units: lattice. Test: tests/kernels/test_RefinementKernels.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdint>
#include <vector>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/stream/StreamCollide.hpp"
#include "kernels/lattice/Unroll.hpp"
#include "kernels/collision/CollisionParams.hpp"

namespace wingbeat::kernels::refinement {

/// Where a fine block sits in its coarse block. lo: coarse block coordinate of the first
/// covered cell; nc: covered extent in coarse cells. The fine block has 2 nc + 4 cells per axis
/// (ghost ring of 2); fine block coordinate b lies in coarse cell lo - 1 + floor(b / 2).
struct Nest {
  int lo[3] = {0, 0, 0};
  int nc[3] = {1, 1, 1};
  static constexpr int ghost = 2;  ///< ghost cells per side of a fine block

  KOKKOS_INLINE_FUNCTION int parentOf(int b, int axis) const { return lo[axis] - 1 + b / 2; }
  /// First fine block coordinate of the children of coarse coordinate p.
  KOKKOS_INLINE_FUNCTION int firstChild(int p, int axis) const { return 2 * (p - lo[axis] + 1); }
  /// Coarse coordinate inside the fine block's footprint F u R.
  KOKKOS_INLINE_FUNCTION bool inFootprint(int x, int y, int z) const {
    return x >= lo[0] - 1 && x <= lo[0] + nc[0] && y >= lo[1] - 1 && y <= lo[1] + nc[1] && z >= lo[2] - 1 &&
           z <= lo[2] + nc[2];
  }
  KOKKOS_INLINE_FUNCTION bool covered(int x, int y, int z) const {
    return x >= lo[0] && x < lo[0] + nc[0] && y >= lo[1] && y < lo[1] + nc[1] && z >= lo[2] && z < lo[2] + nc[2];
  }
  Box fineBlock() const { return Box{2 * nc[0] + 2 * ghost, 2 * nc[1] + 2 * ghost, 2 * nc[2] + 2 * ghost}; }
};

/// Fine ghost-ring cells (fine block indices), host list built once at set-up: the outer layer
/// (2 cells from the active region) first, then the inner layer (1 cell); outerGhostCount
/// gives the split.
inline std::vector<int> ghostCells(const Box& fine) {
  std::vector<int> out;
  const int g = Nest::ghost;
  for (int layer = 0; layer < g; ++layer)  // layer 0: outermost
    for (int z = 0; z < fine.nz; ++z)
      for (int y = 0; y < fine.ny; ++y)
        for (int x = 0; x < fine.nx; ++x) {
          const int d = std::min({x, y, z, fine.nx - 1 - x, fine.ny - 1 - y, fine.nz - 1 - z});
          if (d == layer) out.push_back(fine.index(x, y, z));
        }
  return out;
}
/// Number of outer-layer cells at the front of ghostCells(fine).
inline int outerGhostCount(const Box& fine) {
  const auto c = [](int a, int b, int d) { return std::int64_t(a) * b * d; };
  return int(c(fine.nx, fine.ny, fine.nz) - c(fine.nx - 2, fine.ny - 2, fine.nz - 2));
}

/// Coarse ring cells R (parents of the fine ghost ring: in the fine block's footprint, not
/// covered), coarse block indices; host list built once at set-up. Each has exactly 8
/// children, all fine ghost cells (the ghost ring is Nest::ghost = 2 fine cells = 1 coarse
/// cell). Both interface schemes use this list.
inline std::vector<int> ringCells(const Box& coarse, const Nest& nest) {
  std::vector<int> out;
  for (int z = nest.lo[2] - 1; z <= nest.lo[2] + nest.nc[2]; ++z)
    for (int y = nest.lo[1] - 1; y <= nest.lo[1] + nest.nc[1]; ++y)
      for (int x = nest.lo[0] - 1; x <= nest.lo[0] + nest.nc[0]; ++x)
        if (!nest.covered(x, y, z)) out.push_back(coarse.index(x, y, z));
  return out;
}

/// Step 1: f_i(g) = f_i(parent(g)) for every ghost cell g, all 27 directions.
template <class T, class MemSpace>
struct Explode {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type coarse, fine;  // coarse post-collision state at t (read); fine current state (written)
  Kokkos::View<const int*, MemSpace> ghost;
  Box coarseBox, fineBox;
  Nest nest;
  bool linear = false;  ///< linear (centroid-preserving) instead of uniform distribution
  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int g = ghost(i);
    const int x = g % fineBox.nx, y = (g / fineBox.nx) % fineBox.ny, z = g / (fineBox.nx * fineBox.ny);
    const int px = nest.parentOf(x, 0), py = nest.parentOf(y, 1), pz = nest.parentOf(z, 2);
    const int p = coarseBox.index(px, py, pz);
    if (!linear) {
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) fine(g, n) = coarse(p, n);
      return;
    }
    // child offset from the parent centre: -1/4 or +1/4 coarse cell per axis (sums to 0)
    const T ox = (x % 2) ? T(0.125) : T(-0.125), oy = (y % 2) ? T(0.125) : T(-0.125), oz = (z % 2) ? T(0.125) : T(-0.125);
    const int xm = coarseBox.index(px - 1, py, pz), xp = coarseBox.index(px + 1, py, pz);
    const int ym = coarseBox.index(px, py - 1, pz), yp = coarseBox.index(px, py + 1, pz);
    const int zm = coarseBox.index(px, py, pz - 1), zp = coarseBox.index(px, py, pz + 1);
    for (int n = 0; n < 27; ++n)  // central differences (f(P+e) - f(P-e)) / 2 times the offset
      fine(g, n) = coarse(p, n) + ox * (coarse(xp, n) - coarse(xm, n)) + oy * (coarse(yp, n) - coarse(ym, n)) +
                   oz * (coarse(zp, n) - coarse(zm, n));
  }
};

/// Step 2 (ghost part): pure streaming of the ghost cells, dst(g) = src(g - c_i), no collision.
/// Sources outside the block wrap; those values are never used (see the header).
template <class T, class MemSpace>
struct GhostStream {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type src, dst;
  Kokkos::View<const int*, MemSpace> ghost;
  Box box;
  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int g = ghost(i);
    const int x = g % box.nx, y = (g / box.nx) % box.ny, z = g / (box.nx * box.ny);
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n)
      dst(g, n) = src(box.index(wrapIndex(x - D3Q27::cx(n), box.nx), wrapIndex(y - D3Q27::cy(n), box.ny),
                                wrapIndex(z - D3Q27::cz(n), box.nz)),
                      n);
  }
};

/// Step 3: re-gather the coarse ring cells (coalescence from the fine block where the packet
/// travelled there, coarse pull elsewhere) and collide them with the coarse rate.
template <class T, class Op, class MemSpace>
struct CoalesceCollide {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type coarseSrc, coarseDst;  // coarse state at t (read), at t+1 (written)
  view_type fine;                  // fine state at t+1 (read)
  Kokkos::View<const int*, MemSpace> ring;
  Box coarseBox, fineBox;
  Nest nest;
  CollisionParams<T> params;
  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int c = ring(i);
    const int x = c % coarseBox.nx, y = (c / coarseBox.nx) % coarseBox.ny, z = c / (coarseBox.nx * coarseBox.ny);
    const int bx = nest.firstChild(x, 0), by = nest.firstChild(y, 1), bz = nest.firstChild(z, 2);
    T f[27];
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) {
      const int xs = x - D3Q27::cx(n), ys = y - D3Q27::cy(n), zs = z - D3Q27::cz(n);
      if (nest.inFootprint(xs, ys, zs)) {
        T s = T(0);
        for (int dz = 0; dz < 2; ++dz)
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) s += fine(fineBox.index(bx + dx, by + dy, bz + dz), n);
        f[n] = T(0.125) * s;
      } else {
        f[n] = coarseSrc(coarseBox.index(wrapIndex(xs, coarseBox.nx), wrapIndex(ys, coarseBox.ny),
                                         wrapIndex(zs, coarseBox.nz)),
                         n);
      }
    }
    Op::template collide<T, T>(f, params);
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) coarseDst(c, n) = f[n];
  }
};

/// Sum of drho = sum_i f~_i over the cells of [lo, hi) not covered by `nest` (if hasNest).
template <class T, class MemSpace>
struct UncoveredMass {
  typename PdfField<T, MemSpace>::view_type f;
  Box box;
  Nest nest;
  bool hasNest;
  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int z, double& acc) const {
    if (hasNest && nest.covered(x, y, z)) return;
    const int c = box.index(x, y, z);
    double s = 0;
    for (int n = 0; n < 27; ++n) s += double(f(c, n));
    acc += s;
  }
};

}  // namespace wingbeat::kernels::refinement
