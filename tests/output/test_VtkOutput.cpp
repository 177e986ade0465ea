// Tests: output/AtomicFile, LevelSampling, VtkImageLevels, WingSurfaceVtp, PvdSeries,
// SnapshotSchedule, FlowSnapshotWriter, writeImageLevelPieces (one process, one and two
// levels), src/flow/FlowFields.hpp and output/render_vortices.py.
// References: a solid-body rotation u = w x (X - c) with a linear density (VALIDATION-style
// analytic field: curl u = 2 w, Q = |w|^2, p = rho0 cs^2 (dx/dt)^2 drho, all exact for
// second-order differences of linear fields) on a 2-level GridHierarchy; AMR geometry from
// the level boxes; areas of hand-computed polygons; a Gaussian Q tube whose isosurface radius
// is sigma sqrt(ln(Q0/Qiso)). Files are read back with VTK's own XML readers.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <vtkAMRBox.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDataSetAttributes.h>
#include <vtkDummyController.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOverlappingAMR.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUniformGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUniformGridAMRReader.h>
#include <Eigen/Dense>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include "geometry/Planform.hpp"
#include "geometry/SolidMask.hpp"
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/refinement/GridHierarchy.hpp"
#include "output/AtomicFile.hpp"
#include "output/FlowSnapshotWriter.hpp"
#include "output/LevelSampling.hpp"
#include "output/PvdSeries.hpp"
#include "output/SnapshotSchedule.hpp"
#include "output/VtkImageLevels.hpp"
#include "output/WingSurfaceVtp.hpp"
#include "src/flow/FlowFields.hpp"

namespace fs = std::filesystem;
using namespace wingbeat;

namespace {

/// A fresh, empty scratch directory per test.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("wingbeat_vtk_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<std::string> entries(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

bool anyTemporary(const fs::path& d) {
  for (const auto& e : fs::recursive_directory_iterator(d))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// ---- the analytic field: solid-body rotation + linear density --------------------------------
struct Rotation {
  Eigen::Vector3d omega_ps{300.0, -200.0, 500.0};  // w [1/s]
  Eigen::Vector3d centre_m{0.0106, -0.0195, 0.0054};
  Eigen::Vector3d drhoGrad_pm{1.5, -0.8, 0.6};      // d(rho/rho0)/dX [1/m]
  double rho0 = 1.2;
  Eigen::Vector3d velocity(const Eigen::Vector3d& X) const { return omega_ps.cross(X - centre_m); }
  double drho(const Eigen::Vector3d& X) const { return drhoGrad_pm.dot(X - centre_m); }
};

geometry::LatticeFrame frame0() {
  geometry::LatticeFrame f;
  f.origin_m[0] = 0.01;
  f.origin_m[1] = -0.02;
  f.origin_m[2] = 0.005;
  f.dx_m = 1e-4;
  f.dt_s = 1e-6;
  f.box = kernels::Box{12, 10, 8};
  return f;
}

kernels::refinement::HierarchySpec twoLevels() {
  kernels::refinement::HierarchySpec s;
  kernels::refinement::LevelBox l0, l1;
  l0.n[0] = 12; l0.n[1] = 10; l0.n[2] = 8;
  l1.origin[0] = 3; l1.origin[1] = 3; l1.origin[2] = 2;  // parent cells [3,7) x [3,6) x [2,5)
  l1.n[0] = 8; l1.n[1] = 6; l1.n[2] = 6;
  s.levels = {l0, l1};
  s.tau0 = 0.8;
  return s;
}

template <class Exec>
void initRotation(kernels::refinement::GridHierarchy<double, Exec>& h, const Rotation& rot,
                  const geometry::LatticeFrame& f) {
  const double s = f.dt_s / f.dx_m;  // SI velocity -> lattice
  h.initialise([&](const double pos[3], double& rho, double u[3], double*) {
    const Eigen::Vector3d X(f.origin_m[0] + f.dx_m * pos[0], f.origin_m[1] + f.dx_m * pos[1],
                            f.origin_m[2] + f.dx_m * pos[2]);
    rho = 1.0 + rot.drho(X);
    const Eigen::Vector3d v = rot.velocity(X) * s;
    for (int a = 0; a < 3; ++a) u[a] = v[a];
  });
}

double pressureScale(const geometry::LatticeFrame& f, double rho0) {
  return rho0 / 3.0 * (f.dx_m / f.dt_s) * (f.dx_m / f.dt_s);
}

/// Checks every cell of every level against the analytic rotation; returns cells checked.
std::int64_t checkRotation(const std::vector<output::ImageLevel>& levels, const Rotation& rot,
                           const geometry::LatticeFrame& f) {
  const double umax = rot.omega_ps.norm() * 2e-3, w2 = rot.omega_ps.squaredNorm();
  const Eigen::Vector3d vort = 2.0 * rot.omega_ps;
  const double ps = pressureScale(f, rot.rho0);
  std::int64_t n = 0;
  for (const auto& lv : levels) {
    const auto& s = lv.sampling;
    for (int k = 0; k < s.count[2]; ++k)
      for (int j = 0; j < s.count[1]; ++j)
        for (int i = 0; i < s.count[0]; ++i) {
          const auto c = s.centre_m(i, j, k);
          const Eigen::Vector3d X(c[0], c[1], c[2]);
          const std::size_t e = std::size_t(lv.index(i, j, k));
          const Eigen::Vector3d u = rot.velocity(X);
          for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(lv.velocity_mps[3 * e + a], u[a], 1e-6 * umax) << "level " << s.level << " cell " << i << "," << j << "," << k;
            EXPECT_NEAR(lv.vorticity_ps[3 * e + a], vort[a], 1e-5 * vort.norm()) << "level " << s.level;
          }
          EXPECT_NEAR(lv.qCriterion_ps2[e], w2, 1e-5 * w2) << "level " << s.level;
          EXPECT_NEAR(lv.pressure_Pa[e], ps * rot.drho(X), 1e-5 * ps * 2e-3) << "level " << s.level;
          ++n;
        }
  }
  return n;
}

vtkSmartPointer<vtkOverlappingAMR> readAmr(const fs::path& p) {
  vtkNew<vtkXMLUniformGridAMRReader> r;
  r->SetFileName(p.c_str());
  r->SetMaximumLevelsToReadByDefault(0);  // all levels (VTK 9.1 reads only level 0 by default)
  r->Update();
  return vtkOverlappingAMR::SafeDownCast(r->GetOutputDataObject(0));
}

}  // namespace

