// Implements: the regularised (second-order Hermite) non-equilibrium rescaling of
// scaleHermiteNonEquilibrium (LagravaInterface.hpp; Latt & Chopard 2006, Lagrava et al. 2012)
// on W population sets at once: f~ <- f~ + (scale - 1) f^(1), f^(1)_n = w_n 9/2 (c_n c_n - I/3)
// : Pi^neq, Pi^neq = sum f~ c c - drho/3 I - j j / rho, per lane the same arithmetic.
// Why this layout: f[27][W] keeps the W sets of one direction contiguous and every loop's
// innermost index runs over the lanes with a constant trip count, so on CPUs the moments and
// the update are W-wide vector operations (W = 16 floats: one 512-bit register with AVX-512, 8
// otherwise); on GPUs a thread runs the lanes in sequence. Mass and momentum of each set
// unchanged. Units: lattice.
// Test: tests/kernels/test_InterfaceLanes.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/Unroll.hpp"

namespace wingbeat::kernels::refinement {

template <class T, int W>
KOKKOS_INLINE_FUNCTION void scaleHermiteNonEquilibriumLanes(T f[27][W], T scale) {
  T drho[W], jx[W], jy[W], jz[W], pxx[W], pyy[W], pzz[W], pxy[W], pxz[W], pyz[W];
  for (int l = 0; l < W; ++l)
    drho[l] = jx[l] = jy[l] = jz[l] = pxx[l] = pyy[l] = pzz[l] = pxy[l] = pxz[l] = pyz[l] = T(0);
  WINGBEAT_UNROLL
  for (int n = 0; n < 27; ++n) {
    const T cx = T(D3Q27::cx(n)), cy = T(D3Q27::cy(n)), cz = T(D3Q27::cz(n));
    for (int l = 0; l < W; ++l) {
      const T v = f[n][l];
      drho[l] += v;
      jx[l] += v * cx;
      jy[l] += v * cy;
      jz[l] += v * cz;
      pxx[l] += v * cx * cx;
      pyy[l] += v * cy * cy;
      pzz[l] += v * cz * cz;
      pxy[l] += v * cx * cy;
      pxz[l] += v * cx * cz;
      pyz[l] += v * cy * cz;
    }
  }
  // Pi^neq and its trace / 3, then k (the factor 9/2 (scale - 1)) folded into it
  const T third = T(1) / T(3), k = T(4.5) * (scale - T(1));
  for (int l = 0; l < W; ++l) {
    const T rinv = T(1) / (T(1) + drho[l]);
    const T nxx = pxx[l] - drho[l] * third - jx[l] * jx[l] * rinv;
    const T nyy = pyy[l] - drho[l] * third - jy[l] * jy[l] * rinv;
    const T nzz = pzz[l] - drho[l] * third - jz[l] * jz[l] * rinv;
    const T tr = (nxx + nyy + nzz) * third;
    pxx[l] = nxx, pyy[l] = nyy, pzz[l] = nzz, drho[l] = tr;
    pxy[l] = pxy[l] - jx[l] * jy[l] * rinv;
    pxz[l] = pxz[l] - jx[l] * jz[l] * rinv;
    pyz[l] = pyz[l] - jy[l] * jz[l] * rinv;
  }
  WINGBEAT_UNROLL
  for (int n = 0; n < 27; ++n) {
    const T cx = T(D3Q27::cx(n)), cy = T(D3Q27::cy(n)), cz = T(D3Q27::cz(n)), kw = k * T(D3Q27::w(n));
    for (int l = 0; l < W; ++l) {
      const T q = cx * cx * pxx[l] + cy * cy * pyy[l] + cz * cz * pzz[l] +
                  T(2) * (cx * cy * pxy[l] + cx * cz * pxz[l] + cy * cz * pyz[l]) - drho[l];
      f[n][l] += kw * q;
    }
  }
}

}  // namespace wingbeat::kernels::refinement
