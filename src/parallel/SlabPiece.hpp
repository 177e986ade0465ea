// Implements: the part of a flow snapshot's sampling of a level (output/LevelSampling.hpp) that
// one slab of a decomposed grid (z: uniform grids; y or z: nested levels) writes: the output
// cells whose stride^3 nodes all lie on the slab's planes. The slabs are cut on multiples of
// the stride (costBalancedSlabs with a granule, src/parallel/SlabSplit.hpp), so every output
// cell belongs to exactly one slab and the slab computes it from its own nodes plus one ghost
// plane for the differences; the pieces of all slabs tile the whole sampling. No MPI here. Units: node and cell indices,
// metres. Test: tests/src/test_SlabPiece.cpp
#pragma once
#include "output/LevelSampling.hpp"
#include "src/parallel/SlabSplit.hpp"

namespace wingbeat::parallel {

/// The piece of `global` (planned over the whole grid) on `slab`, a range of planes along
/// `axis` (default z), with first[axis] in the slab's local node index (global node index minus
/// `localOffset`). count[axis] = 0 when the slab holds no output cell. Throws std::logic_error
/// when an output cell straddles the slab's lower cut (the slab is not cut on the stride).
output::LevelSampling slabPiece(const output::LevelSampling& global, const Slab& slab, int localOffset,
                                int axis = 2);

}  // namespace wingbeat::parallel
