// Implements: the D3Q27 cumulant collision of Geier, Schoenherr, Pasquali & Krafczyk (2015),
// "The cumulant lattice Boltzmann equation in three dimensions: theory and validation",
// Comput. Math. Appl. 70:507-547, in its basic parametrisation: second-order cumulants
// relax with omega (deviatoric, sets nu = cs^2 (1/omega - 1/2)) and omegaBulk (trace),
// all cumulants of order 3-6 relax with rate 1 to their equilibrium value 0.
// Moments: Chimera transform (their eqs. 12-20) forward in z, y, x about the velocity u,
// back in x, y, z. Forcing: u includes F/2 and the first-order central moments are
// mirrored (their section 4.5), so the cell gains momentum F per step.
//
// Round-off: populations are deviations f~ = f - w. The transform is linear, so on f~ it
// yields dk_abc = k_abc - K_abc with K_abc = M_a(ux) M_b(uy) M_c(uz), M_0 = 1,
// M_1(u) = -u, M_2(u) = 1/3 + u^2 (central moments of the weights). Every post-collision
// dk' below is written in small quantities only (drho, u, non-equilibrium parts a, p), so
// no O(1) number is subtracted in float. Units: lattice. Test: tests/kernels/test_Collision.cpp
#pragma once
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/Unroll.hpp"
#include "kernels/collision/CollisionParams.hpp"

namespace wingbeat::kernels {

struct Cumulant {
  static constexpr const char* name = "cumulant";

  /// One Chimera pass along an axis with stride s (1: x, 3: y, 9: z) over the 9 triples.
  template <class S, class V>
  KOKKOS_INLINE_FUNCTION static void forwardPass(V* m, int stride, const V& u) {
    const V u2 = u * u;
    WINGBEAT_UNROLL
    for (int t = 0; t < 9; ++t) {
      // base index of the triple: the two digits other than the pass axis
      const int base = stride == 1 ? 3 * t : (stride == 3 ? (t % 3) + 9 * (t / 3) : t);
      const V fm = m[base], f0 = m[base + stride], fp = m[base + 2 * stride];
      const V k0 = fm + f0 + fp;
      const V d = fp - fm;
      m[base] = k0;                                        // sum f
      m[base + stride] = d - u * k0;                       // sum (c-u) f
      m[base + 2 * stride] = (fp + fm) - S(2) * u * d + u2 * k0;  // sum (c-u)^2 f
    }
  }

  template <class S, class V>
  KOKKOS_INLINE_FUNCTION static void backwardPass(V* m, int stride, const V& u) {
    const V u2 = u * u;
    WINGBEAT_UNROLL
    for (int t = 0; t < 9; ++t) {
      const int base = stride == 1 ? 3 * t : (stride == 3 ? (t % 3) + 9 * (t / 3) : t);
      const V k0 = m[base], k1 = m[base + stride], k2 = m[base + 2 * stride];
      // raw moments M1 = k1 + u k0, M2 = k2 + 2u k1 + u^2 k0; f+- = (M2 +- M1)/2, f0 = M0 - M2
      const V M1 = k1 + u * k0;
      const V M2 = k2 + S(2) * u * k1 + u2 * k0;
      m[base] = S(0.5) * (M2 - M1);
      m[base + stride] = k0 - M2;
      m[base + 2 * stride] = S(0.5) * (M2 + M1);
    }
  }

