// Tests: kernels/boundary/InletProfile.hpp and its use in kernels/boundary/FaceBoundary.hpp —
//  - faceCellIndex numbers the cells of every face 0..count-1 exactly once;
//  - a profile holding the face velocity in every cell reproduces the uniform face bit for bit,
//    for a VelocityInlet and for a moving Wall (the existing behaviour is kept);
//  - plane Poiseuille flow driven by a parabolic bounce-back velocity inlet (a Wall face with
//    the profile u(y) = 4 U y (H - y) / H^2 normal to it, halfway side walls, H = ny cells,
//    y = j + 1/2): halfway down the channel the mass flux density rho u_x matches the analytic
//    profile within 0.2 % of U and the cross-flow is below 0.1 % of U; in the first cells next
//    to the inlet, within 2 % of U (the lattice's own profile forms there); everywhere the mass
//    flux sum(rho u_x) equals the flux of the sampled profile within 0.1 % (the bounce-back
//    inlet fixes it exactly). A profile sampled at y = j instead of the cell centres would be
//    off by 12 % of U in the cells next to the walls;
//  - a profile on a face that is neither an inlet nor a wall, or of the wrong size, is rejected.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <array>
#include <cmath>
#include <set>
#include "kernels/refinement/GridHierarchy.hpp"
#include "kernels/stream/UniformLattice.hpp"

using namespace wingbeat::kernels;

namespace {

using Exec = Kokkos::DefaultExecutionSpace;

void faceIndexIsBijective() {
  const Box b{3, 4, 5};
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const int fixed = face % 2 == 0 ? 0 : (axis == 0 ? b.nx : axis == 1 ? b.ny : b.nz) - 1;
    std::set<int> seen;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const int on[3] = {x, y, z};
          if (on[axis] != fixed) continue;
          const int i = faceCellIndex(b, face, x, y, z);
          EXPECT_GE(i, 0);
          EXPECT_LT(i, faceCellCount(b, face));
          seen.insert(i);
        }
    EXPECT_EQ(int(seen.size()), faceCellCount(b, face)) << "face " << face;
  }
}

FaceSet channelFaces(double u) {
  FaceSet f;
  f.kind[0] = FaceKind::VelocityInlet;
  f.velocity[0][0] = u;
  f.kind[1] = FaceKind::Outflow;
  f.kind[2] = FaceKind::Wall;
  f.kind[3] = FaceKind::Wall;
  return f;
}

template <class T>
void constantProfileIsUniformFace(FaceKind kind) {
  const Box b{12, 6, 5};
  const double u = 0.04;
  FaceSet uniform = channelFaces(u);
  uniform.kind[0] = kind;
  FaceSet profiled = uniform;
  setFaceProfile(profiled, b, 0, kind, [&](int, int) { return std::array<double, 3>{u, 0.0, 0.0}; });
  UniformLattice<T, Exec> a(b, uniform, CollisionKind::Cumulant), p(b, profiled, CollisionKind::Cumulant);
  const double zero[3] = {0, 0, 0};
  initUniform<T>(a.space(), a.state(), 1.0, zero);
  initUniform<T>(p.space(), p.state(), 1.0, zero);
  CollisionParams<T> params;
  params.omega = T(1.0 / 0.7);
  for (int s = 0; s < 40; ++s) {
    a.step(params);
    p.step(params);
  }
  a.fence();
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, a.state().storage);
  auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, p.state().storage);
  int differ = 0;
  for (std::size_t i = 0; i < ha.extent(0); ++i)
    if (ha(i) != hp(i)) ++differ;
  EXPECT_EQ(differ, 0);
  // and the flow did move: the profile is not a no-op
  double moved = 0;
  for (std::size_t i = 0; i < ha.extent(0); ++i) moved = std::max(moved, std::abs(double(ha(i))));
  EXPECT_GT(moved, 1e-3);
}

template <class T>
void parabolicInletGivesPoiseuille() {
  const int nx = 32, ny = 16;
  const Box b{nx, ny, 1};
  const double U = 0.02, H = ny, tau = 0.8;
  auto exact = [&](double y) { return 4 * U * y * (H - y) / (H * H); };
  FaceSet faces = channelFaces(0.0);
  // x faces: tangential (a, b) = (y, z); bounce-back velocity inlet
  setFaceProfile(faces, b, 0, FaceKind::Wall, [&](int j, int) { return std::array<double, 3>{exact(j + 0.5), 0.0, 0.0}; });
  double sampledFlux = 0;
  for (int j = 0; j < ny; ++j) sampledFlux += exact(j + 0.5);
  UniformLattice<T, Exec> lat(b, faces, CollisionKind::Cumulant);
  const double zero[3] = {0, 0, 0};
  initUniform<T>(lat.space(), lat.state(), 1.0, zero);
  CollisionParams<T> params;
  params.omega = T(1.0 / tau);
  const double nu = (tau - 0.5) / 3;
  // the channel's slowest shear mode decays as exp(-pi^2 nu t / H^2): after 1.5 H^2/nu it is
  // down to e^-15 ~ 4e-7 of its start, far below the 0.1 % of U checked
  const int steps = int(1.5 * H * H / nu);
  for (int s = 0; s < steps; ++s) lat.step(params);
  MacroFields<typename Exec::memory_space> m(b.cells(), false);
  computeMacro<T>(lat.space(), lat.state(), m, zero);
  lat.fence();
  auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.u);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, m.rho);
  for (int x : {0, 4, nx / 2}) {
    const bool developed = x >= nx / 2;
    double worst = 0, flux = 0, worstV = 0;
    for (int j = 0; j < ny; ++j) {
      const int c = b.index(x, j, 0);
      // mass flux density rho u: the inlet fixes it; the density level itself floats (~1.5 %
      // here) because the zero-gradient outflow sets no pressure
      worst = std::max(worst, std::abs(rho(c) * u(c, 0) - exact(j + 0.5)));
      worstV = std::max(worstV, std::abs(rho(c) * u(c, 1)));
      flux += rho(c) * u(c, 0);
    }
    EXPECT_NEAR(flux / sampledFlux, 1.0, 0.001) << "x = " << x;
    // a few cells next to the inlet the lattice's own Poiseuille profile forms (the
    // bounce-back inlet controls the mass flux, not the near-wall shear): 2 % of U there
    EXPECT_LT(worst / U, developed ? 0.002 : 0.02) << "x = " << x;
    if (developed) {
      EXPECT_LT(worstV / U, 0.001) << "x = " << x;
    }
  }
}

