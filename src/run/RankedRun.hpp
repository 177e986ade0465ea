// Implements: what a flapping run (src/run/FlappingRun.cpp) does differently when an MPI
// launcher starts it on several ranks (src/parallel/Ranks.hpp). The uniform grid is split into
// z slabs (src/parallel/mpi/SlabBodyFlow.hpp), nested grids into y or z slabs of every level
// with overlaps (src/parallel/mpi/SlabHierarchyFlow.hpp, lbm.cut_axis); every rank marches the
// same coupled steps.
//  - Refused before anything is written: the quasi-steady backend, wall-clock checkpoints
//    (ranks would checkpoint at different steps), more ranks than z planes (or than groups of
//    output.vtk_stride planes when flow snapshots are written), nested grids that the ranks
//    cannot split (slabs thinner than the overlaps, a rank without a level, cuts on whole
//    output cells that do not fit).
//  - Rank 0 writes the run folder's outputs as one process would; rank r > 0 keeps only its
//    checkpoints, in OUT/ranks/<r>/ (written at the same steps on every rank), and its piece of
//    each flow snapshot in OUT/vtk/ (output/VtkImageLevels.hpp, writeImageLevelPieces).
//  - Decisions that end the loop are taken together: a stop signal and the divergence scan
//    are combined over the ranks at the scan steps; a refusal on one rank stops all.
// Test: tests/parallel (ctest label mpi).
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include "kernels/refinement/HierarchySpec.hpp"
#include "src/case/FlappingCase.hpp"

namespace wingbeat {

/// The slabs' cut granule: output.vtk_stride when the case writes flow snapshots, so each
/// output cell lies on one rank (src/parallel/SlabPiece.hpp); else 1.
int slabGranule(const FlappingCase& c);

/// The slab axis of nested grids that lbm.cut_axis asks for: 1 (y), 2 (z), -1 (auto,
/// parallel::nestedCut chooses).
int nestedCutAxis(const FlappingCase& c);

/// Throws CaseError for what a run on `ranks` ranks cannot do (nothing with one rank).
/// zPlanes: planes of the uniform grid along z (0: no uniform grid); nested: the hierarchy of
/// nested grids (null: none), which must split over the ranks (src/parallel/HierarchySlices.hpp).
void refuseOnRanks(const FlappingCase& c, int ranks, int zPlanes, const kernels::refinement::HierarchySpec* nested);

/// The folder of this rank's files: `dir` itself on rank 0, dir/ranks/<rank> otherwise.
std::filesystem::path rankDirectory(const std::filesystem::path& dir);

/// Runs `open` on rank 0 first, then on the other ranks; if it throws on any rank, every
/// rank throws (rank 0's exception itself, the others a CaseError naming rank 0's refusal).
void openOnRootFirst(const std::function<void()>& open);

/// Several ranks: every rank's phase times (seconds, src/flow/PhaseTiming.hpp) into
/// j["timing_per_rank"] on rank 0, and one line per rank unless quiet. Collective.
void addRankTimings(nlohmann::json& j, bool quiet);

/// The stop signal the ranks agree on: the largest of their signals (0: none). Collective.
int agreedStopSignal(int localSignal);

}  // namespace wingbeat
