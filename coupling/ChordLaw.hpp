// Implements: the chord law of the benchmark planforms of BENCHMARK_WING.md,
//   c(y) = K (eta + 0.10)^p (1 - eta)^q,  eta = y/R,
// Eristalis-like (benchmark) p = 0.55, q = 0.45, K = 7.8641 mm; honeybee-like p = 0.90,
// q = 0.60, K = 11.2013 mm; R = 15 mm, straight leading edge at z_LE = h_o = 0.035 mm.
// A small local helper for the quasi-steady model; geometry/ provides the full planforms.
// Units: metres. Test: tests/coupling/test_StripPlanform.cpp
#pragma once

namespace wingbeat::coupling {

struct ChordLaw {
  double p = 0.55;
  double q = 0.45;
  double K_m = 7.8641e-3;
  double span_m = 15.0e-3;            ///< R
  double leadingEdgeZ_m = 0.035e-3;   ///< z_LE

  double chord_m(double y_m) const;   ///< 0 outside [0, R]

  static ChordLaw eristalis();
  static ChordLaw honeybee();
};

}  // namespace wingbeat::coupling
