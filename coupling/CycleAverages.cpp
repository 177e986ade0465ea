// Implements: coupling/CycleAverages.hpp.
#include "coupling/CycleAverages.hpp"
#include "coupling/LoadedCentreOfPressure.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace wingbeat::coupling {

namespace {

/// Rows [i0, i1] of the record that span the averaged periods.
struct Window {
  std::size_t i0, i1;
};

/// The rows from the start of period firstPeriod to the end of lastPeriod (numbered from 1),
/// to half a row spacing; refuses a record that does not cover them.
Window averagingWindow(const std::vector<double>& t, double frequency_Hz, int firstPeriod, int lastPeriod) {
  if (!(frequency_Hz > 0)) throw std::invalid_argument("cycle averages: frequency must be > 0");
  if (firstPeriod < 1 || lastPeriod < firstPeriod)
    throw std::invalid_argument(fmt::format("cycle averages: periods {}..{} (numbered from 1)", firstPeriod, lastPeriod));
  const double period = 1.0 / frequency_Hz;
  const double ta = (firstPeriod - 1) * period, tb = lastPeriod * period;
  if (t.size() < 3) throw std::invalid_argument("cycle averages: fewer than 3 recorded rows");
  const double spacing = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const double tol = 0.5 * spacing;
  std::size_t i0 = t.size(), i1 = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= ta - tol && t[i] <= tb + tol) {
      i0 = std::min(i0, i);
      i1 = std::max(i1, i);
    }
  }
  if (i0 >= t.size() || i1 <= i0 || std::abs(t[i0] - ta) > tol || std::abs(t[i1] - tb) > tol)
    throw std::invalid_argument(fmt::format(
        "cycle averages: the record [{}, {}] s does not cover periods {}..{} = [{}, {}] s", t.front(), t.back(),
        firstPeriod, lastPeriod, ta, tb));
  return {i0, i1};
}

/// Trapezoidal time mean of f(i) over the window.
template <class F>
double meanOf(const std::vector<double>& t, Window w, F&& f) {
  const double span = t[w.i1] - t[w.i0];
  double s = 0;
  for (std::size_t i = w.i0; i < w.i1; ++i) s += 0.5 * (f(i) + f(i + 1)) * (t[i + 1] - t[i]);
  return s / span;
}

/// Phase delta of the first harmonic, v ~ A cos(w t - delta), over the window (trapezoidal).
double firstHarmonicPhase(const std::vector<double>& t, Window win, const std::vector<double>& v,
                          double frequency_Hz) {
  const double w = 2.0 * std::numbers::pi * frequency_Hz;
  std::complex<double> c = 0;
  for (std::size_t i = win.i0; i < win.i1; ++i) {
    const std::complex<double> a = v[i] * std::polar(1.0, -w * t[i]);
    const std::complex<double> b = v[i + 1] * std::polar(1.0, -w * t[i + 1]);
    c += 0.5 * (a + b) * (t[i + 1] - t[i]);
  }
  return -std::arg(c);
}

}  // namespace

CycleAverages cycleAverages(const TimeSeries& ts, double frequency_Hz, int firstPeriod, int lastPeriod) {
  const auto& t = ts.t_s;
  const Window w = averagingWindow(t, frequency_Hz, firstPeriod, lastPeriod);
  const std::size_t i0 = w.i0, i1 = w.i1;
  auto mean = [&](const std::vector<double>& v) { return meanOf(t, w, [&](std::size_t i) { return v[i]; }); };

  CycleAverages r;
  r.firstPeriod = firstPeriod;
  r.lastPeriod = lastPeriod;
  r.tStart_s = t[i0];
  r.tEnd_s = t[i1];
  r.meanLift_N = mean(ts.lift_N);
  r.meanSensorForce_N = mean(ts.sensorForce_N);
  r.thetaMax_rad = *std::max_element(ts.theta_rad.begin() + i0, ts.theta_rad.begin() + i1 + 1);
  r.thetaMin_rad = *std::min_element(ts.theta_rad.begin() + i0, ts.theta_rad.begin() + i1 + 1);
  double lag = firstHarmonicPhase(t, w, ts.theta_rad, frequency_Hz) - firstHarmonicPhase(t, w, ts.phi_rad, frequency_Hz);
  lag = std::remainder(lag, 2.0 * std::numbers::pi);
  if (lag <= -std::numbers::pi) lag += 2.0 * std::numbers::pi;
  r.thetaPhaseLag_rad = lag;
  r.meanPowerAeroZ_W = mean(ts.powerAeroZ_W);
  r.meanPowerAeroY_W = mean(ts.powerAeroY_W);
  r.meanPowerAero_W = r.meanPowerAeroZ_W + r.meanPowerAeroY_W;
  r.meanPowerInertial_W = mean(ts.powerInertial_W);
  r.meanPowerHinge_W = mean(ts.powerHinge_W);
  r.meanDrivePower_W = meanOf(t, w, [&](std::size_t i) { return ts.drivingTorque_Nm[i] * ts.phiDot_rad_s[i]; });
  r.meanYCpHat = mean(ts.yCpHat);
  r.meanZCpHat = mean(ts.zCpHat);
  const auto loaded = loadedCentreOfPressure(ts.t_s, ts.normalForce_N, ts.yCpHat, ts.zCpHat, i0, i1,
                                             kCopMinNormalForce_N);
  r.loadedYCpHat = loaded.yHat;
  r.loadedZCpHat = loaded.zHat;
  r.copLoadedFraction = loaded.loadedFraction;
  return r;
}

}  // namespace wingbeat::coupling
