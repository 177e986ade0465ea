// Implements: the registry of `wingbeat validate NAME` cases (VALIDATION.md), each
// returning a Report with measured vs reference values and pass/fail.
#pragma once
#include <string>
#include <vector>
#include "src/validate/Report.hpp"

namespace wingbeat::validate {

struct Options {
  std::string collision = "cumulant";
  std::string precision = "double";
  bool quick = false;  ///< the smaller version that the test suite runs
  bool refined = false;  ///< sphere-drag: the sphere inside a refined patch
  std::vector<int> resolutions;  ///< revolving-wing-box: cells per mean chord (empty: the case's own)
};

std::vector<std::string> caseNames();
/// Throws std::invalid_argument for an unknown name.
Report run(const std::string& name, const Options& opt);

Report taylorGreen(const Options& opt);
Report poiseuille(const Options& opt);
Report couetteOffset(const Options& opt);
Report sphereDrag(const Options& opt);
Report rotatingSphere(const Options& opt);
Report revolvingWing(const Options& opt);
/// The revolving wing at 45 deg in its box and in a box twice as large with a sponge, at
/// several resolutions: confinement against resolution (src/validate/RevolvingWingValidation.cpp).
Report revolvingWingBox(const Options& opt);
Report cylindricalCouette(const Options& opt);
Report oscillatingSphere(const Options& opt);
Report schaeferTurek3d(const Options& opt);
Report wbdEllipse(const Options& opt);
Report plateCrossing(const Options& opt);
/// Free pitch oscillation in still air (src/validate/PitchDecayValidation.cpp).
Report pitchDecay(const Options& opt);

}  // namespace wingbeat::validate
