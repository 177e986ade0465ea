// Implements: the per-level parameters every collision operator receives.
// Units: lattice (omega = 1/tau, force density per cell per step).
#pragma once

namespace wingbeat::kernels {

template <class S>
struct CollisionParams {
  S omega = S(1);       ///< shear relaxation rate 1/tau; nu = cs^2 (1/omega - 1/2)
  S omegaBulk = S(1);   ///< bulk relaxation rate (cumulant only; BGK uses omega)
  S force[3] = {S(0), S(0), S(0)};  ///< uniform body force density (lattice units)
};

}  // namespace wingbeat::kernels
