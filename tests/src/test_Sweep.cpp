// Tests: src/cli/TomlOverride and src/cli/Sweep (`wingbeat sweep`) — parsing of key=v1,v2 settings,
// the TOML type of an assigned value (from the existing value, or inferred), the cartesian
// product's order, the run directory names, the merge of [sweep] and --set, and a whole sweep
// with a fake runner whose "results" are known functions of the case inputs (so sweep.csv must
// carry each case's own numbers): resume skips finished cases, reruns failed, partial and stale
// ones, failed cases are reported without stopping the others; the default subprocess runner
// is exercised with a stand-in executable (a shell script) that writes summary.json; and
// `wingbeat sweep` end to end on cases/hinge_sweep.toml with the quasi-steady backend.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <toml++/toml.h>
#include <sys/wait.h>
#include <unistd.h>
#include "tests/ScratchFiles.hpp"
#include "src/case/CaseReader.hpp"
#include "src/cli/Sweep.hpp"
#include "src/cli/TomlOverride.hpp"

namespace fs = std::filesystem;
using namespace wingbeat::cli;

using wingbeat::test_support::freshDir;
using wingbeat::test_support::slurp;

namespace {

void writeFile(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  out << text;
}

std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) { return wingbeat::test_support::readCsvRows(p); }

const char* kBase = R"(# base case for the sweep tests
[case]
kind = "flapping"
name = "tiny"
[hinge]
k_h = 2.352e-6
[kinematics]
frequency = 100.0
[wing]
planform = "eristalis"
[run]
periods = 4
[sweep]
set = ["hinge.k_h=1e-6,2e-6,3e-6"]
jobs = 2
)";

// The fake run: "results" are analytic functions of the inputs it finds in its case.toml;
// k_h = 3e-6 "crashes" (exit 1, no summary), k_h = 2e-6 at 120 Hz writes a partial summary.
struct FakeRunner {
  std::atomic<int> calls{0};
  std::mutex m;
  std::set<std::string> dirs;
  bool failThree = true;
  int operator()(const fs::path& caseToml, const fs::path& runDir) {
    ++calls;
    {
      std::lock_guard<std::mutex> g(m);
      dirs.insert(runDir.filename().string());
    }
    const toml::table t = toml::parse_file(caseToml.string());
    if (t.contains("sweep")) return 9;  // the [sweep] table must be gone
    const double kh = t.at_path("hinge.k_h").value<double>().value_or(NAN);
    const double f = t.at_path("kinematics.frequency").value<double>().value_or(NAN);
    if (failThree && std::abs(kh - 3e-6) < 1e-12) return 1;
    nlohmann::json j;
    j["mean_lift_uN"] = kh * 1e6 * f;         // known function of the inputs
    j["theta_max_deg"] = 90.0 - kh * 1e7;     // 80, 70, 60 deg for 1, 2, 3 uN m/rad
    j["theta_min_deg"] = -(90.0 - kh * 1e7);
    j["mean_power_mW"] = f / 100.0;
    j["theta_phase_deg"] = -90.0;
    j["status"] = "finished";
    std::ofstream(runDir / "summary.json") << j.dump();
    return 0;
  }
};

}  // namespace

TEST(TomlOverride, ParseSetting) {
  const auto s = parseSetting(" hinge.k_h = 1e-6, 2e-6 ,3e-6");
  EXPECT_EQ(s.key, "hinge.k_h");
  ASSERT_EQ(s.values.size(), 3u);
  EXPECT_EQ(s.values[0], "1e-6");
  EXPECT_EQ(s.values[1], "2e-6");
  EXPECT_EQ(s.values[2], "3e-6");
  EXPECT_EQ(parseSetting("wing.planform=\"honeybee\"").values.at(0), "\"honeybee\"");
  for (const char* bad : {"hinge.k_h", "=1,2", "hinge..k_h=1", "hinge.k h=1", "a=1,,2", "a=", "a=1,"})
    EXPECT_THROW(parseSetting(bad), std::invalid_argument) << bad;
}