// ---- AtomicFile -------------------------------------------------------------------------------

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  const fs::path d = scratch("atomic");
  const fs::path p = d / "sub" / "a.csv";
  output::writeFileAtomically(p.string(), "t,x\n0,1\n");
  EXPECT_EQ(slurp(p), "t,x\n0,1\n");
  output::writeFileAtomically(p.string(), "replaced");
  EXPECT_EQ(slurp(p), "replaced");
  EXPECT_EQ(entries(d / "sub"), std::vector<std::string>{"a.csv"});
  // a writer that fails leaves the old file and no temporary
  EXPECT_THROW(output::writeAtomically(p.string(), [](const std::string& tmp) {
                 std::ofstream(tmp) << "partial";
                 throw std::runtime_error("disk full");
               }),
               std::runtime_error);
  EXPECT_THROW(output::writeAtomically(p.string(), [](const std::string&) {}), std::runtime_error);
  EXPECT_EQ(slurp(p), "replaced");
  EXPECT_EQ(entries(d / "sub"), std::vector<std::string>{"a.csv"});
  const auto bytes = output::writeAtomically((d / "b.txt").string(), [&](const std::string& tmp) {
    EXPECT_EQ(fs::path(tmp).parent_path(), d);
    EXPECT_EQ(fs::path(tmp).extension(), ".txt");
    std::ofstream(tmp) << "12345";
  });
  EXPECT_EQ(bytes, 5u);
  EXPECT_FALSE(anyTemporary(d));
  fs::remove_all(d);
}

// ---- LevelSampling ----------------------------------------------------------------------------

TEST(LevelSampling, NestedBoxesRegionAndStride) {
  // level 0: 16 x 12 x 10 nodes, dx = 1 at node0 = 0; level 1 on parent cells [4,10) x [3,7) x [2,6)
  output::LevelGeometry g0{{0, 0, 0}, 1.0, {16, 12, 10}};
  output::LevelGeometry g1{{4 - 0.5 + 0.25, 3 - 0.5 + 0.25, 2 - 0.5 + 0.25}, 0.5, {12, 8, 8}};
  auto p = output::planSampling({g0, g1}, {});
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].count, (std::array<int, 3>{16, 12, 10}));
  EXPECT_EQ(p[1].count, (std::array<int, 3>{12, 8, 8}));
  EXPECT_EQ(p[1].globalFirst, (std::array<int, 3>{8, 6, 4}));
  EXPECT_NEAR(p[1].corner_m[0], 3.5, 1e-12);
  EXPECT_NEAR(p[0].corner_m[2], -0.5, 1e-12);
  EXPECT_NEAR(p[1].spacing_m, 0.5, 1e-15);

  // stride 2: level-0 blocks of 2 cells from the corner; level 1 trimmed to whole level-0 blocks
  output::SamplingOptions o;
  o.stride = 2;
  p = output::planSampling({g0, g1}, o);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].count, (std::array<int, 3>{8, 6, 5}));
  // level 1 global fine cells x [8,20) -> multiples of 4: [8,20); y [6,14) -> [8,12); z [4,12) -> [4,12)
  EXPECT_EQ(p[1].count, (std::array<int, 3>{6, 2, 4}));
  EXPECT_EQ(p[1].first, (std::array<int, 3>{0, 2, 0}));
  EXPECT_EQ(p[1].globalFirst, (std::array<int, 3>{4, 4, 2}));
  EXPECT_NEAR(p[1].spacing_m, 1.0, 1e-15);
  EXPECT_NEAR(p[1].corner_m[1], -0.5 + 8 * 0.5, 1e-12);

  // a region (metres) keeps the nodes whose centres lie inside
  o = {};
  o.useRegion = true;
  o.regionMin_m = {2.2, -5, 2.6};
  o.regionMax_m = {12.9, 100, 3.9};
  p = output::planSampling({g0, g1}, o);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].first, (std::array<int, 3>{3, 0, 3}));
  EXPECT_EQ(p[0].count, (std::array<int, 3>{10, 12, 1}));
  // level 1 z: parent written [3,4) -> fine global [6,8), centres 2.75 and 3.25 inside [2.6, 3.9]
  EXPECT_EQ(p[1].count[2], 2);
  EXPECT_EQ(p[1].globalFirst[2], 6);
  // x: level 0 nodes 3..12; level 1 (fine global [8,20)) keeps centres in [2.2, 12.9]: all
  EXPECT_EQ(p[1].count[0], 12);
  // a region cutting through a parent cell of level 1 trims level 1 to whole parent cells
  o.regionMin_m[2] = 3.0;  // fine centre 2.75 excluded -> parent cell 3 not whole -> level 1 empty
  EXPECT_EQ(output::planSampling({g0, g1}, o).size(), 1u);
  // a region outside level 1 drops it
  o.regionMin_m = {0, 0, 8.0};
  o.regionMax_m = {20, 20, 9.0};
  EXPECT_EQ(output::planSampling({g0, g1}, o).size(), 1u);

  // a fine level off the parent's cells is refused
  output::LevelGeometry bad = g1;
  bad.node0_m[0] += 0.25;
  EXPECT_THROW(output::planSampling({g0, bad}, {}), std::invalid_argument);
  bad = g1;
  bad.dx_m = 0.4;
  EXPECT_THROW(output::planSampling({g0, bad}, {}), std::invalid_argument);
  o = {};
  o.stride = 0;
  EXPECT_THROW(output::planSampling({g0}, o), std::invalid_argument);
}

