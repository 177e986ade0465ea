// Implements: the part of a flow snapshot's level-0 sampling (output/LevelSampling.hpp) that one
// z slab of a decomposed uniform grid writes: the output cells whose stride^3 nodes all lie on
// the slab's planes. The slabs are cut on multiples of the stride (costBalancedSlabs with a
// granule, src/parallel/SlabSplit.hpp), so every output cell belongs to exactly one slab and
// the slab computes it from its own nodes plus one ghost plane for the differences; the
// pieces of all slabs tile the whole sampling. No MPI here. Units: node and cell indices,
// metres. Test: tests/src/test_SlabPiece.cpp
#pragma once
#include "output/LevelSampling.hpp"
#include "src/parallel/SlabSplit.hpp"

namespace wingbeat::parallel {

/// The piece of `global` (level 0, planned over the whole grid) on `slab`, with first[2] in
/// the slab's local node index (global node index minus `localOffset`). count[2] = 0 when the
/// slab holds no output cell. Throws std::logic_error when an output cell straddles the slab's
/// lower cut (the slab is not cut on the stride).
output::LevelSampling slabPiece(const output::LevelSampling& global, const Slab& slab, int localOffset);

}  // namespace wingbeat::parallel
