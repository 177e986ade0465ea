#include "src/case/TaylorGreenCase.hpp"
#include <fmt/format.h>
#include <cmath>

namespace wingbeat {

TaylorGreenCase TaylorGreenCase::read(CaseReader& r) {
  TaylorGreenCase c;
  using R = CaseReader::Range;
  c.density_kgm3 = r.number("fluid.density", 1.2, R{0.0, {}, true});
  c.viscosity_m2s = r.number("fluid.kinematic_viscosity", 1.5e-5, R{0.0, {}, true});
  c.boxLength_m = r.number("domain.box_length", std::nullopt, R{0.0, {}, true});
  c.cells = int(r.integer("domain.cells", std::nullopt, R{8, 1024}));
  c.thicknessCells = int(r.integer("domain.thickness_cells", 4, R{1, 1024}));
  c.amplitude_ms = r.number("flow.amplitude", std::nullopt, R{0.0, {}, true});
  c.collision = readChoice<kernels::CollisionKind>(r, "numerics.collision", kernels::CollisionKind::Cumulant);
  c.precision = readChoice<Precision>(r, "numerics.precision", Precision::Float);
  c.latticeSpeed = r.number("numerics.lattice_speed", 0.05, R{0.0, 0.4, true});
  c.maxLatticeSpeed = r.number("numerics.max_lattice_speed", UnitConverter::defaultMaxLatticeSpeed, R{0.0, 0.5, true});
  c.endTime_s = r.number("run.end_time", std::nullopt, R{0.0, {}, true});
  return c;
}

UnitConverter TaylorGreenCase::units() const {
  return UnitConverter::fromLatticeSpeed(boxLength_m / cells, amplitude_ms, latticeSpeed, boxLength_m, viscosity_m2s,
                                         density_kgm3);
}

TaylorGreenSetup TaylorGreenCase::setup() const {
  const UnitConverter u = units();
  u.check(maxLatticeSpeed);
  TaylorGreenSetup s;
  s.n = cells;
  s.thickness = thicknessCells;
  s.u0 = u.latticeSpeed();
  s.tau = u.tau();
  s.steps = std::max(1.0, std::round(u.timeToLattice(endTime_s)));
  s.collision = collision;
  s.precision = precision;
  return s;
}

int runTaylorGreenCase(const TaylorGreenCase& c) {
  const UnitConverter u = c.units();
  const TaylorGreenSetup s = c.setup();
  fmt::print("Taylor-Green vortex: {}^2 x {} cells, {} collision, {} storage\n{}", c.cells, c.thicknessCells,
             caseName(c.collision), caseName(c.precision), u.report());
  const auto r = runTaylorGreen(s);
  const double nuSI = r.nuMeasured / u.viscosityLattice() * c.viscosity_m2s;
  const double err = (nuSI - c.viscosity_m2s) / c.viscosity_m2s;
  const double pass = std::abs(err) <= 0.01;
  fmt::print("  ran {} steps ({:.4g} s simulated) in {:.2f} s: {:.1f} MLUPS\n", r.steps, r.steps * u.dt_s, r.wall_s,
             r.mlups);
  fmt::print("  viscosity: measured {:.6g} m^2/s, set {:.6g} m^2/s, error {:+.3f} %  [{}]\n", nuSI, c.viscosity_m2s,
             100 * err, pass ? "within 1 %" : "OUTSIDE 1 %");
  fmt::print("  L2 velocity error vs exact solution: {:.3e}; relative mass drift {:.1e}\n", r.l2Error, r.massDrift);
  return pass ? 0 : 1;
}

}  // namespace wingbeat
