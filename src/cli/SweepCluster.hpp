// Implements: a sweep on a cluster, in two commands around the batch system.
//   wingbeat sweep CASE --set ... --emit-slurm FILE [--ranks-per-case N]
//     plans the sweep as `wingbeat sweep` does (same member folders, same checks, up-to-date
//     members kept, stale ones deleted), writes each member's case.toml, the member list
//     FILE.cases (one absolute member folder per line, product order) and FILE, a SLURM
//     job-array script: array task i runs `wingbeat run` on line i+1 of FILE.cases, so one
//     member per task; a task whose member has a finished summary.json exits at once, any
//     other reruns its member from scratch (--overwrite). Nothing is submitted or run.
//   wingbeat sweep CASE --set ... --collect [DIR]
//     builds DIR/sweep.csv (default DIR: --out, else sweep_<case name>) and the sweep plots from
//     the members that have finished with the current inputs; the others are rows with status
//     "missing" and are counted. Nothing is run.
// SLURM: https://slurm.schedmd.com/job_array.html (SLURM_ARRAY_TASK_ID, %A_%a in --output).
// No partition, account or time limit is written: give them to sbatch (`sbatch -p P -t T FILE`).
// Test: tests/src/test_SweepCluster.cpp
#pragma once
#include <CLI/CLI.hpp>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include "src/cli/Sweep.hpp"

namespace wingbeat::cli {

struct SweepClusterOptions {
  std::string emitSlurm;  ///< script path; empty: no script
  int ranksPerCase = 1;
  bool collect = false;
  std::string collectDir;                     ///< empty: the sweep's folder
  const CLI::Option* collectOption = nullptr;  ///< --collect given (with or without DIR) sets collect
};

/// What a job-array script needs: everything absolute, so sbatch may run from anywhere.
struct SlurmScriptInputs {
  std::string jobName;
  std::filesystem::path casesList, logDir, executable;
  std::size_t members = 0;
  int ranksPerCase = 1;
  int cpusPerTask = 1;
};

/// The text of the job-array script (bash): #SBATCH --array=0-(members-1), --ntasks,
/// --cpus-per-task, --job-name, --output; the member lookup, the finished-member skip and the
/// `wingbeat run` of the member (through srun when ranksPerCase > 1).
std::string slurmScript(const SlurmScriptInputs& in);

struct SlurmEmitted {
  std::filesystem::path script, casesList;
  std::size_t members = 0, finished = 0;
};

/// Plans the sweep (opt.checkCase applies), prepares the member folders and writes the member
/// list and the script. Throws std::invalid_argument on a bad rank count.
SlurmEmitted emitSlurm(const SweepOptions& opt, const std::string& scriptPath, int ranksPerCase, int cpusPerTask,
                       const std::string& executable, std::ostream& log);

/// Tabulates the members found in `dir` (empty: the plan's folder) into sweep.csv without running
/// anything: finished with the planned inputs, else "missing". Throws CaseError when the folder
/// does not exist.
SweepResult collectSweep(const SweepOptions& opt, const std::string& dir);

/// Registers --emit-slurm, --ranks-per-case and --collect on the sweep subcommand.
void addSweepClusterOptions(CLI::App& sweep, SweepClusterOptions& o);
/// True when one of the cluster modes was asked for (after parsing).
bool wantsClusterMode(const SweepClusterOptions& o);
/// Runs the asked mode: prints what it wrote; returns the exit code (collect: 0, also with
/// missing members; 1 when the plots failed). threads > 0: --cpus-per-task of the script.
int sweepClusterCommand(const SweepOptions& opt, const SweepClusterOptions& o, int threads, bool plot);

}  // namespace wingbeat::cli
