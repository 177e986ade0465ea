// Tests: src/parallel/SlabPiece — the pieces of z slabs cut on the stride tile a snapshot's
// sampling (every output cell on exactly one slab, in order, with its AMR index and corner), a
// slab without output cells gets an empty piece, a cut through an output cell is refused; and
// the fields of every piece, computed from the slab's own planes plus its ghost planes
// (src/flow/FlowFields.hpp), equal the single-block snapshot's cells bit for bit.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cmath>
#include <stdexcept>
#include "src/flow/FlowFields.hpp"
#include "src/parallel/SlabPiece.hpp"

using namespace wingbeat;
using wingbeat::parallel::Slab;

namespace {

/// The level-0 sampling of an nx x ny x nz lattice (none when the region holds no whole cell).
std::vector<output::LevelSampling> samplings(int nx, int ny, int nz, int stride, bool region) {
  output::LevelGeometry g;
  g.node0_m = {0.5, 0.5, 0.5};
  g.dx_m = 1.0;
  g.n = {nx, ny, nz};
  output::SamplingOptions o;
  o.stride = stride;
  if (region) {  // the middle third in z only
    o.useRegion = true;
    o.regionMin_m = {0, 0, nz / 3.0};
    o.regionMax_m = {double(nx), double(ny), 2.0 * nz / 3.0};
  }
  return output::planSampling({g}, o);
}

output::LevelSampling globalSampling(int nx, int ny, int nz, int stride) { return samplings(nx, ny, nz, stride, false).at(0); }

}  // namespace

TEST(SlabPiece, PiecesTileTheSampling) {
  for (int nz : {10, 11, 38})
    for (int stride : {1, 2, 3})
      for (bool region : {false, true})
        for (int ranks = 1; ranks <= std::min(5, nz / stride); ++ranks) {
          const auto plan = samplings(7, 6, nz, stride, region);
          if (plan.empty()) continue;
          const auto& g = plan[0];
          const auto slabs = parallel::costBalancedSlabs(parallel::uniformPlaneCost(nz, 7, 6), ranks, stride);
          int next = g.globalFirst[2], cells = 0;
          for (const auto& s : slabs) {
            const auto p = parallel::slabPiece(g, s, s.first - 1);
            EXPECT_EQ(p.count[0], g.count[0]);
            EXPECT_EQ(p.count[1], g.count[1]);
            if (p.count[2] == 0) continue;
            EXPECT_EQ(p.globalFirst[2], next) << "nz " << nz << " stride " << stride << " ranks " << ranks;
            EXPECT_EQ(p.first[2] + s.first - 1, p.globalFirst[2] * stride);  // local -> global node index
            EXPECT_GE(p.first[2], 1);                                            // on the slab's own planes
            EXPECT_LE(p.first[2] + p.count[2] * stride, s.planes + 1);
            EXPECT_NEAR(p.corner_m[2], g.corner_m[2] + g.spacing_m * (p.globalFirst[2] - g.globalFirst[2]), 1e-12);
            next += p.count[2];
            cells += p.count[2];
          }
          EXPECT_EQ(cells, g.count[2]) << "nz " << nz << " stride " << stride << " ranks " << ranks;
        }
}

TEST(SlabPiece, CutThroughAnOutputCellRefused) {
  const auto g = globalSampling(4, 4, 10, 2);
  EXPECT_THROW((void)parallel::slabPiece(g, Slab{3, 7, 0}, 0), std::logic_error);
  EXPECT_NO_THROW((void)parallel::slabPiece(g, Slab{4, 6, 0}, 0));
}

namespace {

using Field = kernels::PdfField<double, Kokkos::DefaultExecutionSpace::memory_space>;

/// A smooth, non-trivial deviation field: every direction and cell differs.
void fill(Field& f, int zOffset) {
  auto h = Kokkos::create_mirror_view(f.storage);
  const auto& b = f.box;
  for (int m = 0; m < 27; ++m)
    for (int k = 0; k < b.nz; ++k)
      for (int j = 0; j < b.ny; ++j)
        for (int i = 0; i < b.nx; ++i)
          h(Field::guard + m * f.stride + std::size_t(b.index(i, j, k))) =
              1e-3 * std::sin(0.7 * i + 0.3 * m) * std::cos(0.4 * j - 0.2 * m) * std::sin(0.5 * (k + zOffset) + 0.1 * m);
  Kokkos::deep_copy(f.storage, h);
}

}  // namespace

TEST(SlabPiece, PieceFieldsEqualTheWholeBlockBitForBit) {
  const int nx = 9, ny = 8, nz = 12, stride = 2;
  const UnitConverter units{1e-4, 1e-6, 1.2};
  Field whole("whole", kernels::Box{nx, ny, nz});
  fill(whole, 0);
  Kokkos::DefaultExecutionSpace space;
  const auto g = globalSampling(nx, ny, nz, stride);
  const auto ref = computeFlowFields<double>(space, whole, {0, 0, 0}, {nx, ny, nz}, g, units);
  const auto slabs = parallel::costBalancedSlabs(parallel::uniformPlaneCost(nz, nx, ny), 3, stride);
  int checked = 0;
  for (std::size_t r = 0; r < slabs.size(); ++r) {
    const int below = r > 0 ? 1 : 0, above = r + 1 < slabs.size() ? 1 : 0;
    const int planes = slabs[r].planes + below + above, offset = slabs[r].first - below;
    Field local("local", kernels::Box{nx, ny, planes});
    fill(local, offset);  // the slab's planes and its ghost planes, as after an exchange
    const auto p = parallel::slabPiece(g, slabs[r], offset);
    const auto piece = computeFlowFields<double>(space, local, {0, 0, 0}, {nx, ny, planes}, p, units);
    for (int k = 0; k < p.count[2]; ++k)
      for (int j = 0; j < p.count[1]; ++j)
        for (int i = 0; i < p.count[0]; ++i) {
          const auto a = std::size_t(piece.index(i, j, k)), b = std::size_t(ref.index(i, j, k + p.globalFirst[2]));
          for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(piece.velocity_mps[3 * a + c], ref.velocity_mps[3 * b + c]) << "rank " << r;
            ASSERT_EQ(piece.vorticity_ps[3 * a + c], ref.vorticity_ps[3 * b + c]) << "rank " << r;
          }
          ASSERT_EQ(piece.pressure_Pa[a], ref.pressure_Pa[b]);
          ASSERT_EQ(piece.qCriterion_ps2[a], ref.qCriterion_ps2[b]);
          ++checked;
        }
  }
  EXPECT_EQ(checked, int(ref.cells()));
}
