// Implements: the quadratic Taylor profile about a coarse parent (the rescaled explosion of
// LagravaInterface.hpp: f0 + o . D f + 1/2 o . H o, D and H by central differences incl. the
// mixed ones) at its 8 children, offsets o = (s_x, s_y, s_z) / 4 coarse cells, s = +-1:
//   child(s) = c + s_x G_x + s_y G_y + s_z G_z + s_x s_y M_xy + s_x s_z M_xz + s_y s_z M_yz,
//   c = f0 + (1/32) sum_a (f(+e_a) - 2 f0 + f(-e_a))     (1/2 o_a^2 H_aa, o_a^2 = 1/16),
//   G_a = (f(+e_a) - f(-e_a)) / 8                         (o_a D_a f),
//   M_ab = (f(++) - f(+-) - f(-+) + f(--)) / 64           (o_a o_b H_ab, H_ab the mixed
//                                                         central difference / 4).
// Why this form: the profile is linear in the 19 stencil values, and evaluated this way the 8
// children cost about 30 additions and multiplications instead of 8 x 19 multiply-adds of a
// weight table; the template runs on scalars (GPU threads) and on host lane vectors (one
// parent per lane, ExplodeRescaled). Child k sits at +1/4 along x, y, z where bit 0, 1, 2 of
// k is set. Units: coarse lattice cells. Test: tests/kernels/test_InterfaceLanes.cpp
#pragma once
#include <Kokkos_Core.hpp>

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
  /// Offset of child k along axis a, coarse cells.
  KOKKOS_INLINE_FUNCTION static double childOffset(int k, int a) { return ((k >> a) & 1) ? 0.25 : -0.25; }
};

/// out[k]: the quadratic profile of the stencil values v (order of QuadraticStencilPoints) at
/// child k. T is the scalar type; V is T or a lane vector of T.
template <class T, class V>
KOKKOS_INLINE_FUNCTION void quadraticChildren(const V v[QuadraticStencilPoints::count], V out[8]) {
  const V f0 = v[0];
  const V c = f0 + T(1.0 / 32.0) * ((v[1] + v[2]) + (v[3] + v[4]) + (v[5] + v[6]) - T(6) * f0);
  const V gx = T(0.125) * (v[1] - v[2]), gy = T(0.125) * (v[3] - v[4]), gz = T(0.125) * (v[5] - v[6]);
  const V mxy = T(1.0 / 64.0) * ((v[7] - v[8]) - (v[9] - v[10]));
  const V mxz = T(1.0 / 64.0) * ((v[11] - v[12]) - (v[13] - v[14]));
  const V myz = T(1.0 / 64.0) * ((v[15] - v[16]) - (v[17] - v[18]));
  for (int sz = 0; sz < 2; ++sz) {
    const V cz = sz ? c + gz : c - gz;
    const V ax = sz ? gx + mxz : gx - mxz, ay = sz ? gy + myz : gy - myz;
    for (int sx = 0; sx < 2; ++sx) {
      const V t = sx ? cz + ax : cz - ax, by = sx ? ay + mxy : ay - mxy;
      out[4 * sz + sx] = t - by;      // s_y = -1
      out[4 * sz + 2 + sx] = t + by;  // s_y = +1
    }
  }
}

}  // namespace wingbeat::kernels::refinement