TEST(TomlOverride, InferKind) {
  EXPECT_EQ(inferKind("5"), ValueKind::Integer);
  EXPECT_EQ(inferKind("-3"), ValueKind::Integer);
  EXPECT_EQ(inferKind("+2"), ValueKind::Integer);
  EXPECT_EQ(inferKind("1.5"), ValueKind::Float);
  EXPECT_EQ(inferKind("1e-6"), ValueKind::Float);
  EXPECT_EQ(inferKind("-2.5E+3"), ValueKind::Float);
  EXPECT_EQ(inferKind("true"), ValueKind::Boolean);
  EXPECT_EQ(inferKind("false"), ValueKind::Boolean);
  EXPECT_EQ(inferKind("honeybee"), ValueKind::String);
  EXPECT_EQ(inferKind("\"100\""), ValueKind::String);
  EXPECT_EQ(inferKind("inf"), ValueKind::String);  // TOML floats must be finite here
  EXPECT_EQ(inferKind("geometry/wing.csv"), ValueKind::String);
}

TEST(TomlOverride, AssignKeepsExistingTypeOrInfers) {
  toml::table t = toml::parse(
      "[hinge]\nk_h = 2.352e-6\n[kinematics]\nfrequency = 100\n[wing]\nplanform = \"eristalis\"\n[run]\nquiet = false\n");
  assignAtPath(t, "hinge.k_h", "3e-6");
  ASSERT_TRUE(t.at_path("hinge.k_h").is_floating_point());
  EXPECT_DOUBLE_EQ(*t.at_path("hinge.k_h").value<double>(), 3e-6);
  assignAtPath(t, "hinge.k_h", "1");  // integer text into a float key stays a float
  EXPECT_TRUE(t.at_path("hinge.k_h").is_floating_point());
  EXPECT_DOUBLE_EQ(*t.at_path("hinge.k_h").value<double>(), 1.0);
  assignAtPath(t, "kinematics.frequency", "120");
  ASSERT_TRUE(t.at_path("kinematics.frequency").is_integer());
  EXPECT_EQ(*t.at_path("kinematics.frequency").value<int64_t>(), 120);
  EXPECT_THROW(assignAtPath(t, "kinematics.frequency", "120.5"), std::invalid_argument);
  assignAtPath(t, "wing.planform", "honeybee");
  EXPECT_EQ(*t.at_path("wing.planform").value<std::string>(), "honeybee");
  assignAtPath(t, "wing.planform", "100");  // a string key keeps a string, even for number text
  ASSERT_TRUE(t.at_path("wing.planform").is_string());
  EXPECT_EQ(*t.at_path("wing.planform").value<std::string>(), "100");
  assignAtPath(t, "run.quiet", "true");
  EXPECT_TRUE(*t.at_path("run.quiet").value<bool>());
  EXPECT_THROW(assignAtPath(t, "run.quiet", "yes"), std::invalid_argument);
  // new keys: inferred type, parent tables created
  assignAtPath(t, "numerics.cells", "64");
  EXPECT_TRUE(t.at_path("numerics.cells").is_integer());
  assignAtPath(t, "a.b.c", "0.25");
  EXPECT_TRUE(t.at_path("a.b.c").is_floating_point());
  assignAtPath(t, "a.b.name", "\"7\"");
  ASSERT_TRUE(t.at_path("a.b.name").is_string());
  EXPECT_EQ(*t.at_path("a.b.name").value<std::string>(), "7");
  EXPECT_THROW(assignAtPath(t, "hinge.k_h.x", "1"), std::invalid_argument);  // k_h is not a table
  EXPECT_THROW(assignAtPath(t, "hinge", "1"), std::invalid_argument);        // a table is not a value
  // the result is valid TOML that reads back the same
  const toml::table back = toml::parse(toTomlText(t));
  EXPECT_DOUBLE_EQ(*back.at_path("a.b.c").value<double>(), 0.25);
  EXPECT_EQ(*back.at_path("kinematics.frequency").value<int64_t>(), 120);
}

