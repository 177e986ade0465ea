// Implements: the one function that gives each refinement level its relaxation rate (after
// waLBerla's per-level omega), for static nested grids refined by 2 in space and time under
// acoustic scaling (lattice speed u_lu the same on all levels, dx_l = dx_0 / 2^l,
// dt_l = dt_0 / 2^l):  nu_lu,l = nu_phys dt_l / dx_l^2 = 2^l nu_lu,0, hence
//   tau_l - 1/2 = 2^l (tau_0 - 1/2)      (tau_f - 1/2 = 2 (tau_c - 1/2) per level),
// and a body-force density (per unit mass, lattice units a dt^2/dx) halves per finer level.
// Units: lattice. Test: tests/kernels/test_RefinementKernels.cpp
#pragma once
#include <cmath>

namespace wingbeat::kernels::refinement {

/// Relaxation time of level `level` given that of level 0 (same physical viscosity).
inline double tauForLevel(double tau0, int level) { return 0.5 + std::ldexp(tau0 - 0.5, level); }
/// Shear relaxation rate 1/tau of level `level` given omega_0 = 1/tau_0.
inline double omegaForLevel(double omega0, int level) { return 1.0 / tauForLevel(1.0 / omega0, level); }
/// Lattice viscosity of level `level`: cs^2 (tau_l - 1/2).
inline double nuForLevel(double tau0, int level) { return (tauForLevel(tau0, level) - 0.5) / 3.0; }
/// Acceleration (force density per unit density) of level `level` in its lattice units.
inline double forceForLevel(double force0, int level) { return std::ldexp(force0, -level); }

}  // namespace wingbeat::kernels::refinement
