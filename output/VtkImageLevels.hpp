// Implements: one flow snapshot over L nested levels as a VTK overlapping-AMR file
// (.vthb: vtkOverlappingAMR written by vtkXMLUniformGridAMRWriter; an index file plus a
// folder "<name>/" holding one .vti image per level, binary appended, zlib-compressed).
// Cell data per level (SI): "velocity" [m/s] (3), "pressure" [Pa, gauge], "vorticity" [1/s]
// (3), "Q" [1/s^2], and "vtkGhostType": cells covered by the next finer level are marked
// REFINEDCELL (8) by vtkAMRUtilities::BlankCells from the AMR boxes; cells inside a closed
// body are additionally marked HIDDENCELL (32). Field data "TimeValue" [s].
// Why .vthb rather than .vtm + .vti: ParaView (all versions in use) knows the nesting of an
// overlapping AMR, hides the blanked coarse cells in surface/slice views and in AMR-aware
// filters (Resample To Image, AMR slices), can load only the coarsest k levels, and the AMR
// boxes are checked to nest on whole parent cells; a multiblock of plain images shows the
// coarse cells under the fine ones in VTK < 9.3 (vtkImageData had no blanking there).
// Sub-region and stride are decided beforehand by output/LevelSampling.hpp.
// Pieces (a run on several processes): writeImageLevelPieces writes levels whose cells are
// split over the processes of a vtkMultiProcessController, each process its own piece of each
// level, with vtkXMLPUniformGridAMRWriter: process r's non-empty piece of level l is dataset r'
// of level l (r' counts the non-empty pieces of l below r), each in its own .vti file of
// <name>/, written by process r; rank 0 writes the index with every piece's AMR box. Only six
// integers per box are gathered, never the fields.
// The snapshot is written into a temporary directory and moved into place (block folder
// first, index last; output/AtomicFile.hpp). Units: SI. Test: tests/output/test_VtkOutput.cpp
#pragma once
#include <cstdint>
#include <string>
#include <vector>
#include "output/ImageLevel.hpp"

class vtkMultiProcessController;

namespace wingbeat::output {

struct ImageWriteOptions {
  bool compress = true;      ///< zlib-compress the appended binary data
  int compressionLevel = 5;  ///< 1 (fast) .. 9 (small)
};

/// Writes `levels` (coarsest first, as planned by planSampling) to `path` (must end in
/// ".vthb"), with the blocks in the folder `path` minus ".vthb". Returns the bytes written
/// (index + blocks). Throws std::invalid_argument for inconsistent levels (array sizes,
/// spacing ratio, AMR boxes off the parent cells) and std::runtime_error if VTK fails.
std::uintmax_t writeImageLevels(const std::string& path, const std::vector<ImageLevel>& levels, double time_s,
                                const ImageWriteOptions& options = {});

/// Writes this process's piece of one level to `path` (collective over `controller`; see the
/// header). `piece` may be empty (no cells here). Returns the bytes of the whole snapshot on
/// every process. Throws std::invalid_argument for inconsistent arrays or no piece anywhere,
/// std::runtime_error on every process if VTK fails on any.
std::uintmax_t writeImageLevelPieces(const std::string& path, const ImageLevel& piece, double time_s,
                                     vtkMultiProcessController* controller, const ImageWriteOptions& options = {});
/// The same for every level of a nested grid: pieces[l] is this process's piece of level l
/// (coarsest first, the same count on every process; a piece may be empty). Each process
/// blanks its coarse cells under the finer boxes of every process (the cuts of a decomposed
/// hierarchy keep a coarse cell and its children on one process). Throws as above, and when a
/// level has no cells on any process.
std::uintmax_t writeImageLevelPieces(const std::string& path, const std::vector<ImageLevel>& pieces, double time_s,
                                     vtkMultiProcessController* controller, const ImageWriteOptions& options = {});

}  // namespace wingbeat::output