// ---- FlowFields on the device, 2 levels, then the .vthb round trip ----------------------------

template <class Exec>
void rotationTwoLevels() {
  const Rotation rot;
  const auto f = frame0();
  kernels::refinement::GridHierarchy<double, Exec> h(twoLevels());
  initRotation(h, rot, f);

  const auto levels = flowSnapshot(h, f, rot.rho0, output::SamplingOptions{});
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].sampling.count, (std::array<int, 3>{12, 10, 8}));
  EXPECT_EQ(levels[1].sampling.count, (std::array<int, 3>{8, 6, 6}));
  EXPECT_EQ(checkRotation(levels, rot, f), 12 * 10 * 8 + 8 * 6 * 6);

  // stride 2 over a sub-region: block means of a linear field are its values at block centres
  output::SamplingOptions o;
  o.stride = 2;
  o.useRegion = true;
  o.regionMin_m = {f.origin_m[0] + 1e-4, f.origin_m[1], f.origin_m[2]};
  o.regionMax_m = {f.origin_m[0] + 1e-3, f.origin_m[1] + 1e-3, f.origin_m[2] + 6e-4};
  const auto coarse = flowSnapshot(h, f, rot.rho0, o);
  ASSERT_EQ(coarse.size(), 2u);
  EXPECT_EQ(coarse[0].sampling.count, (std::array<int, 3>{4, 5, 3}));  // nodes 2..9, 0..9, 0..5
  EXPECT_EQ(coarse[0].sampling.first, (std::array<int, 3>{2, 0, 0}));
  EXPECT_EQ(checkRotation(coarse, rot, f), coarse[0].cells() + coarse[1].cells());

  // write, read back with VTK, check geometry, a known value and the blanking
  const fs::path d = scratch("amr");
  const fs::path file = d / "snap.vthb";
  const auto bytes = output::writeImageLevels(file.string(), levels, 1.25e-3);
  EXPECT_EQ(entries(d), (std::vector<std::string>{"snap", "snap.vthb"}));
  EXPECT_EQ(bytes, output::bytesUnder((d / "snap").string()) + fs::file_size(file));
  EXPECT_FALSE(anyTemporary(d));
  auto amr = readAmr(file);
  ASSERT_TRUE(amr);
  ASSERT_EQ(amr->GetNumberOfLevels(), 2u);
  auto* g0 = vtkUniformGrid::SafeDownCast(amr->GetDataSet(0, 0));
  auto* g1 = vtkUniformGrid::SafeDownCast(amr->GetDataSet(1, 0));
  ASSERT_TRUE(g0 && g1);
  int dims[3];
  double sp[3], org[3];
  g0->GetDimensions(dims);
  g0->GetSpacing(sp);
  g0->GetOrigin(org);
  EXPECT_EQ(dims[0], 13); EXPECT_EQ(dims[1], 11); EXPECT_EQ(dims[2], 9);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sp[a], f.dx_m, 1e-15);
    EXPECT_NEAR(org[a], f.origin_m[a] - 0.5 * f.dx_m, 1e-15);
  }
  g1->GetDimensions(dims);
  g1->GetSpacing(sp);
  g1->GetOrigin(org);
  EXPECT_EQ(dims[0], 9); EXPECT_EQ(dims[1], 7); EXPECT_EQ(dims[2], 7);
  const double lo1[3] = {3 - 0.5, 3 - 0.5, 2 - 0.5};  // first covered parent cell's lower face
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(sp[a], 0.5 * f.dx_m, 1e-15);
    EXPECT_NEAR(org[a], f.origin_m[a] + lo1[a] * f.dx_m, 1e-15);
  }
  // known value: level-0 cell (1, 2, 3) sits at node X = origin + dx (1, 2, 3)
  {
    const int ijk[3] = {1, 2, 3};
    const vtkIdType c = g0->ComputeCellId(const_cast<int*>(ijk));
    double v[3];
    g0->GetCellData()->GetArray("velocity")->GetTuple(c, v);
    const Eigen::Vector3d X(f.origin_m[0] + 1e-4, f.origin_m[1] + 2e-4, f.origin_m[2] + 3e-4);
    const Eigen::Vector3d u = rot.velocity(X);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[a], u[a], 1e-6);
    EXPECT_NEAR(g0->GetCellData()->GetArray("Q")->GetTuple1(c), rot.omega_ps.squaredNorm(),
                1e-5 * rot.omega_ps.squaredNorm());
    EXPECT_NEAR(g0->GetCellData()->GetArray("pressure")->GetTuple1(c), pressureScale(f, rot.rho0) * rot.drho(X),
                1e-5);
  }
  // blanking: exactly the 4 x 3 x 3 coarse cells under level 1
  int hidden = 0;
  for (vtkIdType c = 0; c < g0->GetNumberOfCells(); ++c) hidden += g0->IsCellVisible(c) ? 0 : 1;
  EXPECT_EQ(hidden, 4 * 3 * 3);
  int in[3] = {3, 3, 2}, out1[3] = {2, 3, 2}, out2[3] = {7, 5, 4}, last[3] = {6, 5, 4};
  EXPECT_FALSE(g0->IsCellVisible(g0->ComputeCellId(in)));
  EXPECT_FALSE(g0->IsCellVisible(g0->ComputeCellId(last)));
  EXPECT_TRUE(g0->IsCellVisible(g0->ComputeCellId(out1)));
  EXPECT_TRUE(g0->IsCellVisible(g0->ComputeCellId(out2)));
  for (vtkIdType c = 0; c < g1->GetNumberOfCells(); ++c) ASSERT_TRUE(g1->IsCellVisible(c));
  ASSERT_NE(g0->GetCellData()->GetArray("vtkGhostType"), nullptr);
  EXPECT_EQ(g0->GetCellData()->GetArray("vtkGhostType")->GetTuple1(g0->ComputeCellId(in)),
            double(vtkDataSetAttributes::REFINEDCELL));

  // the strided snapshot also nests (written, read, level count and blanking consistent)
  output::writeImageLevels((d / "coarse.vthb").string(), coarse, 1.25e-3);
  auto amr2 = readAmr(d / "coarse.vthb");
  ASSERT_EQ(amr2->GetNumberOfLevels(), 2u);
  auto* c0 = vtkUniformGrid::SafeDownCast(amr2->GetDataSet(0, 0));
  c0->GetSpacing(sp);
  EXPECT_NEAR(sp[0], 2 * f.dx_m, 1e-15);
  hidden = 0;
  for (vtkIdType c = 0; c < c0->GetNumberOfCells(); ++c) hidden += c0->IsCellVisible(c) ? 0 : 1;
  const auto& cs = coarse[1].sampling;
  EXPECT_EQ(hidden, cs.count[0] * cs.count[1] * cs.count[2] / 8);
  fs::remove_all(d);
}

