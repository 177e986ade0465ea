// Implements: src/flow/PhaseTiming.hpp.
#include "src/flow/PhaseTiming.hpp"
#include <fmt/format.h>

namespace wingbeat::flow {

using kernels::kPhaseCount;
using kernels::Phase;
using kernels::phaseKey;
using kernels::phaseTimer;

nlohmann::json phaseTimingJson() {
  const auto& t = phaseTimer();
  const double total = t.total_s();
  nlohmann::json j, share;
  j["total_s"] = total;
  for (int p = 0; p < kPhaseCount; ++p) {
    j[phaseKey(Phase(p))] = t.seconds(Phase(p));
    share[phaseKey(Phase(p))] = total > 0 ? t.seconds(Phase(p)) / total : 0.0;
  }
  j["other"] = t.other_s();
  share["other"] = total > 0 ? t.other_s() / total : 0.0;
  j["share"] = share;
  return j;
}

std::string phaseTimingLine() {
  const auto& t = phaseTimer();
  const double total = t.total_s();
  const auto pct = [&](double s) { return total > 0 ? 100.0 * s / total : 0.0; };
  std::string out = fmt::format("timing ({:.3g} s):", total);
  for (int p = 0; p < kPhaseCount; ++p)
    out += fmt::format(" {} {:.1f} %,", phaseKey(Phase(p)), pct(t.seconds(Phase(p))));
  out += fmt::format(" other {:.1f} %", pct(t.other_s()));
  return out;
}

}  // namespace wingbeat::flow
