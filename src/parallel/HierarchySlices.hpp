// Implements: the slabs of a nested hierarchy (kernels/refinement/GridHierarchy.hpp) along one
// axis, y or z, over MPI ranks, as overlapping local hierarchies. The cuts lie on level-0 plane
// boundaries (so on whole
// parent cells of every level); rank r owns, on every level, the cells whose level-0 plane is in
// its slab. Its local hierarchy holds those cells plus an overlap of o_l level-l planes on each
// cut side (fewer where the level ends), whose values are copied from the neighbour that owns
// them after every own step and every restriction of that level (src/parallel/mpi/
// SlabHierarchyFlow.hpp). The local blocks look like whole blocks to the kernels: level 0 has a
// periodic face at a cut, a finer level an ordinary ghost ring beyond its overlap, filled by the
// explosion from the local coarser level. Those cut-side values are wrong, but between two
// copies nothing that an owned cell reads depends on them, when
//   o_L = 2 (the finest level: the pull reads one plane; a covered coarse cell next to the cut
//          restricts its children from one coarse cell = 2 fine planes of the overlap),
//   o_l >= o_(l+1)/2 + 2 for l < L (the finer local block must sit two cells inside this one,
//          the stencil reach of the explosion and of the restriction's point correction), even
//          on levels l >= 1 (whole parent cells),
// so o_0 = 4 and o_l = 4 for 0 < l < L. A fine ghost cell whose coarse parent is on the other
// rank is exploded from the local copy of that parent (the overlap), so every owned cell gets
// the arithmetic of one process: the populations equal the single-process ones bit for bit.
// nestedSlabs cuts the slabs at least o_0 planes thick with every cut inside the finest level,
// so every rank owns cells of every level. nestedCut picks the axis: of y and z, the one along
// which the finest level spans more level-0 planes (room for more cuts, and for a wing whose
// stroke plane is horizontal the smaller cut planes), the other when that one cannot be split.
// x is never cut: it is the axis of the step kernels' rows (a level's own step is limited to its
// owned planes by choosing rows, GridHierarchy::setStepPlanes). Refused
// (std::invalid_argument): more ranks than such cuts allow, periodic faces on the cut axis, the
// Rohde interface, and (for slabs from elsewhere) a rank whose local block misses a level or an
// overlap that reaches past the neighbour's own cells.
// Host only, no MPI. Units: cells of each level. Test: tests/src/test_HierarchySlices.cpp
#pragma once
#include <vector>
#include "kernels/refinement/HierarchySpec.hpp"
#include "src/parallel/SlabSplit.hpp"

namespace wingbeat::parallel {

/// One level of one rank's local hierarchy, in global level-l active indices along the cut axis.
struct LevelSlice {
  int lo = 0, hi = 0;        ///< the local active range [lo, hi)
  int ownLo = 0, ownHi = 0;  ///< the owned cells [ownLo, ownHi) (lo <= ownLo <= ownHi <= hi)
  int toLower = 0, toUpper = 0;  ///< owned planes the lower / upper neighbour keeps in its overlap
  int fromLower() const { return ownLo - lo; }
  int fromUpper() const { return hi - ownHi; }
};

struct HierarchySlice {
  kernels::refinement::HierarchySpec spec;  ///< the local hierarchy (cut faces periodic)
  std::vector<LevelSlice> levels;
  Slab slab;                  ///< owned level-0 planes
  int lower = -1, upper = -1; ///< neighbour ranks (-1: none)
  int axis = 2;               ///< the cut axis (1: y, 2: z)
};

/// The split of a hierarchy: the cut axis and one slab of level-0 planes along it per rank.
struct NestedCut {
  int axis = 2;
  std::vector<Slab> slabs;
};

/// Overlap planes o_l of level l in a hierarchy whose finest level is `finest` (header).
int overlapPlanes(int level, int finest);

/// Cost of each level-0 plane normal to `axis`: the cells of every level in it, each updated
/// 2^l times per level-0 step (the level's block, ring included).
std::vector<double> nestedPlaneCost(const kernels::refinement::HierarchySpec& spec, int axis = 2);

/// The slabs of `ranks` ranks along `axis` (1 or 2): cost-balanced by nestedPlaneCost, each at
/// least the level-0 overlap thick, every cut inside the finest level's planes (so every rank
/// owns cells of every level) and on a multiple of `granule` level-0 planes (a flow snapshot at
/// stride s = granule: a level-l output cell spans s level-l cells aligned to the level-0
/// corner, so a cut at level-0 plane A, level-l plane A 2^l, then splits no output cell of any
/// level); one rank: the whole block. Throws std::invalid_argument when no split fits.
std::vector<Slab> nestedSlabs(const kernels::refinement::HierarchySpec& spec, int ranks, int axis = 2,
                              int granule = 1);

/// The split of `ranks` ranks along `axis`, or (axis < 0) along the axis the header says;
/// checked by sliceHierarchy. Throws std::invalid_argument when neither axis fits, with the
/// reason along the axis that has room for more cuts.
NestedCut nestedCut(const kernels::refinement::HierarchySpec& spec, int ranks, int axis = -1, int granule = 1);

/// Every rank's slice of `slabs` along `axis` (from nestedSlabs). Throws std::invalid_argument
/// for what cannot be split (header), naming the rank and the level.
std::vector<HierarchySlice> sliceHierarchy(const kernels::refinement::HierarchySpec& spec,
                                           const std::vector<Slab>& slabs, int axis = 2);
inline std::vector<HierarchySlice> sliceHierarchy(const kernels::refinement::HierarchySpec& spec,
                                                  const NestedCut& cut) {
  return sliceHierarchy(spec, cut.slabs, cut.axis);
}

}  // namespace wingbeat::parallel
