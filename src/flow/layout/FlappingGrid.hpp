// Implements: the uniform lattice around a flapping wing (one level; src/flow/layout/FlappingHierarchy.hpp
// is the nested alternative): spacing dx = c̄ / cellsPerChord, time step from the
// peak tip speed Phi0 2 pi f R at the chosen lattice speed, box reaching `marginChords` mean
// chords beyond the swept disc radially and above O, and the chord plus the margin below O
// (Z points down), its rows along x rounded up to kernels::kAlignedRowCells (aligned SIMD
// rows; the wing stays centred); dt divides the period. Far field: every face holds the
// equilibrium at rest (rho = 1, u = 0; FaceKind::VelocityInlet with zero velocity) behind an
// absorbing layer (kernels/boundary/Sponge.hpp) `spongeChords` mean chords thick. A zero-gradient outflow
// face is not used: the hovering wing draws air in through every face, and zero-gradient
// extrapolation of inflowing populations is unstable (it diverged within 0.22 T at c̄ = 5 cells).
// Units: SI in, lattice scales out.
// Test: tests/validation/test_FlappingLbm.cpp
#pragma once
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <fmt/format.h>
#include "geometry/LatticeFrame.hpp"
#include "geometry/Planform.hpp"
#include "kernels/lattice/Box.hpp"
#include "kernels/boundary/Sponge.hpp"
#include "src/flow/UnitConverter.hpp"

namespace wingbeat {

struct FlappingGridOptions {
  int cellsPerChord = 8;
  double maxLatticeSpeed = 0.1;  ///< lattice speed of the peak tip speed
  double marginChords = 2.5;
  double spongeChords = 1.0;     ///< absorbing-layer thickness (inside the margin)
  double spongeStrength = 0.1;   ///< sigma_max of the absorbing layer
};

struct FlappingGrid {
  geometry::LatticeFrame frame;
  kernels::FaceSet faces;
  Eigen::Vector3d rotationPoint_m;
  UnitConverter units;
  kernels::SpongeSpec sponge;
};

/// Units of the (finest) lattice: dx = c̄ / cellsPerChord, dt from the peak tip speed
/// Phi0 2 pi f R at the chosen lattice speed, rounded down so that the steps per period are a
/// whole multiple of `stepMultiple` (the lattice speed only drops).
inline UnitConverter flappingUnits(const geometry::Planform& planform, double frequency_Hz, double phiAmplitude_rad,
                                   double nu_m2s, double rho_kgm3, const FlappingGridOptions& o, int stepMultiple = 1) {
  const auto p = planform.properties();
  const double dx = p.meanChord_m / o.cellsPerChord;
  const double tipSpeed = phiAmplitude_rad * 2 * 3.14159265358979323846 * frequency_Hz * p.span_m;
  auto u = UnitConverter::fromLatticeSpeed(dx, tipSpeed, o.maxLatticeSpeed, p.meanChord_m, nu_m2s, rho_kgm3);
  const double period = 1.0 / frequency_Hz, m = stepMultiple;
  u.dt_s = period / (m * std::ceil(period / (m * u.dt_s) - 1e-9));
  u.check(o.maxLatticeSpeed + 1e-12);
  return u;
}

inline FlappingGrid makeFlappingGrid(const geometry::Planform& planform, double frequency_Hz, double phiAmplitude_rad,
                                     double nu_m2s, double rho_kgm3, const FlappingGridOptions& o) {
  const auto p = planform.properties();
  FlappingGrid g;
  g.units = flappingUnits(planform, frequency_Hz, phiAmplitude_rad, nu_m2s, rho_kgm3, o);  // whole steps per period
  const double dx = g.units.dx_m;
  const double m = o.marginChords * p.meanChord_m;
  const int nxy = int(std::ceil(2 * (p.span_m + m) / dx));
  const int nz = int(std::ceil((2 * m + p.maxChord_m) / dx));
  g.frame.dx_m = dx;
  g.frame.dt_s = g.units.dt_s;
  const int row = kernels::kAlignedRowCells, nx = (nxy + row - 1) / row * row;
  g.frame.box = kernels::Box{nx, nxy, nz};
  // O off the lattice nodes so no node sits on the hinge line
  g.rotationPoint_m = Eigen::Vector3d((nx / 2 + 0.37) * dx, (nxy / 2 + 0.21) * dx, m + 0.29 * dx);
  for (int f = 0; f < 6; ++f) g.faces.kind[f] = kernels::FaceKind::VelocityInlet;  // at rest
  g.sponge.cells = int(std::lround(o.spongeChords * o.cellsPerChord));
  g.sponge.strength = o.spongeStrength;
  return g;
}

}  // namespace wingbeat