TEST(FlowFields, SolidBodyRotationTwoLevelsRoundTrip) { rotationTwoLevels<Kokkos::DefaultExecutionSpace>(); }

template <class Exec>
void solidCellsHidden() {
  using Mem = typename Exec::memory_space;
  geometry::LatticeFrame f;
  f.dx_m = 2e-4;
  f.dt_s = 1e-6;
  f.box = kernels::Box{8, 8, 8};
  kernels::PdfField<double, Mem> pdf("wingbeat::test::pdf", f.box);
  const double u_lu[3] = {0.02, -0.01, 0.005};
  kernels::initUniform<double>(Exec(), pdf, 1.0, u_lu);
  Kokkos::View<std::uint8_t*, Mem> mask("mask", f.box.cells());
  const kernels::Box box = f.box;
  Kokkos::parallel_for("wingbeat::test::Cube", Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>({2, 2, 2}, {4, 4, 4}),
                       KOKKOS_LAMBDA(int i, int j, int k) { mask(box.index(i, j, k)) = geometry::kSolid; });
  UnitConverter units;
  units.dx_m = f.dx_m;
  units.dt_s = f.dt_s;
  units.rho0_kgm3 = 1.2;
  auto lv = flowSnapshot(Exec(), pdf, f, units, output::SamplingOptions{}, {}, mask);
  ASSERT_EQ(lv.size(), 1u);
  ASSERT_EQ(lv[0].solid.size(), 512u);
  int solid = 0;
  const double us = f.dx_m / f.dt_s;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        const std::size_t e = std::size_t(lv[0].index(i, j, k));
        const bool inCube = i >= 2 && i < 4 && j >= 2 && j < 4 && k >= 2 && k < 4;
        EXPECT_EQ(lv[0].solid[e], inCube ? 1 : 0);
        solid += lv[0].solid[e];
        if (!inCube) {  // uniform flow: exact velocity, no vorticity, also beside the solid cells
          for (int a = 0; a < 3; ++a) EXPECT_NEAR(lv[0].velocity_mps[3 * e + a], u_lu[a] * us, 1e-6);
          for (int a = 0; a < 3; ++a) EXPECT_NEAR(lv[0].vorticity_ps[3 * e + a], 0.0, 1e-3);
        }
      }
  EXPECT_EQ(solid, 8);
  const fs::path d = scratch("solid");
  output::writeImageLevels((d / "s.vthb").string(), lv, 0.0);
  auto amr = readAmr(d / "s.vthb");
  ASSERT_EQ(amr->GetNumberOfLevels(), 1u);
  auto* g = vtkUniformGrid::SafeDownCast(amr->GetDataSet(0, 0));
  int hiddenCells = 0;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) hiddenCells += g->IsCellVisible(c) ? 0 : 1;
  EXPECT_EQ(hiddenCells, 8);
  int ijk[3] = {3, 2, 3};
  EXPECT_EQ(int(g->GetCellData()->GetArray("vtkGhostType")->GetTuple1(g->ComputeCellId(ijk))) &
                vtkDataSetAttributes::HIDDENCELL,
            vtkDataSetAttributes::HIDDENCELL);
  // stride 2: only the block [2,4)^3 is all solid
  output::SamplingOptions o;
  o.stride = 2;
  lv = flowSnapshot(Exec(), pdf, f, units, o, {}, mask);
  int s2 = 0;
  for (auto v : lv[0].solid) s2 += v;
  EXPECT_EQ(s2, 1);
  EXPECT_EQ(lv[0].solid[std::size_t(lv[0].index(1, 1, 1))], 1);
  fs::remove_all(d);
}

