// Implements: the device list of boundary links of moving/curved bodies that the
// interpolated bounce-back and momentum-exchange kernels consume. Filled every step on the
// device by geometry/ (link-surface intersection); no host round trip.
// A link (x_f, i): fluid cell x_f whose neighbour along c_i lies across a body surface;
// the surface cuts the segment x_f -> x_f + c_i at x_f + q c_i, q in (0, 1]. A partial link
// (kLinkPartial, near a smeared plate edge) blocks only a fraction w of the populations.
// Units: lattice (cells, lattice velocity). Memory: 4+4+8+24+4+4 = 48 bytes per link.
#pragma once
#include <Kokkos_Core.hpp>
#include <string>

namespace wingbeat::kernels {

enum LinkFlags : int {
  kLinkSecondNode = 1,  ///< x_f - c_i is a fluid cell on the same side (Bouzidi q < 1/2 usable)
  kLinkPartial = 2,     ///< partly blocked link (smeared plate edge): weight in bits 8-23
};

/// Blocking weight of a link in [0, 1]: 1 unless kLinkPartial (then 16-bit fixed point).
KOKKOS_INLINE_FUNCTION double linkWeight(int flags) {
  return (flags & kLinkPartial) ? double((flags >> 8) & 0xFFFF) * (1.0 / 65535.0) : 1.0;
}
/// Flags bits that store weight w in (0, 1) (kLinkPartial | w in bits 8-23).
KOKKOS_INLINE_FUNCTION int partialLinkFlags(double w) {
  const int q = int(w * 65535.0 + 0.5);
  return kLinkPartial | ((q < 1 ? 1 : (q > 65535 ? 65535 : q)) << 8);
}

template <class MemSpace>
struct BoundaryLinks {
  Kokkos::View<int*, MemSpace> cell;   ///< block index of x_f
  Kokkos::View<int*, MemSpace> dir;    ///< D3Q27 direction i (from x_f towards the wall)
  Kokkos::View<double*, MemSpace> q;   ///< wall fraction along c_i, (0, 1]
  Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace> uw;  ///< (link, 3) wall velocity at the cut point
  Kokkos::View<int*, MemSpace> flags;  ///< LinkFlags bits
  Kokkos::View<int*, MemSpace> body;   ///< body id (index into the caller's body list)
  Kokkos::View<int, MemSpace> count;   ///< number of valid entries (device scalar)
  Kokkos::View<int, MemSpace> overflow;  ///< set to 1 when more links than capacity were found

  BoundaryLinks() = default;
  explicit BoundaryLinks(int capacity, const std::string& label = "wingbeat::links")
      : cell(label + ".cell", capacity), dir(label + ".dir", capacity), q(label + ".q", capacity),
        uw(label + ".uw", capacity, 3), flags(label + ".flags", capacity), body(label + ".body", capacity),
        count(label + ".count"), overflow(label + ".overflow") {}
  KOKKOS_INLINE_FUNCTION int capacity() const { return int(cell.extent(0)); }
  static constexpr std::size_t bytesPerLink() { return 4 + 4 + 8 + 24 + 4 + 4; }

  /// Device-side append; returns the slot or -1 (and flags overflow) when full.
  KOKKOS_INLINE_FUNCTION int append() const {
    const int slot = Kokkos::atomic_fetch_add(&count(), 1);
    if (slot >= int(cell.extent(0))) {
      overflow() = 1;
      return -1;
    }
    return slot;
  }
  /// Device-side reservation of n consecutive slots with one atomic: returns the first; slots
  /// at or past capacity() are not to be written (overflow is flagged, and count still grows
  /// by n, so the caller can regrow the list to the count). One atomic per node instead of
  /// one per link: on CPUs the shared counter's cache line otherwise moves between cores
  /// for every link.
  KOKKOS_INLINE_FUNCTION int reserve(int n) const {
    const int first = Kokkos::atomic_fetch_add(&count(), n);
    if (first + n > int(cell.extent(0))) overflow() = 1;
    return first;
  }
};

}  // namespace wingbeat::kernels
