// Implements: the treatment of lattice nodes that a moving closed body covers or uncovers
// (VALIDATION.md B.6), on copy A before the pull step:
//  - an uncovered node (was solid, now fluid) is refilled with the equilibrium at the local
//    wall velocity and the mean density of its fluid neighbours, plus the mean
//    non-equilibrium part of those neighbours (extrapolation after Caiazzo 2008 / Lallemand
//    & Luo 2003, eq. 18 simplified to a neighbour average);
//  - the momentum the fluid gains or loses in the process is charged to the body
//    (Wen et al. 2014, J. Comput. Phys. 266): a covered node gives its momentum j to the
//    body, an uncovered node takes rho u_w from it.
// A node that a zero-thickness plate sweeps across (it changes side: flagged uncovered but
// never solid) has an old state that belongs to the other side of the plate. It is rebuilt
// from its new side only (`Connected` says whether the segment to a neighbour is free of the
// surface): equilibrium at the wall velocity with the density and non-equilibrium part of
// the neighbour it left behind along the motion, x - c_k with c_k closest to u_w
// (Connected::refillAlongMotion; a non-equilibrium extrapolation in the spirit of Guo,
// Zheng & Shi 2002, Chin. Phys. 11, 366). That node crossed one plane-crossing time
// earlier and has the developed state of the wall layer; the neighbour average (or the
// neighbour along the plate normal, further from the wall) gives the rebuilt node a wrong
// first step, seen as a one-step dip of the plate load (`wingbeat validate plate-crossing`).
// The body is charged j_old - rho u_w.
// Masks: bit `solidBit` marks solid cells; in the new mask `uncoveredBit` marks uncovered ones
// (cleared here after the refill). Units: lattice. Test: tests/kernels/test_Reconstruction.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/Math.hpp"
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/stream/StreamCollide.hpp"

namespace wingbeat::kernels {

/// Rigid velocity field u(x) = V + omega x (x - origin), lattice units, block coordinates.
struct RigidVelocity {
  double v[3] = {0, 0, 0};
  double omega[3] = {0, 0, 0};
  double origin[3] = {0, 0, 0};
  KOKKOS_INLINE_FUNCTION void at(double x, double y, double z, double u[3]) const {
    const double r[3] = {x - origin[0], y - origin[1], z - origin[2]};
    u[0] = v[0] + omega[1] * r[2] - omega[2] * r[1];
    u[1] = v[1] + omega[2] * r[0] - omega[0] * r[2];
    u[2] = v[2] + omega[0] * r[1] - omega[1] * r[0];
  }
};

/// Neighbour filter of the refill: every neighbour counts, the refill takes their average
/// (closed bodies).
struct AlwaysConnected {
  static constexpr bool refillAlongMotion = false;
  KOKKOS_INLINE_FUNCTION bool operator()(int, int, int, int, int, int) const { return true; }
};

template <class T, class MemSpace, class Connected = AlwaysConnected>
struct CoverUncoverKernel {
  /// refillAlongMotion: a neighbour counts as "left behind along the motion" above this
  /// cosine between its link and -u_w (the closest D3Q27 link is within 35.3 deg).
  static constexpr double kBehindCosMin = 0.5;
  using value_type = double[];
  using size_type = int;
  int value_count = 6;
  typename PdfField<T, MemSpace>::view_type f;
  Box box;
  Kokkos::View<const std::uint8_t*, MemSpace> oldMask;
  Kokkos::View<std::uint8_t*, MemSpace> newMask;
  std::uint8_t solidBit, uncoveredBit;
  RigidVelocity motion;
  int lo[3], ext[3];
  Connected connected;

  KOKKOS_INLINE_FUNCTION void init(double* v) const {
    for (int k = 0; k < 6; ++k) v[k] = 0;
  }
  KOKKOS_INLINE_FUNCTION void join(double* d, const double* s) const {
    for (int k = 0; k < 6; ++k) d[k] += s[k];
  }
  KOKKOS_INLINE_FUNCTION void join(volatile double* d, const volatile double* s) const {
    for (int k = 0; k < 6; ++k) d[k] = d[k] + s[k];
  }

