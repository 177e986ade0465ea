// Implements: the complete check of a case file's text without running it or writing anything:
// the strict reading (every key known, typed, in range) and, for a flapping case, every check
// of the run's set-up (src/run/FlappingRun.hpp checkFlappingCase). `wingbeat sweep` runs it on
// every generated case before it starts any. Throws CaseError. Test: tests/src/test_Refusals.cpp
#pragma once
#include <string>

namespace wingbeat {

/// `text` is a case file that would live at `path` (relative file names resolve from there);
/// ranks > 0: a flapping case is also checked for a run on that many MPI ranks.
void checkCaseText(const std::string& text, const std::string& path, int threads, int ranks = 0);

}  // namespace wingbeat
