// Implements: double-exponential (tanh-sinh) quadrature of Takahasi & Mori (1974) on a
// finite interval, with the step halved until two successive estimates agree. It converges
// exponentially even for integrands with algebraic endpoint singularities such as the
// (1 - eta)^q factor of the chord laws (BENCHMARK_WING.md), which defeat Gauss-Legendre.
// Abscissae near the ends are formed from their distance to the end, so f is never
// evaluated at an endpoint itself. Host only. Units: those of the caller.
// Test: tests/geometry/test_ChordLaw.cpp (planform integrals against the table).
#pragma once
#include <cmath>
#include <stdexcept>

namespace wingbeat::geometry {

/// Integral of f over [a, b] to a relative tolerance `relTol` (about 1e-14 is reachable).
template <class F>
double integrateTanhSinh(F&& f, double a, double b, double relTol = 1e-13) {
  if (!(b > a)) return 0.0;
  const double half = 0.5 * (b - a);
  const double pi2 = 1.5707963267948966;
  const double tMax = 3.15;  // weights below ~1e-300 beyond this
  // Sum over the points t = k h for the odd k only (level > 0) or all k (level 0).
  auto partial = [&](double h, bool oddOnly) {
    double s = 0.0;
    const int kMax = int(std::ceil(tMax / h));
    for (int k = -kMax; k <= kMax; ++k) {
      if (oddOnly && (k % 2 == 0)) continue;
      const double t = k * h;
      const double u = pi2 * std::sinh(t);
      const double ch = std::cosh(u);
      const double w = pi2 * std::cosh(t) / (ch * ch);
      // distance of the abscissa to the nearer end, in units of `half`: 1 - |x| = 2/(e^{2|u|}+1)
      const double d = 2.0 / (std::exp(2.0 * std::fabs(u)) + 1.0);
      if (d * half <= 0.0) continue;
      const double x = (u < 0.0) ? a + half * d : b - half * d;
      if (!(x > a && x < b)) continue;
      s += w * f(x);
    }
    return s;
  };
  double h = 0.5;
  double sum = partial(h, false);
  double estimate = half * h * sum;
  for (int level = 1; level < 12; ++level) {
    h *= 0.5;
    sum += partial(h, true);
    const double next = half * h * sum;
    if (std::fabs(next - estimate) <= relTol * std::fabs(next) || next == estimate) return next;
    estimate = next;
  }
  return estimate;
}

}  // namespace wingbeat::geometry
