// Implements: automatic placement of the nested boxes of a static refined grid around a body.
// Input in SI (lattice frame, metres): the body's bounding box, the finest spacing dx, the
// number of levels L, a margin in cells of each level, the far-field distance (in body
// lengths, body length = largest side of the bounding box) from the body box to the outer
// boundary, and an optional sponge thickness (level-0 cells, added outside the far field).
// All boxes live on one integer grid of finest cells anchored at x = 0 m; level l has cells
// of s_l = 2^(L-1-l) finest cells, and its box is aligned to its parent's cells (multiples of
// s_(l-1)). Level L-1 = body box + margin; level l = level l+1 + (1 ring + margin) level-l
// cells (the gap rule of GridHierarchy needs margin >= 1); level 0 also covers the far field.
// Automatic boxes are then grown along x (by whole parent cells, split over both sides) until
// each level's block row (active cells plus the ghost ring, GridHierarchy) is a multiple of
// `rowMultiple` cells (kernels::kAlignedRowCells: aligned SIMD rows of the bulk kernel).
// Explicit boxes (one per level, metres) override the automatic ones: they are rounded
// outwards to their parent's cells and checked for nesting (not grown).
// Output: the kernels' HierarchySpec levels (lattice units) plus each box in metres.
// Test: tests/kernels/test_RefinementLayout.cpp
#pragma once
#include <array>
#include <vector>
#include "kernels/refinement/GridHierarchy.hpp"

namespace wingbeat::flow {

struct BoxSI {
  std::array<double, 3> min_m{0, 0, 0}, max_m{0, 0, 0};
};

struct LayoutRequest {
  BoxSI body;                      ///< body bounding box, lattice frame [m]
  double finestDx_m = 0;           ///< spacing of the finest level [m]
  int levels = 1;                  ///< 1..6
  int marginCells = 4;             ///< margin per level, in that level's cells (>= 1)
  double farField_bodyLengths = 5; ///< body box to outer boundary, in body lengths
  int spongeCells = 0;             ///< extra level-0 cells outside the far field (sponge)
  int rowMultiple = kernels::kAlignedRowCells;  ///< block rows along x a multiple of this (automatic boxes; 1: off)
  std::vector<BoxSI> explicitBoxes;  ///< empty, or one per level (coarsest first) [m]
};

struct Layout {
  std::vector<kernels::refinement::LevelBox> levels;  ///< for HierarchySpec::levels
  std::vector<BoxSI> boxes;        ///< active region of each level [m]
  std::vector<double> dx_m;        ///< spacing of each level [m]
  std::array<double, 3> origin_m{0, 0, 0};  ///< lower corner of level 0 [m]
};

/// Throws std::invalid_argument for an impossible request (levels out of range, explicit
/// boxes that do not nest with the required gap).
Layout placeNestedBoxes(const LayoutRequest& r);

}  // namespace wingbeat::flow
