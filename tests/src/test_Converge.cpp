// Tests: src/cli/Converge (`wingbeat converge`) — (a) with a fake runner whose summary.json holds
// manufactured ladders f = f0 + C h^2 (h = 1/cells_per_chord) and g = g0 + D Ma^2 (h = Ma for a
// max_lattice_speed ladder), convergence.csv/json must give the order 2 and the limits f0, g0,
// one group per value of a second swept key, Fs 1.25; (b) the measure is inferred for the
// known ladder keys and refused (exit-2 error) for an unknown key without --measure, and a
// one-value ladder or a non-positive value is refused before anything runs; (c) end to end:
// `wingbeat converge` on two coarse grids (3 and 4 cells per chord) of a tiny passive LBM case
// (one period, 20 deg amplitude, small box): the mean-lift row has two members, the formal order 2, Fs = 3, and
// its extrapolated value and GCI equal Richardson's formula applied to the two runs' own
// summary.json values; the key plots are written when Python with matplotlib is available.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>
#include <sys/wait.h>
#include <unistd.h>
#include "tests/ScratchFiles.hpp"
#include "src/cli/Converge.hpp"
#include "src/cli/PlotCommand.hpp"

namespace fs = std::filesystem;
using namespace wingbeat::cli;

using wingbeat::test_support::freshDir;
using wingbeat::test_support::slurp;

namespace {

const char* kBase = "[case]\nkind = \"flapping\"\nname = \"tiny\"\n[lbm]\ncells_per_chord = 8\nmax_lattice_speed = 0.1\n"
                    "[hinge]\nk_h = 2.352e-6\n";

/// summary.json from manufactured functions of the case's cells_per_chord n, lattice speed u, k_h.
int fakeRun(const fs::path& caseToml, const fs::path& runDir) {
  const toml::table t = toml::parse_file(caseToml.string());
  const double n = t.at_path("lbm.cells_per_chord").value<double>().value_or(NAN);
  const double u = t.at_path("lbm.max_lattice_speed").value<double>().value_or(NAN);
  const double kh = t.at_path("hinge.k_h").value<double>().value_or(NAN);
  nlohmann::json j;
  j["status"] = "finished";
  j["mean_lift_uN"] = 570.0 * kh / 2e-6 - 2500.0 / (n * n) - 300.0 * u * u;
  j["theta_max_deg"] = 60.0 + 100.0 / (n * n);
  j["wall_s"] = 1.0;  // not a cycle quantity: not estimated
  std::ofstream(runDir / "summary.json") << j.dump();
  return 0;
}

}  // namespace

TEST(Converge, ManufacturedGridLadderInGroups) {
  const fs::path d = freshDir("wingbeat_converge_fake");
  std::ofstream(d / "base.toml") << kBase;
  ConvergeOptions o;
  o.casePath = (d / "base.toml").string();
  o.set = {"lbm.cells_per_chord=8,12,16", "hinge.k_h=2e-6,4e-6"};
  o.outDir = (d / "out").string();
  std::ostringstream log;
  const auto r = runConvergence(o, fakeRun, log);
  EXPECT_EQ(r.measure, "inverse");
  ASSERT_EQ(r.groups.size(), 2u);
  for (const auto& g : r.groups) {
    const double kh = std::stod(g.settings.at(0).second);
    ASSERT_EQ(g.quantities.size(), 2u);  // mean_lift_uN, theta_max_deg; wall_s left out
    for (const auto& [name, e] : g.quantities) {
      EXPECT_NEAR(e.observedOrder, 2.0, 1e-8) << name;
      EXPECT_DOUBLE_EQ(e.safetyFactor, 1.25);
      const double limit = name == "mean_lift_uN" ? 570.0 * kh / 2e-6 - 300.0 * 0.01 : 60.0;
      EXPECT_NEAR(e.extrapolated, limit, 1e-8) << name;
    }
  }
  const auto j = nlohmann::json::parse(slurp(d / "out" / "convergence.json"));
  EXPECT_EQ(j["ladder_key"], "lbm.cells_per_chord");
  EXPECT_EQ(j["groups"].size(), 2u);
  EXPECT_NEAR(j["groups"][0]["quantities"]["theta_max_deg"]["extrapolated"].get<double>(), 60.0, 1e-8);
  const std::string csv = slurp(d / "out" / "convergence.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "hinge.k_h,quantity,ladder_key,members,h,values,observed_order,order_used,safety_factor,extrapolated,"
            "gci_fine_pct,gci_coarse_pct,asymptotic_ratio,monotone,notes");
  fs::remove_all(d);
}

