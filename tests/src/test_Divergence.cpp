// Tests: src/run/FlowDivergence.hpp — the device scan finds the worst cell of a lattice and
// reports it: a NaN population (non-finite), a cell whose lattice speed 0.6 passes the limit
// 0.4 (populations +-0.3 along +-x: rho = 1, u = 0.6), a density outside [0.5, 1.5]; its
// position is the lattice node x = origin + i dx in SI and relative to the hinge point; a state
// at rest passes; a bad cell anywhere, also in the partial last chunk of the first pass, is
// found. The diagnosis names the step, the level, tau and the keys to change.
#include <gtest/gtest.h>
#include "kernels/stream/UniformLattice.hpp"
#include "src/case/FlappingCase.hpp"
#include "src/run/FlowDivergence.hpp"

using namespace wingbeat;

namespace {

using Lattice = kernels::UniformLattice<double>;

int direction(int cx, int cy, int cz) {
  for (int n = 0; n < 27; ++n)
    if (kernels::D3Q27::cx(n) == cx && kernels::D3Q27::cy(n) == cy && kernels::D3Q27::cz(n) == cz) return n;
  return -1;
}

/// Sets f~(cell, n) of the current state.
void setPopulation(Lattice& lat, int x, int y, int z, int n, double v) {
  auto& st = lat.state();
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), st.storage);
  host(kernels::PdfField<double>::guard + std::size_t(n) * st.stride + st.box.index(x, y, z)) = v;
  Kokkos::deep_copy(st.storage, host);
}

geometry::LatticeFrame frame(const kernels::Box& b) {
  geometry::LatticeFrame f;
  f.origin_m[0] = 1e-3, f.origin_m[1] = 2e-3, f.origin_m[2] = 3e-3;
  f.dx_m = 0.5e-3;
  f.box = b;
  return f;
}

}  // namespace

TEST(Divergence, ScanLocatesTheBadCell) {
  const kernels::Box b{8, 6, 5};
  kernels::FaceSet faces;
  for (auto& k : faces.kind) k = kernels::FaceKind::Periodic;
  Lattice lat(b, faces, kernels::CollisionKind::Bgk);
  Kokkos::deep_copy(lat.state().storage, 0.0);
  const Eigen::Vector3d hinge(2e-3, 2e-3, 2e-3);
  EXPECT_FALSE(scanUniformLattice<double>(lat, frame(b), hinge, 0.6, 0.1).has_value());

  setPopulation(lat, 5, 1, 3, direction(1, 0, 0), 0.3);
  setPopulation(lat, 5, 1, 3, direction(-1, 0, 0), -0.3);
  auto h = scanUniformLattice<double>(lat, frame(b), hinge, 0.6, 0.1);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->cell[0], 5);
  EXPECT_EQ(h->cell[1], 1);
  EXPECT_EQ(h->cell[2], 3);
  EXPECT_TRUE(h->finite);
  EXPECT_NEAR(h->speed, 0.6, 1e-12);
  EXPECT_NEAR(h->rho, 1.0, 1e-12);
  EXPECT_NEAR(h->position_m.x(), 1e-3 + 5 * 0.5e-3, 1e-15);
  EXPECT_NEAR(h->position_m.z(), 3e-3 + 3 * 0.5e-3, 1e-15);
  EXPECT_NEAR(h->fromHinge_m.y(), 2e-3 + 0.5e-3 - 2e-3, 1e-15);

  setPopulation(lat, 2, 4, 1, direction(0, 0, 0), std::nan(""));  // a NaN scores above any finite cell
  h = scanUniformLattice<double>(lat, frame(b), hinge, 0.6, 0.1);
  ASSERT_TRUE(h.has_value());
  EXPECT_FALSE(h->finite);
  EXPECT_EQ(h->cell[0], 2);
  EXPECT_EQ(h->cell[1], 4);
  EXPECT_EQ(h->cell[2], 1);

  FlappingCase c;
  c.sourcePath = "x.toml";
  const std::string msg = describeDivergence(*h, 120, 1.2e-3, 1e-2, c);
  for (const char* s : {"step 120", "non-finite", "level 0", "cell (2, 4, 1)", "tau = 0.600000", "lbm.max_lattice_speed",
                        "lbm.cells_per_chord"})
    EXPECT_NE(msg.find(s), std::string::npos) << s << " in " << msg;
}

TEST(Divergence, DensityOutsideBand) {
  const kernels::Box b{4, 4, 4};
  kernels::FaceSet faces;
  for (auto& k : faces.kind) k = kernels::FaceKind::Periodic;
  Lattice lat(b, faces, kernels::CollisionKind::Bgk);
  Kokkos::deep_copy(lat.state().storage, 0.0);
  const int rest = direction(0, 0, 0);
  setPopulation(lat, 1, 2, 3, rest, 0.49);  // rho = 1.49, u = 0: inside
  EXPECT_FALSE(scanUniformLattice<double>(lat, frame(b), Eigen::Vector3d::Zero(), 0.6, 0.1).has_value());
  setPopulation(lat, 1, 2, 3, rest, 0.51);  // rho = 1.51: outside
  const auto h = scanUniformLattice<double>(lat, frame(b), Eigen::Vector3d::Zero(), 0.6, 0.1);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR(h->rho, 1.51, 1e-12);
}

TEST(Divergence, EveryCellOfThePartialLastChunkIsScanned) {
  // 7 x 5 x 3 = 105 cells: one whole chunk of 64 and a partial one of 41
  const kernels::Box b{7, 5, 3};
  kernels::FaceSet faces;
  for (auto& k : faces.kind) k = kernels::FaceKind::Periodic;
  Lattice lat(b, faces, kernels::CollisionKind::Bgk);
  const int rest = direction(0, 0, 0);
  for (const int cell : {0, 63, 64, 104}) {
    Kokkos::deep_copy(lat.state().storage, 0.0);
    const int x = cell % b.nx, y = (cell / b.nx) % b.ny, z = cell / (b.nx * b.ny);
    setPopulation(lat, x, y, z, rest, -0.6);  // rho = 0.4: outside the band
    const auto h = scanUniformLattice<double>(lat, frame(b), Eigen::Vector3d::Zero(), 0.6, 0.1);
    ASSERT_TRUE(h.has_value()) << "cell " << cell;
    EXPECT_EQ(h->cell[0] + b.nx * (h->cell[1] + b.ny * h->cell[2]), cell);
  }
}
