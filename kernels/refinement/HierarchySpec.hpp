// Implements: what a nested hierarchy is made of (LevelBox per level, faces and sponge of level
// 0, collision, tau_0, interface scheme) and the checks a spec must pass before anything is
// allocated: 1 to 6 levels, even fine extents, every level two parent cells inside its parent
// (the interface stencils reach that far), level 1 clear of the sponge (which lies along the
// non-periodic faces only), and, for the rescaled interface, |tau - 1| >= 0.02 on both sides of
// every interface (a rate-1 collision erases the non-equilibrium the rescaling carries). Host
// only, lattice units.
// Test: tests/kernels/test_RefinementLayout.cpp
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>
#include "kernels/boundary/FaceBoundary.hpp"
#include "kernels/boundary/Sponge.hpp"
#include "kernels/collision/Registry.hpp"
#include "kernels/refinement/InterfaceScheme.hpp"
#include "kernels/refinement/LevelScaling.hpp"

namespace wingbeat::kernels::refinement {

/// One level's active region. Level 0: n = the whole block, origin ignored. Level l > 0:
/// origin = first covered cell in level-(l-1) active coordinates, n = active cells of level l
/// (even, = 2 x the covered extent). Gap rule: origin >= 2 and origin + n/2 + 2 <= n_parent.
struct LevelBox {
  int origin[3] = {0, 0, 0};
  int n[3] = {1, 1, 1};
};

struct HierarchySpec {
  std::vector<LevelBox> levels;  ///< coarsest first
  FaceSet faces;                 ///< faces of level 0
  SpongeSpec sponge;             ///< on level 0
  CollisionKind collision = CollisionKind::Cumulant;
  double tau0 = 0.8;             ///< relaxation time of level 0
  double omegaBulk = 1.0;        ///< bulk rate, same on every level (cumulant)
  InterfaceScheme interface = InterfaceScheme::Rescaled;
  /// Rohde only: explode with the centroid-preserving linear profile (Explode)
  bool linearExplosion = true;
  /// Rohde only: collide the inner ghost layer in the first fine sub-step (RohdeInterface.hpp)
  bool collideInnerGhosts = true;
};

struct LevelStats {
  int level = 0;
  std::int64_t blockCells = 0;   ///< cells stored (active + ghost ring)
  std::int64_t activeCells = 0;  ///< cells of the level's active region
  std::int64_t ownCells = 0;     ///< active cells not covered by a finer level
  std::int64_t bytes = 0;        ///< PDF copies + cell lists
  std::int64_t updatesPerCoarseStep = 0;  ///< bulk + re-collided cell updates per level-0 step
  double tau = 0;
};

constexpr int maxHierarchyLevels = 6;

/// Level l > 0 on axis a: even extent >= 2, two parent cells inside its parent, and (level 1)
/// clear of the level-0 sponge.
inline void checkLevelBox(const HierarchySpec& spec, int l, int a) {
  const LevelBox& lb = spec.levels[l];
  const std::string lev = "GridHierarchy: level " + std::to_string(l);
  if (lb.n[a] < 1 || (l > 0 && (lb.n[a] % 2 != 0 || lb.n[a] < 2)))
    throw std::invalid_argument(lev + " needs an even extent >= 2");
  if (l == 0) return;
  const int np = spec.levels[l - 1].n[a];
  if (lb.origin[a] < 2 || lb.origin[a] + lb.n[a] / 2 + 2 > np)
    throw std::invalid_argument(lev + " must lie 2 parent cells inside its parent (axis " + std::to_string(a) + ")");
  // the layer lies along the non-periodic faces only (kernels/boundary/Sponge.hpp)
  const auto layer = [&](int side) { return spec.faces.kind[2 * a + side] == FaceKind::Periodic ? 0 : spec.sponge.cells; };
  const int lo = layer(0), hi = layer(1);
  if (l == 1 && ((lo > 0 && lb.origin[a] - 1 < lo + 1) || (hi > 0 && lb.origin[a] + lb.n[a] / 2 + 1 > np - hi - 1)))
    throw std::invalid_argument("GridHierarchy: level 1 overlaps the sponge layer");
}

/// Every check of the spec, before any allocation.
inline void checkHierarchySpec(const HierarchySpec& spec) {
  const int L = int(spec.levels.size());
  if (L < 1 || L > maxHierarchyLevels) throw std::invalid_argument("GridHierarchy: 1 to 6 levels");
  for (int l = 0; l < L; ++l)
    for (int a = 0; a < 3; ++a) checkLevelBox(spec, l, a);
  if (spec.interface == InterfaceScheme::Rohde) return;
  for (int k = 0; k < L && L > 1; ++k) {
    const double tau = tauForLevel(spec.tau0, k);
    if (std::abs(tau - 1.0) < 0.02)
      throw std::invalid_argument("GridHierarchy: level " + std::to_string(k) + " has tau = " + std::to_string(tau) +
                                  "; the rescaled interface needs |tau - 1| >= 0.02 on both sides (a rate-1 "
                                  "collision erases the non-equilibrium); change tau or use interface = rohde");
  }
}

}  // namespace wingbeat::kernels::refinement
