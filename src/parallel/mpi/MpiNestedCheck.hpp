// Implements: the check of `wingbeat_mpi nested`: a nested hierarchy without bodies, split into
// slabs along z or y over the ranks (src/parallel/mpi/SlabHierarchyFlow.hpp), against the whole hierarchy
// advanced on every rank alone (kernels/refinement/GridHierarchy.hpp). A walled box (no-slip on
// all six faces, so level 0 has face cells on every side) holds the flow
//   u = U sin(2 pi x / n_x) cos(2 pi y / n_y) sin(pi z / n_z), v = -U cos(..) sin(..) sin(..),
//   w = U sin(2 pi x / n_x) sin(pi z / n_z) / 2  (level-0 cell units),
// with 2 or 3 levels nested around its centre, so the refinement interfaces cross the cuts
// (--axis y: the same box and flow with the roles of y and z swapped, cut along y).
// After the steps every rank compares the planes it owns, on every level, with the whole
// hierarchy's, bit for bit; the ranks' counts are summed, and the check also asks that every
// population of every level was compared exactly once (the owned planes tile the levels). Not
// compared: the outermost ghost planes of a finer level at its z ends, which hold the wrapped
// pull of the last step until the next explosion overwrites them (no state), at the ends along
// the split axis.
// Units: lattice. Test: tests/parallel (ctest label mpi).
#pragma once
#include <mpi.h>
#include <cstdint>
#include <string>
#include <vector>
#include "src/parallel/SlabSplit.hpp"

namespace wingbeat::parallel {

struct MpiNestedOptions {
  int levels = 3;       ///< 2 or 3
  int steps = 3;        ///< level-0 steps
  int nz = 24;          ///< level-0 planes along the split axis
  int axis = 2;         ///< the split axis (1: y, 2: z)
  std::string precision = "float";
  double u0 = 0.04;     ///< lattice units of level 0
};

struct MpiNestedReport {
  int ranks = 1;
  std::vector<Slab> slabs;
  std::int64_t compared = 0, expected = 0, mismatches = 0;
  double maxAbsDiff = 0;
};

/// Runs the check on every rank of `comm` (collective). Throws std::invalid_argument for what
/// the ranks cannot split, on every rank alike.
MpiNestedReport runMpiNestedCheck(MPI_Comm comm, const MpiNestedOptions& o);

/// The report as text (rank 0 prints it).
std::string reportText(const MpiNestedOptions& o, const MpiNestedReport& r);

}  // namespace wingbeat::parallel
