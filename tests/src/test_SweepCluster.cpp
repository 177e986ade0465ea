// Tests: src/cli/SweepCluster (`wingbeat sweep --emit-slurm / --collect`). The job-array script
// names every member folder exactly once (its member list is the sweep's product, in order) and
// its array range covers the list; several ranks per member are refused for members that cannot
// run on that many ranks (quasi-steady; nested grids on more ranks than their overlaps allow)
// and in a build without MPI.
// End to end with the real executable and the quasi-steady backend: the script itself (run by
// bash with SLURM_ARRAY_TASK_ID, as SLURM would) runs two of three members, --collect then
// tabulates those two with the numbers of their own summary.json and counts the third missing;
// a stiffer hinge pitches less (the physics the members must still show); running a finished
// task again skips it; a member whose inputs changed counts as missing.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include <sys/wait.h>
#include "tests/ScratchFiles.hpp"
#include "src/cli/SweepCluster.hpp"

namespace fs = std::filesystem;
using namespace wingbeat::cli;
using wingbeat::test_support::freshDir;
using wingbeat::test_support::slurp;

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

int shell(const std::string& cmd) {
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// CSV rows keyed by the dir column.
std::map<std::string, std::map<std::string, std::string>> csvByDir(const fs::path& p) {
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (auto& r : wingbeat::test_support::readCsvRows(p)) rows[r["dir"]] = r;
  return rows;
}

const char* kBase = R"([case]
kind = "flapping"
name = "tiny"
[hinge]
k_h = 2.352e-6
[kinematics]
frequency = 100.0
)";

}  // namespace

TEST(SweepCluster, ScriptNamesEveryMemberOnce) {
  const fs::path d = freshDir("wingbeat_slurm");
  std::ofstream(d / "base.toml") << kBase;
  SweepOptions opt;
  opt.casePath = (d / "base.toml").string();
  opt.set = {"hinge.k_h=1e-6,2e-6,3e-6", "kinematics.frequency=100,120"};
  opt.outDir = (d / "out").string();
  std::ostringstream log;
  const auto e = emitSlurm(opt, (d / "job.sh").string(), 1, 3, "/opt/wb/wingbeat", log);
  EXPECT_EQ(e.members, 6u);
  EXPECT_EQ(e.finished, 0u);

  const auto list = lines(slurp(e.casesList));
  ASSERT_EQ(list.size(), 6u);
  const auto product = cartesianProduct({{"hinge.k_h", {"1e-6", "2e-6", "3e-6"}},
                                          {"kinematics.frequency", {"100", "120"}}});
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    EXPECT_TRUE(fs::path(list[i]).is_absolute()) << list[i];
    EXPECT_EQ(fs::path(list[i]).filename().string(), product[i].dirName);  // line i+1 = array task i
    EXPECT_TRUE(fs::is_regular_file(fs::path(list[i]) / "case.toml")) << list[i];
    seen.insert(list[i]);
  }
  EXPECT_EQ(seen.size(), 6u);  // each member once

  const std::string script = slurp(e.script);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("#SBATCH --array=0-5\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --ntasks=1\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=3\n"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --job-name=wingbeat-tiny\n"), std::string::npos);
  EXPECT_EQ(script.find("--partition"), std::string::npos);
  EXPECT_EQ(script.find("srun"), std::string::npos);  // one rank: no launcher
  EXPECT_NE(script.find("'/opt/wb/wingbeat'"), std::string::npos);
  for (const auto& m : list) EXPECT_EQ(script.find(m), std::string::npos);  // members only in the list

  // several ranks per member: --ntasks and srun (the generator; which members may use them:
  // SeveralRanksPerMemberForUniformLbmMembersOnly)
  SlurmScriptInputs in{"j", "/l", "/o", "/x", 4, 3, 2};
  const std::string multi = slurmScript(in);
  EXPECT_NE(multi.find("#SBATCH --array=0-3\n"), std::string::npos);
  EXPECT_NE(multi.find("#SBATCH --ntasks=3\n"), std::string::npos);
  EXPECT_NE(multi.find("srun --ntasks="), std::string::npos);
  fs::remove_all(d);
}

