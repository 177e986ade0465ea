// Implements: the quadratic Taylor profile about a coarse parent (quadraticProfile in
// LagravaInterface.hpp: f0 + o . D f + 1/2 o . H o, D and H by central differences incl. the
// mixed ones) at its 8 children, offsets o = (+-1/4)^3 coarse cells, written as a constant
// linear map from the 19 stencil values to the 8 child values: child k = sum_s w[s][k] v[s].
// Per stencil point d (|d|_1 = m): m = 0: 1 - |o|^2; m = 1 (axis a): (d_a o_a + o_a^2) / 2;
// m = 2 (axes a, b): d_a d_b o_a o_b / 4. Every weight is a multiple of 1/64, exact in float.
// Why a table: the profile is linear in the stencil, so the 8 children of one direction are
// 19 multiply-adds over 8 contiguous lanes (w[s][0..7]), which the compiler emits as vector
// FMAs on CPUs (8 floats = one 256-bit register); a GPU thread runs the same loop scalar.
// Child k sits at +1/4 along x, y, z where bit 0, 1, 2 of k is set (ExplodeRescaled).
// Units: coarse lattice cells. Test: tests/kernels/test_InterfaceLanes.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include "kernels/lattice/Unroll.hpp"

namespace wingbeat::kernels::refinement {

/// The 19-point stencil of the quadratic profile: centre, 6 axis neighbours, 12 edge neighbours.
struct QuadraticStencilPoints {
  static constexpr int count = 19;
  /// Offset (dx, dy, dz) of stencil point s, coarse cells.
  KOKKOS_INLINE_FUNCTION static void offset(int s, int d[3]) {
    const int t[count][3] = {{0, 0, 0},   {1, 0, 0},   {-1, 0, 0},  {0, 1, 0},  {0, -1, 0}, {0, 0, 1},  {0, 0, -1},
                             {1, 1, 0},   {1, -1, 0},  {-1, 1, 0},  {-1, -1, 0}, {1, 0, 1},  {1, 0, -1}, {-1, 0, 1},
                             {-1, 0, -1}, {0, 1, 1},   {0, 1, -1},  {0, -1, 1}, {0, -1, -1}};
    for (int a = 0; a < 3; ++a) d[a] = t[s][a];
  }
};

template <class T>
struct QuadraticChildWeights {
  static constexpr int children = 8;
  T w[QuadraticStencilPoints::count][children];

  KOKKOS_INLINE_FUNCTION QuadraticChildWeights() {
    for (int s = 0; s < QuadraticStencilPoints::count; ++s) {
      int d[3];
      QuadraticStencilPoints::offset(s, d);
      for (int k = 0; k < children; ++k) w[s][k] = T(weight(d, k));
    }
  }
  /// Offset of child k along axis a, coarse cells.
  KOKKOS_INLINE_FUNCTION static double childOffset(int k, int a) { return ((k >> a) & 1) ? 0.25 : -0.25; }
  KOKKOS_INLINE_FUNCTION static double weight(const int d[3], int k) {
    int m = 0;
    for (int a = 0; a < 3; ++a) m += d[a] != 0 ? 1 : 0;
    double o[3], r = m == 2 ? 0.25 : 0.0;
    for (int a = 0; a < 3; ++a) o[a] = childOffset(k, a);
    if (m == 0) return 1.0 - (o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0) continue;
      if (m == 1) return 0.5 * (d[a] * o[a] + o[a] * o[a]);
      r *= d[a] * o[a];
    }
    return r;
  }
  /// out[k] = sum_s w[s][k] v[s], the profile at the 8 children.
  /// (the stencil loop unrolled, the lane loop innermost: one broadcast multiply-add per point)
  KOKKOS_INLINE_FUNCTION void apply(const T v[QuadraticStencilPoints::count], T out[children]) const {
    T acc[children];
    for (int k = 0; k < children; ++k) acc[k] = w[0][k] * v[0];
    WINGBEAT_UNROLL
    for (int s = 1; s < QuadraticStencilPoints::count; ++s) {
      const T vs = v[s];
      for (int k = 0; k < children; ++k) acc[k] += w[s][k] * vs;
    }
    for (int k = 0; k < children; ++k) out[k] = acc[k];
  }
};

}  // namespace wingbeat::kernels::refinement