  /// Adds the momentum sum_n c_n f_n of cell c to j.
  KOKKOS_INLINE_FUNCTION void addMomentum(int c, double j[3]) const {
    for (int n = 0; n < 27; ++n) {
      j[0] += D3Q27::cx(n) * double(f(c, n));
      j[1] += D3Q27::cy(n) * double(f(c, n));
      j[2] += D3Q27::cz(n) * double(f(c, n));
    }
  }
  /// Adds the non-equilibrium part f - f_eq(rho, u) of cell c to neq; returns its density.
  KOKKOS_INLINE_FUNCTION double addNonEquilibrium(int c, double neq[27]) const {
    double rho = 1, j[3] = {0, 0, 0};
    for (int n = 0; n < 27; ++n) rho += double(f(c, n));
    addMomentum(c, j);
    const double u[3] = {j[0] / rho, j[1] / rho, j[2] / rho};
    for (int n = 0; n < 27; ++n) neq[n] += double(f(c, n)) - equilibriumDeviation(n, rho, u);
    return rho;
  }
  /// Cell index of neighbour m of (x, y, z) if it can serve the refill (inside the block, fluid
  /// before and after, not itself uncovered, connected), else -1.
  KOKKOS_INLINE_FUNCTION int refillSource(int x, int y, int z, int m) const {
    const int xn = x + D3Q27::cx(m), yn = y + D3Q27::cy(m), zn = z + D3Q27::cz(m);
    if (xn < 0 || yn < 0 || zn < 0 || xn >= box.nx || yn >= box.ny || zn >= box.nz) return -1;
    const int cn = box.index(xn, yn, zn);
    if ((newMask(cn) & (solidBit | uncoveredBit)) || (oldMask(cn) & solidBit)) return -1;
    return connected(x, y, z, xn, yn, zn) ? cn : -1;
  }

  /// Refill along the motion: the usable neighbour x - c_k with c_k closest to u_w behind
  /// the node (cosine above kBehindCosMin), or -1.
  KOKKOS_INLINE_FUNCTION int behindSource(int x, int y, int z, const double uw[3]) const {
    int best = -1;
    if constexpr (Connected::refillAlongMotion) {
      const double uwLen = math::sqrt(uw[0] * uw[0] + uw[1] * uw[1] + uw[2] * uw[2]);
      double bestCos = kBehindCosMin;
      for (int m = 0; m < 27 && uwLen > 0; ++m) {
        if (m == D3Q27::rest) continue;
        const int cn = refillSource(x, y, z, m);
        if (cn < 0) continue;
        const double c2 = D3Q27::cx(m) * D3Q27::cx(m) + D3Q27::cy(m) * D3Q27::cy(m) + D3Q27::cz(m) * D3Q27::cz(m);
        const double cosBehind =
            -(D3Q27::cx(m) * uw[0] + D3Q27::cy(m) * uw[1] + D3Q27::cz(m) * uw[2]) / (uwLen * math::sqrt(c2));
        if (cosBehind > bestCos) {
          bestCos = cosBehind;
          best = cn;
        }
      }
    }
    return best;
  }

