// Implements: a PROJECTION (a model, not a measurement) of the strong and weak scaling of the
// decomposed lattice to many ranks (nodes or GPUs), from the measured single-rank bulk rate and
// the halo volume of the decomposition. Per rank and step:
//   compute   t_c = cells / R                 (R: measured cell updates per second of one rank)
//   boundary  t_b = cells within one cell of a cut face / R   (updated after the wait)
//   pack      t_p = 2 x 2 h / (R B_cell)      (read + write of the h halo bytes, pack and
//                                              unpack, at the kernel's own memory rate
//                                              R x B_cell, B_cell = bytes moved per update)
//   network   t_n = m L + h / W               (m messages of latency L, h bytes through one
//                                              link of bandwidth W, full duplex)
//   step      t = t_p + max(t_c - t_b, t_n) + t_b   (the exchange overlaps the interior)
// Decompositions: "slab" (z slabs, as implemented: 2 neighbours, h = 2 x 9 nx ny values, at
// most nz ranks) and "block" (px x py x pz near-cubic blocks, NOT implemented, for comparison:
// every population leaving through a face, edge or corner to the one neighbour that holds its
// destination, up to 26 messages). One rank exchanges
// nothing. Strong scaling: a fixed box, efficiency t(1) / (P t(P)); weak: a fixed box per
// rank, efficiency t_c / t. Units: cells, bytes, seconds, MLUPS. Test: tests/src/test_ScalingProjection.cpp
#pragma once
#include <array>
#include <string>
#include <vector>

namespace wingbeat::parallel {

struct ProjectionAssumptions {
  double rankMlups = 30.0;         ///< measured bulk rate of one rank [M cell updates / s]
  double bytesPerCellMoved = 216;  ///< kernel traffic per cell update (float D3Q27 A-B: 216 B)
  int valueBytes = 4;              ///< bytes per population (float 4, double 8)
  double bandwidth_GBs = 12.5;     ///< network bandwidth per rank and direction [GB/s]
  double latency_us = 2.0;         ///< per message [µs]
};

enum class Decomposition { Slab, Block };

struct ProjectionRow {
  std::string study;            ///< "strong NxNxN" or "weak NxNxN per rank"
  Decomposition decomposition;
  int ranks = 1;
  bool feasible = true;         ///< false: more slabs than planes
  double cellsPerRank = 0, haloBytesPerRank = 0;
  double compute_s = 0, pack_s = 0, network_s = 0, step_s = 0;
  double mlups = 0, efficiency = 0;
};

/// One rank's step under the model for a block of `local` cells cut on the faces given by
/// `cutFaces` (per axis: 0, 1 or 2 faces cut), with `messages` neighbours.
ProjectionRow projectRank(const ProjectionAssumptions& a, const std::array<double, 3>& local,
                          const std::array<int, 3>& cutFaces, int messages);

/// The ranks' step for a box split `d`-wise over P ranks (no exchange when P = 1).
ProjectionRow projectBox(const ProjectionAssumptions& a, const std::array<int, 3>& box, int ranks, Decomposition d);

/// Strong scaling of `box`, one row per rank count.
std::vector<ProjectionRow> projectStrong(const ProjectionAssumptions& a, const std::array<int, 3>& box,
                                         const std::vector<int>& ranks, Decomposition d, const std::string& study);
/// Weak scaling with `perRank` cells per rank (slab: the box grows along z; block: along the
/// axes of the rank grid).
std::vector<ProjectionRow> projectWeak(const ProjectionAssumptions& a, const std::array<int, 3>& perRank,
                                       const std::vector<int>& ranks, Decomposition d, const std::string& study);

/// The rank grid px x py x pz of P ranks for a block split: the factorisation with the
/// smallest total cut area of `box`.
std::array<int, 3> blockGrid(const std::array<int, 3>& box, int ranks);

/// The rows as CSV (first line a comment saying it is a projection and its assumptions).
std::string projectionCsv(const ProjectionAssumptions& a, const std::vector<ProjectionRow>& rows);
/// The rows as a Markdown table under a "PROJECTION" title.
std::string projectionTable(const ProjectionAssumptions& a, const std::vector<ProjectionRow>& rows);

}  // namespace wingbeat::parallel
