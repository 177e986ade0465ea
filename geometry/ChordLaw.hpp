// Implements: the chord-law planforms of BENCHMARK_WING.md,
//   c(y) = K (eta + a)^p (1 - eta)^q,  eta = y/R,  a = 0.10,
// with a straight leading edge z_LE = h_o = 0.035 mm and trailing edge z_LE + c(y), and
// their exact area moments by tanh-sinh quadrature (the (1 - eta)^q factor has an unbounded
// derivative at the tip). The maximum chord is analytic: d ln c/d eta = 0 at
//   eta* = (p - a q)/(p + q).
// Named laws: "eristalis" (p 0.55, q 0.45, K 7.8641 mm), "honeybee" (p 0.90, q 0.60,
// K 11.2013 mm), both R = 15 mm. Units: metres (host). Test: tests/geometry/test_ChordLaw.cpp
#pragma once
#include <string>
#include <vector>
#include "geometry/AreaMoments.hpp"

namespace wingbeat::geometry {

struct ChordLaw {
  std::string name;
  double p = 0.55, q = 0.45;
  double K_m = 7.8641e-3;
  double offset = 0.10;     ///< a in (eta + a)^p
  double span_m = 15.0e-3;  ///< R
  double zLeadingEdge_m = 0.035e-3;

  /// "eristalis" or "honeybee" (case-insensitive); throws std::invalid_argument otherwise.
  static ChordLaw named(const std::string& name);
  static std::vector<std::string> names() { return {"eristalis", "honeybee"}; }

  /// c(y) for y in [0, R]; 0 outside.
  double chord(double y_m) const;
  double etaOfMaxChord() const { return (p - offset * q) / (p + q); }
  double maxChord_m() const { return chord(etaOfMaxChord() * span_m); }
  /// ∫_0^R c(y) y^k dy by quadrature.
  double chordMoment(int k) const;
  /// Area moments of the region z_LE <= z <= z_LE + c(y), 0 <= y <= R (quadrature).
  AreaMoments moments() const;
  /// Stations y_j (cosine spacing, clustered at root and tip), j = 0..n, y_0 = 0, y_n = R.
  std::vector<double> stations(int n) const;
};

}  // namespace wingbeat::geometry