TEST(TomlOverride, TextKeepsSourceOrderOfTheBase) {
  const toml::table base = toml::parse("[wing]\nplanform = \"eristalis\"\nmass = 1e-6\n[case]\nname = \"x\"\n"
                                       "kind = \"flapping\"\n[hinge]\nk_h = 2.352e-6\n");
  toml::table t = base;  // a copy: toml++ drops the source positions
  assignAtPath(t, "hinge.k_h", "1e-6");
  assignAtPath(t, "case.periods", "6");
  const std::string s = toTomlText(t, &base);
  EXPECT_LT(s.find("[wing]"), s.find("[case]")) << s;
  EXPECT_LT(s.find("[case]"), s.find("[hinge]")) << s;
  EXPECT_LT(s.find("planform"), s.find("mass")) << s;
  EXPECT_LT(s.find("name ="), s.find("kind =")) << s;
  EXPECT_LT(s.find("kind ="), s.find("periods = 6")) << s;  // new keys last in their table
  EXPECT_NE(s.find("k_h = 1e-06\n"), std::string::npos) << s;  // shortest exact float text
  EXPECT_NE(s.find("mass = 1e-06\n"), std::string::npos) << s;
  const toml::table back = toml::parse(s);
  EXPECT_DOUBLE_EQ(*back.at_path("hinge.k_h").value<double>(), 1e-6);
  EXPECT_EQ(*back.at_path("case.periods").value<int64_t>(), 6);
}

TEST(Sweep, ProductOrderLastSettingFastest) {
  const auto cases = cartesianProduct({{"hinge.k_h", {"1e-6", "2e-6"}}, {"kinematics.frequency", {"100", "110", "120"}}});
  ASSERT_EQ(cases.size(), 6u);
  const char* kh[] = {"1e-6", "1e-6", "1e-6", "2e-6", "2e-6", "2e-6"};
  const char* f[] = {"100", "110", "120", "100", "110", "120"};
  for (std::size_t i = 0; i < 6; ++i) {
    ASSERT_EQ(cases[i].values.size(), 2u);
    EXPECT_EQ(cases[i].values[0].first, "hinge.k_h");
    EXPECT_EQ(cases[i].values[0].second, kh[i]) << i;
    EXPECT_EQ(cases[i].values[1].second, f[i]) << i;
  }
  EXPECT_EQ(cases[0].dirName, "k_h=1e-6__frequency=100");
  EXPECT_EQ(cases[5].dirName, "k_h=2e-6__frequency=120");
  EXPECT_EQ(cartesianProduct({{"a", {"1"}}, {"b", {"x", "y"}}, {"c", {"p", "q"}}}).size(), 4u);
  EXPECT_TRUE(cartesianProduct({}).empty());
}

TEST(Sweep, DirectoryNamesAreSafeAndUnique) {
  auto c = cartesianProduct({{"wing.planform", {"honeybee", "geometry/my wing.csv", "other/my wing.csv", "\"a b\""}}});
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].dirName, "planform=honeybee");
  EXPECT_EQ(c[1].dirName, "planform=my_wing");
  EXPECT_EQ(c[2].dirName, "planform=my_wing_2");
  EXPECT_EQ(c[3].dirName, "planform=a_b");
  // the same last segment in two keys: the full keys name the directory
  auto d = cartesianProduct({{"hinge.k", {"1"}}, {"wing.k", {"2.5e-3"}}});
  EXPECT_EQ(d.at(0).dirName, "hinge-k=1__wing-k=2.5e-3");
  for (const auto& x : {c[0], c[1], c[2], c[3], d[0]})
    for (char ch : x.dirName) EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(ch)) || std::string("._+-=").find(ch) != std::string::npos) << x.dirName;
}

