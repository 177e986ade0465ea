// Reference for tests: the rescaled explosion (kernels/refinement/LagravaInterface.hpp,
// ExplodeRescaled) in its direct per-child form: per direction, the quadratic profile's
// central differences about the parent are taken once (QuadraticStencilReference), each of the 8
// children at (+-1/4)^3 evaluates f0 + o . D f + 1/2 o . H o for `now` and `next` and blends the
// two values in time, then each child's Hermite non-equilibrium is rescaled on its own
// (scaleHermiteNonEquilibrium). The production kernel must equal it to round-off.
// Units: lattice. Used by: tests/kernels/test_InterfaceLanes.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include "kernels/refinement/LagravaInterface.hpp"

namespace wingbeat::test {

using kernels::Box;
using kernels::PdfField;
using kernels::refinement::Nest;

template <class T>
struct QuadraticStencilReference {
  T f0, gx, gy, gz, lx, ly, lz, hxy, hxz, hyz;
  template <class V>
  KOKKOS_INLINE_FUNCTION QuadraticStencilReference(const V& v, const Box& b, int px, int py, int pz, int n) {
    const auto at = [&](int dx, int dy, int dz) -> T { return v(b.index(px + dx, py + dy, pz + dz), n); };
    f0 = at(0, 0, 0);
    const T xp = at(1, 0, 0), xm = at(-1, 0, 0), yp = at(0, 1, 0), ym = at(0, -1, 0), zp = at(0, 0, 1), zm = at(0, 0, -1);
    gx = xp - xm, gy = yp - ym, gz = zp - zm;
    lx = xp - T(2) * f0 + xm, ly = yp - T(2) * f0 + ym, lz = zp - T(2) * f0 + zm;
    hxy = T(0.25) * (at(1, 1, 0) - at(1, -1, 0) - at(-1, 1, 0) + at(-1, -1, 0));
    hxz = T(0.25) * (at(1, 0, 1) - at(1, 0, -1) - at(-1, 0, 1) + at(-1, 0, -1));
    hyz = T(0.25) * (at(0, 1, 1) - at(0, 1, -1) - at(0, -1, 1) + at(0, -1, -1));
  }
  KOKKOS_INLINE_FUNCTION T at(T ox, T oy, T oz) const {
    return f0 + T(0.5) * (ox * gx + oy * gy + oz * gz) + T(0.5) * (ox * ox * lx + oy * oy * ly + oz * oz * lz) +
           ox * oy * hxy + ox * oz * hxz + oy * oz * hyz;
  }
};

template <class T, class MemSpace>
struct ExplodeRescaledReference {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type now, next, fine;
  Kokkos::View<const int*, MemSpace> parents;
  Box coarseBox, fineBox;
  Nest nest;
  T theta = 0, scale = 1;
  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int p = parents(i);
    const int px = p % coarseBox.nx, py = (p / coarseBox.nx) % coarseBox.ny, pz = p / (coarseBox.nx * coarseBox.ny);
    const int bx = nest.firstChild(px, 0), by = nest.firstChild(py, 1), bz = nest.firstChild(pz, 2);
    T f[8][27];
    for (int n = 0; n < 27; ++n) {
      const QuadraticStencilReference<T> a(now, coarseBox, px, py, pz, n);
      const QuadraticStencilReference<T> b(next, coarseBox, px, py, pz, n);
      for (int k = 0; k < 8; ++k) {
        const T ox = (k & 1) ? T(0.25) : T(-0.25), oy = (k & 2) ? T(0.25) : T(-0.25), oz = (k & 4) ? T(0.25) : T(-0.25);
        const T v = a.at(ox, oy, oz);
        f[k][n] = theta != T(0) ? v + theta * (b.at(ox, oy, oz) - v) : v;
      }
    }
    for (int k = 0; k < 8; ++k) {
      kernels::refinement::scaleHermiteNonEquilibrium(f[k], scale);
      const int g = fineBox.index(bx + (k & 1), by + ((k >> 1) & 1), bz + ((k >> 2) & 1));
      for (int n = 0; n < 27; ++n) fine(g, n) = f[k][n];
    }
  }
};

}  // namespace wingbeat::test
