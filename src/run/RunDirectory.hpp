// Implements: the output folder of one run (src/run/FlappingRun.hpp), opened only after every
// input check has passed:
//   - a lock file OUT/.wingbeat.lock holding the PID of the running process; a second run into
//     the same folder is refused while that process lives (a stale lock of a dead process is
//     taken over);
//   - a folder that holds another run's outputs (summary.json, timeseries.csv, vtk/, plots/, ranks/) is
//     refused unless overwrite is set, which removes them first (so no old snapshot survives
//     under a final name);
//   - hidden temporaries of interrupted writers (".<name>.tmp-<pid>-<n>", output/AtomicFile.hpp)
//     are removed at start.
// Also the check that case.name is a plain folder name. Test: tests/src/test_RunLock.cpp
#pragma once
#include <filesystem>
#include <string>

namespace wingbeat {

/// Throws CaseError unless `name` is a plain folder name (no '/', '\', "..", absolute, empty).
void checkPlainName(const std::string& name, const std::string& sourcePath);

class RunDirectory {
 public:
  /// Creates `dir` if needed and takes its lock; throws CaseError (refused input: a live run
  /// holds the lock, or old outputs without overwrite). `resume`: a run continued from a
  /// checkpoint in `dir` (src/run/RunCheckpoint.hpp), whose outputs stay.
  RunDirectory(std::filesystem::path dir, bool overwrite, bool resume = false);
  ~RunDirectory();
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path operator/(const std::string& f) const { return dir_ / f; }

  /// The outputs a run leaves in its folder (what overwrite removes).
  static const char* const* outputNames();

 private:
  std::filesystem::path dir_, lock_;
};

/// Removes hidden temporaries ".*.tmp-<pid>-<n>*" (files or folders) directly inside `dir`.
void removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace wingbeat
