// Tests: `wingbeat run --restart` (src/run/RunCheckpoint.hpp) end to end on tiny LBM cases (3
// cells per mean chord, 138 finest steps per period, one host thread).
//   - A run with output.checkpoint_every_periods = 0.5 leaves checkpoint.prev.bin at step 69
//     (mid-period; on two levels also mid-way through a level-0 step) and checkpoint.bin at the
//     end. A copy of its folder, with the newest checkpoint damaged and the outputs removed,
//     continued with --restart from step 69, must be BIT-IDENTICAL to the uninterrupted run:
//     timeseries.csv byte for byte, every section of the final checkpoint (the populations of
//     every level, masks, pitch state, every time-series column exactly) and the summary.
//     Uniform and two-level grids, float and double.
//   - Continuing a finished run with more case.periods equals the longer uninterrupted run.
//   - Refusals (exit 2, the folder left byte for byte as it was): a checkpoint of another case
//     (names the key), grid (names "grid") or precision; no checkpoint; only damaged ones.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <string>
#include "src/run/Checkpoint.hpp"
#include "tests/src/CliRun.hpp"

namespace fs = std::filesystem;
using namespace wingbeat;
using namespace wingbeat::testing;

namespace {

std::string tinyCase(const std::string& lbm, int periods = 1, const std::string& extra = "") {
  return "[case]\nkind = \"flapping\"\nname = \"tiny\"\nperiods = " + std::to_string(periods) +
         "\naverage_first_period = 1\naverage_last_period = 1\n"
         "[kinematics]\nfrequency = 100.0\nphi_amplitude_deg = 20.0\ntheta_initial_deg = 54.85\n"
         "[lbm]\ncells_per_chord = 3\nmargin_chords = 1.0\nsponge_chords = 0.3\nmax_lattice_speed = 0.2\n" + lbm +
         "[output]\nrows_per_period = 100\nplots = false\ncheckpoint_every_periods = 0.5\n" + extra;
}

CliResult run(const fs::path& caseFile, const std::string& args) {
  return runCli("--threads 1 run " + caseFile.string() + " --quiet " + args);
}

std::map<std::string, CheckpointReader::Section> sectionsByName(const fs::path& f) {
  std::map<std::string, CheckpointReader::Section> m;
  for (const auto& s : CheckpointReader::sections(f.string())) m[s.name] = s;
  return m;
}

long stepOf(const fs::path& f) {
  return nlohmann::json::parse(CheckpointReader::headerText(f.string())).at("step").get<long>();
}

/// Runs the case uninterrupted into A, continues a damaged copy B from the mid-period
/// checkpoint, and compares.
void expectBitIdenticalRestart(const std::string& name, const std::string& lbm, const std::vector<std::string>& pdfs) {
  const fs::path d = freshTempDir("wingbeat_restart_" + name);
  writeAll(d / "tiny.toml", tinyCase(lbm));
  const auto a = run(d / "tiny.toml", "--out " + (d / "A").string());
  ASSERT_EQ(a.code, 0) << a.out;
  ASSERT_EQ(stepOf(d / "A" / "checkpoint.prev.bin"), 69);
  ASSERT_EQ(stepOf(d / "A" / "checkpoint.bin"), 138);

  fs::copy(d / "A", d / "B", fs::copy_options::recursive);
  const std::string newest = readAll(d / "B" / "checkpoint.bin");
  writeAll(d / "B" / "checkpoint.bin", newest.substr(0, newest.size() / 3));  // damaged: the previous one is used
  fs::remove(d / "B" / "timeseries.csv");
  fs::remove(d / "B" / "summary.json");
  const auto b = runCli("--threads 1 run " + (d / "tiny.toml").string() + " --restart " + (d / "B").string());
  ASSERT_EQ(b.code, 0) << b.out;
  EXPECT_NE(b.out.find("skipped"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("at step 69"), std::string::npos) << b.out;

  EXPECT_TRUE(readAll(d / "A" / "timeseries.csv") == readAll(d / "B" / "timeseries.csv")) << "theta(t), loads";
  const auto sa = sectionsByName(d / "A" / "checkpoint.bin"), sb = sectionsByName(d / "B" / "checkpoint.bin");
  for (const auto& p : pdfs) {
    ASSERT_TRUE(sa.count(p)) << p;
    EXPECT_GT(sa.at(p).bytes, 10000u) << p;
    EXPECT_EQ(sa.at(p).hash, sb.at(p).hash) << "populations " << p;
  }
  for (const char* s : {"series.theta_rad", "series.lift_N", "series.momentY_Nm", "pitch.theta", "bodies.mask"}) {
    ASSERT_TRUE(sa.count(s)) << s;
    EXPECT_EQ(sa.at(s).hash, sb.at(s).hash) << s;
  }
  EXPECT_TRUE(readAll(d / "A" / "checkpoint.bin") == readAll(d / "B" / "checkpoint.bin")) << "every section";
  const auto ja = nlohmann::json::parse(readAll(d / "A" / "summary.json"));
  const auto jb = nlohmann::json::parse(readAll(d / "B" / "summary.json"));
  EXPECT_EQ(jb.at("status"), "finished");
  EXPECT_EQ(ja.at("mean_lift_uN").get<double>(), jb.at("mean_lift_uN").get<double>());
  EXPECT_EQ(ja.at("theta_max_deg").get<double>(), jb.at("theta_max_deg").get<double>());
  fs::remove_all(d);
}

const std::vector<std::string> kUniformPdfs{"lattice.pdf"};
const std::vector<std::string> kNestedPdfs{"level0.pdfA", "level0.pdfB", "level1.pdfA", "level1.pdfB"};
const std::string kNested = "levels = 2\nlevel_margin_cells = 3\n";

}  // namespace

TEST(CheckpointRestart, UniformFloatIsBitIdentical) { expectBitIdenticalRestart("uf", "", kUniformPdfs); }
TEST(CheckpointRestart, UniformDoubleIsBitIdentical) {
  expectBitIdenticalRestart("ud", "precision = \"double\"\n", kUniformPdfs);
}
TEST(CheckpointRestart, NestedFloatIsBitIdentical) { expectBitIdenticalRestart("nf", kNested, kNestedPdfs); }
TEST(CheckpointRestart, NestedDoubleIsBitIdentical) {
  expectBitIdenticalRestart("nd", kNested + "precision = \"double\"\n", kNestedPdfs);
}

TEST(CheckpointRestart, FinishedRunContinuesForMorePeriods) {
  const fs::path d = freshTempDir("wingbeat_restart_extend");
  writeAll(d / "one.toml", tinyCase("", 1));
  writeAll(d / "two.toml", tinyCase("", 2));
  ASSERT_EQ(run(d / "two.toml", "--out " + (d / "long").string()).code, 0);
  ASSERT_EQ(run(d / "one.toml", "--out " + (d / "ext").string()).code, 0);
  const auto r = run(d / "two.toml", "--restart " + (d / "ext").string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(readAll(d / "long" / "timeseries.csv") == readAll(d / "ext" / "timeseries.csv"));
  EXPECT_TRUE(readAll(d / "long" / "checkpoint.bin") == readAll(d / "ext" / "checkpoint.bin"));
  fs::remove_all(d);
}

TEST(CheckpointRestart, RefusesAnotherCaseGridOrPrecisionAndTouchesNothing) {
  const fs::path d = freshTempDir("wingbeat_restart_refuse");
  writeAll(d / "tiny.toml", tinyCase(""));
  ASSERT_EQ(run(d / "tiny.toml", "--out " + (d / "A").string()).code, 0);
  const auto before = folderContents(d / "A");
  struct Refusal {
    std::string name, lbm, extra;
    std::vector<std::string> says;
  };
  const std::vector<Refusal> cases{
      {"case", "", "[hinge]\nk_h = 3e-6\n", {"another case", "hinge.k_h", "in the checkpoint"}},
      {"grid", "cells_per_chord = 4\n", "", {"grid", "lbm.cells_per_chord"}},
      {"precision", "precision = \"double\"\n", "", {"precision", "float in the checkpoint, double now"}},
  };
  for (const auto& c : cases) {
    std::string text = tinyCase(c.lbm, 1, c.extra);
    if (!c.lbm.empty() && c.lbm.rfind("cells_per_chord", 0) == 0)
      text.replace(text.find("cells_per_chord = 3\n"), 20, "");  // the changed value only
    writeAll(d / (c.name + ".toml"), text);
    const auto r = run(d / (c.name + ".toml"), "--restart " + (d / "A").string());
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.out;
    for (const auto& s : c.says) EXPECT_NE(r.out.find(s), std::string::npos) << c.name << " lacks '" << s << "': " << r.out;
    EXPECT_TRUE(folderContents(d / "A") == before) << c.name << ": the folder was modified";
  }
  fs::create_directories(d / "empty");
  const auto none = run(d / "tiny.toml", "--restart " + (d / "empty").string());
  EXPECT_EQ(none.code, 2) << none.out;
  EXPECT_NE(none.out.find("no intact checkpoint"), std::string::npos) << none.out;
  EXPECT_TRUE(fs::is_empty(d / "empty"));
  for (const char* f : {"checkpoint.bin", "checkpoint.prev.bin"}) {
    const std::string full = readAll(d / "A" / f);
    writeAll(d / "A" / f, full.substr(0, full.size() - 5));
  }
  const auto damaged = run(d / "tiny.toml", "--restart " + (d / "A").string());
  EXPECT_EQ(damaged.code, 2) << damaged.out;
  EXPECT_NE(damaged.out.find("truncated"), std::string::npos) << damaged.out;
  fs::remove_all(d);
}
