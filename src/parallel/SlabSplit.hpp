// Implements: the cost-balanced split of a block into contiguous slabs of planes along one axis,
// one slab per MPI rank. Each plane has a cost (cell updates per level-0 step: cells x 2^l for
// a plane of level l, so a uniform lattice's planes cost the same); the split puts the k-th cut
// at the plane boundary whose cumulative cost is nearest k/P of the total, at least one plane
// per slab, so the slabs may be uneven (nz = 8 on 3 ranks: 3, 2, 3 planes). Used by the
// decomposed lattice (src/parallel/mpi/SlabLattice.hpp); no MPI here. Units: planes, cell
// updates. Test: tests/src/test_SlabSplit.cpp
#pragma once
#include <string>
#include <vector>

namespace wingbeat::parallel {

struct Slab {
  int first = 0;      ///< first plane (global index)
  int planes = 0;     ///< number of planes
  double cost = 0.0;  ///< sum of its planes' costs
};

/// The slabs of `ranks` ranks over planes with the given costs (all > 0). Throws
/// std::invalid_argument when ranks < 1 or ranks > planes (each slab needs a plane), naming
/// the largest rank count the block allows.
std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks);

/// Limits on the cuts of a split: every slab at least minPlanes thick, every cut (the first
/// plane of slabs 1 .. P-1) in firstCut .. lastCut.
struct SlabLimits {
  int minPlanes = 1;
  int firstCut = 0, lastCut = 1 << 30;
  int granule = 1;  ///< every cut on a multiple of it (whole output cells of a flow snapshot)
};

/// The same split within `limits` (a decomposed nested hierarchy: slabs as thick as its
/// overlaps, cuts inside its finest level, src/parallel/HierarchySlices.hpp). Throws
/// std::invalid_argument when no split fits, naming the largest rank count that does.
std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks, const SlabLimits& limits);

/// The same split with every cut on a multiple of `granule` planes (the last slab ends at the
/// last plane): a flow snapshot that averages granule^3 nodes per output cell then finds each
/// cell's nodes on one rank. Throws std::invalid_argument when granule < 1 or the ranks
/// outnumber the granules (ceil(planes / granule)).
std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks, int granule);

/// Per-plane cost of a uniform block: nx ny cells, each updated 2^level times per level-0 step.
std::vector<double> uniformPlaneCost(int planes, int nx, int ny, int level = 0);

/// One line per rank: planes, first plane and share of the total cost in percent.
std::string describeSlabs(const std::vector<Slab>& slabs);

}  // namespace wingbeat::parallel
