// Implements: the device kernels of a z-slab halo exchange for the A-B pull scheme
// (kernels/stream/StreamCollide.hpp). A slab of the lattice is stored with one ghost plane
// below (z = 0) and one above (z = nz - 1) its own planes. A cell of the first own plane pulls
// from the ghost plane below only the 9 populations with c_z = +1, one of the last own plane
// from the ghost plane above only the 9 with c_z = -1; so a bulk-only face exchange moves 9
// populations per face cell (ZCrossing). Pack copies, in one kernel, the populations that leave
// through both faces into one buffer, per face direction-major with the cell index x + nx y
// fastest; unpack writes a received buffer into the two ghost planes. Buffer length:
// 2 x 9 nx ny values. One kernel per direction of transfer keeps the thread synchronisations
// per exchange at two. Moving bodies also read whole neighbour cells across the face
// (interpolated bounce-back, refill), but only near the body: PlaneSegment copies a rectangle
// of a plane in a chosen direction set (9 crossing, the 18 others, or all 27), so a decomposed
// flow with bodies sends whole cells only there. No communication here (that is the caller's,
// src/parallel/mpi/). Units: lattice. Test: tests/kernels/test_HaloPack.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"

namespace wingbeat::kernels {

/// A set of D3Q27 directions in direction order: the 9 with c_z = sign (+1 or -1), the 18
/// others, or all 27.
struct ZCrossing {
  int dir[27] = {};
  int count = 0;
  static ZCrossing of(int sign) {
    ZCrossing z;
    for (int n = 0; n < 27; ++n)
      if (D3Q27::cz(n) == sign) z.dir[z.count++] = n;
    return z;
  }
  static ZCrossing allDirections() {
    ZCrossing z;
    for (int n = 0; n < 27; ++n) z.dir[z.count++] = n;
    return z;
  }
  /// The 18 directions with c_z != sign.
  static ZCrossing notCrossing(int sign) {
    ZCrossing z;
    for (int n = 0; n < 27; ++n)
      if (D3Q27::cz(n) != sign) z.dir[z.count++] = n;
    return z;
  }
};

/// A rectangle x0 <= x < x1, y0 <= y < y1 of plane z and a set of directions: one segment of
/// a face buffer, direction-major, x fastest.
struct PlaneSegment {
  int z = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  ZCrossing dirs;
  std::int64_t length() const { return std::int64_t(dirs.count) * (x1 - x0) * (y1 - y0); }
};

/// A box lo <= (x, y, z) < hi of a block and a set of directions: the part of a nested
/// level's overlap that a decomposed hierarchy copies (src/parallel/mpi/SlabHierarchyFlow.hpp),
/// whatever its cut axis; a PlaneSegment is the box of one plane. Buffer order:
/// direction-major, then z, y, x fastest.
struct BoxSegment {
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  ZCrossing dirs;
  std::int64_t cells() const {
    std::int64_t n = 1;
    for (int a = 0; a < 3; ++a) n *= hi[a] > lo[a] ? hi[a] - lo[a] : 0;
    return n;
  }
  std::int64_t length() const { return std::int64_t(dirs.count) * cells(); }
};

/// One value per (x, y, z, direction k) of a box segment: x fastest, so the x-runs are
/// contiguous in both the block and the buffer (vector loads on a host, coalesced on a GPU); no
/// index division per value.
template <class T, class MemSpace, bool Pack>
struct BoxCopy {
  typename PdfField<T, MemSpace>::view_type f;
  Kokkos::View<T*, MemSpace> buffer;
  BoxSegment seg;
  Box box;
  std::int64_t offset = 0;
  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int z, int k) const {
    const std::int64_t w = seg.hi[0] - seg.lo[0], h = seg.hi[1] - seg.lo[1], d = seg.hi[2] - seg.lo[2];
    const std::int64_t i = offset + (x - seg.lo[0]) + w * ((y - seg.lo[1]) + h * ((z - seg.lo[2]) + d * k));
    const std::int64_t cell = box.index(x, y, z);
    if constexpr (Pack) buffer(i) = f(cell, seg.dirs.dir[k]);
    else f(cell, seg.dirs.dir[k]) = buffer(i);
  }
};

/// A BoxCopy of one plane, launched over (x, y, k).
template <class T, class MemSpace, bool Pack>
struct PlaneCopy {
  BoxCopy<T, MemSpace, Pack> copy;
  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int k) const { copy(x, y, copy.seg.lo[2], k); }
};

/// Copies `seg` between `pdf` and buffer[offset, offset + seg.length()). Does not fence.
template <bool Pack, class T, class ExecSpace>
void copyBox(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf, const BoxSegment& seg,
             const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer, std::int64_t offset) {
  if (seg.length() <= 0) return;
  BoxCopy<T, typename ExecSpace::memory_space, Pack> k{pdf.f, buffer, seg, pdf.box, offset};
  using Policy = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<4, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>;
  const int w = seg.hi[0] - seg.lo[0], tile = w < 256 ? w : 256;  // one x-run per tile (a GPU block of <= 256)
  Kokkos::parallel_for(Pack ? "wingbeat::HaloPackBox" : "wingbeat::HaloUnpackBox",
                       Policy(space, {seg.lo[0], seg.lo[1], seg.lo[2], 0},
                              {seg.hi[0], seg.hi[1], seg.hi[2], seg.dirs.count}, {tile, 1, 1, 1}),
                       k);
}

