// Tests: coupling/ChordLaw.hpp and coupling/StripPlanform.hpp against the tables of BENCHMARK_WING.md.
#include <gtest/gtest.h>
#include "coupling/StripPlanform.hpp"

namespace wc = wingbeat::coupling;

TEST(CouplingQuasiSteadyPlanform, ChordLawMatchesStationTable) {
  const auto e = wc::ChordLaw::eristalis(), b = wc::ChordLaw::honeybee();
  struct Row {
    double eta, ce_mm, cb_mm;
  };
  for (const Row r : {Row{0.0, 2.216, 1.410}, Row{0.25, 3.878, 3.664}, Row{0.5, 4.347, 4.666}, Row{0.55, 4.332, 4.708},
                      Row{0.8, 3.597, 3.879}, Row{0.95, 2.098, 1.940}, Row{1.0, 0.0, 0.0}}) {
    EXPECT_NEAR(e.chord_m(r.eta * 15e-3) * 1e3, r.ce_mm, 0.0015) << r.eta;  // table has 3 decimals
    EXPECT_NEAR(b.chord_m(r.eta * 15e-3) * 1e3, r.cb_mm, 0.0015) << r.eta;
  }
  EXPECT_EQ(e.chord_m(-1e-3), 0.0);
  EXPECT_EQ(e.chord_m(16e-3), 0.0);
}

TEST(CouplingQuasiSteadyPlanform, StripIntegralsMatchPublishedAreaAndRadii) {
  // Midpoint rule on 200 strips; the (1 - eta)^q tip makes it converge like N^-(1+q): ~1e-4 relative.
  struct Case {
    wc::ChordLaw law;
    double cmax_mm, r1, r2;
  };
  for (const Case c : {Case{wc::ChordLaw::eristalis(), 4.347, 0.489, 0.554}, Case{wc::ChordLaw::honeybee(), 4.709, 0.508, 0.566}}) {
    const auto p = wc::StripPlanform::fromChordLaw(c.law, 200);
    EXPECT_NEAR(p.area_m2() * 1e6, 54.0, 0.1);  // S = 54.0 mm^2 (3 significant digits)
    EXPECT_NEAR(p.rHat(1), c.r1, 0.0015);
    EXPECT_NEAR(p.rHat(2), c.r2, 0.0015);
    EXPECT_NEAR(p.maxChord_m() * 1e3, c.cmax_mm, 0.003);
    EXPECT_NEAR(p.strips.front().zLE_m, 0.035e-3, 1e-15);
    EXPECT_NEAR(p.strips.front().width_m * 200, 15e-3, 1e-15);
  }
}
