// Tests: SIGTERM during a run writes a checkpoint (src/run/RunCheckpoint.hpp) at the step where
// it stopped, exits 143 and prints the `--restart` command; continuing from it (with
// case.periods cut to just past the stop) gives the same timeseries.csv, byte for byte, as an
// uninterrupted run of that length — a restart at an arbitrary step. Quasi-steady backend
// (same driver, pitch and output state as the LBM runs; test_CheckpointRestart covers the flow).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include "src/run/Checkpoint.hpp"
#include "tests/src/CliRun.hpp"
#include "tests/src/SignalRun.hpp"

namespace fs = std::filesystem;
using namespace wingbeat::testing;

namespace {

std::string qsCase(int periods) {
  return "[case]\nkind = \"flapping\"\nname = \"qs\"\nbackend = \"quasi-steady\"\nperiods = " + std::to_string(periods) +
         "\naverage_first_period = 1\naverage_last_period = 1\n"
         "[quasi_steady]\nsteps_per_period = 2000\nstrips = 50\n[output]\nplots = false\nrows_per_period = 50\n";
}

/// Starts `wingbeat run`, sends SIGTERM half a second after it wrote case.toml (the step loop
/// runs then: the quasi-steady set-up takes milliseconds); returns the exit code.
int runAndStop(const fs::path& caseFile, const fs::path& out, std::string& log) {
  return runAndSignal(caseFile, out, SIGTERM, "case.toml", std::chrono::milliseconds(500), log);
}

}  // namespace

TEST(CheckpointSignal, StopWritesACheckpointThatContinuesBitIdentically) {
  const fs::path d = freshTempDir("wingbeat_ckpt_signal");
  writeAll(d / "long.toml", qsCase(1000));
  std::string log;
  ASSERT_EQ(runAndStop(d / "long.toml", d / "out", log), 143) << log;
  EXPECT_NE(log.find("--restart " + (d / "out").string()), std::string::npos) << log;
  ASSERT_EQ(wingbeat::CheckpointReader::verify((d / "out" / "checkpoint.bin").string()), "") << log;
  const auto h = nlohmann::json::parse(wingbeat::CheckpointReader::headerText((d / "out" / "checkpoint.bin").string()));
  const long step = h.at("step").get<long>();
  ASSERT_GT(step, 0);
  EXPECT_NE(log.find("after step " + std::to_string(step) + " "), std::string::npos) << log;

  const int periods = int(step / 2000) + 2;
  writeAll(d / "short.toml", qsCase(periods));
  const auto r = runCli("--threads 1 run " + (d / "short.toml").string() + " --quiet --restart " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto ref = runCli("--threads 1 run " + (d / "short.toml").string() + " --quiet --out " + (d / "ref").string());
  ASSERT_EQ(ref.code, 0) << ref.out;
  EXPECT_TRUE(readAll(d / "out" / "timeseries.csv") == readAll(d / "ref" / "timeseries.csv"));
  const auto js = nlohmann::json::parse(readAll(d / "out" / "summary.json"));
  EXPECT_EQ(js.at("status"), "finished");
  EXPECT_EQ(js.at("periods_done").get<int>(), periods);
  fs::remove_all(d);
}
