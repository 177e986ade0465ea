// Implements: src/run/CaseCheck.hpp.
#include "src/run/CaseCheck.hpp"
#include "src/case/CaseReader.hpp"
#include "src/case/TaylorGreenCase.hpp"
#include "src/run/FlappingRun.hpp"

namespace wingbeat {

void checkCaseText(const std::string& text, const std::string& path, int threads, int ranks) {
  auto reader = CaseReader::fromString(text, path);
  const std::string kind = reader.string("case.kind", std::nullopt, {"flapping", "taylor-green"});
  if (kind == "flapping") {
    const auto c = FlappingCase::read(reader, path);
    reader.finish();
    checkFlappingCase(c, threads, ranks);
    return;
  }
  const auto c = TaylorGreenCase::read(reader);
  reader.finish();
  try {
    (void)c.setup();
  } catch (const std::invalid_argument& e) {
    throw CaseError(path + ": " + e.what());
  }
}

}  // namespace wingbeat