TEST(FlowFields, SolidCellsAreLeftOutAndHidden) { solidCellsHidden<Kokkos::DefaultExecutionSpace>(); }

// ---- wing surface -----------------------------------------------------------------------------

namespace {
struct PolyStats {
  int verts = 0, lines = 0, tris = 0;
  double area = 0;
  Eigen::Vector3d lineEnd[2];
};
PolyStats readPolyStats(const fs::path& p) {
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(p.c_str());
  r->Update();
  vtkPolyData* pd = r->GetOutput();
  PolyStats s;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
    pd->GetCellPoints(c, ids);
    const int type = pd->GetCellType(c);
    if (type == VTK_VERTEX) ++s.verts;
    if (type == VTK_LINE) {
      ++s.lines;
      for (int e = 0; e < 2; ++e) {
        double x[3];
        pd->GetPoint(ids->GetId(e), x);
        s.lineEnd[e] = Eigen::Vector3d(x[0], x[1], x[2]);
      }
    }
    if (type == VTK_TRIANGLE) {
      ++s.tris;
      double a[3], b[3], c3[3];
      pd->GetPoint(ids->GetId(0), a);
      pd->GetPoint(ids->GetId(1), b);
      pd->GetPoint(ids->GetId(2), c3);
      const Eigen::Vector3d A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), C(c3[0], c3[1], c3[2]);
      s.area += 0.5 * (B - A).cross(C - A).norm();
    }
  }
  return s;
}
}  // namespace

TEST(WingSurface, TriangulatedAreaAndHingeInPose) {
  const fs::path d = scratch("wing");
  // non-convex L-shaped outline (mm), clockwise on purpose: area 4 x 1 + 1 x 2 = 6 mm^2
  const std::vector<geometry::Point2> L = {{0, 0}, {0, 3e-3}, {1e-3, 3e-3}, {1e-3, 1e-3}, {4e-3, 1e-3}, {4e-3, 0}};
  const auto pose = geometry::Pose::fromEulerZYX(0.3, -0.7, 0.2, Eigen::Vector3d(0.01, 0.02, 0.03));
  auto w = output::WingSurface::fromPolygon(L, pose);
  EXPECT_NEAR(w.area_m2(), 6e-6, 1e-18);
  w.pressureJump_Pa.assign(w.triangles.size(), 1.5);
  const auto bytes = output::writeWingSurfaceVtp((d / "w.vtp").string(), w, 0.1);
  EXPECT_EQ(bytes, fs::file_size(d / "w.vtp"));
  EXPECT_EQ(entries(d), std::vector<std::string>{"w.vtp"});
  auto s = readPolyStats(d / "w.vtp");
  EXPECT_EQ(s.verts, 1);
  EXPECT_EQ(s.lines, 1);
  EXPECT_EQ(s.tris, 4);  // n - 2 triangles for a simple hexagon
  EXPECT_NEAR(s.area, 6e-6, 1e-15);
  // hinge from O = T to the tip station R = 4 mm along the body y axis
  EXPECT_NEAR((s.lineEnd[0] - pose.translation_m).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.lineEnd[1] - (pose.translation_m + pose.rotation.col(1) * 4e-3)).norm(), 0.0, 1e-15);

  // benchmark planform: area of its triangulation equals the planform's (outline) area
  const auto er = geometry::Planform::named("eristalis");
  const auto we = output::WingSurface::fromPlanform(er, pose);
  output::writeWingSurfaceVtp((d / "e.vtp").string(), we, 0.0);
  s = readPolyStats(d / "e.vtp");
  EXPECT_NEAR(s.area / er.properties().area_m2, 1.0, 1e-4);  // outline polygon is 3e-5 short of the law
  EXPECT_NEAR((s.lineEnd[1] - s.lineEnd[0]).norm(), er.properties().span_m, 1e-12);
  // a self-intersecting outline is refused
  EXPECT_THROW(output::WingSurface::fromPolygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, pose), std::invalid_argument);
  fs::remove_all(d);
}

