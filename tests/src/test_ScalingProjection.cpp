// Tests: src/parallel/ScalingProjection — the halo volume of the model equals a brute-force count
// of the populations that leave a block through its cut faces (slab: only the two z faces;
// block: faces, edges and corners); the step time obeys the model's two limits (compute-bound:
// pack + compute; network-bound: pack + latency + bytes / bandwidth + boundary cells); one rank
// exchanges nothing and has efficiency 1; more slabs than planes are marked infeasible; the
// block grid minimises the cut area.
#include <gtest/gtest.h>
#include <array>
#include "kernels/lattice/D3Q27.hpp"
#include "src/parallel/ScalingProjection.hpp"

using namespace wingbeat::parallel;
using wingbeat::kernels::D3Q27;

namespace {

/// Populations (cell, direction) of an l0 x l1 x l2 block whose neighbour cell lies beyond a cut
/// face (cut[i] = 2: both faces of axis i are shared with other ranks; 0: the axis is not cut).
double leavingPopulations(const std::array<int, 3>& l, const std::array<int, 3>& cut) {
  double count = 0;
  for (int z = 0; z < l[2]; ++z)
    for (int y = 0; y < l[1]; ++y)
      for (int x = 0; x < l[0]; ++x)
        for (int n = 0; n < 27; ++n) {
          const int p[3] = {x + D3Q27::cx(n), y + D3Q27::cy(n), z + D3Q27::cz(n)};
          bool leaves = false;
          for (int i = 0; i < 3; ++i) leaves = leaves || (cut[i] && (p[i] < 0 || p[i] >= l[i]));
          count += leaves;
        }
  return count;
}

}  // namespace

TEST(ScalingProjection, HaloVolumeIsTheCountOfLeavingPopulations) {
  ProjectionAssumptions a;
  a.valueBytes = 4;
  const auto slab = projectRank(a, {96, 96, 48}, {0, 0, 2}, 2);
  EXPECT_DOUBLE_EQ(slab.haloBytesPerRank, 4 * leavingPopulations({96, 96, 48}, {0, 0, 2}));
  EXPECT_DOUBLE_EQ(slab.haloBytesPerRank, 2.0 * 9 * 96 * 96 * 4);  // what SlabLattice sends
  for (const auto& cut : {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{2, 2, 0}, std::array<int, 3>{0, 2, 0}}) {
    const auto r = projectRank(a, {7, 5, 6}, cut, 26);
    EXPECT_DOUBLE_EQ(r.haloBytesPerRank, 4 * leavingPopulations({7, 5, 6}, cut)) << cut[0] << cut[1] << cut[2];
  }
}

TEST(ScalingProjection, StepTimeLimits) {
  ProjectionAssumptions a;
  a.rankMlups = 10;
  a.bytesPerCellMoved = 216;
  // compute-bound: the exchange hides behind the interior, the step is pack + compute
  a.bandwidth_GBs = 1e9;
  a.latency_us = 0;
  auto r = projectRank(a, {64, 64, 64}, {0, 0, 2}, 2);
  const double h = 2.0 * 9 * 64 * 64 * 4;
  EXPECT_NEAR(r.compute_s, 64.0 * 64 * 64 / 10e6, 1e-15);
  EXPECT_NEAR(r.pack_s, 4 * h / (10e6 * 216), 1e-15);
  EXPECT_NEAR(r.step_s, r.pack_s + r.compute_s, 1e-12);
  // network-bound: pack + messages x latency + bytes / bandwidth + the two boundary planes
  a.bandwidth_GBs = 0.001;
  a.latency_us = 1000;
  r = projectRank(a, {64, 64, 64}, {0, 0, 2}, 2);
  const double net = 2 * 1e-3 + h / 1e6, boundary = 2.0 * 64 * 64 / 10e6;
  EXPECT_NEAR(r.network_s, net, 1e-12);
  EXPECT_GT(net, r.compute_s);
  EXPECT_NEAR(r.step_s, r.pack_s + net + boundary, 1e-12);
}

TEST(ScalingProjection, StrongWeakAndFeasibility) {
  ProjectionAssumptions a;
  const auto strong = projectStrong(a, {32, 32, 16}, {1, 2, 16, 32}, Decomposition::Slab, "s");
  EXPECT_DOUBLE_EQ(strong[0].efficiency, 1.0);
  EXPECT_DOUBLE_EQ(strong[0].haloBytesPerRank, 0.0);
  EXPECT_LT(strong[1].efficiency, 1.0);
  EXPECT_LT(strong[2].efficiency, strong[1].efficiency);  // the halo per rank stays, the work shrinks
  EXPECT_FALSE(strong[3].feasible);                       // 32 slabs of 16 planes
  const auto weak = projectWeak(a, {64, 64, 64}, {2, 8, 64}, Decomposition::Slab, "w");
  EXPECT_DOUBLE_EQ(weak[0].efficiency, weak[2].efficiency);  // slab halo per rank is constant
  EXPECT_EQ(blockGrid({64, 64, 64}, 8), (std::array<int, 3>{2, 2, 2}));
  EXPECT_EQ(blockGrid({256, 64, 64}, 4), (std::array<int, 3>{4, 1, 1}));
  const auto block = projectStrong(a, {64, 64, 64}, {64}, Decomposition::Block, "b");
  EXPECT_DOUBLE_EQ(block[0].cellsPerRank, 16.0 * 16 * 16);
}
