// Implements: link-surface intersection on the device, filling kernels::BoundaryLinks for
// the interpolated bounce-back of Bouzidi, Firdaouss & Lallemand (2001). For every node x_f
// of the band and each of the 26 non-rest D3Q27 directions i, the segment x_f -> x_f + c_i
// is tested against the body surface; a cut appends one link with
//   cell  = box.index(x_f)           dir = i (from x_f towards the wall)
//   q     = |x_f -> cut| / |c_i|, clamped to [kMinLinkQ, 1]
//   uw    = v(x_cut) dt/dx, lattice units, lattice-frame components (v = V + omega × (X - x_O))
//   flags = kLinkSecondNode when x_f - c_i is inside the block (or wraps across a face that
//           options.periodic marks), not solid (own closed body or options.solidMask & kSolid)
//           and x_f - c_i -> x_f is not cut by this surface (tested at the unwrapped position:
//           right for bodies that do not cross the periodic face, and for infinite cylinders
//           along a periodic axis, e.g. quasi-2-D cases one cell thick)
//   body  = bodyId
// Closed shapes (sphere, cylinder, also inverted: fluid inside): links only from fluid nodes to
// solid nodes (DeviceShape::inside; a node on the surface is solid, so q is in (0, 1] with
// q = 1 when the neighbour lies on the surface). Segments between two outside nodes that graze the
// body are not links. Zero-thickness plate: both sides are fluid, so one geometric crossing
// gives two links, (x_f, i, q) and (x_f + c_i, opposite(i), 1 - q). Only - side nodes test
// their segments, and each crossing writes both links (the + side end's only if that node lies
// in the band without wrapping and is fluid), so every crossing is computed once; each end
// keeps its own rules (its second node; a partial link is snapped to 0 or 1 unless the other
// end is fluid in the block), so the links are those of testing each node on its own. The
// search therefore visits the band grown by one node (a + side node's - side neighbour may
// lie just outside). Side rule: a node is on
// the + side iff x_b > 0, i.e. nodes exactly on the plate plane belong to the - side; the
// - side node of such a crossing has q = 0, clamped to kMinLinkQ (so q + q' = 1 + 1e-6 for
// that pair only). Every node therefore has exactly one side and no link is ever lost.
// Smeared plate edge (options.plateEdgeBlend_cells = width > 0): a crossing within width/2 of
// the outline gives a partial link of weight w = 1/2 + s/width (s signed distance, + inside;
// both ends of the segment get the same w), so that links switch on and off gradually as the
// outline sweeps across the lattice instead of all at once along an edge aligned with it.
// Work is proportional to the band (MDRange over the band and one node around it). Does not
// fence; does not reset out.count (call resetLinks once per step before the first body). Units: lattice
// (cells, cells per step); shape in body metres. Test: tests/geometry/test_FindLinksSphere.cpp,
// tests/geometry/test_FindLinksPlate.cpp (BothEndsOfACrossingMatchThePerNodeRule),
// tests/geometry/test_FindLinksInverted.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include "geometry/LatticeFrame.hpp"
#include "geometry/LatticeTransform.hpp"
#include "geometry/PlateEdgeGrid.hpp"
#include "geometry/RigidMotionPod.hpp"
#include "geometry/Shape.hpp"
#include "geometry/SolidMask.hpp"
#include "kernels/boundary/BoundaryLinks.hpp"
#include "kernels/lattice/D3Q27.hpp"