TEST(Sweep, CommandLineReplacesTableSetting) {
  const auto m = mergeSettings({{"hinge.k_h", {"1e-6", "2e-6"}}, {"kinematics.frequency", {"100"}}},
                               {{"kinematics.frequency", {"90", "110"}}, {"wing.planform", {"honeybee"}}});
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].key, "hinge.k_h");
  EXPECT_EQ(m[1].key, "kinematics.frequency");
  EXPECT_EQ(m[1].values, (std::vector<std::string>{"90", "110"}));
  EXPECT_EQ(m[2].key, "wing.planform");
  EXPECT_THROW(mergeSettings({}, {{"a", {"1"}}, {"a", {"2"}}}), std::invalid_argument);
}

TEST(Sweep, RunnerArguments) {
  EXPECT_EQ(runnerArguments("/x/wingbeat", 2, "/s/d/case.toml", "/s/d"),
            (std::vector<std::string>{"/x/wingbeat", "--threads", "2", "run", "/s/d/case.toml", "--out", "/s/d", "--quiet"}));
  EXPECT_EQ(runnerArguments("wb", 0, "c.toml", "d").size(), 6u);
}

TEST(Sweep, RunsResumesAndTabulates) {
  const fs::path d = freshDir("wingbeat_sweep");
  writeFile(d / "base.toml", kBase);
  SweepOptions opt;
  opt.casePath = (d / "base.toml").string();
  opt.set = {"kinematics.frequency=100,120"};
  opt.outDir = (d / "out").string();
  EXPECT_EQ(effectiveJobs(opt), 2);  // from the [sweep] table

  FakeRunner fake;
  std::ostringstream log;
  auto runner = [&](const fs::path& c, const fs::path& r) { return fake(c, r); };
  auto res = runSweep(opt, runner, log);
  EXPECT_EQ(fake.calls.load(), 6);
  EXPECT_EQ(res.rows.size(), 6u);
  EXPECT_EQ(res.failed, 2);  // k_h = 3e-6 at both frequencies
  EXPECT_EQ(res.ran, 4);
  EXPECT_EQ(res.skipped, 0);
  EXPECT_NE(log.str().find("FAILED"), std::string::npos) << log.str();

  // each run directory holds the base case with its overrides and without [sweep]
  const toml::table c = toml::parse_file((d / "out" / "k_h=2e-6__frequency=120" / "case.toml").string());
  EXPECT_DOUBLE_EQ(*c.at_path("hinge.k_h").value<double>(), 2e-6);
  EXPECT_DOUBLE_EQ(*c.at_path("kinematics.frequency").value<double>(), 120.0);
  EXPECT_TRUE(c.at_path("kinematics.frequency").is_floating_point());
  EXPECT_EQ(*c.at_path("run.periods").value<int64_t>(), 4);
  EXPECT_EQ(*c.at_path("wing.planform").value<std::string>(), "eristalis");
  EXPECT_FALSE(c.contains("sweep"));

  // sweep.csv: one row per case in product order, each with its own case's numbers
  const auto rows = readCsv(d / "out" / "sweep.csv");
  ASSERT_EQ(rows.size(), 6u);
  const std::string header = slurp(d / "out" / "sweep.csv").substr(0, slurp(d / "out" / "sweep.csv").find('\n'));
  EXPECT_EQ(header,
            "hinge.k_h,kinematics.frequency,mean_lift_uN,theta_max_deg,theta_min_deg,mean_power_mW,theta_phase_deg,"
            "cop_y_hat,cop_z_hat,cop_y_hat_loaded,cop_z_hat_loaded,status,dir");
  const double khs[] = {1e-6, 1e-6, 2e-6, 2e-6, 3e-6, 3e-6};
  const double fs_[] = {100, 120, 100, 120, 100, 120};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& r = rows[i];
    EXPECT_DOUBLE_EQ(std::stod(r.at("hinge.k_h")), khs[i]);
    EXPECT_DOUBLE_EQ(std::stod(r.at("kinematics.frequency")), fs_[i]);
    if (i >= 4) {
      EXPECT_EQ(r.at("status"), "failed");
      EXPECT_EQ(r.at("mean_lift_uN"), "nan");
      continue;
    }
    EXPECT_EQ(r.at("status"), "finished");
    EXPECT_NEAR(std::stod(r.at("mean_lift_uN")), khs[i] * 1e6 * fs_[i], 1e-9);
    EXPECT_NEAR(std::stod(r.at("theta_max_deg")), 90.0 - khs[i] * 1e7, 1e-9);
    EXPECT_NEAR(std::stod(r.at("theta_min_deg")), -(90.0 - khs[i] * 1e7), 1e-9);
    EXPECT_NEAR(std::stod(r.at("mean_power_mW")), fs_[i] / 100.0, 1e-12);
    EXPECT_NEAR(std::stod(r.at("theta_phase_deg")), -90.0, 1e-12);
    EXPECT_EQ(r.at("dir"), cartesianProduct({{"hinge.k_h", {"1e-6", "2e-6", "3e-6"}},
                                             {"kinematics.frequency", {"100", "120"}}})[i].dirName);
  }

  // resume: make one finished case partial (summary status "running", a stray file); the
  // failed ones now succeed; finished ones must not run again
  const fs::path partial = d / "out" / "k_h=1e-6__frequency=120";
  writeFile(partial / "summary.json", R"({"status": "running"})");
  writeFile(partial / "stray.txt", "left from a crash");
  fake.failThree = false;
  fake.calls = 0;
  fake.dirs.clear();
  res = runSweep(opt, runner, log);
  EXPECT_EQ(fake.calls.load(), 3);
  EXPECT_EQ(fake.dirs, (std::set<std::string>{"k_h=1e-6__frequency=120", "k_h=3e-6__frequency=100",
                                               "k_h=3e-6__frequency=120"}));
  EXPECT_EQ(res.skipped, 3);
  EXPECT_EQ(res.ran, 3);
  EXPECT_EQ(res.failed, 0);
  EXPECT_FALSE(fs::exists(partial / "stray.txt"));  // rerun from scratch
  for (const auto& r : readCsv(d / "out" / "sweep.csv")) EXPECT_EQ(r.at("status"), "finished");

  // a third run with nothing to do runs nothing; a changed base case reruns everything
  fake.calls = 0;
  res = runSweep(opt, runner, log);
  EXPECT_EQ(fake.calls.load(), 0);
  EXPECT_EQ(res.skipped, 6);
  std::string changed = kBase;
  changed.replace(changed.find("periods = 4"), 11, "periods = 5");
  writeFile(d / "base.toml", changed);
  res = runSweep(opt, runner, log);
  EXPECT_EQ(fake.calls.load(), 6);
  fs::remove_all(d);
}

