// Implements: the non-periodic block faces. For a population n of cell x whose source x - c_n
// lies beyond a face:
//   Wall: halfway bounce-back (Ladd 1994) with the moving-wall term (Bouzidi, Firdaouss &
//     Lallemand 2001) at rho_w = 1:  f~_n(x, t+1) = f~*_opp(n)(x, t) + 6 w_n (c_n . u_w);
//     the wall sits half a cell outside the first/last cell layer. u_w is the face velocity or,
//     where the face has a profile, the profile value of the cell: with u_w normal to the face
//     this is the bounce-back velocity inlet, which fixes the mass flux through the halfway
//     plane exactly (sum over incoming n of 6 w_n c_n (c_n . u_w) = u_w).
//   VelocityInlet: f~_n = f~eq_n(rho = 1, u_in) (second-order equilibrium), u_in the face
//     velocity or, where the face has a profile, the profile value of the cell
//     (kernels/boundary/InletProfile.hpp).
//   Outflow: f~_n(x, t+1) = f~*_n(x, t), zero-gradient extrapolation of the outgoing state.
// The listed cells (those touching a non-periodic face) are re-gathered from the source
// copy and re-collided after the bulk kernel, so the bulk kernel stays branch-free.
// Units: lattice.
// Test: tests/kernels/test_FaceBoundary.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <vector>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/boundary/InletProfile.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/stream/StreamCollide.hpp"
#include "kernels/lattice/Unroll.hpp"

namespace wingbeat::kernels {

template <class T, class Op, class MemSpace>
struct WallStreamCollide {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type src, dst;
  Kokkos::View<const int*, MemSpace> cells;
  Box box;
  int wall[6];         // FaceKind of each face (0 = periodic)
  T uw[6][3];          // face velocities
  CollisionParams<T> params;
  FaceProfiles<T, MemSpace> profiles = {};  // per-cell inlet velocities (empty: uw of the face)
  SpongeProfile<T, MemSpace> sponge = {};  // absorbing layer after the collision

  /// Velocity of face `face` at cell (x, y, z): its profile value, else the face's uniform uw.
  KOKKOS_INLINE_FUNCTION void faceVelocity(int face, int x, int y, int z, T u[3]) const {
    if (profiles.has(face)) {
      const int p = 3 * faceCellIndex(box, face, x, y, z);
      for (int d = 0; d < 3; ++d) u[d] = profiles.u[face](p + d);
    } else {
      for (int d = 0; d < 3; ++d) u[d] = uw[face][d];
    }
  }

  /// Population n of cell (x, y, z) after the pull: the face rule where its source x - c_n
  /// lies beyond a non-periodic face, else the (wrapped) neighbour's.
  KOKKOS_INLINE_FUNCTION T population(int n, int x, int y, int z) const {
    const int cx = D3Q27::cx(n), cy = D3Q27::cy(n), cz = D3Q27::cz(n);
    const int xs = x - cx, ys = y - cy, zs = z - cz;
    int face = -1;
    if (xs < 0 && wall[0]) face = 0;
    else if (xs >= box.nx && wall[1]) face = 1;
    else if (ys < 0 && wall[2]) face = 2;
    else if (ys >= box.ny && wall[3]) face = 3;
    else if (zs < 0 && wall[4]) face = 4;
    else if (zs >= box.nz && wall[5]) face = 5;
    if (face < 0) return src(box.index(wrapIndex(xs, box.nx), wrapIndex(ys, box.ny), wrapIndex(zs, box.nz)), n);
    const int c = box.index(x, y, z);
    if (wall[face] == int(FaceKind::Wall)) {
      T u[3];
      faceVelocity(face, x, y, z, u);
      const T cu = T(cx) * u[0] + T(cy) * u[1] + T(cz) * u[2];
      return src(c, D3Q27::opposite(n)) + T(6.0 * D3Q27::w(n)) * cu;
    }
    if (wall[face] == int(FaceKind::VelocityInlet)) {
      T u[3];
      faceVelocity(face, x, y, z, u);
      const T cu = T(cx) * u[0] + T(cy) * u[1] + T(cz) * u[2];
      const T usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
      return T(D3Q27::w(n)) * (T(3) * cu + T(4.5) * cu * cu - T(1.5) * usq);
    }
    return src(c, n);
  }

  /// Pull, collide (and the sponge) of cell (x, y, z) into dst.
  KOKKOS_INLINE_FUNCTION void cellAt(int x, int y, int z) const {
    T f[27];
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) f[n] = population(n, x, y, z);
    Op::template collide<T, T>(f, params);
    if (sponge.on) {
      const T s = sponge.sigma(x, y, z);
      if (s != T(0)) sponge.relax(f, s);
    }
    const int c = box.index(x, y, z);
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) dst(c, n) = f[n];
  }

  KOKKOS_INLINE_FUNCTION void operator()(int i) const {
    const int c = cells(i);
    cellAt(c % box.nx, (c / box.nx) % box.ny, c / (box.nx * box.ny));
  }
};

/// Cells of the block that touch a wall face (host list, built once at set-up).
inline std::vector<int> wallCells(const Box& b, const FaceSet& faces) {
  std::vector<int> out;
  bool w[6];
  for (int k = 0; k < 6; ++k) w[k] = faces.kind[k] != FaceKind::Periodic;
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const bool touch = (w[0] && x == 0) || (w[1] && x == b.nx - 1) || (w[2] && y == 0) ||
                           (w[3] && y == b.ny - 1) || (w[4] && z == 0) || (w[5] && z == b.nz - 1);
        if (touch) out.push_back(b.index(x, y, z));
      }
  return out;
}

}  // namespace wingbeat::kernels
