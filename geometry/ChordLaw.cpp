// Implements: see ChordLaw.hpp.
#include "geometry/ChordLaw.hpp"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include "geometry/Quadrature.hpp"

namespace wingbeat::geometry {

ChordLaw ChordLaw::named(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  ChordLaw law;
  law.name = n;
  if (n == "eristalis") {
    law.p = 0.55;
    law.q = 0.45;
    law.K_m = 7.8641e-3;
  } else if (n == "honeybee") {
    law.p = 0.90;
    law.q = 0.60;
    law.K_m = 11.2013e-3;
  } else {
    throw std::invalid_argument("unknown planform '" + name + "' (known: eristalis, honeybee)");
  }
  return law;
}

double ChordLaw::chord(double y_m) const {
  const double eta = y_m / span_m;
  if (eta < 0.0 || eta >= 1.0) return 0.0;
  return K_m * std::pow(eta + offset, p) * std::pow(1.0 - eta, q);
}

double ChordLaw::chordMoment(int k) const {
  const double R = span_m;
  // ∫_0^R c y^k dy = R^{k+1} ∫_0^1 c(eta R) eta^k d eta
  const double I = integrateTanhSinh([&](double eta) { return chord(eta * R) * std::pow(eta, k); }, 0.0, 1.0);
  return std::pow(R, k + 1) * I;
}

AreaMoments ChordLaw::moments() const {
  const double R = span_m, z0 = zLeadingEdge_m;
  auto integ = [&](auto f) { return R * integrateTanhSinh([&](double eta) { return f(eta * R); }, 0.0, 1.0); };
  AreaMoments m;
  m.S_m2 = integ([&](double y) { return chord(y); });
  m.Sy_m3 = integ([&](double y) { return chord(y) * y; });
  m.Syy_m4 = integ([&](double y) { return chord(y) * y * y; });
  // inner integrals over z in [z0, z0 + c]
  m.Sz_m3 = integ([&](double y) { const double z1 = z0 + chord(y); return 0.5 * (z1 * z1 - z0 * z0); });
  m.Szz_m4 = integ([&](double y) { const double z1 = z0 + chord(y); return (z1 * z1 * z1 - z0 * z0 * z0) / 3; });
  m.Syz_m4 = integ([&](double y) { const double z1 = z0 + chord(y); return y * 0.5 * (z1 * z1 - z0 * z0); });
  return m;
}

std::vector<double> ChordLaw::stations(int n) const {
  std::vector<double> y(n + 1);
  const double pi = 3.14159265358979323846;
  for (int j = 0; j <= n; ++j) y[j] = span_m * 0.5 * (1.0 - std::cos(pi * j / n));
  y[0] = 0.0;
  y[n] = span_m;
  return y;
}

}  // namespace wingbeat::geometry
