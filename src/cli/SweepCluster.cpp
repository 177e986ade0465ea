#include "src/cli/SweepCluster.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <ostream>
#include <stdexcept>
#include "output/AtomicFile.hpp"
#include "src/case/CaseReader.hpp"
#include "src/cli/PlotCommand.hpp"
#include "src/cli/Subprocess.hpp"
#include "src/run/CaseCheck.hpp"

namespace fs = std::filesystem;

namespace wingbeat::cli {

namespace {

/// A word for bash, in single quotes (a ' inside becomes '\'').
std::string shellQuoted(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

/// The refusal of a rank count `wingbeat run` cannot use: several ranks per member need a build
/// with MPI and members that run on that many ranks (every check of the run, the split over
/// the ranks included: src/run/CaseCheck.hpp); otherwise more ranks would run the same member
/// several times into one folder, or every task would stop at its start.
void checkRanksPerCase(int ranks, const SweepPlan& plan) {
  if (ranks < 1)
    throw std::invalid_argument(fmt::format("--ranks-per-case {}: must be at least 1", ranks));
  if (ranks == 1) return;
#if !defined(WINGBEAT_HAVE_MPI)
  throw std::invalid_argument(fmt::format(
      "--ranks-per-case {}: this wingbeat was built without MPI (-DWINGBEAT_MPI=OFF), so a member runs as one "
      "process; give --ranks-per-case 1 and use --threads for the cores of each task",
      ranks));
#endif
  for (std::size_t i = 0; i < plan.texts.size(); ++i) {
    try {
      checkCaseText(plan.texts[i], (std::filesystem::absolute(plan.outDir) / plan.cases[i].dirName / "case.toml").string(),
                    1, ranks);
    } catch (const CaseError& e) {
      throw std::invalid_argument(fmt::format("--ranks-per-case {}: member {}: {}. Give fewer ranks per case, or 1 "
                                              "and --threads for the cores of each task",
                                              ranks, plan.cases[i].dirName, e.what()));
    }
  }
}

}  // namespace

std::string slurmScript(const SlurmScriptInputs& in) {
  if (in.members == 0) throw std::invalid_argument("a job array needs at least one member");
  const std::string launch = in.ranksPerCase > 1 ? "srun --ntasks=\"$SLURM_NTASKS\" " : "";
  std::string s = "#!/bin/bash\n";
  s += "# wingbeat sweep job array: array task i runs `wingbeat run` on the member folder on line i+1 of\n";
  s += "# the member list; a member whose summary.json says finished is skipped, any other is rerun\n";
  s += "# from scratch. Submit with `sbatch [-p PARTITION] [-t TIME] [-A ACCOUNT] THIS_FILE`;\n";
  s += "# `wingbeat sweep ... --collect` tabulates whatever has finished.\n";
  s += fmt::format("#SBATCH --job-name={}\n", in.jobName);
  s += fmt::format("#SBATCH --array=0-{}\n", in.members - 1);
  s += fmt::format("#SBATCH --ntasks={}\n", in.ranksPerCase);
  s += fmt::format("#SBATCH --cpus-per-task={}\n", in.cpusPerTask);
  s += fmt::format("#SBATCH --output={}\n", (in.logDir / "slurm-%A_%a.out").string());
  s += "set -euo pipefail\n";
  s += fmt::format("CASES={}\nWINGBEAT={}\n", shellQuoted(in.casesList.string()), shellQuoted(in.executable.string()));
  s += ": \"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch (it reads SLURM_ARRAY_TASK_ID)}\"\n";
  s += "MEMBER=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$CASES\")\n";
  s += "if [ -z \"$MEMBER\" ]; then\n"
       "  echo \"error: array task $SLURM_ARRAY_TASK_ID has no member in $CASES\" >&2\n"
       "  exit 2\n"
       "fi\n";
  s += "if grep -Eq '\"status\": *\"finished\"' \"$MEMBER/summary.json\" 2>/dev/null; then\n"
       "  echo \"$MEMBER: finished before, skipped\"\n"
       "  exit 0\n"
       "fi\n";
  s += fmt::format("THREADS=\"${{SLURM_CPUS_PER_TASK:-{}}}\"\n", in.cpusPerTask);
  s += "export OMP_NUM_THREADS=\"$THREADS\"\n";
  s += "echo \"$MEMBER: running on $(hostname) with $THREADS threads\"\n";
  s += "exec " + launch +
       "\"$WINGBEAT\" --threads \"$THREADS\" run \"$MEMBER/case.toml\" --out \"$MEMBER\" --overwrite --quiet "
       "> \"$MEMBER/run.log\" 2>&1\n";
  return s;
}

SlurmEmitted emitSlurm(const SweepOptions& opt, const std::string& scriptPath, int ranksPerCase, int cpusPerTask,
                       const std::string& executable, std::ostream& log) {
  const SweepPlan plan = planSweep(opt);
  checkRanksPerCase(ranksPerCase, plan);
  SweepResult res = emptyResult(plan);
  log << fmt::format("wingbeat sweep {} --emit-slurm: {} members into {}\n", opt.casePath, plan.cases.size(),
                     plan.outDir.string());
  (void)prepareCaseDirs(plan, res, log);

  SlurmEmitted out;
  out.script = fs::absolute(scriptPath);
  out.casesList = fs::path(out.script.string() + ".cases");
  out.members = plan.cases.size();
  out.finished = std::size_t(std::count_if(res.rows.begin(), res.rows.end(), [](const SweepRow& r) { return r.skipped; }));
  std::string list;
  for (const auto& c : plan.cases) list += fs::weakly_canonical(fs::absolute(plan.outDir / c.dirName)).string() + "\n";
  if (out.script.has_parent_path()) fs::create_directories(out.script.parent_path());
  output::writeFileAtomically(out.casesList.string(), list);

  SlurmScriptInputs in;
  in.jobName = "wingbeat-" + plan.caseName;
  in.casesList = out.casesList;
  in.logDir = fs::weakly_canonical(fs::absolute(plan.outDir));
  in.executable = executable;
  in.members = out.members;
  in.ranksPerCase = ranksPerCase;
  in.cpusPerTask = std::max(1, cpusPerTask);
  output::writeFileAtomically(out.script.string(), slurmScript(in));
  fs::permissions(out.script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  return out;
}

SweepResult collectSweep(const SweepOptions& opt, const std::string& dir) {
  SweepOptions o = opt;
  if (!dir.empty()) o.outDir = dir;
  const SweepPlan plan = planSweep(o);
  std::error_code ec;
  if (!fs::is_directory(plan.outDir, ec))
    throw CaseError(fmt::format("--collect: no sweep folder {}; run the sweep or its --emit-slurm job first, or give "
                                "--collect DIR (or --out DIR) for the folder it wrote",
                                plan.outDir.string()));
  SweepResult res = emptyResult(plan);
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const bool done = memberUpToDate(plan.outDir / plan.cases[i].dirName, plan.texts[i]);
    res.rows[i].status = done ? "finished" : "missing";
    res.rows[i].skipped = done;
  }
  tabulate(res);
  return res;
}

void addSweepClusterOptions(CLI::App& sweep, SweepClusterOptions& o) {
  auto* emit = sweep.add_option("--emit-slurm", o.emitSlurm,
                                "write a SLURM job-array script FILE (one member per array task) and FILE.cases; "
                                "runs nothing");
  sweep.add_option("--ranks-per-case", o.ranksPerCase, "MPI ranks of each array task (--ntasks)")
      ->check(CLI::PositiveNumber)
      ->needs(emit);
  o.collectOption = sweep.add_option("--collect", o.collectDir,
                   "build sweep.csv and the plots from the finished members in DIR (default: the sweep folder); "
                   "runs nothing")
      ->expected(0, 1)
      ->excludes(emit);
}

bool wantsClusterMode(const SweepClusterOptions& o) {
  return !o.emitSlurm.empty() || o.collect || (o.collectOption && o.collectOption->count() > 0);
}

int sweepClusterCommand(const SweepOptions& opt, const SweepClusterOptions& o, int threads, bool plot) {
  const int cpus = threads > 0 ? threads : 1;
  SweepOptions checked = opt;
  checked.checkCase = [cpus](const std::string& text, const std::string& path) { checkCaseText(text, path, cpus); };
  if (!o.emitSlurm.empty()) {
    const std::string exe = selfExecutable();
    if (exe.empty()) throw std::runtime_error("cannot find this executable (/proc/self/exe) for the job script");
    const auto e = emitSlurm(checked, o.emitSlurm, o.ranksPerCase, cpus, exe, std::cout);
    std::cout << fmt::format("{}: {} array tasks ({} finished before), member list {}\nsubmit: sbatch {}\n",
                             e.script.string(), e.members, e.finished, e.casesList.string(), e.script.string());
    return 0;
  }
  const auto r = collectSweep(opt, o.collectDir);
  std::cout << fmt::format("{}: {} of {} members finished, {} missing{}\n", r.csvPath.string(),
                           r.rows.size() - std::size_t(r.missing + r.failed), r.rows.size(), r.missing,
                           r.failed ? fmt::format(", {} unreadable", r.failed) : std::string());
  std::cout << sweepCsv(r);
  std::cout.flush();
  if (!plot || r.missing + r.failed == int(r.rows.size())) return 0;
  if (plotSweep(r.outDir.string()) != 0) {
    std::cerr << "error: the sweep plots failed (sweep.csv is complete; --no-plot skips the plots)\n";
    return 1;
  }
  return 0;
}

}  // namespace wingbeat::cli
