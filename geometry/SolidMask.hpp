// Implements: the per-cell solid mask of a closed body over a block, updated on the device
// over a band: mask(c) = kSolid when the node is inside the body (DeviceShape::inside, the
// same test findLinks uses, so the two agree bit for bit), kUncovered when it was kSolid and
// is now outside (a newly uncovered cell the caller must refill, then clear), else 0.
// One mask per body (or one shared mask when bodies never overlap). The band must contain
// every cell that was solid before: with bands of bbox + 2 cells that holds while the body
// moves less than one cell per update; otherwise pass Band::unite(old, new).
// Plates have no interior: updateSolidMask does nothing for them. Units: cells.
// Test: tests/geometry/test_FindLinksSphere.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include "geometry/LatticeFrame.hpp"
#include "geometry/LatticeTransform.hpp"
#include "geometry/RigidMotionPod.hpp"
#include "geometry/Shape.hpp"

namespace wingbeat::geometry {

enum SolidMaskBits : std::uint8_t { kSolid = 1, kUncovered = 2 };

template <class MemSpace>
struct UpdateSolidMaskKernel {
  DeviceShape<MemSpace> shape;
  LatticeTransform xf;
  kernels::Box box;
  Kokkos::View<std::uint8_t*, MemSpace> mask;

  KOKKOS_INLINE_FUNCTION void operator()(int i, int j, int k) const {
    double xb[3];
    xf.toBody(i, j, k, xb);
    const int c = box.index(i, j, k);
    const std::uint8_t old = mask(c);
    mask(c) = shape.inside(xb) ? std::uint8_t(kSolid) : ((old & kSolid) ? std::uint8_t(kUncovered) : std::uint8_t(0));
  }
};

/// Updates `mask` (size box.cells()) over `band` for the body at `motion`. Does not fence.
template <class ExecSpace>
void updateSolidMask(const ExecSpace& space, const DeviceShape<typename ExecSpace::memory_space>& shape,
                     const RigidMotionPod& motion, const LatticeFrame& frame, const Band& band,
                     const Kokkos::View<std::uint8_t*, typename ExecSpace::memory_space>& mask) {
  if (!shape.closed() || band.empty()) return;
  using Mem = typename ExecSpace::memory_space;
  UpdateSolidMaskKernel<Mem> k{shape, LatticeTransform::make(motion, frame), frame.box, mask};
  Kokkos::parallel_for("wingbeat::geometry::UpdateSolidMask",
                       Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                           space, {band.lo[0], band.lo[1], band.lo[2]}, {band.hi[0], band.hi[1], band.hi[2]}),
                       k);
}

}  // namespace wingbeat::geometry