  /// Mean density and non-equilibrium part (into neq) of the usable neighbours; 1 and 0 if none.
  KOKKOS_INLINE_FUNCTION double neighbourMean(int x, int y, int z, double neq[27]) const {
    double rhoSum = 0;
    int count = 0;
    for (int m = 0; m < 27; ++m) {
      if (m == D3Q27::rest) continue;
      const int cn = refillSource(x, y, z, m);
      if (cn < 0) continue;
      rhoSum += addNonEquilibrium(cn, neq);
      ++count;
    }
    if (count == 0) return 1.0;
    for (int n = 0; n < 27; ++n) neq[n] /= count;
    return rhoSum / count;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int idx, double* acc) const {
    const int x = lo[0] + idx % ext[0], y = lo[1] + (idx / ext[0]) % ext[1], z = lo[2] + idx / (ext[0] * ext[1]);
    const int c = box.index(x, y, z);
    const bool wasSolid = oldMask(c) & solidBit;
    const bool isSolid = newMask(c) & solidBit;
    const double r[3] = {x - motion.origin[0], y - motion.origin[1], z - motion.origin[2]};
    double dp[3] = {0, 0, 0};
    if (!wasSolid && isSolid) {  // covered: the body absorbs the cell's momentum
      addMomentum(c, dp);
    } else if (newMask(c) & uncoveredBit) {  // uncovered: refill
      double uw[3];
      motion.at(x, y, z, uw);
      double neq[27];
      for (int n = 0; n < 27; ++n) neq[n] = 0;
      const int best = behindSource(x, y, z, uw);
      const double rho = best >= 0 ? addNonEquilibrium(best, neq) : neighbourMean(x, y, z, neq);
      if (!wasSolid) addMomentum(c, dp);  // side change of a plate: the old fluid momentum goes to the body
      for (int n = 0; n < 27; ++n) f(c, n) = T(equilibriumDeviation(n, rho, uw) + neq[n]);
      for (int d = 0; d < 3; ++d) dp[d] -= rho * uw[d];
    } else {
      return;
    }
    acc[0] += dp[0];
    acc[1] += dp[1];
    acc[2] += dp[2];
    acc[3] += r[1] * dp[2] - r[2] * dp[1];
    acc[4] += r[2] * dp[0] - r[0] * dp[2];
    acc[5] += r[0] * dp[1] - r[1] * dp[0];
  }
};

/// Refills uncovered cells of `band` ([lo, hi) cell indices) and returns the momentum
/// exchanged with the body (force[3], moment[3] about motion.origin, lattice units per step).
template <class T, class ExecSpace, class Connected = AlwaysConnected>
void coverUncover(const ExecSpace& space, PdfField<T, typename ExecSpace::memory_space>& a,
                  const Kokkos::View<const std::uint8_t*, typename ExecSpace::memory_space>& oldMask,
                  const Kokkos::View<std::uint8_t*, typename ExecSpace::memory_space>& newMask,
                  std::uint8_t solidBit, std::uint8_t uncoveredBit, const RigidVelocity& motion, const int lo[3],
                  const int hi[3], double loads[6], const Connected& connected = Connected{}) {
  CoverUncoverKernel<T, typename ExecSpace::memory_space, Connected> k{
      6, a.f, a.box, oldMask, newMask, solidBit, uncoveredBit, motion,
      {lo[0], lo[1], lo[2]}, {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}, connected};
  const int n = k.ext[0] * k.ext[1] * k.ext[2];
  for (int d = 0; d < 6; ++d) loads[d] = 0;
  if (n <= 0) return;
  Kokkos::View<double*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>> res(loads, 6);
  Kokkos::parallel_reduce("wingbeat::CoverUncover", Kokkos::RangePolicy<ExecSpace>(space, 0, n), k, res);
  // the uncovered bits are cleared only now: inside the refill they keep every uncovered node
  // out of its neighbours' sources, whatever order the threads take the nodes in
  auto mask = newMask;
  const Box box = a.box;
  const int l0 = lo[0], l1 = lo[1], l2 = lo[2], e0 = k.ext[0], e1 = k.ext[1];
  Kokkos::parallel_for(
      "wingbeat::ClearUncovered", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int idx) {
        const int c = box.index(l0 + idx % e0, l1 + (idx / e0) % e1, l2 + idx / (e0 * e1));
        mask(c) = std::uint8_t(mask(c) & ~uncoveredBit);
      });
}

}  // namespace wingbeat::kernels