TEST(Sweep, BadSettingsStopBeforeAnythingRuns) {
  const fs::path d = freshDir("wingbeat_sweep_bad");
  writeFile(d / "base.toml", kBase);
  FakeRunner fake;
  std::ostringstream log;
  auto runner = [&](const fs::path& c, const fs::path& r) { return fake(c, r); };
  SweepOptions opt;
  opt.casePath = (d / "base.toml").string();
  opt.outDir = (d / "out").string();
  opt.set = {"run.periods=4,4.5"};  // an integer key cannot take 4.5
  EXPECT_THROW(runSweep(opt, runner, log), std::invalid_argument);
  EXPECT_EQ(fake.calls.load(), 0);
  EXPECT_FALSE(fs::exists(d / "out"));
  writeFile(d / "base2.toml", "[case]\nkind = \"flapping\"\n[sweep]\nsets = [\"a=1\"]\n");
  opt.casePath = (d / "base2.toml").string();
  opt.set = {};
  EXPECT_THROW(runSweep(opt, runner, log), wingbeat::CaseError);  // unknown key sweep.sets
  writeFile(d / "base3.toml", "[case]\nkind = \"flapping\"\n");
  opt.casePath = (d / "base3.toml").string();
  EXPECT_THROW(runSweep(opt, runner, log), std::invalid_argument);  // nothing to sweep
  fs::remove_all(d);
}

