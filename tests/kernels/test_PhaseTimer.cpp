// Tests: kernels/lattice/PhaseTimer.hpp — time is charged exclusively to the innermost open phase
// (the phases never add up to more than the timed wall time, which an inclusive timer with a
// nested phase would), a phase gets at least the time spent in it, nothing is charged while
// timing is off, and the JSON report carries every phase, "other" and "total_s".
#include <gtest/gtest.h>
#include <chrono>
#include <thread>
#include "kernels/lattice/PhaseTimer.hpp"
#include "src/flow/PhaseTiming.hpp"

using namespace wingbeat::kernels;
using namespace wingbeat::flow;

namespace {
void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }
}  // namespace

TEST(PhaseTimer, NestedPhasesAreChargedExclusively) {
  auto& t = phaseTimer();
  t.start();
  {
    PhaseScope outer(Phase::Bulk);
    sleepMs(30);
    {
      PhaseScope inner(Phase::Faces);
      sleepMs(20);
    }
    sleepMs(10);
  }
  sleepMs(5);  // outside every phase: "other"
  t.stop();
  EXPECT_GE(t.seconds(Phase::Bulk), 0.040);
  EXPECT_GE(t.seconds(Phase::Faces), 0.020);
  EXPECT_LE(t.phases_s(), t.total_s() + 1e-12);
  EXPECT_GE(t.other_s(), 0.005 - 1e-4);
  EXPECT_EQ(t.seconds(Phase::Sponge), 0.0);
}

TEST(PhaseTimer, OffChargesNothingAndJsonHasEveryPhase) {
  auto& t = phaseTimer();
  t.start();
  t.stop();
  {
    PhaseScope s(Phase::Explode);  // timing off: not charged
    sleepMs(5);
  }
  EXPECT_EQ(t.seconds(Phase::Explode), 0.0);
  startPhaseTiming();
  {
    PhaseScope s(Phase::Links);
    sleepMs(5);
  }
  const auto j = phaseTimingJson();
  for (int p = 0; p < kPhaseCount; ++p) EXPECT_TRUE(j.contains(phaseKey(Phase(p)))) << phaseKey(Phase(p));
  EXPECT_TRUE(j.contains("other"));
  EXPECT_GE(j["links"].get<double>(), 0.005);
  EXPECT_GE(j["total_s"].get<double>(), j["links"].get<double>());
  EXPECT_NE(phaseTimingLine().find("links"), std::string::npos);
}