/// Level 0 of a nested grid runs its faces through the same face stage as the uniform grid,
/// so an inlet profile there must act: the face's own velocity is zero and only the profile
/// carries the inflow. Reference: the same hierarchy with the uniform face velocity, bit for bit.
template <class T>
void nestedLevelZeroHonoursProfile() {
  using wingbeat::kernels::refinement::GridHierarchy;
  using wingbeat::kernels::refinement::HierarchySpec;
  using wingbeat::kernels::refinement::LevelBox;
  const double u = 0.04;
  HierarchySpec spec;
  spec.tau0 = 0.7;
  LevelBox l0, l1;
  l0.n[0] = 12; l0.n[1] = 8; l0.n[2] = 8;
  l1.origin[0] = 4; l1.origin[1] = 2; l1.origin[2] = 2;
  l1.n[0] = 8; l1.n[1] = 8; l1.n[2] = 8;
  spec.levels = {l0, l1};
  spec.faces = channelFaces(u);
  HierarchySpec profiled = spec;
  profiled.faces.velocity[0][0] = 0.0;
  setFaceProfile(profiled.faces, Box{l0.n[0], l0.n[1], l0.n[2]}, 0, FaceKind::VelocityInlet,
                 [&](int, int) { return std::array<double, 3>{u, 0.0, 0.0}; });
  GridHierarchy<T, Exec> a(spec), p(profiled);
  const auto rest = [](const double*, double& rho, double v[3], double grad[9]) {
    rho = 1.0;
    for (int d = 0; d < 3; ++d) v[d] = 0;
    for (int d = 0; d < 9; ++d) grad[d] = 0;
  };
  a.initialise(rest);
  p.initialise(rest);
  for (int s = 0; s < 20; ++s) {
    a.step();
    p.step();
  }
  Kokkos::fence();
  for (int l = 0; l < 2; ++l) {
    auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, a.state(l).storage);
    auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, p.state(l).storage);
    int differ = 0;
    for (std::size_t i = 0; i < ha.extent(0); ++i)
      if (ha(i) != hp(i)) ++differ;
    EXPECT_EQ(differ, 0) << "level " << l;
  }
}

void badProfilesAreRejected() {
  const Box b{4, 3, 2};
  FaceSet f = channelFaces(0.01);
  f.profile[0] = std::vector<double>(5, 0.0);  // needs 3 * 3 * 2
  EXPECT_THROW((FaceProfiles<double, Exec::memory_space>::make(b, f)), std::invalid_argument);
  FaceSet g = channelFaces(0.01);
  g.profile[1] = std::vector<double>(3 * 3 * 2, 0.0);  // outflow face
  EXPECT_THROW((FaceProfiles<double, Exec::memory_space>::make(b, g)), std::invalid_argument);
  FaceSet ok = channelFaces(0.01);
  ok.profile[0] = std::vector<double>(3 * 3 * 2, 0.0);
  EXPECT_NO_THROW((FaceProfiles<double, Exec::memory_space>::make(b, ok)));
}

}  // namespace

TEST(InletProfile, FaceIndexIsBijective) { faceIndexIsBijective(); }
TEST(InletProfile, ConstantProfileIsUniformInletDouble) { constantProfileIsUniformFace<double>(FaceKind::VelocityInlet); }
TEST(InletProfile, ConstantProfileIsUniformInletFloat) { constantProfileIsUniformFace<float>(FaceKind::VelocityInlet); }
TEST(InletProfile, ConstantProfileIsUniformMovingWall) { constantProfileIsUniformFace<double>(FaceKind::Wall); }
TEST(InletProfile, BounceBackParabolicInletGivesPoiseuille) { parabolicInletGivesPoiseuille<double>(); }
TEST(InletProfile, NestedLevelZeroHonoursProfile) { nestedLevelZeroHonoursProfile<double>(); }
TEST(InletProfile, BadProfilesAreRejected) { badProfilesAreRejected(); }