TEST(Sweep, RelativeFilePathsBecomeAbsolute) {
  const fs::path d = freshDir("wingbeat_sweep_paths");
  writeFile(d / "mywing.csv", "y_m,z_m\n0,0\n0.01,0\n0.01,0.003\n");
  writeFile(d / "base.toml", "[case]\nkind = \"flapping\"\n[wing]\nplanform = \"mywing.csv\"\n[hinge]\nk_h = 2e-6\n");
  FakeRunner fake;
  std::ostringstream log;
  SweepOptions opt;
  opt.casePath = (d / "base.toml").string();
  opt.outDir = (d / "out").string();
  opt.set = {"hinge.k_h=1e-6,2e-6"};
  (void)runSweep(opt, [&](const fs::path& c, const fs::path& r) { return fake(c, r); }, log);
  const toml::table c = toml::parse_file((d / "out" / "k_h=1e-6" / "case.toml").string());
  const std::string p = *c.at_path("wing.planform").value<std::string>();
  EXPECT_TRUE(fs::path(p).is_absolute()) << p;
  EXPECT_TRUE(fs::equivalent(p, d / "mywing.csv")) << p;
  fs::remove_all(d);
}

TEST(Sweep, SubprocessRunnerWithStandInExecutable) {
  const fs::path d = freshDir("wingbeat_sweep_exe");
  // stand-in for `wingbeat [--threads N] run CASE --out DIR --quiet`: checks its arguments,
  // writes a finished summary.json with the hinge stiffness it read from CASE; k_h=3e-6 fails
  const fs::path exe = d / "fake_wingbeat.sh";
  writeFile(exe, R"(#!/bin/sh
[ "$1" = "--threads" ] && [ "$2" = "1" ] || { echo "bad threads: $*"; exit 5; }
[ "$3" = "run" ] && [ "$5" = "--out" ] && [ "$7" = "--quiet" ] || { echo "bad args: $*"; exit 6; }
kh=$(sed -n 's/^k_h = //p' "$4")
echo "running with k_h=$kh"
case "$kh" in 3e-06|3.0e-06|3e-6) echo "diverged" >&2; exit 3;; esac
printf '{"status": "finished", "mean_lift_uN": 1.5, "theta_max_deg": %s}\n' "$kh" > "$6/summary.json"
)");
  fs::permissions(exe, fs::perms::owner_all);
  writeFile(d / "base.toml", kBase);
  SweepOptions opt;
  opt.casePath = (d / "base.toml").string();
  opt.outDir = (d / "out").string();
  std::ostringstream log;
  const auto res = runSweep(opt, subprocessRunner(exe.string(), 1), log);
  ASSERT_EQ(res.rows.size(), 3u);
  EXPECT_EQ(res.failed, 1) << log.str();
  EXPECT_EQ(res.rows[0].status, "finished");
  EXPECT_EQ(res.rows[2].status, "failed");
  EXPECT_EQ(res.rows[2].exitCode, 3);
  EXPECT_NEAR(res.rows[1].thetaMax_deg, 2e-6, 1e-18);  // the value the child read from its own case.toml
  EXPECT_NE(slurp(d / "out" / "k_h=3e-6" / "run.log").find("diverged"), std::string::npos);
  EXPECT_NE(slurp(d / "out" / "k_h=1e-6" / "run.log").find("running with k_h=1e-06"), std::string::npos)
      << slurp(d / "out" / "k_h=1e-6" / "run.log");
  fs::remove_all(d);
}

