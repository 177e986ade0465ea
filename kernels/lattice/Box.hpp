// Implements: a uniform Cartesian block of cells, lexicographic index n = x + nx (y + ny z)
// (x fastest, so structure-of-arrays rows are contiguous in x). Units: cells.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <vector>

namespace wingbeat::kernels {

/// Row length (cells along x) that the automatic grid layouts round a block up to: with float
/// populations every row then starts 32-byte aligned, where a row of 4 n + 2 cells leaves every
/// other row's SIMD loads and stores in the bulk kernel only 8-byte aligned, which slows that
/// kernel markedly (measured with `wingbeat bench`, docs/RESULTS.md).
inline constexpr int kAlignedRowCells = 8;

struct Box {
  int nx = 1, ny = 1, nz = 1;
  KOKKOS_INLINE_FUNCTION std::int64_t cells() const {
    return std::int64_t(nx) * std::int64_t(ny) * std::int64_t(nz);
  }
  KOKKOS_INLINE_FUNCTION int index(int x, int y, int z) const { return x + nx * (y + ny * z); }
};

/// Per-face boundary kind of a block: periodic wrap; (moving) halfway bounce-back wall;
/// velocity inlet (incoming populations at equilibrium, rho = 1, u = face velocity or the
/// per-cell profile of kernels/boundary/InletProfile.hpp);
/// outflow (incoming populations copied from the cell's own post-collision state,
/// a zero-gradient extrapolation).
enum class FaceKind : int { Periodic = 0, Wall = 1, VelocityInlet = 2, Outflow = 3 };

/// Faces are ordered x-, x+, y-, y+, z-, z+.
struct FaceSet {
  FaceKind kind[6] = {FaceKind::Periodic, FaceKind::Periodic, FaceKind::Periodic,
                      FaceKind::Periodic, FaceKind::Periodic, FaceKind::Periodic};
  double velocity[6][3] = {};  ///< wall or inlet velocity of each face, lattice units
  /// Optional per-cell velocity of a VelocityInlet or Wall face, 3 values per face cell in the
  /// order of kernels/boundary/InletProfile.hpp (faceCellIndex), lattice units; empty: velocity[face].
  std::vector<double> profile[6];
  bool anyWall() const {
    for (auto k : kind)
      if (k != FaceKind::Periodic) return true;
    return false;
  }
};

}  // namespace wingbeat::kernels
