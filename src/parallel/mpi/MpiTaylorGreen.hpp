// Implements: the decomposed Taylor-Green check and benchmark of `wingbeat_mpi taylor-green`.
// The periodic box holds the 3D Taylor-Green vortex (Taylor & Green 1937; Brachet et al. 1983),
//   u = U sin(kx) cos(ky) cos(kz), v = -U cos(kx) sin(ky) cos(kz), w = 0, rho = 1,
// k = 2 pi / n per axis, initialised at equilibrium plus the non-equilibrium part of its
// gradient (kernels/lattice/Macroscopic.hpp), cell by cell from global coordinates, so every
// decomposition starts from the same bits. The box is split into z slabs over the ranks of
// MPI_COMM_WORLD (src/parallel/SlabSplit.hpp) and advanced by SlabLattice.
//  - verify: the slabs are gathered on rank 0 and compared bit for bit with the single-process
//    UniformLattice (kernels/stream/UniformLattice.hpp) after the same steps;
//  - bench: MLUPS of the whole box (slowest rank's wall time), halo bytes per step and the
//    exchange time per step (pack + exposed wait + unpack, slowest rank).
// Units: lattice (U, tau), cell updates, bytes, seconds. Test: tests/parallel (label mpi).
#pragma once
#include <mpi.h>
#include <cstdint>
#include <string>
#include <vector>
#include "src/parallel/SlabSplit.hpp"
#include "src/parallel/mpi/SlabTimes.hpp"

namespace wingbeat::parallel {

struct MpiTaylorGreenOptions {
  int nx = 32, ny = 32, nz = 32;
  int steps = 20;
  int warmup = 2;  ///< untimed steps before a bench
  std::string precision = "float", collision = "cumulant";
  double tau = 0.6, u0 = 0.05;  ///< lattice units
  bool verify = false;
};

struct MpiTaylorGreenReport {
  int ranks = 1, threads = 1;
  std::vector<Slab> slabs;
  std::int64_t cells = 0;
  double wall_s = 0, mlups = 0;
  std::int64_t haloBytesPerStep = 0;  ///< sent by all ranks together per step
  double exchange_s = 0, wait_s = 0;  ///< per step, slowest rank
  SlabTimes phases;                   ///< per step, slowest rank in each phase
  bool verified = false;
  std::int64_t compared = 0, mismatches = 0;  ///< populations compared, not bit-identical
  double maxAbsDiff = 0;
};

/// Runs the case on every rank of `comm` (collective). Throws std::invalid_argument for more
/// ranks than z planes or a bad option, on every rank alike.
MpiTaylorGreenReport runMpiTaylorGreen(MPI_Comm comm, const MpiTaylorGreenOptions& o);

/// The report as text (rank 0 prints it).
std::string reportText(const MpiTaylorGreenOptions& o, const MpiTaylorGreenReport& r);

}  // namespace wingbeat::parallel
