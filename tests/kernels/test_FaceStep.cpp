// Tests: kernels/boundary/FaceStep.hpp — the split step (SIMD face rows, the other rows by the
// bulk kernel or, with x faces, the row kernel with the x face rule at the row ends) gives the values of the reference order (bulk over every
// row, then the scalar WallStreamCollide over every face cell) for a random state, all face
// kinds (moving wall, moving inlet, outflow, periodic; each x face kind at the row ends) and
// the absorbing layer fused in, with
// rows shorter and longer than a SIMD pack; the step by plane ranges equals the whole step bit
// for bit and leaves planes outside the ranges alone; and the fused sponge's sigma equals the
// listed one (kernels/boundary/Sponge.hpp) on every cell.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <cstring>
#include <random>
#include <utility>
#include "kernels/boundary/FaceStep.hpp"
#include "kernels/collision/Cumulant.hpp"

using namespace wingbeat::kernels;

namespace {

/// Every stored value of `a` uniform in [-0.02, 0.02] (deviations from the weights).
template <class Field>
void randomState(Field& a, unsigned seed) {
  auto h = Kokkos::create_mirror_view(a.storage);
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = typename Field::value_type(u(g));
  Kokkos::deep_copy(a.storage, h);
}

template <class T>
double splitMinusReference(const Box& b, const FaceSet& faces, bool sponge) {
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  PdfField<T, Mem> a("a", b), ref("ref", b), out("out", b);
  randomState(a, 3);
  CollisionParams<T> p;
  p.omega = T(1.0 / 0.57);
  SpongeSpec ss;
  ss.cells = sponge ? 3 : 0;
  ss.strength = 0.2;
  ss.velocity[0] = 0.01;
  const auto sp = makeSpongeProfile<T, Mem>(b, faces, ss);
  using Op = Cumulant;
  // reference order
  streamCollide<T, Op>(Exec{}, a, ref, p, sp);
  const auto cells = wallCells(b, faces);
  Kokkos::View<int*, Mem> cv("cells", cells.size());
  auto hc = Kokkos::create_mirror_view(cv);
  for (std::size_t i = 0; i < cells.size(); ++i) hc(i) = cells[i];
  Kokkos::deep_copy(cv, hc);
  WallStreamCollide<T, Op, Mem> k{a.f, ref.f, cv, b, {}, {}, p};
  for (int f = 0; f < 6; ++f) {
    k.wall[f] = int(faces.kind[f]);
    for (int d = 0; d < 3; ++d) k.uw[f][d] = T(faces.velocity[f][d]);
  }
  k.sponge = sp;
  Kokkos::parallel_for("test::walls", Kokkos::RangePolicy<Exec>(0, cells.size()), k);
  // split
  FaceStep<T, Exec> fs(b, faces, FaceProfiles<T, Mem>{});
  EXPECT_EQ(fs.cellCount(), std::int64_t(cells.size()));
  fs.template bulk<Op>(Exec{}, a, out, p, sp);
  fs.template run<Op>(Exec{}, a, out, p, sp);
  Kokkos::fence();
  auto r = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, ref.storage);
  auto o = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, out.storage);
  double worst = 0;
  for (int n = 0; n < 27; ++n)
    for (int c = 0; c < b.cells(); ++c) {
      const std::size_t i = PdfField<T, Mem>::guard + n * a.stride + c;
      worst = std::max(worst, std::abs(double(r(i)) - double(o(i))));
    }
  return worst;
}

FaceSet mixedFaces(bool periodicX) {
  FaceSet f;
  f.kind[0] = periodicX ? FaceKind::Periodic : FaceKind::Wall;
  f.kind[1] = periodicX ? FaceKind::Periodic : FaceKind::VelocityInlet;
  f.kind[2] = FaceKind::Wall;
  f.kind[3] = FaceKind::VelocityInlet;
  f.kind[4] = FaceKind::Outflow;
  f.kind[5] = FaceKind::Wall;
  f.velocity[2][0] = 0.03;
  f.velocity[3][1] = -0.02;
  f.velocity[5][2] = 0.01;
  if (!periodicX) f.velocity[1][0] = 0.02;
  return f;
}

}  // namespace

