// Tests: src/case/FlappingCase.hpp: every shipped flapping case reads cleanly (strict reader),
// the resolved case is itself a valid case that resolves to the same text, and bad inputs are
// refused with the key named.
#include <gtest/gtest.h>
#include <filesystem>
#include "src/case/FlappingCase.hpp"

using namespace wingbeat;

namespace {

FlappingCase readText(const std::string& text, const std::string& name = "/tmp/case.toml") {
  auto r = CaseReader::fromString(text, name);
  auto c = FlappingCase::read(r, name);
  r.finish();
  return c;
}

std::string errorOf(const std::string& text) {
  try {
    (void)readText(text);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

const std::string kMinimal = "[case]\nkind = \"flapping\"\nbackend = \"quasi-steady\"\n";

}  // namespace

TEST(FlappingCase, ShippedCasesRead) {
  const std::string src = WINGBEAT_SOURCE_DIR;
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(src + "/cases")) {
    if (e.path().extension() != ".toml") continue;
    auto r = CaseReader::fromFile(e.path().string());
    if (r.string("case.kind", std::nullopt) != "flapping") continue;
    SCOPED_TRACE(e.path().string());
    auto c = FlappingCase::read(r, e.path().string());
    EXPECT_NO_THROW(r.finish());
    EXPECT_GT(c.periods, 0);
    ++n;
  }
  EXPECT_GE(n, 4);  // quickstart, benchmark_active, benchmark_passive, quasi_steady_passive
}

TEST(FlappingCase, DefaultsAreTheBenchmark) {
  const auto c = readText(kMinimal);
  EXPECT_EQ(c.planform, "eristalis");
  EXPECT_DOUBLE_EQ(c.frequency_Hz, 100.0);
  EXPECT_DOUBLE_EQ(c.kh_Nm_rad, 2.352e-6);
  EXPECT_DOUBLE_EQ(c.Jy_kgm2, 1.7e-12);
  EXPECT_DOUBLE_EQ(c.Jyz_kgm2, -3.5e-12);
  EXPECT_DOUBLE_EQ(c.thetaInitial_deg, 54.85);
  EXPECT_EQ(c.phi.type, AngleForm::Sine);
  EXPECT_DOUBLE_EQ(c.phi.amplitude_deg, 55.0);
  // beta = asin(phi(0)/Phi0) with phi(0) = -16.17 deg
  EXPECT_NEAR(c.phi.phase_deg, std::asin(-16.17 / 55.0) * 180 / M_PI, 1e-9);
  EXPECT_EQ(c.averageFirst, 3);
  EXPECT_EQ(c.averageLast, 4);
}

TEST(FlappingCase, ResolvedCaseRoundTrips) {
  const auto c = readText(kMinimal + "mode = \"active\"\n[hinge]\ntype = \"table\"\ntheta_deg = [-90, 0, 90]\n"
                                     "moment = [1e-6, 0, -1e-6]\n[output]\nvtk_phases = [0.25, 0.75]\n");
  const std::string once = c.resolvedToml();
  const auto again = readText(once);
  EXPECT_EQ(again.resolvedToml(), once);
  EXPECT_EQ(again.tableTheta_deg.size(), 3u);
  EXPECT_EQ(again.vtkPhases.size(), 2u);
}

TEST(FlappingCase, SweepTableIsIgnoredByTheRun) {
  EXPECT_NO_THROW(readText(kMinimal + "[sweep]\nset = [\"hinge.k_h=1e-6,2e-6\"]\njobs = 2\n"));
}

TEST(FlappingCase, BadInputsNameTheKey) {
  EXPECT_NE(errorOf(kMinimal + "[hinge]\nk_hh = 1e-6\n").find("hinge.k_hh"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[hinge]\nk_h = -1e-6\n").find("hinge.k_h"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[wing]\nplanform = \"no_such_wing.csv\"\n").find("wing.planform"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[lbm]\nsponge_chords = 3\nmargin_chords = 2\n").find("sponge_chords"),
            std::string::npos);
  EXPECT_NE(errorOf("[case]\nkind = \"flapping\"\n[pitch]\nscheme = \"rk4\"\n").find("rk4"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[kinematics]\nphi_type = \"fourier\"\nphi_cos_deg = [1, 2]\nphi_sin_deg = [1]\n")
                .find("equal length"),
            std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[case]\n").find("syntax"), std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[lbm]\nplate_edge_blend_cells = 4\n").find("lbm.plate_edge_blend_cells"),
            std::string::npos);
  EXPECT_NE(errorOf(kMinimal + "[lbm]\nswept_spread_steps = 0\n").find("lbm.swept_spread_steps"), std::string::npos);
}

TEST(FlappingCase, PlateTreatmentKeysRoundTrip) {
  const auto d = readText(kMinimal);
  EXPECT_EQ(d.plateEdgeBlend_cells, 1.0);  // the documented defaults
  EXPECT_EQ(d.sweptSpreadSteps, 16);
  const auto c = readText(kMinimal + "[lbm]\nplate_edge_blend_cells = 0\nswept_spread_steps = 1\n");
  const auto again = readText(c.resolvedToml());
  EXPECT_EQ(again.plateEdgeBlend_cells, 0.0);
  EXPECT_EQ(again.sweptSpreadSteps, 1);
}