// ---- schedule ---------------------------------------------------------------------------------

TEST(SnapshotSchedule, StepsAndPhases) {
  output::SnapshotSchedule s;
  s.everySteps = 40;
  std::vector<int> got;
  for (int n = 0; n <= 100; ++n)
    if (s.due(n, 0.01)) got.push_back(n);
  EXPECT_EQ(got, (std::vector<int>{0, 40, 80}));
  // every period at phases 0 and 1/4, dt dividing T
  s = {};
  s.everyPeriods = 1;
  s.phases = {0.0, 0.25};
  s.period_s = 1.0;
  got.clear();
  for (int n = 0; n <= 200; ++n)
    if (s.due(n, 0.01)) got.push_back(n);
  EXPECT_EQ(got, (std::vector<int>{0, 25, 100, 125, 200}));
  // dt not dividing T: the first step at or after each target; every 2 periods; start at 1 T
  s.everyPeriods = 2;
  s.phases = {0.5};
  s.start_s = 1.0;
  got.clear();
  for (int n = 0; n <= 200; ++n)
    if (s.due(n, 0.03)) got.push_back(n);
  // targets 0.5 (before start: skipped), 2.5, 4.5 -> steps ceil(2.5/0.03) = 84, ceil(4.5/0.03) = 150
  EXPECT_EQ(got, (std::vector<int>{84, 150}));
  s.period_s = 0;
  EXPECT_THROW(s.due(30, 0.1), std::invalid_argument);
}

// ---- the folder: snapshots + .pvd series ------------------------------------------------------

