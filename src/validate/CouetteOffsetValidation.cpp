// Implements: `wingbeat validate couette-offset` (VALIDATION.md A.2): plates at arbitrary
// fractions of a cell with interpolated bounce-back. Checks: second-order convergence of
// the Poiseuille L2 error (H = 8..64 at a fixed wall offset, tau fixed, u ~ 1/H), the error
// independent of the offset q within a small factor, the Couette profile exact, and the
// momentum-exchange wall force balancing the body force.
// With BGK the Couette profile is exact to round-off; with the cumulant operator the
// post-collision populations carry O(u^2 grad u) terms that the linear interpolation does not
// reproduce exactly, an O(Ma^2) error (relative 1e-5 at Ma = 0.087), hence the 1e-4 bound.
#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include "src/validate/common/OffsetChannel.hpp"
#include "src/validate/Cases.hpp"

namespace wingbeat::validate {

namespace {

/// Poiseuille convergence at a fixed odd offset (both walls off the nodes, different q each
/// side): observed order and the wall force against the body force.
void addConvergence(Report& r, const OffsetChannelSetup& base, const std::vector<double>& hs) {
  std::vector<double> err;
  double forceRatio = 0;
  for (double h : hs) {
    auto s = base;
    s.height = h;
    s.qa = 0.3;
    s.uMax = 0.05 * 8.0 / h;
    const auto res = runOffsetChannel(s);
    err.push_back(res.l2Error);
    forceRatio = res.wallForceRatio;
    r.lines.push_back(fmt::format("Poiseuille H={:5.1f} (plate a at node+0.30, plate b at node+{:.2f}) steps={:7d} L2 error={:.4e} wall force / body force={:.8f}",
                                  h, std::fmod(1.3 + h, 1.0), res.steps, res.l2Error, res.wallForceRatio));
  }
  for (std::size_t i = 1; i < err.size(); ++i)
    r.lines.push_back(fmt::format("observed order H={:.1f}->{:.1f}: {:.3f}", hs[i - 1], hs[i],
                                  std::log(err[i - 1] / err[i]) / std::log(hs[i] / hs[i - 1])));
  const std::size_t m = err.size() - 1;
  r.add("order", std::log(err[m - 1] / err[m]) / std::log(hs[m] / hs[m - 1]), 2.0, 0.15, "Poiseuille, offset walls");
  r.add("wall_force_balance", forceRatio, 1.0, 1e-6, "sum F_x(plates) / (F cells)");
}

/// Spread of the Poiseuille L2 error over the offset q_a at H ~ 16.
void addOffsetSweep(Report& r, const OffsetChannelSetup& base) {
  double emin = 1e30, emax = 0;
  for (double qa : {0.05, 0.25, 0.5, 0.75, 0.95}) {
    auto s = base;
    s.height = 16.0 + 0.37;
    s.qa = qa;
    s.uMax = 0.025;
    const auto res = runOffsetChannel(s);
    emin = std::min(emin, res.l2Error);
    emax = std::max(emax, res.l2Error);
    r.lines.push_back(fmt::format("q sweep: plate a at node+{:.2f}, H=16.37: L2 error={:.4e}", qa, res.l2Error));
  }
  r.addMaximum("q_spread", emax / emin, 10.0, "max/min L2 error over q_a in [0.05, 0.95]");
}

/// Couette flow between offset walls: the linear profile and the shear on plate a.
void addCouette(Report& r, const OffsetChannelSetup& base) {
  auto s = base;
  s.couette = true;
  s.height = 12.6;
  s.qa = 0.2;
  s.uMax = 0.05;
  const auto res = runOffsetChannel(s);
  const double nu = (s.tau - 0.5) / 3.0;
  // plate a is sheared from both sides: the channel (height H) and the periodic complement
  const double shear = nu * s.uMax * (1.0 / s.height + 1.0 / res.complementHeight);
  r.lines.push_back(fmt::format("Couette H=12.6: L2 error={:.3e}, shear force on plate a {:.6e} (exact {:.6e})",
                                res.l2Error, res.couetteForce, shear));
  r.addMaximum("couette_l2_error", res.l2Error, 1e-4, "linear profile, offset walls, Ma=0.087");
  r.add("couette_wall_shear", res.couetteForce, shear, 1e-4, "rho nu U (1/H + 1/H_out) per cell area");
}

}  // namespace

Report couetteOffset(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "couette-offset";
  OffsetChannelSetup base;
  base.collision = kernels::collisionFromName(opt.collision);
  base.precision = precisionFromName(opt.precision);
  base.tolerance = base.precision == Precision::Double ? 1e-11 : 1e-6;
  std::vector<double> hs = opt.quick ? std::vector<double>{8.4, 16.4, 32.4} : std::vector<double>{8.4, 16.4, 32.4, 64.4};
  addConvergence(r, base, hs);
  addOffsetSweep(r, base);
  addCouette(r, base);
  r.grid = {{"h", hs}, {"collision", opt.collision}, {"precision", opt.precision}};
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
