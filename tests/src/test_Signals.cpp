// Tests: src/run/StopSignal.hpp end to end — a long quasi-steady run stopped with SIGTERM or
// SIGINT after its first published period exits 143 / 130, says where it stopped, and leaves
// summary.json with status "interrupted" and a timeseries.csv holding every row up to the stop
// (t of the last row > one period), and no lock file.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include "tests/src/CliRun.hpp"
#include "tests/src/SignalRun.hpp"

namespace fs = std::filesystem;
using namespace wingbeat::testing;

namespace {

/// Starts `wingbeat run`, waits for a published summary.json, sends `sig`; returns the exit code.
int runAndStop(const fs::path& caseFile, const fs::path& out, int sig, std::string& log) {
  return runAndSignal(caseFile, out, sig, "summary.json", std::chrono::milliseconds(0), log);
}

}  // namespace

TEST(Signals, StopWritesPartialOutputsAndExitCode) {
  const fs::path d = freshTempDir("wingbeat_signals");
  // 1000 periods of 2000 steps: far longer than the test waits
  writeAll(d / "long.toml", "[case]\nkind = \"flapping\"\nbackend = \"quasi-steady\"\nperiods = 1000\n"
                            "[quasi_steady]\nsteps_per_period = 2000\nstrips = 50\n[output]\nplots = false\n"
                            "rows_per_period = 20\n");
  for (const auto& [sig, code] : {std::pair{SIGTERM, 143}, std::pair{SIGINT, 130}}) {
    const fs::path out = d / ("out" + std::to_string(sig));
    std::string log;
    EXPECT_EQ(runAndStop(d / "long.toml", out, sig, log), code) << log;
    EXPECT_NE(log.find("stopped by signal"), std::string::npos) << log;
    std::ifstream in(out / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("status"), "interrupted");
    EXPECT_GE(j.at("periods_done").get<int>(), 1);
    EXPECT_EQ(j.at("per_period").size(), j.at("periods_done").get<std::size_t>());
    std::ifstream csv(out / "timeseries.csv");
    std::string line, last;
    int rows = -1;
    while (std::getline(csv, line)) ++rows, last = line;
    EXPECT_GE(rows, 20) << "rows of the first period";
    EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), j.at("t_end_s").get<double>(), 0.01 / 100);
    EXPECT_FALSE(fs::exists(out / ".wingbeat.lock"));
  }
  fs::remove_all(d);
}