namespace wingbeat::geometry {

/// Smallest q stored (a node lying on the surface itself).
inline constexpr double kMinLinkQ = 1e-6;

template <class MemSpace>
struct FindLinksOptions {
  /// Optional, size box.cells(): cells with the kSolid bit are not fluid (other bodies, or
  /// a combined mask at the current pose). Empty: only this body's own interior is excluded.
  Kokkos::View<const std::uint8_t*, MemSpace> solidMask;
  /// Optional diagnostic: incremented once per visited node (tests; costs one atomic/node).
  Kokkos::View<unsigned long long, MemSpace> visited;
  /// Axes along which the block is periodic: the second node x_f - c_i wraps across them.
  bool periodic[3] = {false, false, false};
  /// Plates: width (cells) over which the outline is smeared; 0 = sharp edge. A crossing at
  /// signed distance s from the outline (+ inside) blocks the weight w = 1/2 + s/width of the
  /// link (clamped to [0, 1]; kLinkPartial when 0 < w < 1).
  double plateEdgeBlend_cells = 0.0;
  /// Plates, optional: edge lists for the outline tests (geometry/PlateEdgeGrid.hpp), built for
  /// the blend width plateEdgeBlend_cells dx; same results, fewer edges visited.
  PlateEdgeGrid<MemSpace> plateEdges = {};
};

template <class MemSpace>
struct FindLinksKernel {
  DeviceShape<MemSpace> shape;
  LatticeTransform xf;
  kernels::Box box;
  kernels::BoundaryLinks<MemSpace> out;
  Kokkos::View<const std::uint8_t*, MemSpace> solidMask;
  Kokkos::View<unsigned long long, MemSpace> visited;
  double reach_m;  ///< longest link in body metres (sqrt(3) dx), for the quick reject
  int bodyId;
  bool periodic[3];
  double blend_m;  ///< plate edge smearing width, body metres (0: sharp)
  PlateEdgeGrid<MemSpace> edges;  ///< plates: edge lists (edges.on false: every edge visited)
  Band own;  ///< the nodes whose links are wanted

  KOKKOS_INLINE_FUNCTION double crossingWeight(const double a[3], const double b[3], double& t) const {
    return edges.on ? edges.crossingWeight(shape, a, b, t) : shape.plateCrossingWeight(a, b, blend_m, t);
  }
  KOKKOS_INLINE_FUNCTION bool crossing(const double a[3], const double b[3], double& t) const {
    return edges.on ? edges.crossing(shape, a, b, t) : shape.plateCrossing(a, b, t);
  }
  KOKKOS_INLINE_FUNCTION bool cut(const double a[3], const double b[3]) const {
    return edges.on && !shape.closed() ? edges.segmentCut(shape, a, b) : shape.segmentCut(a, b);
  }

  /// Index m along an axis of n cells, wrapped when periodic; -1 when outside the block.
  KOKKOS_INLINE_FUNCTION static int wrapOrOut(int m, int n, bool wrap) {
    if (m >= 0 && m < n) return m;
    if (!wrap) return -1;
    return m < 0 ? m + n : m - n;
  }

  KOKKOS_INLINE_FUNCTION bool maskedSolid(int c) const {
    return solidMask.data() != nullptr && (solidMask(c) & kSolid) != 0;
  }

  /// kLinkSecondNode if the node x_f - c_i is fluid on the same side (quadratic interpolation).
  KOKKOS_INLINE_FUNCTION int secondNodeFlag(int i, int j, int k, const int c[3], const double x0[3]) const {
    const int mi = i - c[0], mj = j - c[1], mk = k - c[2];
    const int wi = wrapOrOut(mi, box.nx, periodic[0]), wj = wrapOrOut(mj, box.ny, periodic[1]),
              wk = wrapOrOut(mk, box.nz, periodic[2]);
    if (wi < 0 || wj < 0 || wk < 0 || maskedSolid(box.index(wi, wj, wk))) return 0;
    double xm[3];
    xf.toBody(mi, mj, mk, xm);
    return !(shape.closed() && shape.inside(xm)) && !cut(xm, x0) ? kernels::kLinkSecondNode : 0;
  }

  /// Writes link (cell, n, q) with the wall velocity at its wall point into `slot`.
  KOKKOS_INLINE_FUNCTION void write(int slot, int cell, int i, int j, int k, int n, double q, int flags) const {
    const int c[3] = {kernels::D3Q27::cx(n), kernels::D3Q27::cy(n), kernels::D3Q27::cz(n)};
    const double pc[3] = {i + q * c[0], j + q * c[1], k + q * c[2]};
    double u[3];
    xf.wallVelocity(pc, u);
    out.cell(slot) = cell;
    out.dir(slot) = n;
    out.q(slot) = q;
    out.uw(slot, 0) = u[0];
    out.uw(slot, 1) = u[1];
    out.uw(slot, 2) = u[2];
    out.flags(slot) = flags;
    out.body(slot) = bodyId;
  }

