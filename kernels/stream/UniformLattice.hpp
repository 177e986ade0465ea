// Implements: one uniform block of the D3Q27 lattice advanced by the A-B pull scheme:
// bulk stream-collide (periodic wrap everywhere) and the face cells (kernels/boundary/FaceStep.hpp:
// SIMD face rows, the other rows by the bulk kernel), an optional absorbing layer fused into
// the collision, then swap of the two copies. Memory: 2 x 27 sizeof(T) bytes per cell plus
// 4 bytes per row (or per face cell where a face has a velocity profile). Units: lattice. Test: tests/kernels/test_StreamCollide.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <functional>
#include <utility>
#include <vector>
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/stream/StreamCollide.hpp"
#include "kernels/boundary/FaceBoundary.hpp"
#include "kernels/boundary/FaceStep.hpp"
#include "kernels/collision/Registry.hpp"
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat::kernels {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class UniformLattice {
 public:
  using exec_space = ExecSpace;
  using mem_space = typename ExecSpace::memory_space;
  using field_type = PdfField<T, mem_space>;

  UniformLattice(const Box& box, const FaceSet& faces, CollisionKind collision)
      : box_(box), faces_(faces), collision_(collision),
        a_("wingbeat::pdfA", box), b_("wingbeat::pdfB", box),
        profiles_(FaceProfiles<T, mem_space>::make(box, faces)), faceStep_(box, faces, profiles_) {}

  const Box& box() const { return box_; }
  CollisionKind collision() const { return collision_; }
  /// The current (post-collision) state.
  field_type& state() { return a_; }
  const field_type& state() const { return a_; }

  /// Bytes per cell kept (both copies) and moved per cell update (bulk).
  static constexpr std::size_t bytesPerCellStored() { return 2 * field_type::bytesPerCell(); }
  static constexpr std::size_t bytesPerCellMoved() { return 2 * field_type::bytesPerCell(); }
  std::int64_t wallCellCount() const { return faceStep_.cellCount(); }

  /// One time step. `beforeStream(src)` runs on the source copy (post-collision state of the
  /// last step) before the bulk kernel: moving-body boundaries write their bounce-back
  /// values there. Does not fence.
  void step(const CollisionParams<T>& p, const std::function<void(field_type&)>& beforeStream = {}) {
    if (beforeStream) beforeStream(a_);
    withCollision(collision_, [&](auto op) {
      using Op = decltype(op);
      {
        kernels::PhaseScope timed(kernels::Phase::Bulk);
        faceStep_.template bulk<Op>(space_, a_, b_, p, sponge_);
      }
      if (!faceStep_.empty()) {
        kernels::PhaseScope timed(kernels::Phase::Faces);
        faceStep_.template run<Op>(space_, a_, b_, p, sponge_);
      }
    });
    std::swap(a_, b_);
  }

  /// True when stepPlanes can run (host back-end with face rows, kernels/boundary/FaceStep.hpp).
  bool stepsPlanes() const { return faceStep_.stepsPlanes(); }
  /// One time step of planes only, part by part: `parts` are plane ranges [z0, z1), updated in
  /// order, afterPart(k, dst) after part k (dst: the new state of its planes, before the
  /// swap); planes in no part are not updated. Per cell the arithmetic of step(). Fences
  /// before each afterPart.
  void stepPlanes(const CollisionParams<T>& p, const std::function<void(field_type&)>& beforeStream,
                  const std::vector<std::pair<int, int>>& parts,
                  const std::function<void(std::size_t, field_type&)>& afterPart) {
    if (beforeStream) beforeStream(a_);
    withCollision(collision_, [&](auto op) {
      using Op = decltype(op);
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const auto [z0, z1] = parts[k];
        {
          kernels::PhaseScope timed(kernels::Phase::Bulk);
          faceStep_.template bulk<Op>(space_, a_, b_, p, sponge_, z0, z1);
        }
        {
          kernels::PhaseScope timed(kernels::Phase::Faces);
          faceStep_.template run<Op>(space_, a_, b_, p, sponge_, z0, z1);
        }
        space_.fence();
        if (afterPart) afterPart(k, b_);
      }
    });
    std::swap(a_, b_);
  }

  /// Absorbing layer applied in every step after the collision (kernels/boundary/Sponge.hpp).
  void setSponge(const SpongeProfile<T, mem_space>& s) { sponge_ = s; }

  void fence() const { space_.fence(); }
  const ExecSpace& space() const { return space_; }
  const FaceSet& faces() const { return faces_; }

  /// Saves or loads the state (src/run/Checkpoint.hpp): the post-collision copy only, since
  /// the pull step writes every cell of the other copy before anything reads it.
  template <class Ar>
  void checkpoint(Ar& ar) {
    ar.view("lattice.pdf", a_.storage);
  }

 private:
  Box box_;
  FaceSet faces_;
  CollisionKind collision_;
  ExecSpace space_{};
  field_type a_, b_;
  FaceProfiles<T, mem_space> profiles_;  ///< per-cell inlet velocities (kernels/boundary/InletProfile.hpp)
  FaceStep<T, ExecSpace> faceStep_;     ///< the face cells (kernels/boundary/FaceStep.hpp)
  SpongeProfile<T, mem_space> sponge_;
};

}  // namespace wingbeat::kernels