/// Copies `seg` between `pdf` and buffer[offset, offset + seg.length()) (the layout of its
/// BoxSegment). Does not fence.
template <bool Pack, class T, class ExecSpace>
void copySegment(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf,
                 const PlaneSegment& seg, const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer,
                 std::int64_t offset) {
  if (seg.length() <= 0) return;
  const BoxSegment box{{seg.x0, seg.y0, seg.z}, {seg.x1, seg.y1, seg.z + 1}, seg.dirs};
  PlaneCopy<T, typename ExecSpace::memory_space, Pack> k{{pdf.f, buffer, box, pdf.box, offset}};
  using Policy = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left, Kokkos::Iterate::Left>>;
  const int tile = seg.x1 - seg.x0 < 256 ? seg.x1 - seg.x0 : 256;  // one x-run per tile (a GPU block of <= 256)
  Kokkos::parallel_for(Pack ? "wingbeat::HaloPackSegment" : "wingbeat::HaloUnpackSegment",
                       Policy(space, {seg.x0, seg.y0, 0}, {seg.x1, seg.y1, seg.dirs.count}, {tile, 1, 1}), k);
}

inline constexpr int kHaloDirections = 9;

/// Values in the buffer of one face of a box.
KOKKOS_INLINE_FUNCTION std::int64_t haloLength(const Box& b) { return std::int64_t(kHaloDirections) * b.nx * b.ny; }

/// Two planes of a slab and their crossing directions: entries [0, L) of a face buffer belong
/// to plane zLow with directions `low`, entries [L, 2L) to plane zHigh with `high`
/// (L = haloLength of the box).
struct HaloFaces {
  int zLow = 0, zHigh = 0;
  ZCrossing low, high;
};

/// One value per (cell c of the plane, direction slot k of both faces: k < 9 the lower face's,
/// k >= 9 the upper face's): c fastest, contiguous in the plane and in the buffer; no index
/// division per value.
template <class T, class MemSpace, bool Pack>
struct HaloCopyPlanes {
  typename PdfField<T, MemSpace>::view_type f;
  Kokkos::View<T*, MemSpace> buffer;
  HaloFaces faces;
  std::int64_t plane = 0;  ///< cells per plane
  KOKKOS_INLINE_FUNCTION void operator()(std::int64_t c, std::int64_t slot) const {
    const int k = int(slot);
    const bool high = k >= kHaloDirections;
    const std::int64_t i = plane * k + c;
    const std::int64_t cell = plane * (high ? faces.zHigh : faces.zLow) + c;
    const int n = high ? faces.high.dir[k - kHaloDirections] : faces.low.dir[k];
    if constexpr (Pack) buffer(i) = f(cell, n);
    else f(cell, n) = buffer(i);
  }
};

/// Values in the buffer of both faces of a box.
KOKKOS_INLINE_FUNCTION std::int64_t haloFacesLength(const Box& b) { return 2 * haloLength(b); }

/// Copies between the planes of `faces` and `buffer` (haloFacesLength values), one kernel.
/// Does not fence.
template <bool Pack, class T, class ExecSpace>
void copyHaloFaces(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf,
                   const HaloFaces& faces, const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  const std::int64_t plane = std::int64_t(pdf.box.nx) * pdf.box.ny;
  HaloCopyPlanes<T, typename ExecSpace::memory_space, Pack> k{pdf.f, buffer, faces, plane};
  using Policy = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<2, Kokkos::Iterate::Left, Kokkos::Iterate::Left>,
                                       Kokkos::IndexType<std::int64_t>>;
  const std::int64_t tile = plane < 256 ? plane : 256;  // a run of the plane per tile (a GPU block of <= 256)
  Kokkos::parallel_for(Pack ? "wingbeat::HaloPack" : "wingbeat::HaloUnpack",
                       Policy(space, {0, 0}, {plane, std::int64_t(2 * kHaloDirections)}, {tile, 1}), k);
}

/// Packs the c_z = -1 populations of plane zLow and the c_z = +1 ones of plane zHigh of `pdf`
/// into `buffer` (haloFacesLength values: the lower face's, then the upper face's), one kernel.
/// Does not fence.
template <class T, class ExecSpace>
void packHaloFaces(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf, int zLow,
                   int zHigh, const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  copyHaloFaces<true>(space, pdf, HaloFaces{zLow, zHigh, ZCrossing::of(-1), ZCrossing::of(+1)}, buffer);
}

/// Writes a received buffer into the ghost planes: its first half (the lower neighbour's c_z = +1
/// populations) into plane zLow, its second half (the upper neighbour's c_z = -1 ones) into plane
/// zHigh. Does not fence.
template <class T, class ExecSpace>
void unpackHaloFaces(const ExecSpace& space, PdfField<T, typename ExecSpace::memory_space>& pdf, int zLow, int zHigh,
                     const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  copyHaloFaces<false>(space, pdf, HaloFaces{zLow, zHigh, ZCrossing::of(+1), ZCrossing::of(-1)}, buffer);
}
}  // namespace wingbeat::kernels
