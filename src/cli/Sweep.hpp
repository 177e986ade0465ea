// Implements: `wingbeat sweep CASE --set key=v1,v2,... [--jobs N] [--out DIR]`, a parameter
// sweep over a case file: the settings of the case's [sweep] table and of --set (a --set of the
// same key replaces the table's), their cartesian product (odometer order: the first setting
// varies slowest, the last fastest), one run directory per case under DIR (default
// sweep_<case name>/) named from its settings, holding case.toml = the base case with the
// overrides applied and without [sweep] (TomlOverride.hpp); each case is run by a CaseRunner
// (by default `<this executable> [--threads N] run DIR/case.toml --out DIR --quiet`, output to
// DIR/run.log), N at a time. Resumable: a case whose summary.json says "finished" and whose
// inputs are unchanged (sweep_input.toml) is skipped; any other existing case directory
// (crashed, partial, stale) is deleted and rerun. At the end DIR/sweep.csv has one row per case:
// the set values, mean_lift_uN, theta_max_deg, theta_min_deg, mean_power_mW, theta_phase_deg,
// cop_y_hat, cop_z_hat (whole-period means), cop_y_hat_loaded, cop_z_hat_loaded (|F_p,x| >= 0.5 mN),
// status ("finished" or "failed"), dir. Failed cases do not stop the others.
// Units: those of summary.json (µN, deg, mW); set values as written (SI in case files).
// Test: tests/src/test_Sweep.cpp
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>
#include "src/cli/TomlOverride.hpp"

namespace wingbeat::cli {

/// One case of the product: (key, value text) per setting, in setting order.
struct SweepCase {
  std::vector<std::pair<std::string, std::string>> values;
  std::string dirName;
};

/// Merges the [sweep] table's settings with the command line's (same key: the command line's
/// values, at the table's position; new keys appended).
std::vector<Setting> mergeSettings(const std::vector<Setting>& fromTable, const std::vector<Setting>& fromCli);
/// The cartesian product with directory names (see caseDirNames).
std::vector<SweepCase> cartesianProduct(const std::vector<Setting>& settings);
/// Safe, unique directory names "<key>=<value>__<key>=<value>": key = last dotted segment (the
/// full key with '.' -> '-' where two settings share it), value = the text, or the file stem for a
/// path; characters outside [A-Za-z0-9._+-] become '_'; duplicates get a suffix _2, _3, ...
void caseDirNames(std::vector<SweepCase>& cases);

/// Runs one case: (case file, run directory) -> exit code. Must be safe to call from several
/// threads at once when jobs > 1.
using CaseRunner = std::function<int(const std::filesystem::path& caseToml, const std::filesystem::path& runDir)>;
/// The default runner: `exe [--threads N] run CASE --out DIR --quiet` with output to DIR/run.log
/// (threads <= 0: not passed).
CaseRunner subprocessRunner(const std::string& exe, int threads);
/// The argument vector the default runner spawns (for the test).
std::vector<std::string> runnerArguments(const std::string& exe, int threads, const std::filesystem::path& caseToml,
                                         const std::filesystem::path& runDir);

struct SweepOptions {
  std::string casePath;
  std::vector<std::string> set;  ///< "key=v1,v2,..." texts from the command line
  int jobs = 0;                  ///< 0: the [sweep] table's jobs, else 1
  std::string outDir;            ///< empty: sweep_<case name>
  /// Checks one generated case file (text, its path) before any case runs; throws CaseError.
  /// `wingbeat sweep` sets it to the full case check (src/run/CaseCheck.hpp).
  std::function<void(const std::string&, const std::string&)> checkCase;
};

struct SweepRow {
  SweepCase c;
  std::string status;  ///< "finished" or "failed"
  bool skipped = false;
  int exitCode = 0;
  double meanLift_uN, thetaMax_deg, thetaMin_deg, meanPower_mW, thetaPhase_deg;  ///< NaN when absent
  double copYHat, copZHat, copYHatLoaded, copZHatLoaded;                        ///< NaN when absent
};

struct SweepResult {
  std::filesystem::path outDir, csvPath;
  std::vector<std::string> keys;
  std::vector<SweepRow> rows;
  int ran = 0, skipped = 0, failed = 0;
  int missing = 0;  ///< rows with status "missing" (`--collect`: not finished, or inputs changed)
};

/// A planned sweep: the merged settings, the cases (product order) and their generated case
/// files, the sweep folder; nothing is written yet.
struct SweepPlan {
  std::vector<Setting> settings;
  std::vector<SweepCase> cases;
  std::vector<std::string> texts;          ///< case.toml text per case
  std::vector<std::string> keysNotInBase;  ///< swept keys the base case does not have
  std::filesystem::path outDir;
  std::string caseName;  ///< case.name (or the file stem), as a safe folder name
  int jobs = 1;
};

/// Reads the base case and the settings, builds every case file and checks each with
/// opt.checkCase (a refusal names the case). Throws std::invalid_argument / CaseError.
SweepPlan planSweep(const SweepOptions& opt);
/// A result with one row per planned case (status empty) and csvPath = outDir/sweep.csv.
SweepResult emptyResult(const SweepPlan& plan);
/// True when the member in `dir` finished and ran the case file `text` (its sweep_input.toml).
bool memberUpToDate(const std::filesystem::path& dir, const std::string& text);
/// Marks up-to-date members finished and skipped; deletes any other existing member folder and
/// writes case.toml and sweep_input.toml for it. Returns the indices of the members to run.
std::vector<std::size_t> prepareCaseDirs(const SweepPlan& plan, SweepResult& res, std::ostream& log);
/// Reads summary.json of the "finished" rows (unreadable: "failed"), counts the rows and writes
/// res.csvPath.
void tabulate(SweepResult& res);

/// Cases run at a time: opt.jobs, else the [sweep] table's jobs, else 1.
int effectiveJobs(const SweepOptions& opt);
/// Plans, runs (through `runner`) and tabulates the sweep; progress and failures go to `log`.
/// Throws std::invalid_argument / CaseError on a bad base case or setting.
SweepResult runSweep(const SweepOptions& opt, const CaseRunner& runner, std::ostream& log);
/// True when DIR/summary.json exists, parses and has status "finished".
bool runFinished(const std::filesystem::path& runDir);
/// The sweep.csv text of a result.
std::string sweepCsv(const SweepResult& r);

/// `wingbeat sweep`: runSweep with the subprocess runner on this executable (threads <= 0 and no
/// OMP_NUM_THREADS: each child gets cores / jobs threads), prints the table, then the sweep plots
/// unless !plot. Returns 0, 1 when a case failed (or the plots failed), throws on bad input.
int sweepCommand(const SweepOptions& opt, int threads, bool plot);

}  // namespace wingbeat::cli