TEST(SweepCluster, CollectTabulatesFinishedAndCountsMissing) {
  const fs::path d = freshDir("wingbeat_collect");
  const std::string bin = WINGBEAT_BINARY;
  const std::string base = std::string(WINGBEAT_SOURCE_DIR) + "/cases/hinge_sweep.toml";
  const std::string sweep = "OMP_NUM_THREADS=1 " + bin + " --threads 1 sweep " + base +
                            " --set hinge.k_h=2e-6,4e-6,6e-6 --set kinematics.frequency=100"
                            " --set quasi_steady.steps_per_period=400 --out " + (d / "s").string();
  const std::string out = " > " + (d / "out.log").string() + " 2>&1";
  ASSERT_EQ(shell(sweep + " --emit-slurm " + (d / "job.sh").string() + out), 0) << slurp(d / "out.log");
  const auto list = lines(slurp(d / "job.sh.cases"));
  ASSERT_EQ(list.size(), 3u);

  // the script as array tasks 0 and 2; task 1 never runs; a task beyond the list is refused
  const auto task = [&](int i) {
    return shell("SLURM_ARRAY_TASK_ID=" + std::to_string(i) + " bash " + (d / "job.sh").string() + out);
  };
  ASSERT_EQ(task(0), 0) << slurp(d / "out.log") << slurp(fs::path(list[0]) / "run.log");
  ASSERT_EQ(task(2), 0) << slurp(d / "out.log") << slurp(fs::path(list[2]) / "run.log");
  EXPECT_EQ(task(3), 2);
  EXPECT_NE(shell("bash " + (d / "job.sh").string() + out), 0);  // not under SLURM

  ASSERT_EQ(shell(sweep + " --no-plot --collect" + out), 0) << slurp(d / "out.log");
  EXPECT_NE(slurp(d / "out.log").find("2 of 3 members finished, 1 missing"), std::string::npos) << slurp(d / "out.log");
  auto rows = csvByDir(d / "s" / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  std::map<int, double> thetaMax;
  for (int i : {0, 2}) {
    const auto& r = rows.at(fs::path(list[i]).filename().string());
    ASSERT_EQ(r.at("status"), "finished");
    std::ifstream in(fs::path(list[i]) / "summary.json");
    const auto j = nlohmann::json::parse(in);
    for (const char* k : {"mean_lift_uN", "theta_max_deg", "mean_power_mW"})
      EXPECT_NEAR(std::stod(r.at(k)), j.at(k).get<double>(), 1e-9 * std::abs(j.at(k).get<double>())) << k;
    thetaMax[i] = std::stod(r.at("theta_max_deg"));
  }
  EXPECT_LT(thetaMax[2], thetaMax[0]);  // k_h = 6e-6 pitches less than 2e-6
  const auto& miss = rows.at(fs::path(list[1]).filename().string());
  EXPECT_EQ(miss.at("status"), "missing");
  EXPECT_EQ(miss.at("mean_lift_uN"), "nan");

  // a finished task is skipped when it runs again; changed inputs make a member missing
  const auto before = fs::last_write_time(fs::path(list[0]) / "summary.json");
  EXPECT_EQ(task(0), 0);
  EXPECT_NE(slurp(d / "out.log").find("finished before, skipped"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(fs::path(list[0]) / "summary.json"), before);
  std::ofstream(fs::path(list[2]) / "sweep_input.toml", std::ios::app) << "# edited\n";
  ASSERT_EQ(shell(sweep + " --no-plot --collect " + (d / "s").string() + out), 0);
  EXPECT_NE(slurp(d / "out.log").find("1 of 3 members finished, 2 missing"), std::string::npos) << slurp(d / "out.log");
  EXPECT_EQ(shell(sweep + " --no-plot --collect " + (d / "nowhere").string() + out), 2);
  fs::remove_all(d);
}

TEST(SweepCluster, SeveralRanksPerMemberOnlyWhereTheMembersSplit) {
  const fs::path d = freshDir("wingbeat_slurm_ranks");
  const std::string tiny = std::string(WINGBEAT_SOURCE_DIR) + "/tests/parallel/tiny_flapping.toml";
  SweepOptions opt;
  opt.casePath = tiny;
  opt.set = {"hinge.k_h=1e-6,2e-6"};
  opt.outDir = (d / "uniform").string();
  std::ostringstream log;
#if defined(WINGBEAT_HAVE_MPI)
  const auto e = emitSlurm(opt, (d / "job.sh").string(), 2, 1, "/x", log);
  const std::string script = slurp(e.script);
  EXPECT_NE(script.find("#SBATCH --ntasks=2\n"), std::string::npos) << script;
  EXPECT_NE(script.find("srun --ntasks="), std::string::npos);
#else
  EXPECT_THROW(emitSlurm(opt, (d / "job.sh").string(), 2, 1, "/x", log), std::invalid_argument);
#endif
  opt.set = {"hinge.k_h=1e-6,2e-6", "lbm.levels=2"};  // nested members split over 2 ranks
  opt.outDir = (d / "nested").string();
#if defined(WINGBEAT_HAVE_MPI)
  EXPECT_NO_THROW(emitSlurm(opt, (d / "job2.sh").string(), 2, 1, "/x", log));
  // but not over 8: their slabs would be thinner than the nested grids' overlaps
  opt.outDir = (d / "nested8").string();
  try {
    emitSlurm(opt, (d / "job3.sh").string(), 8, 1, "/x", log);
    ADD_FAILURE() << "8 ranks per nested member accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be split"), std::string::npos) << e.what();
  }
#endif
  opt.set = {"hinge.k_h=1e-6,2e-6", "case.backend=\"quasi-steady\""};  // one process only
  opt.outDir = (d / "qs").string();
  EXPECT_THROW(emitSlurm(opt, (d / "job4.sh").string(), 2, 1, "/x", log), std::invalid_argument);
  fs::remove_all(d);
}
