// Implements: the run's VTK output folder: for each snapshot
//   <dir>/flow_NNNNNN.vthb + <dir>/flow_NNNNNN/  flow on every level (output/VtkImageLevels.hpp)
//   <dir>/wing_NNNNNN.vtp                        wing surface and hinge (output/WingSurfaceVtp.hpp)
// and the time series <dir>/flow.pvd and <dir>/wing.pvd (output/PvdSeries.hpp), rewritten
// after each snapshot, so opening either .pvd in ParaView plays the run (time in seconds),
// plus the same lists as ParaView file-series indexes flow.vthb.series / wing.vtp.series
// (they expose the AMR reader's "Default Number Of Levels"; see PvdSeries.hpp).
// Every file is published atomically. Typical use from the run driver:
//   output::FlowSnapshotWriter writer(runDir + "/vtk", options);
//   if (schedule.due(step, dt)) {                      // output/SnapshotSchedule.hpp
//     // uniform grid (UniformBodyFlow): src/flow/FlowFields.hpp
//     auto levels = wingbeat::flowSnapshot(flow.lattice().space(), flow.lattice().state(), flow.frame(), units,
//                                          writer.options().sampling, {}, flow.solidMask());
//     // nested grid: wingbeat::flowSnapshot(hierarchy, frame0, rho0, writer.options().sampling)
//     auto bytes = writer.write(t, levels, output::WingSurface::fromPlanform(planform, pose));
//   }
// A run on several processes gives the writer their controller (SnapshotOptions::controller)
// and calls writePieces on every process with its own piece of each level; rank 0 writes the
// index, the wing and the collections (output/VtkImageLevels.hpp, writeImageLevelPieces).
// Units: SI. Test: tests/output/test_VtkOutput.cpp (FlowSnapshotWriter.*), tests/parallel.
#pragma once
#include <vtkMultiProcessController.h>
#include <vtkSmartPointer.h>
#include <cstdint>
#include <string>
#include <vector>
#include "output/ImageLevel.hpp"
#include "output/LevelSampling.hpp"
#include "output/PvdSeries.hpp"
#include "output/VtkImageLevels.hpp"
#include "output/WingSurfaceVtp.hpp"

namespace wingbeat::output {

struct SnapshotOptions {
  SamplingOptions sampling;   ///< sub-region and stride, for the caller's flowSnapshot(...)
  ImageWriteOptions image;    ///< compression
  std::string flowName = "flow";
  std::string wingName = "wing";
  vtkSmartPointer<vtkMultiProcessController> controller;  ///< several processes: writePieces
};

struct SnapshotBytes {
  std::uintmax_t flow = 0, wing = 0, collections = 0;
  std::uintmax_t total() const { return flow + wing + collections; }
};

class FlowSnapshotWriter {
 public:
  /// Creates `directory` if needed. Existing .pvd files there are replaced at the first write.
  explicit FlowSnapshotWriter(std::string directory, SnapshotOptions options = {});

  /// Writes one snapshot at time t [s]: the levels (skipped if empty) and the wing (if any).
  SnapshotBytes write(double time_s, const std::vector<ImageLevel>& levels, const WingSurface* wing = nullptr);
  SnapshotBytes write(double time_s, const std::vector<ImageLevel>& levels, const WingSurface& wing) {
    return write(time_s, levels, &wing);
  }

  /// One snapshot of levels split over the controller's processes (collective): `pieces` holds
  /// this process's part of each sampled level (coarsest first; a part may have no cells),
  /// none on every process when the sampling is empty (then only the wing); the wing and the
  /// collections are written by rank 0.
  SnapshotBytes writePieces(double time_s, const std::vector<ImageLevel>& pieces, const WingSurface& wing);

  const SnapshotOptions& options() const { return options_; }
  const std::string& directory() const { return dir_; }
  int snapshots() const { return count_; }
  std::uintmax_t totalBytes() const { return total_; }
  const PvdSeries& flowSeries() const { return flowPvd_; }
  const PvdSeries& wingSeries() const { return wingPvd_; }
  /// Continues a series (a restarted run): `count` snapshots of `total` bytes were written,
  /// listed in `flow` and `wing`; the collections are rewritten to that list and the next
  /// snapshot is number `count`.
  void resume(int count, std::uintmax_t total, std::vector<PvdSeries::Entry> flow, std::vector<PvdSeries::Entry> wing);

 private:
  /// "<stem>_NNNNNN<extension>" of the next snapshot.
  std::string fileName(const std::string& stem, const char* extension) const;
  /// The wing file of the next snapshot and its entry in wing.pvd, counted into b.
  void addWing(double time_s, const WingSurface& wing, SnapshotBytes& b);
  /// Counts the snapshot written (number and bytes) and returns b.
  SnapshotBytes close(const SnapshotBytes& b);

  std::string dir_;
  SnapshotOptions options_;
  PvdSeries flowPvd_, wingPvd_;
  int count_ = 0;
  std::uintmax_t total_ = 0;
};

}  // namespace wingbeat::output