TEST(Converge, MachLadderIsLinearInMachSquared) {
  const fs::path d = freshDir("wingbeat_converge_mach");
  std::ofstream(d / "base.toml") << kBase;
  ConvergeOptions o;
  o.casePath = (d / "base.toml").string();
  o.set = {"lbm.max_lattice_speed=0.1,0.05,0.035"};
  o.outDir = (d / "out").string();
  std::ostringstream log;
  const auto r = runConvergence(o, fakeRun, log);
  EXPECT_EQ(r.measure, "direct");
  ASSERT_EQ(r.groups.size(), 1u);
  const auto& e = r.groups[0].quantities.at(0).second;
  EXPECT_NEAR(e.observedOrder, 2.0, 1e-8);
  EXPECT_NEAR(e.extrapolated, 570.0 * 2.352e-6 / 2e-6 - 2500.0 / 64, 1e-8);  // the base case's k_h
  fs::remove_all(d);
}

TEST(Converge, BadLaddersAreRefusedBeforeRunning) {
  const fs::path d = freshDir("wingbeat_converge_bad");
  std::ofstream(d / "base.toml") << kBase;
  int calls = 0;
  const CaseRunner counting = [&](const fs::path& c, const fs::path& r) { return ++calls, fakeRun(c, r); };
  std::ostringstream log;
  ConvergeOptions o;
  o.casePath = (d / "base.toml").string();
  o.outDir = (d / "out").string();
  o.set = {"hinge.k_h=1e-6,2e-6"};  // no measure can be inferred
  EXPECT_THROW(runConvergence(o, counting, log), std::invalid_argument);
  o.measure = "direct";
  EXPECT_NO_THROW(runConvergence(o, counting, log));
  o.measure = "auto";
  o.set = {"lbm.cells_per_chord=8"};
  EXPECT_THROW(runConvergence(o, counting, log), std::invalid_argument);
  o.set = {"lbm.cells_per_chord=8,0"};
  EXPECT_THROW(runConvergence(o, counting, log), std::invalid_argument);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(inferMeasure("lbm.cells_per_chord"), "inverse");
  EXPECT_EQ(inferMeasure("lbm.max_lattice_speed"), "direct");
  EXPECT_EQ(inferMeasure("lbm.margin_chords"), "");
  fs::remove_all(d);
}

TEST(Converge, CommandOnTwoCoarseGridsOfATinyLbmCase) {
  const fs::path d = freshDir("wingbeat_converge_cli");
  std::ofstream(d / "tiny.toml")
      << "[case]\nkind = \"flapping\"\nname = \"tiny\"\nbackend = \"lbm\"\nmode = \"passive\"\nperiods = 1\n"
         "average_first_period = 1\naverage_last_period = 1\n[wing]\nplanform = \"eristalis\"\n"
         "[kinematics]\nfrequency = 100.0\nphi_amplitude_deg = 20.0\nphi_phase_deg = -17.1033\n"
         "theta_initial_deg = 54.85\n[lbm]\ncells_per_chord = 4\nmargin_chords = 1.0\nsponge_chords = 0.3\n"
         "[output]\nrows_per_period = 100\nplots = false\n";
  const std::string cmd = std::string("OMP_NUM_THREADS=1 ") + WINGBEAT_BINARY + " converge " + (d / "tiny.toml").string() +
                          " --set lbm.cells_per_chord=3,4 --out " + (d / "c").string() + " > " +
                          (d / "log").string() + " 2>&1";
  const int st = std::system(cmd.c_str());
  const bool plots = plottingAvailable();
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << slurp(d / "log");
  const auto j = nlohmann::json::parse(slurp(d / "c" / "convergence.json"));
  const auto& q = j["groups"][0]["quantities"]["mean_lift_uN"];
  ASSERT_EQ(q["values"].size(), 2u);
  EXPECT_DOUBLE_EQ(q["order_used"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(q["safety_factor"].get<double>(), 3.0);
  // Richardson and GCI from the runs' own summaries (cells 4 is the finer, r = 4/3)
  const auto lift = [&](const char* dir) {
    return nlohmann::json::parse(slurp(d / "c" / dir / "summary.json"))["mean_lift_uN"].get<double>();
  };
  const double f1 = lift("cells_per_chord=4"), f2 = lift("cells_per_chord=3"), r2 = 16.0 / 9.0;
  EXPECT_NEAR(q["extrapolated"].get<double>(), (r2 * f1 - f2) / (r2 - 1), 1e-9 * std::abs(f1) + 1e-9);
  EXPECT_NEAR(q["gci_fine"].get<double>(), 3.0 * std::abs((f1 - f2) / f1) / (r2 - 1), 1e-12);
  EXPECT_NE(slurp(d / "c" / "convergence.csv").find("\nmean_lift_uN,lbm.cells_per_chord,2,"), std::string::npos);
  if (plots) {
    EXPECT_TRUE(fs::exists(d / "c" / "plots" / "convergence_mean_lift_uN.png")) << slurp(d / "log");
  }
  fs::remove_all(d);
}