TEST(FaceStep, SplitEqualsScalarReferenceDouble) {
  for (bool px : {false, true})
    for (bool sponge : {false, true}) {
      EXPECT_LT(splitMinusReference<double>(Box{19, 7, 6}, mixedFaces(px), sponge), 1e-15) << px << sponge;
      EXPECT_LT(splitMinusReference<double>(Box{5, 6, 7}, mixedFaces(px), sponge), 1e-15) << px << sponge;
    }
}

TEST(FaceStep, SplitEqualsScalarReferenceFloat) {
  for (bool px : {false, true}) {
    EXPECT_LT(splitMinusReference<float>(Box{37, 6, 5}, mixedFaces(px), true), 1e-7) << px;
    EXPECT_LT(splitMinusReference<float>(Box{16, 5, 6}, mixedFaces(px), true), 1e-7) << px;
  }
}

TEST(FaceStep, RowEndsOfOutflowAndMovingWallXFaces) {
  // the row-end rules of the other x face kinds: outflow at x = 0, a moving wall at x = nx - 1
  FaceSet f = mixedFaces(false);
  f.kind[0] = FaceKind::Outflow;
  f.kind[1] = FaceKind::Wall;
  f.velocity[1][0] = 0.01, f.velocity[1][1] = -0.02, f.velocity[1][2] = 0.015;
  for (bool sponge : {false, true}) EXPECT_LT(splitMinusReference<double>(Box{21, 6, 5}, f, sponge), 1e-15) << sponge;
  EXPECT_LT(splitMinusReference<float>(Box{37, 6, 5}, f, true), 1e-7);
}

TEST(FaceStep, PlaneRangesGiveTheWholeStepBitForBit) {
  // the planes next to a neighbour first, then the others, as a decomposed block steps them
  // (src/parallel/mpi/SlabBodyFlow.hpp); plane 0 in no range keeps its old values
  using T = float;
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  for (bool px : {false, true}) {
    const Box b{19, 7, 8};
    const FaceSet faces = mixedFaces(px);
    PdfField<T, Mem> a("a", b), whole("whole", b), parts("parts", b);
    randomState(a, 5);
    Kokkos::deep_copy(parts.storage, T(7));
    CollisionParams<T> p;
    p.omega = T(1.0 / 0.57);
    SpongeSpec ss;
    ss.cells = 2, ss.strength = 0.2;
    const auto sp = makeSpongeProfile<T, Mem>(b, faces, ss);
    FaceStep<T, Exec> fs(b, faces, FaceProfiles<T, Mem>{});
    ASSERT_TRUE(fs.stepsPlanes());
    fs.template bulk<Cumulant>(Exec{}, a, whole, p, sp);
    fs.template run<Cumulant>(Exec{}, a, whole, p, sp);
    for (const auto& [z0, z1] : {std::pair{1, 2}, std::pair{6, 8}, std::pair{2, 6}}) {
      fs.template bulk<Cumulant>(Exec{}, a, parts, p, sp, z0, z1);
      fs.template run<Cumulant>(Exec{}, a, parts, p, sp, z0, z1);
    }
    Kokkos::fence();
    auto w = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, whole.storage);
    auto q = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, parts.storage);
    int differ = 0, kept = 0;
    for (int n = 0; n < 27; ++n)
      for (int c = 0; c < b.cells(); ++c) {
        const std::size_t i = PdfField<T, Mem>::guard + n * a.stride + c;
        if (c / (b.nx * b.ny) == 0) kept += q(i) == T(7) ? 1 : 0;
        else differ += std::memcmp(&w(i), &q(i), sizeof(T)) != 0 ? 1 : 0;
      }
    EXPECT_EQ(differ, 0) << px;
    EXPECT_EQ(kept, 27 * b.nx * b.ny) << px;
  }
}

TEST(FaceStep, FusedSpongeSigmaEqualsListedSigma) {
  const Box b{12, 9, 10};
  FaceSet faces = mixedFaces(true);
  SpongeSpec s;
  s.cells = 4;
  s.strength = 0.3;
  std::vector<int> cells;
  std::vector<double> sigma;
  spongeCells(b, faces, s, cells, sigma);
  const auto p = makeSpongeProfile<float, Kokkos::HostSpace>(b, faces, s);
  std::vector<float> want(b.cells(), 0.0f);
  for (std::size_t i = 0; i < cells.size(); ++i) want[cells[i]] = float(sigma[i]);
  int bad = 0;
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) bad += p.sigma(x, y, z) != want[b.index(x, y, z)];
  EXPECT_EQ(bad, 0);
  EXPECT_TRUE(p.on);
}
