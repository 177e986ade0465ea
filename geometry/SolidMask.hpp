// Implements: the per-cell solid mask of a closed body over a block, updated on the device
// over a band, with the inside test findLinks uses (DeviceShape::inside at the node's body
// coordinates), so mask and links agree bit for bit. Per node of the band:
//   inside now                 -> kSolid set, kUncovered cleared
//   not inside, kSolid was set -> kSolid cleared, kUncovered set (newly uncovered: the caller
//                                 refills it, then clears kUncovered)
//   otherwise                  -> unchanged (other bits are preserved)
// The band must contain every cell that was solid before: with bands of bbox + 2 cells that
// holds while the body moves less than one cell per update; otherwise pass
// Band::unite(old, new).
// Sharing one mask between several closed bodies: the one-pose form would take another
// body's solid cells inside this body's band for uncovered ones. Use the two-pose form
// (previous and current motion), which only uncovers cells that were inside THIS body at its
// previous pose, or one mask per body. Plates have no interior: both forms do nothing for
// them. Units: cells. Test: tests/geometry/test_FindLinksSphere.cpp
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
  LatticeTransform xf, xfPrev;
  bool usePrev;
  kernels::Box box;
  Kokkos::View<std::uint8_t*, MemSpace> mask;

  KOKKOS_INLINE_FUNCTION void operator()(int i, int j, int k) const {
    double xb[3];
    xf.toBody(i, j, k, xb);
    const int c = box.index(i, j, k);
    const std::uint8_t old = mask(c);
    if (shape.inside(xb)) {
      mask(c) = std::uint8_t((old & ~std::uint8_t(kUncovered)) | kSolid);
      return;
    }
    if (!(old & kSolid)) return;
    if (usePrev) {
      double xp[3];
      xfPrev.toBody(i, j, k, xp);
      if (!shape.inside(xp)) return;  // solid, but not ours
    }
    mask(c) = std::uint8_t((old & ~std::uint8_t(kSolid)) | kUncovered);
  }
};

namespace detail {
template <class ExecSpace>
void launchSolidMask(const ExecSpace& space, const UpdateSolidMaskKernel<typename ExecSpace::memory_space>& k,
                     const Band& band) {
  Kokkos::parallel_for("wingbeat::geometry::UpdateSolidMask",
                       Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                           space, {band.lo[0], band.lo[1], band.lo[2]}, {band.hi[0], band.hi[1], band.hi[2]}),
                       k);
}
}  // namespace detail

/// Updates `mask` (size box.cells()) over `band` for the body at `motion`: any kSolid cell
/// of the band outside the body becomes kUncovered. Does not fence.
template <class ExecSpace>
void updateSolidMask(const ExecSpace& space, const DeviceShape<typename ExecSpace::memory_space>& shape,
                     const RigidMotionPod& motion, const LatticeFrame& frame, const Band& band,
                     const Kokkos::View<std::uint8_t*, typename ExecSpace::memory_space>& mask) {
  if (!shape.closed() || band.empty()) return;
  const LatticeTransform xf = LatticeTransform::make(motion, frame);
  detail::launchSolidMask(space, UpdateSolidMaskKernel<typename ExecSpace::memory_space>{shape, xf, xf, false, frame.box, mask},
                          band);
}

/// As above, for a mask shared by several bodies: only cells inside this body at
/// `previous` (its last update) can become kUncovered. For the first placement pass the
/// same motion twice (marks the interior, uncovers nothing). Does not fence.
template <class ExecSpace>
void updateSolidMask(const ExecSpace& space, const DeviceShape<typename ExecSpace::memory_space>& shape,
                     const RigidMotionPod& previous, const RigidMotionPod& motion, const LatticeFrame& frame,
                     const Band& band, const Kokkos::View<std::uint8_t*, typename ExecSpace::memory_space>& mask) {
  if (!shape.closed() || band.empty()) return;
  detail::launchSolidMask(space,
                          UpdateSolidMaskKernel<typename ExecSpace::memory_space>{
                              shape, LatticeTransform::make(motion, frame), LatticeTransform::make(previous, frame),
                              true, frame.box, mask},
                          band);
}

}  // namespace wingbeat::geometry
