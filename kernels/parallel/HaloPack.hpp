// Implements: the device kernels of a z-slab halo exchange for the A-B pull scheme
// (kernels/stream/StreamCollide.hpp). A slab of the lattice is stored with one ghost plane
// below (z = 0) and one above (z = nz - 1) its own planes. A cell of the first own plane pulls
// from the ghost plane below only the 9 populations with c_z = +1, one of the last own plane
// from the ghost plane above only the 9 with c_z = -1; so a face exchange moves 9 populations
// per face cell. Pack copies, in one kernel, the populations that leave through both faces
// (c_z = -1 of the first own plane, c_z = +1 of the last) into one buffer, per face
// direction-major with the cell index x + nx y fastest; unpack writes a received buffer into
// the two ghost planes. Buffer length: 2 x 9 nx ny values. One kernel per direction of
// transfer keeps the thread synchronisations per step at two. No communication here (that is the caller's,
// src/parallel/mpi/). Units: lattice. Test: tests/kernels/test_HaloPack.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"

namespace wingbeat::kernels {

/// The 9 D3Q27 directions with c_z = sign (+1 or -1), in direction order.
struct ZCrossing {
  int dir[9] = {};
  static ZCrossing of(int sign) {
    ZCrossing z;
    int k = 0;
    for (int n = 0; n < 27; ++n)
      if (D3Q27::cz(n) == sign) z.dir[k++] = n;
    return z;
  }
};

inline constexpr int kHaloDirections = 9;

/// Values in the buffer of one face of a box.
KOKKOS_INLINE_FUNCTION std::int64_t haloLength(const Box& b) {
  return std::int64_t(kHaloDirections) * b.nx * b.ny;
}

/// Two planes of a slab and their crossing directions: entries [0, L) of a face buffer belong
/// to plane zLow with directions `low`, entries [L, 2L) to plane zHigh with `high`
/// (L = haloLength of the box).
struct HaloFaces {
  int zLow = 0, zHigh = 0;
  ZCrossing low, high;
};

template <class T, class MemSpace, bool Pack>
struct HaloCopyPlanes {
  typename PdfField<T, MemSpace>::view_type f;
  Kokkos::View<T*, MemSpace> buffer;
  HaloFaces faces;
  std::int64_t plane = 0;  ///< cells per plane
  KOKKOS_INLINE_FUNCTION void operator()(std::int64_t i) const {
    const std::int64_t half = kHaloDirections * plane;
    const bool high = i >= half;
    const std::int64_t j = high ? i - half : i;
    const int k = int(j / plane);
    const std::int64_t cell = plane * (high ? faces.zHigh : faces.zLow) + j % plane;
    const int n = high ? faces.high.dir[k] : faces.low.dir[k];
    if constexpr (Pack) buffer(i) = f(cell, n);
    else f(cell, n) = buffer(i);
  }
};

/// Values in the buffer of both faces of a box.
KOKKOS_INLINE_FUNCTION std::int64_t haloFacesLength(const Box& b) { return 2 * haloLength(b); }

/// Packs the c_z = -1 populations of plane zLow and the c_z = +1 ones of plane zHigh of `pdf`
/// into `buffer` (haloFacesLength values: the lower face's, then the upper face's), one kernel.
/// Does not fence.
template <class T, class ExecSpace>
void packHaloFaces(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf, int zLow,
                   int zHigh, const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  const HaloFaces faces{zLow, zHigh, ZCrossing::of(-1), ZCrossing::of(+1)};
  HaloCopyPlanes<T, typename ExecSpace::memory_space, true> k{pdf.f, buffer, faces,
                                                              std::int64_t(pdf.box.nx) * pdf.box.ny};
  Kokkos::parallel_for("wingbeat::HaloPack",
                       Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<std::int64_t>>(space, 0, haloFacesLength(pdf.box)), k);
}

/// Writes a received buffer into the ghost planes: its first half (the lower neighbour's c_z = +1
/// populations) into plane zLow, its second half (the upper neighbour's c_z = -1 ones) into plane
/// zHigh. Does not fence.
template <class T, class ExecSpace>
void unpackHaloFaces(const ExecSpace& space, PdfField<T, typename ExecSpace::memory_space>& pdf, int zLow, int zHigh,
                     const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  const HaloFaces faces{zLow, zHigh, ZCrossing::of(+1), ZCrossing::of(-1)};
  HaloCopyPlanes<T, typename ExecSpace::memory_space, false> k{pdf.f, buffer, faces,
                                                               std::int64_t(pdf.box.nx) * pdf.box.ny};
  Kokkos::parallel_for("wingbeat::HaloUnpack",
                       Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<std::int64_t>>(space, 0, haloFacesLength(pdf.box)), k);
}

}  // namespace wingbeat::kernels
