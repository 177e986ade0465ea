// Implements: checkpoint and restart of a flapping run (src/run/FlappingRun.hpp), in the file
// format of src/run/Checkpoint.hpp:
//   - what a checkpoint holds (saveRunState / loadRunState): the FSI driver (pitch ODE state,
//     its history and held load, the rows of timeseries.csv so far, the step counter), the
//     flow (LBM: the populations of every level, both A-B copies where the scheme reads the
//     older one, solid masks and plate sides, the swept-load ring, the wing state), whether
//     a flow snapshot is waiting for the levels to align, and the snapshot series written so
//     far. Links, bounce-back values and loads are rebuilt from these at the next step; the
//     cycle averages are computed from the rows, so there are no accumulators to keep.
//   - its header (JSON): format version, byte order, build id, precision, grid cells per
//     level, the resolved case without the keys a continued run may change
//     (restartInvariantToml) and its hash, the step and time;
//   - where: OUT/checkpoint.bin, the one before as OUT/checkpoint.prev.bin, written to a
//     hidden temporary and renamed into place (a killed writer leaves both intact);
//   - findRestartCheckpoint: the newest intact one, refused (CaseError, before OUT is touched)
//     when its header differs from the run's, with a message naming what differs.
// Test: tests/src/test_Checkpoint.cpp, tests/src/test_CheckpointRestart.cpp
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include "coupling/FsiDriver.hpp"
#include "output/FlowSnapshotWriter.hpp"
#include "src/case/FlappingCase.hpp"
#include "src/run/Checkpoint.hpp"

namespace wingbeat {

constexpr int kCheckpointFormat = 1;
inline const char* const kCheckpointName = "checkpoint.bin";
inline const char* const kPreviousCheckpointName = "checkpoint.prev.bin";

/// What a checkpoint must match to continue a run.
struct CheckpointIdentity {
  std::string caseToml;                 ///< restartInvariantToml of the case
  std::string precision;                ///< "float" | "double" | "" (quasi-steady)
  std::vector<std::array<int, 3>> grid;  ///< cells per level (empty: quasi-steady)
  std::string build;                    ///< buildId()
  long totalSteps = 0;                  ///< steps of this run (a checkpoint must not lie beyond)
};

/// The resolved case without the keys a continued run may change: case.periods, the averaged
/// periods, output.plots and the checkpoint keys.
std::string restartInvariantToml(const FlappingCase& c);
/// Compiler, Kokkos version and execution space of this executable.
std::string buildId();

/// State of the run loop that a checkpoint holds besides the driver and the flow.
struct RunState {
  coupling::FsiDriver* driver = nullptr;
  std::function<void(CheckpointWriter&)> saveFlow;  ///< null: no flow (quasi-steady)
  std::function<void(CheckpointReader&)> loadFlow;
  bool* snapshotDue = nullptr;
  output::FlowSnapshotWriter* vtk = nullptr;  ///< null: no snapshots
};

struct CheckpointWritten {
  std::string path;
  std::uint64_t bytes = 0;
  double seconds = 0;
};

/// Writes OUT/checkpoint.bin of the state after `step`, keeping the previous one as
/// checkpoint.prev.bin.
CheckpointWritten writeCheckpoint(const std::filesystem::path& dir, const CheckpointIdentity& id, long step,
                                  double t_s, const RunState& s);

struct FoundCheckpoint {
  std::string path;
  long step = 0;
  double t_s = 0;
};

/// The newest intact checkpoint in `dir` whose header matches `id`; throws CaseError when there
/// is none or it does not match (naming what differs). Reads only.
FoundCheckpoint findRestartCheckpoint(const std::filesystem::path& dir, const CheckpointIdentity& id);

/// Loads the state of a found checkpoint into a run built from step 0.
void loadCheckpoint(const FoundCheckpoint& f, const RunState& s);

/// When checkpoints are due: every `everySteps` steps, after `everyMinutes` of wall time, and
/// at the last step when either is on.
class CheckpointSchedule {
 public:
  CheckpointSchedule(long everySteps, double everyMinutes, long totalSteps)
      : steps_(everySteps), minutes_(everyMinutes), total_(totalSteps) {}
  bool enabled() const { return steps_ > 0 || minutes_ > 0; }
  bool due(long step) const;
  void written() { last_ = std::chrono::steady_clock::now(); }

 private:
  long steps_;
  double minutes_;
  long total_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

/// The checkpoints of one run: when due, written into the run folder, reported (a log line
/// unless quiet or on a terminal, where the progress line is being rewritten).
class RunCheckpoints {
 public:
  RunCheckpoints(std::filesystem::path dir, CheckpointIdentity id, RunState state, CheckpointSchedule schedule,
                 bool quiet)
      : dir_(std::move(dir)), id_(std::move(id)), state_(std::move(state)), schedule_(schedule), quiet_(quiet) {}
  bool due(long step) const { return schedule_.due(step); }
  /// Writes the state after `step`; returns {path, step, bytes, write_s} for summary.json.
  nlohmann::json write(long step, double t_s);
  /// As write, for a run being stopped: a failure is a warning (returns null), not an error.
  nlohmann::json writeOnStop(long step, double t_s);
  /// Loads a found checkpoint into the run (built from step 0), with a line saying so.
  void load(const FoundCheckpoint& f, double period_s);

 private:
  std::filesystem::path dir_;
  CheckpointIdentity id_;
  RunState state_;
  CheckpointSchedule schedule_;
  bool quiet_;
};

}  // namespace wingbeat
