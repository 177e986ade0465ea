// Implements: the run-level face of kernels/lattice/PhaseTimer.hpp: start timing with the Kokkos fence,
// and report the phases as JSON (seconds per phase, "other", "total_s", each phase's share)
// and as one breakdown line "timing: bulk 41% (12.3 s), faces 3% ...".
// Units: seconds. Test: tests/kernels/test_PhaseTimer.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat::flow {

/// Starts the process-wide phase timer with a Kokkos fence at every phase boundary.
inline void startPhaseTiming() {
  kernels::phaseTimer().start(+[] { Kokkos::fence(); });
}
/// Stops the timer and freezes its total (what the JSON and the line report afterwards).
inline void stopPhaseTiming() { kernels::phaseTimer().stop(); }

/// The phases so far (the timer keeps running if on): {"total_s", "other", phase: seconds...,
/// "share": {phase: fraction of total_s}}.
nlohmann::json phaseTimingJson();

/// One line: "timing (total 12.3 s): bulk 41.0 %, faces 3.2 %, ..., other 1.0 %".
std::string phaseTimingLine();

}  // namespace wingbeat::flow
