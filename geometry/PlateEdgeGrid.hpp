// Implements: edge lists that let the plate tests of geometry/Shape.hpp visit only the polygon
// edges that can matter at a query point (y, z), with the same per-edge arithmetic and so the
// same results:
//  - inPolygon (even-odd ray cast along +y): only edges whose z-range straddles z count; edges
//    are listed per z-slab of height h (every slab their closed z-range overlaps; edges with
//    zi == zj never count and are left out). The parity does not depend on the order.
//  - edgeWeight (smeared outline of width w): 0.5 + (+-d)/w clamped to [0, 1] only depends on
//    the distance d to the nearest edge while d < w/2; edges are listed per square cell of side
//    h of a grid over the polygon bounds grown by w (every cell their bounding box grown by
//    w/2 overlaps), so every edge closer than w/2 to a point is in the point's cell; with no
//    such edge the minimum over the cell's list (or +inf) is >= w/2 and clamps alike.
// h = max(w, extent / 256). Built once per plate on the host, searched on the device.
// Units: body metres. Test: tests/geometry/test_FindLinksPlate.cpp (accelerated vs plain lists)
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <vector>
#include "geometry/Shape.hpp"
#include "kernels/lattice/Math.hpp"

namespace wingbeat::geometry {

template <class MemSpace>
struct PlateEdgeGrid {
  Kokkos::View<const int*, MemSpace> slabStart, slabEdges, cellStart, cellEdges;
  double y0 = 0, z0 = 0, h = 1;  ///< origin of cells and slabs, their size
  int ny = 0, nz = 0;            ///< cells per axis (slabs: nz)
  double w = 0;                  ///< blend width the cell lists are built for
  bool on = false;

  KOKKOS_INLINE_FUNCTION int slabOf(double z) const {
    const double s = (z - z0) / h;
    return s < 0.0 ? -1 : (s >= nz ? nz : int(s));
  }

  /// DeviceShape::inPolygon over the straddling edges only.
  KOKKOS_INLINE_FUNCTION bool inPolygon(const DeviceShape<MemSpace>& p, double y, double z) const {
    if (y < p.yMin || y > p.yMax || z < p.zMin || z > p.zMax) return false;
    const int s = slabOf(z);
    if (s < 0 || s >= nz) return p.inPolygon(y, z);
    bool in = false;
    for (int k = slabStart(s); k < slabStart(s + 1); ++k) {
      const int i = slabEdges(k), j = i == 0 ? p.nVertices - 1 : i - 1;
      const double yi = p.polygon(i, 0), zi = p.polygon(i, 1), yj = p.polygon(j, 0), zj = p.polygon(j, 1);
      if ((zi > z) != (zj > z)) {
        const double yc = yi + (z - zi) * (yj - yi) / (zj - zi);
        if (y < yc) in = !in;
      }
    }
    return in;
  }

  /// DeviceShape::edgeWeight(y, z, w) with the distance over the cell's edges only.
  KOKKOS_INLINE_FUNCTION double edgeWeight(const DeviceShape<MemSpace>& p, double y, double z) const {
    if (y < p.yMin - w || y > p.yMax + w || z < p.zMin - w || z > p.zMax + w) return 0.0;
    const int cy = int((y - y0) / h), cz = int((z - z0) / h);
    if (cy < 0 || cy >= ny || cz < 0 || cz >= nz) return p.edgeWeight(y, z, w);
    const int c = cy + ny * cz;
    double best = 1e300;
    for (int k = cellStart(c); k < cellStart(c + 1); ++k) {
      const int i = cellEdges(k), j = i == 0 ? p.nVertices - 1 : i - 1;
      const double d2 = p.edgeDistance2(i, j, y, z);
      best = d2 < best ? d2 : best;
    }
    const double d = kernels::math::sqrt(best);
    const double b = 0.5 + (inPolygon(p, y, z) ? d : -d) / w;
    return b < 0.0 ? 0.0 : (b > 1.0 ? 1.0 : b);
  }

