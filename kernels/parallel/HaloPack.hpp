// Implements: the device kernels of a z-slab halo exchange for the A-B pull scheme
// (kernels/stream/StreamCollide.hpp). A slab of the lattice is stored with one ghost plane
// below (z = 0) and one above (z = nz - 1) its own planes. A cell of the first own plane pulls
// from the ghost plane below only the 9 populations with c_z = +1, one of the last own plane
// from the ghost plane above only the 9 with c_z = -1; so a face exchange moves 9 populations
// per face cell: pack copies those 9 planes of a slab's own boundary plane into a contiguous
// buffer (direction-major, cell index x + nx y fastest), unpack copies a received buffer into
// a ghost plane. Buffer length: 9 nx ny values. No communication here (that is the caller's,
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

template <class T, class MemSpace>
struct HaloPackPlane {
  typename PdfField<T, MemSpace>::view_type f;
  Kokkos::View<T*, MemSpace> buffer;
  ZCrossing dirs;
  std::int64_t plane = 0, offset = 0;  ///< cells per plane; first cell of the plane
  KOKKOS_INLINE_FUNCTION void operator()(std::int64_t i) const {
    const int k = int(i / plane);
    buffer(i) = f(offset + i % plane, dirs.dir[k]);
  }
};

template <class T, class MemSpace>
struct HaloUnpackPlane {
  typename PdfField<T, MemSpace>::view_type f;
  Kokkos::View<const T*, MemSpace> buffer;
  ZCrossing dirs;
  std::int64_t plane = 0, offset = 0;
  KOKKOS_INLINE_FUNCTION void operator()(std::int64_t i) const {
    const int k = int(i / plane);
    f(offset + i % plane, dirs.dir[k]) = buffer(i);
  }
};

/// Copies the populations with c_z = sign of plane z of `pdf` into `buffer` (haloLength values).
/// Does not fence.
template <class T, class ExecSpace>
void packHalo(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& pdf, int z, int sign,
              const Kokkos::View<T*, typename ExecSpace::memory_space>& buffer) {
  const std::int64_t plane = std::int64_t(pdf.box.nx) * pdf.box.ny;
  HaloPackPlane<T, typename ExecSpace::memory_space> k{pdf.f, buffer, ZCrossing::of(sign), plane, plane * z};
  Kokkos::parallel_for("wingbeat::HaloPack", Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<std::int64_t>>(
                                                  space, 0, haloLength(pdf.box)),
                       k);
}

/// Writes `buffer` (from packHalo with the same sign) into plane z of `pdf`. Does not fence.
template <class T, class ExecSpace>
void unpackHalo(const ExecSpace& space, PdfField<T, typename ExecSpace::memory_space>& pdf, int z, int sign,
                const Kokkos::View<const T*, typename ExecSpace::memory_space>& buffer) {
  const std::int64_t plane = std::int64_t(pdf.box.nx) * pdf.box.ny;
  HaloUnpackPlane<T, typename ExecSpace::memory_space> k{pdf.f, buffer, ZCrossing::of(sign), plane, plane * z};
  Kokkos::parallel_for("wingbeat::HaloUnpack", Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<std::int64_t>>(
                                                    space, 0, haloLength(pdf.box)),
                       k);
}

}  // namespace wingbeat::kernels