  /// Links collected by one node before they are appended: its own (at most 26) and, for a
  /// plate, those of its + side partners (at most 26).
  struct Collected {
    int m = 0;
    int cell[52], node[52][3], dir[52], flags[52];
    double q[52];
    KOKKOS_INLINE_FUNCTION void add(int c, int i, int j, int k, int n, double qv, int f) {
      cell[m] = c, node[m][0] = i, node[m][1] = j, node[m][2] = k, dir[m] = n, flags[m] = f;
      q[m++] = qv < kMinLinkQ ? kMinLinkQ : (qv > 1.0 ? 1.0 : qv);
    }
  };

  /// Closed shape: the link of fluid node (i, j, k) at x0 along direction n, if x1 is solid.
  KOKKOS_INLINE_FUNCTION void closedLink(int i, int j, int k, int n, const double x0[3], const double x1[3],
                                         Collected& out) const {
    if (!shape.inside(x1)) return;
    const int c[3] = {kernels::D3Q27::cx(n), kernels::D3Q27::cy(n), kernels::D3Q27::cz(n)};
    const double d[3] = {x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]};
    out.add(box.index(i, j, k), i, j, k, n, shape.solidEntry(x0, d), secondNodeFlag(i, j, k, c, x0));
  }

  /// Plate: both links of the crossing of - side node (i, j, k) at x0 and its neighbour along
  /// n at x1, if the segment crosses: the node's own (when `mine`) and the neighbour's (when
  /// it lies inside the block without wrapping, inside `own` and is fluid), each with the
  /// flags of its own end: second node, partial weight (the crossing is computed once).
  KOKKOS_INLINE_FUNCTION void plateLinks(int i, int j, int k, int n, const double x0[3], const double x1[3], bool mine,
                                         Collected& out) const {
    const int c[3] = {kernels::D3Q27::cx(n), kernels::D3Q27::cy(n), kernels::D3Q27::cz(n)};
    const int pi = i + c[0], pj = j + c[1], pk = k + c[2];
    // the other end: fluid in the block (periodic faces wrap, as for the second node); its own
    // link is wanted only inside `own`, where it is not wrapped
    const int wi = wrapOrOut(pi, box.nx, periodic[0]), wj = wrapOrOut(pj, box.ny, periodic[1]),
              wk = wrapOrOut(pk, box.nz, periodic[2]);
    const bool fluid = wi >= 0 && wj >= 0 && wk >= 0 && !maskedSolid(box.index(wi, wj, wk));
    const bool partner = fluid && own.contains(pi, pj, pk);
    if (!mine && !partner) return;
    double t, w = 1.0;
    if (!crossingOf(x0, x1, t, w)) return;
    if (mine) {  // the other end decides the partial link: snapped unless it is fluid
      const double wm = w < 1.0 && !fluid ? (w >= 0.5 ? 1.0 : 0.0) : w;
      if (wm > 0.0) out.add(box.index(i, j, k), i, j, k, n, t, partialFlags(wm) | secondNodeFlag(i, j, k, c, x0));
    }
    if (partner) {  // this node is its partner end: fluid in the block unless masked
      const double wp = w < 1.0 && maskedSolid(box.index(i, j, k)) ? (w >= 0.5 ? 1.0 : 0.0) : w;
      const int cb[3] = {-c[0], -c[1], -c[2]};
      if (wp > 0.0)
        out.add(box.index(pi, pj, pk), pi, pj, pk, kernels::D3Q27::opposite(n), 1.0 - t,
                partialFlags(wp) | secondNodeFlag(pi, pj, pk, cb, x1));
    }
  }
  /// The plate crossing of segment x0 (- side) -> x1 (+ side): parameter t from x0 and, smeared,
  /// the weight w (false: no crossing, or no weight).
  KOKKOS_INLINE_FUNCTION bool crossingOf(const double x0[3], const double x1[3], double& t, double& w) const {
    if (blend_m > 0.0) {
      w = crossingWeight(x0, x1, t);
      return w > 0.0;
    }
    return crossing(x0, x1, t);
  }
  KOKKOS_INLINE_FUNCTION static int partialFlags(double w) { return w < 1.0 ? kernels::partialLinkFlags(w) : 0; }

