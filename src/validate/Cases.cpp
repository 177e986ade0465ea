// Implements: src/validate/Cases.hpp, one table of the validation cases.
#include "src/validate/Cases.hpp"
#include <stdexcept>
#include <utility>
#include "src/validate/RefinementValidation.hpp"

namespace wingbeat::validate {
namespace {

using CaseFn = Report (*)(const Options&);
const std::vector<std::pair<std::string, CaseFn>>& table() {
  static const std::vector<std::pair<std::string, CaseFn>> t{
      {"taylor-green", taylorGreen},
      {"poiseuille", poiseuille},
      {"couette-offset", couetteOffset},
      {"sphere-drag", sphereDrag},
      {"rotating-sphere", rotatingSphere},
      {"revolving-wing", revolvingWing},
      {"revolving-wing-box", revolvingWingBox},
      {"refinement-taylor-green", refinementTaylorGreen},
      {"cylindrical-couette", cylindricalCouette},
      {"oscillating-sphere", oscillatingSphere},
      {"schaefer-turek-3d", schaeferTurek3d},
      {"wbd-ellipse", wbdEllipse},
      {"plate-crossing", plateCrossing},
      {"pitch-decay", pitchDecay},
  };
  return t;
}

}  // namespace

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  for (const auto& [name, fn] : table()) names.push_back(name);
  return names;
}

Report run(const std::string& name, const Options& opt) {
  for (const auto& [n, fn] : table())
    if (n == name) return fn(opt);
  std::string known;
  for (const auto& n : caseNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown validation case '" + name + "' (known: " + known + ")");
}

}  // namespace wingbeat::validate
