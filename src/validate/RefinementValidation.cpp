// Implements: `wingbeat validate refinement-taylor-green`: the Taylor-Green vortex of
// VALIDATION.md A.1 on a two-level grid (fine patch over the middle half of a periodic coarse
// box, nested in all three axes; kernels/refinement/GridHierarchy.hpp with the default
// rescaled interface, kernels/refinement/LagravaInterface.hpp) against the uniform coarse and
// uniform fine grids at the same physical time (acoustic scaling). Checks: global mass drift
// (the rescaled interface conserves mass to its truncation error: criterion 1e-5 relative
// over half a decay time; Rohde's volumetric interface, run beside it, to round-off);
// viscosity from the decay within 2 % of the set one; refined L2 error no larger than the
// uniform coarse one (no interface artefacts; also on a band of 2 coarse cells around the
// interface) and the cost ratio (cell updates refined / uniform fine). Run at tau_0 = 0.55
// (tau - 1/2 small, the regime of the flapping runs). The L2 criterion holds at the full size
// (64^2); at --quick (32^2) the interface error, which falls faster with resolution than the
// bulk error, still dominates, so the quick version bounds the ratio at 1.6 (as
// tests/validation/test_RefinementTaylorGreen.cpp) and reports the interface band unchecked.
#include "src/validate/RefinementValidation.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include "src/validate/common/RefinementTaylorGreen.hpp"

namespace wingbeat::validate {
namespace {

/// Rohde's volumetric interface on the refined grid, as published (uniform explosion, inner
/// ghosts only stream) and with the linear explosion and collided inner ghosts: its lines, its
/// L2 errors in r.grid and its mass conservation (round-off) as a check.
void addRohdeComparison(Report& r, const RefinedTaylorGreenSetup& s, bool dbl) {
  RefinedTaylorGreenSetup u = s;  // Rohde's volumetric interface, for comparison
  u.grid = RefinedTaylorGreenSetup::Grid::Refined;
  u.interface = kernels::refinement::InterfaceScheme::Rohde;
  const auto rl = runRefinedTaylorGreen(u);  // with our changes (linear, collided inner ghosts)
  u.linearExplosion = false;
  u.collideInnerGhosts = false;
  const auto ru = runRefinedTaylorGreen(u);  // as published
  r.lines.push_back(fmt::format("refined, Rohde 2006 as published (uniform explosion, ghosts only stream): nu={:.6g} "
                                "L2={:.4e} L2(interface band)={:.4e} mass drift={:.2e}",
                                ru.nuMeasured, ru.l2Error, ru.l2ErrorInterface, ru.massDrift));
  r.lines.push_back(fmt::format("refined, Rohde 2006 + linear explosion + collided inner ghosts: nu={:.6g} L2={:.4e} "
                                "mass drift={:.2e}",
                                rl.nuMeasured, rl.l2Error, rl.massDrift));
  r.grid["l2_refined_rohde_as_published"] = ru.l2Error;
  r.grid["l2_refined_rohde_linear"] = rl.l2Error;
  r.addMaximum("mass_drift_rohde", std::max(std::abs(ru.massDrift), std::abs(rl.massDrift)), dbl ? 1e-12 : 1e-5,
               "relative, Rohde's volumetric interface (round-off)");
}

}  // namespace

Report refinementTaylorGreen(const Options& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  r.caseName = "refinement-taylor-green";
  RefinedTaylorGreenSetup s;
  s.collision = kernels::collisionFromName(opt.collision);
  s.precision = precisionFromName(opt.precision);
  s.n = opt.quick ? 32 : 64;
  s.nz = 6;
  s.u0 = 0.02;
  s.tau0 = 0.55;  // tau - 1/2 small, as in the flapping runs (there ~1e-3)
  const char* names[3] = {"uniform coarse", "uniform fine", "refined"};
  RefinedTaylorGreenResult res[3];
  for (int k = 0; k < 3; ++k) {
    s.grid = RefinedTaylorGreenSetup::Grid(k);
    res[k] = runRefinedTaylorGreen(s);
    r.lines.push_back(fmt::format("{:>15}: steps={} nu={:.6g} (set {:.6g}, {:+.2f} %) L2={:.4e} L2(interface band)={:.4e} "
                                  "mass drift={:.2e} cell updates={} bytes={} wall={:.2f} s",
                                  names[k], res[k].coarseSteps, res[k].nuMeasured, res[k].nuSet,
                                  100 * (res[k].nuMeasured / res[k].nuSet - 1), res[k].l2Error, res[k].l2ErrorInterface,
                                  res[k].massDrift, res[k].cellUpdates, res[k].bytes, res[k].wall_s));
  }
  const auto& c = res[0];
  const auto& f = res[1];
  const auto& ref = res[2];
  const bool dbl = s.precision == Precision::Double;
  r.addMaximum("mass_drift", std::abs(ref.massDrift), dbl ? 1e-5 : 1e-4,
               "relative, refined run (rescaled interface: truncation error, not round-off)");
  r.add("nu", ref.nuMeasured, ref.nuSet, 0.02, "refined run, from the composite energy decay");
  // quick (32^2): the interface error still dominates the bulk error (see the header)
  r.addMaximum("l2_refined_over_coarse", ref.l2Error / c.l2Error, opt.quick ? 1.6 : 1.0,
               fmt::format("L2 refined {:.3e}, uniform coarse {:.3e}, uniform fine {:.3e}", ref.l2Error, c.l2Error, f.l2Error));
  if (!opt.quick)
    r.addMaximum("l2_interface_refined_over_coarse", ref.l2ErrorInterface / c.l2ErrorInterface, 1.0,
                 "band of 2 coarse cells around the interface");
  else
    r.lines.push_back(fmt::format("L2 on the band of 2 coarse cells around the interface, refined / uniform coarse = {:.3f} "
                                  "(checked at the full size)", ref.l2ErrorInterface / c.l2ErrorInterface));
  addRohdeComparison(r, s, dbl);
  r.lines.push_back(fmt::format("L2 refined / uniform fine = {:.3f}; refined / uniform coarse = {:.3f}",
                                ref.l2Error / f.l2Error, ref.l2Error / c.l2Error));
  r.lines.push_back(fmt::format("cost: cell updates refined / uniform fine = {:.3f}, memory refined / uniform fine = {:.3f}",
                                double(ref.cellUpdates) / double(f.cellUpdates), double(ref.bytes) / double(f.bytes)));
  const auto extra = r.grid;
  r.grid = {{"coarse", {s.n, s.n, s.nz}},
            {"patch_coarse_cells", {s.n / 2, s.n / 2, s.nz - 4}},
            {"tau_coarse", s.tau0},
            {"u0", s.u0},
            {"collision", opt.collision},
            {"precision", opt.precision},
            {"cost_ratio_refined_over_fine", double(ref.cellUpdates) / double(f.cellUpdates)},
            {"l2_uniform_coarse", c.l2Error},
            {"l2_uniform_fine", f.l2Error},
            {"l2_refined", ref.l2Error}};
  for (auto it = extra.begin(); it != extra.end(); ++it) r.grid[it.key()] = it.value();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace wingbeat::validate
