// Implements: storage of the 27 populations of a block, structure of arrays (cell index
// fastest, one plane per direction), stored as deviations f~_i = f_i - w_i.
// The planes are `stride` elements apart (cells rounded up to 64 bytes) inside one
// allocation with `guard` spare elements before and after, so SIMD rows may read one element
// past either end of a plane. Bytes per cell stored: 27 sizeof(T) per copy; the A-B scheme
// keeps two copies. Units: lattice.
#pragma once
#include <Kokkos_Core.hpp>
#include <string>
#include "kernels/lattice/Box.hpp"

namespace wingbeat::kernels {

template <class T, class MemSpace = Kokkos::DefaultExecutionSpace::memory_space>
struct PdfField {
  using value_type = T;
  /// f(cell, direction). LayoutLeft over (stride, 27): the cell index has unit stride known at
  /// compile time, so loops over neighbouring cells are contiguous vector loads (a LayoutStride
  /// view's runtime unit stride makes them gathers). Cells past box.cells() are padding.
  using view_type = Kokkos::View<T**, Kokkos::LayoutLeft, MemSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
  static constexpr std::size_t guard = 64;
  Box box;
  std::size_t stride = 0;
  Kokkos::View<T*, MemSpace> storage;  ///< owns the memory
  view_type f;

  PdfField() = default;
  PdfField(const std::string& label, const Box& b) : box(b) {
    const std::size_t align = 64 / sizeof(T);
    stride = (std::size_t(b.cells()) + align - 1) / align * align;
    storage = Kokkos::View<T*, MemSpace>(label, 27 * stride + 2 * guard);
    f = view_type(storage.data() + guard, stride, 27);
  }
  T* data() const { return storage.data() + guard; }

  static constexpr std::size_t bytesPerCell() { return 27 * sizeof(T); }
};

}  // namespace wingbeat::kernels
