// Implements: the launches of the coarse-fine coupling between two levels of a nested
// hierarchy (GridHierarchy.hpp), one function per step of each scheme:
// - explosion (ghost ring of level l+1 from level l): Rohde et al. 2006 from l's state at t
//   (RohdeInterface.hpp), or rescaled (Lagrava et al. 2012) from l's previous state b and
//   current state a blended at t + sub/2, non-equilibrium scaled by s_cf (LagravaInterface.hpp);
// - restriction (level l's covered cells from level l+1): rescaled, means with the
//   non-equilibrium scaled by 1/s_cf into l's free copy b, then point values into a (both with
//   up to 8 cells of an x-row per work item); Rohde, plain means (output only);
// - Rohde only: the fine ghost ring's own stream, and the coarse ring's coalesce-and-collide.
// Each launch is timed under its phase (PhaseTimer.hpp). Does not fence. Units: lattice.
// Test: tests/kernels/test_RefinementKernels.cpp, tests/kernels/test_InterfaceLanes.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <string>
#include <type_traits>
#include "kernels/lattice/PhaseTimer.hpp"
#include "kernels/refinement/HierarchyLevel.hpp"
#include "kernels/refinement/LagravaInterface.hpp"
#include "kernels/refinement/RohdeInterface.hpp"

namespace wingbeat::kernels::refinement {

template <class T, class ExecSpace, class Level>
void explodeRohde(const ExecSpace& space, const Level& v, Level& f, bool linear) {
  PhaseScope timed(Phase::Explode);
  using M = typename ExecSpace::memory_space;
  Explode<T, M> ex{v.a.f, f.a.f, f.ghost, v.block, f.block, v.nest, linear};
  Kokkos::parallel_for("wingbeat::refinement::Explode", Kokkos::RangePolicy<ExecSpace>(space, 0, f.ghost.extent(0)), ex);
}

template <class T, class ExecSpace, class Level>
void explodeRescaled(const ExecSpace& space, const Level& v, Level& f, int sub) {
  PhaseScope timed(Phase::Explode);
  using M = typename ExecSpace::memory_space;
  using Explode = ExplodeRescaled<T, M>;
  Explode ex{v.b.f, v.a.f, f.a.f, v.parentRuns, v.block, f.block, v.nest, T(0.5 * sub), T(v.neqScale)};
  // dynamic: the runs along y (the x faces, first in ringRuns) cost several times a run along
  // x, so equal halves of the list would leave one host thread waiting
  using Policy = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>;
  Kokkos::parallel_for("wingbeat::refinement::ExplodeRescaled", Policy(space, 0, Explode::items(v.parentRuns)), ex);
}

/// Level l's covered cells, x fastest: the children of neighbouring work items are contiguous.
template <class ExecSpace>
auto coveredCells(const ExecSpace& space, const Nest& n) {
  return Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
      space, {n.lo[0], n.lo[1], n.lo[2]}, {n.lo[0] + n.nc[0], n.lo[1] + n.nc[1], n.lo[2] + n.nc[2]});
}

/// Level l's covered x-rows in chunks of `Lanes::W` cells (work item (chunk, y, z)).
template <class Lanes, class ExecSpace>
auto coveredRowChunks(const ExecSpace& space, const Nest& n) {
  return Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
      space, {0, n.lo[1], n.lo[2]}, {Lanes::chunks(n), n.lo[1] + n.nc[1], n.lo[2] + n.nc[2]});
}

/// Work item r = one covered x-row (y, z) = (lo[1] + r % nc[1], lo[2] + r / nc[1]) of level l,
/// its chunks of `Lanes::W` cells in order.
template <class Lanes>
struct CoveredRow {
  Lanes lanes;
  KOKKOS_INLINE_FUNCTION void operator()(int r) const {
    const Nest& n = lanes.nest;
    const int y = n.lo[1] + r % n.nc[1], z = n.lo[2] + r / n.nc[1], chunks = Lanes::chunks(n);
    for (int c = 0; c < chunks; ++c) lanes(c, y, z);
  }
};

/// Launches `lanes` over level l's covered x-rows: on the host one row per work item, statically
/// split over z-major rows (faster than MDRange tiles, which interleave z-planes, in the
/// restriction and in the coarse step after it), on devices one chunk per work item.
template <class ExecSpace, class Lanes>
void overCoveredRows(const ExecSpace& space, const char* name, const Lanes& lanes) {
  const Nest& n = lanes.nest;
  if constexpr (std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>)
    Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(space, 0, n.nc[1] * n.nc[2]), CoveredRow<Lanes>{lanes});
  else
    Kokkos::parallel_for(name, coveredRowChunks<Lanes>(space, n), lanes);
}

template <class T, class ExecSpace, class Level>
void restrictRescaled(const ExecSpace& space, Level& v, const Level& f) {
  PhaseScope timed(Phase::Restrict);
  using M = typename ExecSpace::memory_space;
  using Means = RestrictLanes<T, M>;
  using Points = RestrictPointLanes<T, M>;
  overCoveredRows(space, "wingbeat::refinement::RestrictLanes", Means{f.a.f, v.b.f, v.block, f.block, v.nest, T(1.0 / v.neqScale)});
  overCoveredRows(space, "wingbeat::refinement::RestrictPointLanes", Points{v.b.f, v.a.f, v.block, v.nest});
}

template <class T, class ExecSpace, class Level>
void restrictRohde(const ExecSpace& space, const Level& v, const Level& f, typename Level::field_type& into) {
  PhaseScope timed(Phase::Restrict);
  using M = typename ExecSpace::memory_space;
  Kokkos::parallel_for("wingbeat::refinement::Restrict", coveredCells(space, v.nest),
                       Restrict<T, M>{f.a.f, into.f, v.block, f.block, v.nest, T(1)});
}

/// Rohde: the first `n` ghost cells of level v stream from their neighbours (no collision).
template <class T, class ExecSpace, class Level>
void ghostStreamRohde(const ExecSpace& space, Level& v, int n) {
  PhaseScope timed(Phase::Explode);
  GhostStream<T, typename ExecSpace::memory_space> gs{v.a.f, v.b.f, v.ghost, v.block};
  Kokkos::parallel_for("wingbeat::refinement::GhostStream", Kokkos::RangePolicy<ExecSpace>(space, 0, n), gs);
}

/// Rohde: the coarse ring of child f coalesces the packets leaving f and collides; then the
/// covered cells get the child's means (output only).
template <class T, class Op, class ExecSpace, class Level>
void coalesceRohde(const ExecSpace& space, Level& v, const Level& f) {
  {
    PhaseScope timed(Phase::Restrict);
    CoalesceCollide<T, Op, typename ExecSpace::memory_space> cc{v.a.f, v.b.f, f.a.f, v.ring, v.block, f.block, v.nest, v.params};
    Kokkos::parallel_for(std::string("wingbeat::refinement::CoalesceCollide<") + Op::name + ">",
                         Kokkos::RangePolicy<ExecSpace>(space, 0, v.ring.extent(0)), cc);
  }
  restrictRohde<T>(space, v, f, v.b);
}

}  // namespace wingbeat::kernels::refinement
