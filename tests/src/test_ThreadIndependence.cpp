// Tests: a coupled run does not depend on the host thread count beyond round-off. The
// passive-pitching benchmark wing (cases/quickstart.toml's physics) on a small uniform grid
// (c̄ = 4 cells, 0.8 c̄ margin, lattice tip speed 0.15) is run for one period by the
// `wingbeat` executable with 1 and with 2 threads; theta, the lift and the pitch moment My of
// every recorded step must agree to 1e-5 of the series' largest magnitude. Every cell update is independent of the thread
// partition; what may differ is the order of the double-precision load reduction (about 1e-16
// relative), which the float lattice and the pose then carry on at about float round-off.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const char* kCase = R"(
[case]
kind = "flapping"
name = "threads"
backend = "lbm"
mode = "passive"
periods = 1
average_first_period = 1
average_last_period = 1
[fluid]
density = 1.2
kinematic_viscosity = 1.5e-5
[wing]
planform = "eristalis"
[kinematics]
frequency = 100.0
phi_type = "sine"
phi_amplitude_deg = 55.0
phi_phase_deg = -17.1033
theta_initial_deg = 54.85
[hinge]
type = "linear"
k_h = 2.352e-6
[pitch]
scheme = "heun-frozen"
[lbm]
cells_per_chord = 4
max_lattice_speed = 0.15
margin_chords = 0.8
sponge_chords = 0.4
collision = "cumulant"
precision = "float"
[output]
rows_per_period = 100
plots = false
)";

/// Columns of timeseries.csv by header name.
std::vector<std::vector<double>> readColumns(const fs::path& csv, const std::vector<std::string>& names) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) head.push_back(h);
  std::vector<int> idx;
  for (const auto& n : names) {
    const auto it = std::find_if(head.begin(), head.end(), [&](const std::string& h) { return h == n; });
    idx.push_back(it == head.end() ? -1 : int(it - head.begin()));
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) row.push_back(std::stod(v));
    for (std::size_t k = 0; k < names.size(); ++k)
      if (idx[k] >= 0) out[k].push_back(row.at(idx[k]));
  }
  return out;
}

}  // namespace

TEST(ThreadIndependence, CoupledRunGivesSameLoadsOnOneAndTwoThreads) {
  const fs::path d = fs::temp_directory_path() / ("wingbeat_threads_" + std::to_string(::getpid()));
  fs::create_directories(d);
  { std::ofstream(d / "case.toml") << kCase; }
  const std::vector<std::string> names = {"theta_rad", "F_L_N", "My_Nm"};
  std::vector<std::vector<double>> cols[2];
  for (int t = 1; t <= 2; ++t) {
    const fs::path out = d / ("t" + std::to_string(t));
    const std::string cmd = std::string(WINGBEAT_BINARY) + " --threads " + std::to_string(t) + " run " +
                            (d / "case.toml").string() + " --out " + out.string() + " --quiet > " +
                            (d / "log.txt").string() + " 2>&1";
    const int st = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << cmd;
    cols[t - 1] = readColumns(out / "timeseries.csv", names);
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto& a = cols[0][k];
    const auto& b = cols[1][k];
    ASSERT_FALSE(a.empty()) << "no column " << names[k];
    ASSERT_EQ(a.size(), b.size());
    double scale = 0, diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      scale = std::max(scale, std::abs(a[i]));
      diff = std::max(diff, std::abs(a[i] - b[i]));
    }
    RecordProperty(names[k] + "_max_diff_rel", std::to_string(diff / scale));
    EXPECT_LE(diff, 1e-5 * scale) << names[k] << ": max |1 thread - 2 threads| " << diff << " of " << scale;
  }
  fs::remove_all(d);
}
