// Implements: a ParaView data collection (.pvd, the VTK XML "Collection" format read by
// vtkPVDReader / vtkXMLCollectionReader): one <DataSet timestep="t [s]" file="..."/> per
// snapshot, so opening the .pvd plays the run with the physical time on the time axis.
// The file is rewritten atomically after every add (output/AtomicFile.hpp), so a crashed or
// running simulation always leaves a valid collection listing only complete snapshots.
// Optionally the same list is also written as a ParaView file-series index
// ("<name>.<ext>.series", JSON {"file-series-version": "1.0", "files": [{"name", "time"}]},
// ParaView >= 5.5): opened that way, ParaView uses the native reader of <ext> with all its
// properties (for .vthb: "Default Number Of Levels", which is 1 in VTK <= 9.2, so a .pvd of
// .vthb files shows only level 0 there; the .series lets the user set it to 0 = all levels).
// File names are stored relative to the index's folder. Units: seconds.
// Test: tests/output/test_VtkOutput.cpp (PvdSeries.*)
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace wingbeat::output {

class PvdSeries {
 public:
  struct Entry {
    double time_s = 0;
    std::string file;  ///< relative to the .pvd's folder
  };

  /// A new, empty collection at `path` (nothing is written until the first add); with
  /// `seriesPath` (e.g. "flow.vthb.series", same folder) the file-series index as well.
  explicit PvdSeries(std::string path, std::string seriesPath = {})
      : path_(std::move(path)), seriesPath_(std::move(seriesPath)) {}

  /// Appends a snapshot and rewrites the collection (and the .series); returns bytes written.
  std::uintmax_t add(double time_s, const std::string& relativeFile);
  const std::vector<Entry>& entries() const { return entries_; }
  /// Replaces the list (a continued run, src/run/RunCheckpoint.hpp) and rewrites the files.
  void restore(std::vector<Entry> entries);
  const std::string& path() const { return path_; }
  const std::string& seriesPath() const { return seriesPath_; }
  /// The collection's XML text.
  std::string xml() const;
  /// The file-series JSON text.
  std::string seriesJson() const;

 private:
  std::string path_, seriesPath_;
  std::vector<Entry> entries_;
};

}  // namespace wingbeat::output