namespace {
std::vector<std::pair<double, std::string>> readPvd(const fs::path& p) {
  std::vector<std::pair<double, std::string>> e;
  const std::string xml = slurp(p);
  const std::regex ds("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), ds); it != std::sregex_iterator(); ++it)
    e.emplace_back(std::stod((*it)[1]), (*it)[2]);
  return e;
}
}  // namespace

template <class Exec>
void seriesFolder() {
  const Rotation rot;
  const auto f = frame0();
  kernels::refinement::GridHierarchy<double, Exec> h(twoLevels());
  initRotation(h, rot, f);
  const fs::path d = scratch("series");
  output::FlowSnapshotWriter writer((d / "vtk").string());
  const auto planform = geometry::Planform::named("honeybee", 40);
  const double times[3] = {0.0, 2.5e-4, 5.0e-4};
  std::uintmax_t flowBytes = 0;
  for (int n = 0; n < 3; ++n) {
    const auto levels = flowSnapshot(h, f, rot.rho0, writer.options().sampling);
    const auto wing = output::WingSurface::fromPlanform(
        planform, geometry::Pose::fromEulerZYX(0.5 * n, 0.1, 0.0, rot.centre_m));
    const auto b = writer.write(times[n], levels, wing);
    EXPECT_GT(b.flow, 1000u);
    EXPECT_GT(b.wing, 100u);
    flowBytes += b.flow;
  }
  EXPECT_EQ(writer.snapshots(), 3);
  const fs::path v = d / "vtk";
  for (const char* name : {"flow.pvd", "wing.pvd"}) {
    const auto e = readPvd(v / name);
    ASSERT_EQ(e.size(), 3u) << name;
    for (int n = 0; n < 3; ++n) {
      EXPECT_DOUBLE_EQ(e[n].first, times[n]);
      EXPECT_TRUE(fs::exists(v / e[n].second)) << e[n].second;
    }
  }
  EXPECT_EQ(readPvd(v / "flow.pvd")[2].second, "flow_000002.vthb");
  // the ParaView file-series index lists the same files and times
  for (const char* name : {"flow.vthb.series", "wing.vtp.series"}) {
    const auto j = nlohmann::json::parse(slurp(v / name));
    EXPECT_EQ(j["file-series-version"], "1.0");
    ASSERT_EQ(j["files"].size(), 3u) << name;
    for (int n = 0; n < 3; ++n) {
      EXPECT_DOUBLE_EQ(j["files"][n]["time"].get<double>(), times[n]);
      EXPECT_TRUE(fs::exists(v / j["files"][n]["name"].get<std::string>()));
    }
  }
  auto amr = readAmr(v / "flow_000001.vthb");
  EXPECT_EQ(amr->GetNumberOfLevels(), 2u);
  EXPECT_EQ(readPolyStats(v / "wing_000002.vtp").verts, 1);
  std::uintmax_t onDisk = 0;
  for (int n = 0; n < 3; ++n) {
    const std::string id = "00000" + std::to_string(n);
    onDisk += fs::file_size(v / ("flow_" + id + ".vthb")) + output::bytesUnder((v / ("flow_" + id)).string());
  }
  EXPECT_EQ(flowBytes, onDisk);
  EXPECT_FALSE(anyTemporary(v));
  fs::remove_all(d);
}

TEST(FlowSnapshotWriter, FolderWithPvdSeries) { seriesFolder<Kokkos::DefaultExecutionSpace>(); }

// ---- render_vortices.py -----------------------------------------------------------------------

namespace {
int runCommand(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A Gaussian Q tube along z through both levels: Q = Q0 exp(-rho^2 / sigma^2), rho the
/// distance from the axis x = y = 11.5 dx0; swirl velocity for the colours.
output::ImageLevel gaussianTube(const output::LevelSampling& s, double axis_m, double sigma_m, double Q0) {
  output::ImageLevel lv;
  lv.sampling = s;
  lv.allocate(false);
  for (int k = 0; k < s.count[2]; ++k)
    for (int j = 0; j < s.count[1]; ++j)
      for (int i = 0; i < s.count[0]; ++i) {
        const auto c = s.centre_m(i, j, k);
        const double x = c[0] - axis_m, y = c[1] - axis_m, r2 = x * x + y * y;
        const std::size_t e = std::size_t(lv.index(i, j, k));
        lv.qCriterion_ps2[e] = float(Q0 * std::exp(-r2 / (sigma_m * sigma_m)));
        lv.velocity_mps[3 * e + 0] = float(-100 * y);
        lv.velocity_mps[3 * e + 1] = float(100 * x);
        lv.vorticity_ps[3 * e + 2] = 200.f;
      }
  return lv;
}
}  // namespace

TEST(RenderVortices, QIsosurfaceOfAGaussianTube) {
  std::string out;
  const std::string script = std::string(WINGBEAT_SOURCE_DIR) + "/output/render_vortices.py";
  if (runCommand("/usr/bin/python3 -c 'import vtk, numpy'", out) != 0)
    GTEST_SKIP() << "/usr/bin/python3 with vtk (python3-vtk9) and numpy is not available: " << out;
  if (!std::getenv("DISPLAY") && runCommand("command -v xvfb-run", out) != 0)
    GTEST_SKIP() << "no DISPLAY and no xvfb-run: Debian's VTK 9.1 renders only through X11/GLX "
                    "(no EGL/OSMesa window); install xvfb to run this test";
  const double dx = 1e-3, sigma = 3 * dx, Q0 = 4e4, axis = 11.5 * dx, qiso = 0.3 * Q0;
  output::LevelGeometry g0{{0, 0, 0}, dx, {24, 24, 16}};
  output::LevelGeometry g1{{(8 - 0.25) * dx, (8 - 0.25) * dx, (4 - 0.25) * dx}, 0.5 * dx, {16, 16, 16}};
  const auto plan = output::planSampling({g0, g1}, {});
  ASSERT_EQ(plan.size(), 2u);
  std::vector<output::ImageLevel> levels{gaussianTube(plan[0], axis, sigma, Q0), gaussianTube(plan[1], axis, sigma, Q0)};
  const fs::path d = scratch("render");
  output::FlowSnapshotWriter writer((d / "vtk").string());
  auto wing = output::WingSurface::fromPolygon({{0, 0}, {6e-3, 0}, {6e-3, 2e-3}, {0, 2e-3}},
                                               geometry::Pose::fromEulerZYX(0, 0, 0, Eigen::Vector3d(4e-3, 4e-3, 8e-3)));
  writer.write(0.0, levels, wing);
  const fs::path png = d / "q.png";
  const int rc = runCommand("/usr/bin/python3 " + script + " " + (d / "vtk").string() + " --q " + std::to_string(qiso) +
                                " --size 400x300 --json --out " + png.string(),
                            out);
  if (rc == 3) GTEST_SKIP() << "rendering is not possible here: " << out;
  ASSERT_EQ(rc, 0) << out;
  // last line of stdout is the JSON report
  const auto brace = out.rfind("\n{");
  const auto info = nlohmann::json::parse(out.substr(brace == std::string::npos ? out.find('{') : brace + 1));
  EXPECT_EQ(info["levels"].get<int>(), 2);
  EXPECT_GT(info["triangles"].get<int>(), 100);
  EXPECT_GT(info["foreground_fraction"].get<double>(), 0.01);
  // the isosurface is the cylinder rho = sigma sqrt(ln(Q0/Qiso)) around the axis
  const double rstar = sigma * std::sqrt(std::log(Q0 / qiso));
  const auto b = info["bounds"];
  EXPECT_NEAR(b[0].get<double>(), axis - rstar, 0.25 * dx);
  EXPECT_NEAR(b[1].get<double>(), axis + rstar, 0.25 * dx);
  EXPECT_NEAR(b[2].get<double>(), axis - rstar, 0.25 * dx);
  EXPECT_NEAR(b[3].get<double>(), axis + rstar, 0.25 * dx);
  // PNG signature
  std::ifstream f(png, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  fs::remove_all(d);
}

// ---- writeImageLevelPieces ---------------------------------------------------------------------
// On one process (vtkDummyController) the piece writer goes through the same gather, shared
// temporary folder and parallel VTK writer as on several ranks (those: tests/parallel); the
// file it writes reads back with the serial writer's cells and AMR box.

TEST(VtkImageLevelPieces, OneProcessReadsBackAsTheSerialWriter) {
  output::LevelGeometry g;
  g.node0_m = {0.5e-3, 0.5e-3, 0.5e-3};
  g.dx_m = 1e-3;
  g.n = {12, 10, 8};
  output::SamplingOptions o;
  o.stride = 2;
  const auto s = output::planSampling({g}, o).at(0);
  const auto lv = gaussianTube(s, 6e-3, 2e-3, 1e4);
  const fs::path d = scratch("vtk_pieces");
  output::writeImageLevels((d / "serial.vthb").string(), {lv}, 0.25);
  vtkNew<vtkDummyController> one;
  const auto bytes = output::writeImageLevelPieces((d / "pieces.vthb").string(), lv, 0.25, one);
  EXPECT_EQ(bytes, output::bytesUnder((d / "pieces").string()) + fs::file_size(d / "pieces.vthb"));
  EXPECT_TRUE(fs::exists(d / "pieces" / "pieces_0.vti"));
  EXPECT_FALSE(anyTemporary(d));
  const auto a = readAmr(d / "serial.vthb"), b = readAmr(d / "pieces.vthb");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(b->GetNumberOfLevels(), 1u);
  ASSERT_EQ(b->GetNumberOfDataSets(0), 1u);
  const auto ba = a->GetAMRBox(0, 0), bb = b->GetAMRBox(0, 0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ba.GetLoCorner()[k], bb.GetLoCorner()[k]);
    EXPECT_EQ(ba.GetHiCorner()[k], bb.GetHiCorner()[k]);
  }
  for (const char* name : {"velocity", "pressure", "vorticity", "Q"}) {
    vtkDataArray* x = a->GetDataSet(0, 0)->GetCellData()->GetArray(name);
    vtkDataArray* y = b->GetDataSet(0, 0)->GetCellData()->GetArray(name);
    ASSERT_TRUE(x && y) << name;
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues());
    for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i) ASSERT_EQ(x->GetVariantValue(i).ToDouble(), y->GetVariantValue(i).ToDouble());
  }
}