  /// The links of node (i, j, k), collected first and appended with one reservation. Closed
  /// shapes: the node's own links, if it is fluid and inside `own`. Plates: only nodes on the -
  /// side look: each of their segments that crosses the plate is computed once and gives both
  /// ends' links (plateLinks); a + side node's links come from its - side neighbours, so
  /// findLinks visits `own` grown by one node.
  KOKKOS_INLINE_FUNCTION void operator()(int i, int j, int k) const {
    if (visited.data() != nullptr) Kokkos::atomic_increment(&visited());
    const bool plate = !shape.closed();
    const bool mine = own.contains(i, j, k) && !maskedSolid(box.index(i, j, k));
    if (!plate && !mine) return;
    double x0[3];
    xf.toBody(i, j, k, x0);
    if (shape.farFrom(x0, reach_m)) return;
    if (plate ? DeviceShape<MemSpace>::plusSide(x0) : shape.inside(x0)) return;
    Collected links;
    for (int n = 0; n < 27; ++n) {
      if (n == kernels::D3Q27::rest) continue;
      double x1[3];
      xf.toBody(i + kernels::D3Q27::cx(n), j + kernels::D3Q27::cy(n), k + kernels::D3Q27::cz(n), x1);
      if (!plate) {
        closedLink(i, j, k, n, x0, x1, links);
      } else if (DeviceShape<MemSpace>::plusSide(x1)) {
        plateLinks(i, j, k, n, x0, x1, mine, links);
      }
    }
    if (links.m == 0) return;
    const int first = out.reserve(links.m);
    for (int e = 0; e < links.m && first + e < out.capacity(); ++e)
      write(first + e, links.cell[e], links.node[e][0], links.node[e][1], links.node[e][2], links.dir[e], links.q[e],
            links.flags[e]);
  }
};

/// `band` grown by one node on every side, clipped to `box`.
inline Band grownInside(const Band& band, const kernels::Box& box) {
  const int n[3] = {box.nx, box.ny, box.nz};
  Band g = band;
  for (int d = 0; d < 3; ++d) {
    g.lo[d] = std::max(0, band.lo[d] - 1);
    g.hi[d] = std::min(n[d], band.hi[d] + 1);
  }
  return g;
}

/// Appends the links of one body to `out` (see the header comment for every field).
/// `band`: nodes to search, usually Shape::band(pose, frame) (body bounds + 2 cells).
template <class ExecSpace>
void findLinks(const ExecSpace& space, const DeviceShape<typename ExecSpace::memory_space>& shape,
               const RigidMotionPod& motion, const LatticeFrame& frame, int bodyId, const Band& band,
               const kernels::BoundaryLinks<typename ExecSpace::memory_space>& out,
               const FindLinksOptions<typename ExecSpace::memory_space>& options = {}) {
  if (band.empty()) return;
  using Mem = typename ExecSpace::memory_space;
  const double blend_m = options.plateEdgeBlend_cells * frame.dx_m;
  if (options.plateEdges.on && options.plateEdges.w != blend_m)
    throw std::invalid_argument("findLinks: the plate edge lists were built for another blend width");
  FindLinksKernel<Mem> k{shape,
                         LatticeTransform::make(motion, frame),
                         frame.box,
                         out,
                         options.solidMask,
                         options.visited,
                         1.7320508075688772 * frame.dx_m * (1.0 + 1e-12),
                         bodyId,
                         {options.periodic[0], options.periodic[1], options.periodic[2]},
                         blend_m,
                         options.plateEdges,
                         band};
  // a plate's + side links are written by their - side neighbours: visit one node more
  const Band look = shape.closed() ? band : grownInside(band, frame.box);
  Kokkos::parallel_for("wingbeat::geometry::FindLinks",
                       Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                           space, {look.lo[0], look.lo[1], look.lo[2]}, {look.hi[0], look.hi[1], look.hi[2]}),
                       k);
}

/// Empties the list (count = 0, overflow = 0) on `space`, without fencing.
template <class ExecSpace>
void resetLinks(const ExecSpace& space, const kernels::BoundaryLinks<typename ExecSpace::memory_space>& out) {
  Kokkos::deep_copy(space, out.count, 0);
  Kokkos::deep_copy(space, out.overflow, 0);
}

}  // namespace wingbeat::geometry
