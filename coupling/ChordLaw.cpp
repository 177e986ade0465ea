// Implements: coupling/ChordLaw.hpp.
#include "coupling/ChordLaw.hpp"
#include <cmath>

namespace wingbeat::coupling {

double ChordLaw::chord_m(double y_m) const {
  const double eta = y_m / span_m;
  if (!(eta >= 0.0 && eta <= 1.0)) return 0.0;
  return K_m * std::pow(eta + 0.10, p) * std::pow(1.0 - eta, q);
}

ChordLaw ChordLaw::eristalis() { return ChordLaw{0.55, 0.45, 7.8641e-3, 15.0e-3, 0.035e-3}; }
ChordLaw ChordLaw::honeybee() { return ChordLaw{0.90, 0.60, 11.2013e-3, 15.0e-3, 0.035e-3}; }

}  // namespace wingbeat::coupling
