// Implements: the motion of a body expressed in lattice units for the kernels, precomputed
// on the host from RigidMotionPod (SI) and LatticeFrame:
//   body coordinates of node p = (i, j, k):  x_b = A p + b,  A = R^T dx,  b = R^T (origin - T)
//   wall velocity at lattice point p:        u_lu = V_lu + W_lu × (p - p_O),
//   V_lu = V dt/dx,  W_lu = omega dt,  p_O = (x_O - origin)/dx,
// which equals v(X) dt/dx with X = origin + dx p exactly (v is affine in X). Node body
// coordinates depend only on the integer index, so every kernel (links of either end node,
// solid mask) sees bit-identical values for the same node. Units: lattice (cells, cells per
// step) and body metres. Test: tests/geometry/test_FindLinksPlate.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include "geometry/LatticeFrame.hpp"
#include "geometry/RigidMotionPod.hpp"

namespace wingbeat::geometry {

struct LatticeTransform {
  double A[3][3];
  double b[3];
  double Vlu[3], Wlu[3], pO[3];

  static LatticeTransform make(const RigidMotionPod& m, const LatticeFrame& f) {
    LatticeTransform t{};
    const double d[3] = {f.origin_m[0] - m.T[0], f.origin_m[1] - m.T[1], f.origin_m[2] - m.T[2]};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) t.A[r][c] = m.R[c][r] * f.dx_m;
      t.b[r] = m.R[0][r] * d[0] + m.R[1][r] * d[1] + m.R[2][r] * d[2];
      t.Vlu[r] = m.V[r] * f.dt_s / f.dx_m;
      t.Wlu[r] = m.omega[r] * f.dt_s;
      t.pO[r] = (m.xO[r] - f.origin_m[r]) / f.dx_m;
    }
    return t;
  }
  KOKKOS_INLINE_FUNCTION void toBody(int i, int j, int k, double xb[3]) const {
    const double p0 = double(i), p1 = double(j), p2 = double(k);
    for (int r = 0; r < 3; ++r) xb[r] = A[r][0] * p0 + A[r][1] * p1 + A[r][2] * p2 + b[r];
  }
  KOKKOS_INLINE_FUNCTION void wallVelocity(const double p[3], double u[3]) const {
    const double r[3] = {p[0] - pO[0], p[1] - pO[1], p[2] - pO[2]};
    u[0] = Vlu[0] + Wlu[1] * r[2] - Wlu[2] * r[1];
    u[1] = Vlu[1] + Wlu[2] * r[0] - Wlu[0] * r[2];
    u[2] = Vlu[2] + Wlu[0] * r[1] - Wlu[1] * r[0];
  }
};

}  // namespace wingbeat::geometry
