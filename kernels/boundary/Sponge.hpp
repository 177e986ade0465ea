// Implements: an absorbing (sponge) layer along the non-periodic faces of the outermost block,
// in the form analysed by Xu & Sagaut (2013), "Analysis of the absorbing layers for the
// weakly-compressible lattice Boltzmann methods", J. Comput. Phys. 245:14-42 (after Israeli &
// Orszag 1981): after each step the populations of the last N cells are relaxed towards the
// equilibrium of the far field (rho = 1, u = u_inf),
//   f~_i <- f~_i - sigma(d) (f~_i - f~eq_i(1, u_inf)),   sigma(d) = sigma_max ((N - d) / N)^2,
// d = 0 at the face cell layer, d = N - 1 innermost; sigma of a cell is the largest over the
// faces. It damps outgoing vortices and acoustic waves smoothly so the Outflow/VelocityInlet
// face condition behind it sees (almost) the far field and reflects little. It removes mass
// and momentum by design. The relaxation is fused into the collision of the bulk and face
// kernels (SpongeProfile; kernels/stream/StreamCollide.hpp, kernels/boundary/FaceBoundary.hpp). Units: lattice. Test: tests/kernels/test_RefinementSponge.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <vector>
#include "kernels/lattice/Box.hpp"
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/lattice/Unroll.hpp"

namespace wingbeat::kernels {

struct SpongeSpec {
  int cells = 0;            ///< N: thickness in cells of the outermost level (0: no sponge)
  double strength = 0.2;    ///< sigma_max per step at the face layer (0 < sigma_max <= 1)
  double velocity[3] = {0, 0, 0};  ///< far-field velocity u_inf, lattice units
};

/// Cells and their sigma (host lists, built once at set-up). Only non-periodic faces absorb.
inline void spongeCells(const Box& b, const FaceSet& faces, const SpongeSpec& s, std::vector<int>& cells,
                        std::vector<double>& sigma) {
  cells.clear();
  sigma.clear();
  if (s.cells <= 0) return;
  const int n[3] = {b.nx, b.ny, b.nz};
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const int p[3] = {x, y, z};
        double sg = 0;
        for (int a = 0; a < 3; ++a) {
          const int dist[2] = {p[a], n[a] - 1 - p[a]};
          for (int side = 0; side < 2; ++side) {
            if (faces.kind[2 * a + side] == FaceKind::Periodic || dist[side] >= s.cells) continue;
            const double r = double(s.cells - dist[side]) / s.cells;
            sg = std::max(sg, s.strength * r * r);
          }
        }
        if (sg > 0) {
          cells.push_back(b.index(x, y, z));
          sigma.push_back(sg);
        }
      }
}

/// The layer as the bulk and face kernels apply it, fused into their collision (no extra
/// pass over the PDFs): axis[a](p) is the largest sigma of axis a's non-periodic faces at
/// coordinate p (0 outside the layer), a cell's sigma the largest of its three entries, which
/// is the T of the double spongeCells() lists (rounding to T is monotonic). After the
/// collision: f~_i <- f~_i - sigma (f~_i - f~eq_i(1, u_inf)); a cell with sigma = 0 is skipped
/// (the update would leave it unchanged). `on` false: no layer.
template <class T, class MemSpace>
struct SpongeProfile {
  Kokkos::View<const T*, MemSpace> axis[3];
  T feq[27] = {};
  bool on = false;
  KOKKOS_INLINE_FUNCTION T sigma(int x, int y, int z) const {
    const T a = axis[0](x), b = axis[1](y), c = axis[2](z);
    const T m = a > b ? a : b;
    return m > c ? m : c;
  }
  /// f (27 scalars or packs) relaxed with rate s (same type as f's elements or scalar).
  template <class V, class S>
  KOKKOS_INLINE_FUNCTION void relax(V* f, const S& s) const {
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) f[n] -= s * (f[n] - feq[n]);
  }
};

/// The profile of block b (sigma per axis coordinate, far-field equilibrium); off when the
/// spec has no cells or every face is periodic.
template <class T, class MemSpace>
SpongeProfile<T, MemSpace> makeSpongeProfile(const Box& b, const FaceSet& faces, const SpongeSpec& s) {
  SpongeProfile<T, MemSpace> p;
  const int n[3] = {b.nx, b.ny, b.nz};
  bool any = false;
  for (int a = 0; a < 3; ++a) {
    Kokkos::View<T*, MemSpace> v("wingbeat::spongeSigmaAxis", n[a]);
    auto h = Kokkos::create_mirror_view(v);
    for (int q = 0; q < n[a]; ++q) {
      double sg = 0;
      const int dist[2] = {q, n[a] - 1 - q};
      for (int side = 0; side < 2; ++side) {
        if (s.cells <= 0 || faces.kind[2 * a + side] == FaceKind::Periodic || dist[side] >= s.cells) continue;
        const double r = double(s.cells - dist[side]) / s.cells;
        sg = std::max(sg, s.strength * r * r);
      }
      h(q) = T(sg);
      any = any || sg > 0;
    }
    Kokkos::deep_copy(v, h);
    p.axis[a] = v;
  }
  const T u[3] = {T(s.velocity[0]), T(s.velocity[1]), T(s.velocity[2])};
  const T usq = T(1.5) * (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (int k = 0; k < 27; ++k) {
    const T cu = T(D3Q27::cx(k)) * u[0] + T(D3Q27::cy(k)) * u[1] + T(D3Q27::cz(k)) * u[2];
    p.feq[k] = T(D3Q27::w(k)) * (T(3) * cu + T(4.5) * cu * cu - usq);
  }
  p.on = any;
  return p;
}

}  // namespace wingbeat::kernels