  /// Kept whole: the moment transform, cumulant relaxation and back-transform share the 27
  /// values and the moments in registers; split, each piece would pass all 27 through memory.
  template <class S, class V>
  KOKKOS_INLINE_FUNCTION static void collide(V* f, const CollisionParams<S>& p) {
    // --- macroscopic moments (on deviations: sum w = 1, sum c w = 0) ---
    V drho = f[0];
    WINGBEAT_UNROLL
    for (int n = 1; n < 27; ++n) drho += f[n];
    // momentum from differences of opposite populations
    V jx{}, jy{}, jz{};
    WINGBEAT_UNROLL
    for (int n = 14; n < 27; ++n) {
      const V d = f[n] - f[26 - n];
      if (D3Q27::cx(n) != 0) jx += S(D3Q27::cx(n)) * d;
      if (D3Q27::cy(n) != 0) jy += S(D3Q27::cy(n)) * d;
      if (D3Q27::cz(n) != 0) jz += S(D3Q27::cz(n)) * d;
    }
    const V rho = S(1) + drho;
    const V invRho = S(1) / rho;
    const V ux = (jx + S(0.5) * p.force[0]) * invRho;
    const V uy = (jy + S(0.5) * p.force[1]) * invRho;
    const V uz = (jz + S(0.5) * p.force[2]) * invRho;

    // --- Chimera forward: f~ -> dk (index a + 3b + 9c holds order (a,b,c)) ---
    forwardPass<S, V>(f, 9, uz);
    forwardPass<S, V>(f, 3, uy);
    forwardPass<S, V>(f, 1, ux);
    V* k = f;

    const S third = S(1) / S(3);
    const V ux2 = ux * ux, uy2 = uy * uy, uz2 = uz * uz;
    // non-equilibrium of the second-order cumulants: a = k_aa - rho/3, p = k_ab
    V ax = k[2] + ux2 - drho * third;
    V ay = k[6] + uy2 - drho * third;
    V az = k[18] + uz2 - drho * third;
    V pxy = k[4] + ux * uy;
    V pxz = k[10] + ux * uz;
    V pyz = k[12] + uy * uz;

    // --- relaxation of order 2 (Geier 2015 eqs. 41-46 without the Galilean correction) ---
    const S om = p.omega, omb = p.omegaBulk;
    const V tr = (ax + ay + az) * third;
    ax = (S(1) - om) * (ax - tr) + (S(1) - omb) * tr;
    ay = (S(1) - om) * (ay - tr) + (S(1) - omb) * tr;
    az = (S(1) - om) * (az - tr) + (S(1) - omb) * tr;
    pxy = (S(1) - om) * pxy;
    pxz = (S(1) - om) * pxz;
    pyz = (S(1) - om) * pyz;

    // --- post-collision deviations dk' = k' - K(u), in small quantities only ---
    const V m2x = third + ux2, m2y = third + uy2, m2z = third + uz2;  // M_2
    // order 0, 1 (forcing mirrors the first-order central moments: k'_100 = +F/2)
    k[0] = drho;
    k[1] = ux + S(0.5) * p.force[0];
    k[3] = uy + S(0.5) * p.force[1];
    k[9] = uz + S(0.5) * p.force[2];
    // order 2
    k[2] = ax + drho * third - ux2;
    k[6] = ay + drho * third - uy2;
    k[18] = az + drho * third - uz2;
    k[4] = pxy - ux * uy;
    k[10] = pxz - ux * uz;
    k[12] = pyz - uy * uz;
    // order 3: central moments relax to 0, dk' = -K
    k[5] = m2x * uy;          // 210
    k[11] = m2x * uz;         // 201
    k[7] = m2y * ux;          // 120
    k[15] = m2y * uz;         // 021
    k[19] = m2z * ux;         // 102
    k[21] = m2z * uy;         // 012
    k[13] = ux * uy * uz;     // 111
    // order 4: cumulants 0 -> k'_220 = (k'_200 k'_020 + 2 k'_110^2)/rho etc.
    const V exy = (ax + ay) * third + (ax * ay + S(2) * pxy * pxy) * invRho;
    const V exz = (ax + az) * third + (ax * az + S(2) * pxz * pxz) * invRho;
    const V eyz = (ay + az) * third + (ay * az + S(2) * pyz * pyz) * invRho;
    const S ninth = S(1) / S(9);
    k[8] = drho * ninth + exy - (ux2 + uy2) * third - ux2 * uy2;   // 220
    k[20] = drho * ninth + exz - (ux2 + uz2) * third - ux2 * uz2;  // 202
    k[24] = drho * ninth + eyz - (uy2 + uz2) * third - uy2 * uz2;  // 022
    // k'_211 = (k'_200 k'_011 + 2 k'_110 k'_101)/rho = q
    const V qx = pyz * third + (ax * pyz + S(2) * pxy * pxz) * invRho;
    const V qy = pxz * third + (ay * pxz + S(2) * pxy * pyz) * invRho;
    const V qz = pxy * third + (az * pxy + S(2) * pxz * pyz) * invRho;
    k[14] = qx - m2x * uy * uz;  // 211 (index 2 + 3 + 9)
    k[16] = qy - m2y * ux * uz;  // 121 (1 + 6 + 9)
    k[22] = qz - m2z * ux * uy;  // 112 (1 + 3 + 18)
    // order 5: all terms carry a third-order factor (= 0) -> k' = 0, dk' = -K
    k[17] = m2x * m2y * uz;  // 221
    k[23] = m2x * m2z * uy;  // 212
    k[25] = m2y * m2z * ux;  // 122
    // order 6: k'_222 from C_222 = 0 (Geier 2015 appendix), expanded around rho/27
    {
      const V sumA = ax + ay + az;
      const V sumE = exy + exz + eyz;
      const V pairsA = ax * ay + ax * az + ay * az;
      const V sumP2 = pxy * pxy + pxz * pxz + pyz * pyz;
      const V termB = S(4) * (pyz * qx + pxz * qy + pxy * qz) * invRho;
      const V third3 = S(2) * ax * ay * az + S(16) * pxy * pxz * pyz +
                       S(4) * (pxz * pxz * ay + pyz * pyz * ax + pxy * pxy * az);
      k[26] = drho * (S(1) / S(27)) + sumE * third - sumA * ninth +
              (ax * eyz + ay * exz + az * exy) * invRho + termB -
              (S(2) * pairsA + S(4) * sumP2) * third * invRho - third3 * invRho * invRho -
              (ux2 + uy2 + uz2) * ninth - (ux2 * uy2 + ux2 * uz2 + uy2 * uz2) * third -
              ux2 * uy2 * uz2;
    }

    // --- Chimera backward: dk' -> f~' ---
    backwardPass<S, V>(f, 1, ux);
    backwardPass<S, V>(f, 3, uy);
    backwardPass<S, V>(f, 9, uz);
  }
};

}  // namespace wingbeat::kernels
