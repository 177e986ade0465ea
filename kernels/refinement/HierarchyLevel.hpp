// Implements: the storage of one level of a nested hierarchy (GridHierarchy.hpp): its block
// (active region plus, for l > 0, a ghost ring of Nest::ghost cells), both PdfFields of the A-B
// pull scheme, its relaxation from tauForLevel (acoustic scaling), its origin in level-0 units,
// and the cell lists of its interfaces: its own ghost ring (l > 0) and, where a finer level
// sits inside it, that level's Nest and coarse ring (Rohde: re-collided ring; rescaled: ring
// parents of the child's ghosts, as x-runs). Memory: 2 x 27 sizeof(T) per block cell + 4 B per
// listed cell (8 B per run).
// Units: lattice (each level in its own units; origin in level-0 cell units).
// Test: tests/kernels/test_RefinementKernels.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cmath>
#include "kernels/collision/CollisionParams.hpp"
#include "kernels/lattice/DeviceIndexList.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/refinement/HierarchySpec.hpp"
#include "kernels/refinement/LagravaInterface.hpp"
#include "kernels/refinement/RohdeInterface.hpp"

namespace wingbeat::kernels::refinement {

template <class T, class MemSpace>
struct HierarchyLevel {
  using field_type = PdfField<T, MemSpace>;
  using IndexView = Kokkos::View<int*, MemSpace>;

  Box block;
  int pad = 0;          ///< offset of the active region inside the block
  double tau = 0.5, origin0[3] = {0, 0, 0};
  double neqScale = 1;  ///< s_cf of the interface to level l+1 (rescaled scheme)
  CollisionParams<T> params;
  field_type a, b;      ///< current (post-collision) state and the stream target
  Nest nest;            ///< where level l+1 sits (if any)
  IndexView ghost;      ///< own ghost ring (l > 0), outer layer first
  int outerGhosts = 0;  ///< outer-layer cells at the front of `ghost`
  IndexView ring;       ///< coarse ring of level l+1 (if any; Rohde scheme)
  IndexView parentRuns; ///< coarse ring of level l+1 (parents of its ghosts) as runs (ringRuns; rescaled)
  IndexView walls;      ///< level-0 wall-face cells

  /// Level l of a checked spec (checkHierarchySpec); `parent` is level l-1 (null for l = 0).
  static HierarchyLevel make(const HierarchySpec& spec, int l, const HierarchyLevel* parent) {
    HierarchyLevel v;
    const LevelBox& lb = spec.levels[l];
    v.pad = l == 0 ? 0 : Nest::ghost;
    v.block = Box{lb.n[0] + 2 * v.pad, lb.n[1] + 2 * v.pad, lb.n[2] + 2 * v.pad};
    v.a = field_type("wingbeat::refinement::pdfA", v.block);
    v.b = field_type("wingbeat::refinement::pdfB", v.block);
    v.tau = tauForLevel(spec.tau0, l);
    v.params.omega = T(1.0 / v.tau);
    v.params.omegaBulk = T(spec.omegaBulk);
    if (!parent) return v;
    for (int a = 0; a < 3; ++a) v.origin0[a] = parent->origin0[a] + std::ldexp(double(lb.origin[a]), -(l - 1));
    v.ghost = toDevice<MemSpace>("wingbeat::refinement::ghostCells", ghostCells(v.block));
    v.outerGhosts = outerGhostCount(v.block);
    return v;
  }

  /// Records where `child` (level l+1, box `cb`) sits and lists the coarse ring of the scheme.
  void attach(const LevelBox& cb, const HierarchyLevel& child, InterfaceScheme scheme) {
    for (int a = 0; a < 3; ++a) {
      nest.lo[a] = pad + cb.origin[a];
      nest.nc[a] = cb.n[a] / 2;
    }
    if (scheme == InterfaceScheme::Rohde) {
      ring = toDevice<MemSpace>("wingbeat::refinement::ringCells", ringCells(block, nest));
      return;
    }
    neqScale = neqScaleCoarseToFine(tau, child.tau);
    parentRuns = toDevice<MemSpace>("wingbeat::refinement::ringParentRuns", ringRuns(block, nest, interfaceLanes<MemSpace>));
  }
};

}  // namespace wingbeat::kernels::refinement