TEST(VtkImageLevelPieces, TwoLevelsOnOneProcessBlankAsTheSerialWriter) {
  output::LevelGeometry g0, g1;
  g0.node0_m = {0.5e-3, 0.5e-3, 0.5e-3};
  g0.dx_m = 1e-3;
  g0.n = {12, 10, 8};
  g1.dx_m = 0.5e-3;
  g1.node0_m = {4.25e-3, 3.25e-3, 2.25e-3};  // level-0 cells 4.., 3.., 2.. refined
  g1.n = {8, 6, 4};
  const auto plan = output::planSampling({g0, g1}, output::SamplingOptions{});
  ASSERT_EQ(plan.size(), 2u);
  const std::vector<output::ImageLevel> levels{gaussianTube(plan[0], 6e-3, 2e-3, 1e4),
                                               gaussianTube(plan[1], 6e-3, 2e-3, 1e4)};
  const fs::path d = scratch("vtk_pieces_levels");
  output::writeImageLevels((d / "serial.vthb").string(), levels, 0.5);
  vtkNew<vtkDummyController> one;
  (void)output::writeImageLevelPieces((d / "pieces.vthb").string(), levels, 0.5, one);
  const auto a = readAmr(d / "serial.vthb"), b = readAmr(d / "pieces.vthb");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(b->GetNumberOfLevels(), 2u);
  for (unsigned l = 0; l < 2; ++l)
    for (const char* name : {"velocity", "Q", "vtkGhostType"}) {
      vtkDataArray* x = a->GetDataSet(l, 0)->GetCellData()->GetArray(name);
      vtkDataArray* y = b->GetDataSet(l, 0)->GetCellData()->GetArray(name);
      ASSERT_TRUE(x && y) << name;
      ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues());
      for (vtkIdType i = 0; i < x->GetNumberOfValues(); ++i)
        ASSERT_EQ(x->GetVariantValue(i).ToDouble(), y->GetVariantValue(i).ToDouble()) << name << " level " << l;
    }
  // the covered level-0 cells are blanked: 4 x 3 x 2 of them
  vtkDataArray* ghost = b->GetDataSet(0, 0)->GetCellData()->GetArray("vtkGhostType");
  int refined = 0;
  for (vtkIdType i = 0; i < ghost->GetNumberOfValues(); ++i) refined += int(ghost->GetVariantValue(i).ToInt()) & 8 ? 1 : 0;
  EXPECT_EQ(refined, 4 * 3 * 2);
}

TEST(VtkImageLevelPieces, NoCellsAnywhereRefused) {
  output::ImageLevel empty;
  empty.sampling.stride = 1;
  vtkNew<vtkDummyController> one;
  EXPECT_THROW(output::writeImageLevelPieces((scratch("vtk_pieces_empty") / "f.vthb").string(), empty, 0.0, one),
               std::invalid_argument);
  EXPECT_THROW(output::writeImageLevelPieces((scratch("vtk_pieces_empty") / "f.vti").string(), empty, 0.0, one),
               std::invalid_argument);
}