// End to end with the real executable and the quasi-steady backend (about a second per case):
// cases/hinge_sweep.toml with k_h = 2, 4 uN m/rad and one that cannot run (1e3 N m/rad on the
// benchmark wing: omega dt ~ 16, the pitch integration diverges, so that case fails and the
// exit code is 1 while the others finish; an out-of-range value would refuse the whole sweep
// before anything runs, exit 2). Physics
// checks: a stiffer hinge pitches less (theta_max(4e-6) < theta_max(2e-6) at both frequencies),
// theta_min = -theta_max to 1 deg (the symmetric stroke of the benchmark kinematics), and each
// sweep row equals a direct `wingbeat run` of the same case to 1e-9 relative.
TEST(Sweep, EndToEndQuasiSteady) {
  const fs::path d = freshDir("wingbeat_sweep_e2e");
  const std::string bin = WINGBEAT_BINARY;
  const std::string base = std::string(WINGBEAT_SOURCE_DIR) + "/cases/hinge_sweep.toml";
  const auto sh = [&](const std::string& args) {
    const std::string cmd = "OMP_NUM_THREADS=1 " + bin + " " + args + " > " + (d / "out.log").string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  EXPECT_EQ(sh("sweep " + base + " --set hinge.k_h=2e-6,4e-6,1e3 --no-plot --out " + (d / "s").string()), 1)
      << slurp(d / "out.log");
  const auto rows = readCsv(d / "s" / "sweep.csv");
  ASSERT_EQ(rows.size(), 6u) << slurp(d / "out.log");
  std::map<std::string, double> thetaMax;
  for (const auto& r : rows) {
    if (r.at("hinge.k_h") == "1e3") {
      EXPECT_EQ(r.at("status"), "failed");
      continue;
    }
    ASSERT_EQ(r.at("status"), "finished") << r.at("dir");
    const double tmax = std::stod(r.at("theta_max_deg")), tmin = std::stod(r.at("theta_min_deg"));
    EXPECT_NEAR(tmin, -tmax, 1.0) << r.at("dir");
    thetaMax[r.at("hinge.k_h") + "@" + r.at("kinematics.frequency")] = tmax;
  }
  EXPECT_LT(thetaMax.at("4e-6@100"), thetaMax.at("2e-6@100"));
  EXPECT_LT(thetaMax.at("4e-6@120"), thetaMax.at("2e-6@120"));
  // the same case run directly gives the same numbers
  const fs::path one = d / "s" / "k_h=4e-6__frequency=120";
  ASSERT_EQ(sh("run " + (one / "sweep_input.toml").string() + " --quiet --out " + (d / "direct").string()), 0)
      << slurp(d / "out.log");
  std::ifstream a(one / "summary.json"), b(d / "direct" / "summary.json");
  const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  for (const char* k : {"mean_lift_uN", "theta_max_deg", "mean_power_mW"})
    EXPECT_NEAR(ja.at(k).get<double>(), jb.at(k).get<double>(), 1e-9 * std::abs(jb.at(k).get<double>())) << k;
  // a second sweep skips the finished cases and reruns only the failed one
  EXPECT_EQ(sh("sweep " + base + " --set hinge.k_h=2e-6,4e-6,1e3 --no-plot --out " + (d / "s").string()), 1);
  const std::string log = slurp(d / "out.log");
  std::size_t skipped = 0;
  for (auto p = log.find("skipped\n"); p != std::string::npos; p = log.find("skipped\n", p + 1)) ++skipped;
  EXPECT_EQ(skipped, 4u) << log;
  // bad settings: exit code 2 before anything runs
  EXPECT_EQ(sh("sweep " + base + " --set hinge.k_h --no-plot --out " + (d / "bad").string()), 2);
  EXPECT_FALSE(fs::exists(d / "bad"));
  EXPECT_EQ(sh("sweep " + base + " --set hinge.k_h=2e-6,-1 --no-plot --out " + (d / "bad").string()), 2);
  EXPECT_FALSE(fs::exists(d / "bad"));
  fs::remove_all(d);
}