  /// DeviceShape::plateCrossingWeight / plateCrossing / segmentCut (plates) with the lists.
  KOKKOS_INLINE_FUNCTION double crossingWeight(const DeviceShape<MemSpace>& p, const double a[3], const double b[3],
                                               double& t) const {
    double y, z;
    DeviceShape<MemSpace>::planeCrossing(a, b, t, y, z);
    return edgeWeight(p, y, z);
  }
  KOKKOS_INLINE_FUNCTION bool crossing(const DeviceShape<MemSpace>& p, const double a[3], const double b[3],
                                       double& t) const {
    double y, z;
    DeviceShape<MemSpace>::planeCrossing(a, b, t, y, z);
    return inPolygon(p, y, z);
  }
  KOKKOS_INLINE_FUNCTION bool segmentCut(const DeviceShape<MemSpace>& p, const double a[3], const double b[3]) const {
    const bool s0 = DeviceShape<MemSpace>::plusSide(a), s1 = DeviceShape<MemSpace>::plusSide(b);
    if (s0 == s1) return false;
    double t;
    return s0 ? crossing(p, b, a, t) : crossing(p, a, b, t);
  }
};

/// The lists of plate `shape` for blend width w (body metres, 0: sharp outline).
template <class MemSpace>
PlateEdgeGrid<MemSpace> makePlateEdgeGrid(const DeviceShape<MemSpace>& shape, double w) {
  PlateEdgeGrid<MemSpace> g;
  if (shape.closed() || shape.nVertices < 3) return g;
  auto poly = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, shape.polygon);
  const int n = shape.nVertices;
  const double ext = std::max(shape.yMax - shape.yMin, shape.zMax - shape.zMin);
  g.w = w;
  g.h = std::max(w, ext / 256.0);
  const double pad = w + g.h;  // cells beyond the bounds +- w, so every weighed point has a cell
  g.y0 = shape.yMin - pad;
  g.z0 = shape.zMin - pad;
  g.ny = int(std::ceil((shape.yMax + pad - g.y0) / g.h)) + 1;
  g.nz = int(std::ceil((shape.zMax + pad - g.z0) / g.h)) + 1;
  const double slack = 1e-9 * (ext + w);
  std::vector<std::vector<int>> slabs(g.nz), cells(std::size_t(g.ny) * g.nz);
  const auto clampIndex = [](double v, int m) { return std::min(std::max(int(std::floor(v)), 0), m - 1); };
  for (int i = 0; i < n; ++i) {
    const int j = i == 0 ? n - 1 : i - 1;
    const double ylo = std::min(poly(i, 0), poly(j, 0)), yhi = std::max(poly(i, 0), poly(j, 0));
    const double zlo = std::min(poly(i, 1), poly(j, 1)), zhi = std::max(poly(i, 1), poly(j, 1));
    if (zlo != zhi) {
      const int s0 = clampIndex((zlo - slack - g.z0) / g.h, g.nz), s1 = clampIndex((zhi + slack - g.z0) / g.h, g.nz);
      for (int s = s0; s <= s1; ++s) slabs[s].push_back(i);
    }
    if (w <= 0) continue;
    const double r = 0.5 * w + slack;
    const int a0 = clampIndex((ylo - r - g.y0) / g.h, g.ny), a1 = clampIndex((yhi + r - g.y0) / g.h, g.ny);
    const int b0 = clampIndex((zlo - r - g.z0) / g.h, g.nz), b1 = clampIndex((zhi + r - g.z0) / g.h, g.nz);
    for (int b = b0; b <= b1; ++b)
      for (int a = a0; a <= a1; ++a) cells[std::size_t(a) + std::size_t(g.ny) * b].push_back(i);
  }
  const auto toCsr = [](const std::vector<std::vector<int>>& lists, const char* label,
                        Kokkos::View<const int*, MemSpace>& start, Kokkos::View<const int*, MemSpace>& items) {
    Kokkos::View<int*, MemSpace> s(std::string(label) + ".start", lists.size() + 1);
    std::size_t total = 0;
    for (const auto& l : lists) total += l.size();
    Kokkos::View<int*, MemSpace> it(std::string(label) + ".items", std::max<std::size_t>(total, 1));
    auto hs = Kokkos::create_mirror_view(s);
    auto hi = Kokkos::create_mirror_view(it);
    std::size_t k = 0;
    for (std::size_t c = 0; c < lists.size(); ++c) {
      hs(c) = int(k);
      for (int e : lists[c]) hi(k++) = e;
    }
    hs(lists.size()) = int(k);
    Kokkos::deep_copy(s, hs);
    Kokkos::deep_copy(it, hi);
    start = s;
    items = it;
  };
  toCsr(slabs, "wingbeat::plateEdgeGrid.slabs", g.slabStart, g.slabEdges);
  if (w > 0) toCsr(cells, "wingbeat::plateEdgeGrid.cells", g.cellStart, g.cellEdges);
  else g.ny = 0;  // no cell lists: edgeWeight is not used for a sharp outline
  g.on = true;
  return g;
}

}  // namespace wingbeat::geometry
