// Tests: kernels/refinement/LagravaInterface.hpp (ExplodeRescaled, RestrictLanes, RestrictPointLanes),
// QuadraticChildren.hpp, HermiteLanes.hpp — the lane form of the rescaled explosion (parents
// of an x- or y-run on the lanes, time blend of the stencil, Hermite rescaling over the lanes) equals the direct per-child
// form (tests/kernels/ExplodeRescaledReference.hpp) on random coarse fields, both time
// levels and a non-trivial rescaling, to round-off: max |difference| below 1e-6 (float) and
// 1e-13 (double) of the field's largest |f~|. quadraticChildren reproduces the profile of a
// quadratic exactly (weights of the constant, linear and quadratic monomials). RestrictLanes
// and RestrictPointLanes (8 covered cells of an x-row per work item, partial last chunk
// included) equal Restrict and RestrictPoint to the same tolerances.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include "tests/kernels/NestOf.hpp"
#include "kernels/lattice/DeviceIndexList.hpp"
#include "kernels/refinement/LagravaInterface.hpp"
#include "tests/kernels/ExplodeRescaledReference.hpp"

using namespace wingbeat::kernels;
using namespace wingbeat::kernels::refinement;

namespace {

/// Largest |a - b| over two device arrays; `written` gets the largest |b|.
template <class V>
double maxDifference(const V& a, const V& b, double& written) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, b);
  double err = 0;
  written = 0;
  for (std::size_t i = 0; i < ha.extent(0); ++i) {
    err = std::max(err, std::abs(double(ha(i)) - double(hb(i))));
    written = std::max(written, std::abs(double(hb(i))));
  }
  return err;
}

/// W: lanes (ring parents of one x-run) per work item: the CPU width, or 1 as on GPUs.
template <class T, int W = interfaceLanes<Kokkos::DefaultExecutionSpace::memory_space>>
double laneVsReferenceError(double theta, double scale) {
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  const Box coarse{12, 10, 9};
  const Nest nest = wingbeat::test::nestOf({3, 3, 3}, {5, 4, 3});
  const Box fine = nest.fineBlock();
  PdfField<T, Mem> now("now", coarse), next("next", coarse), lanes("lanes", fine), ref("ref", fine);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  double fieldScale = 0;
  for (PdfField<T, Mem>* p : {&now, &next}) {
    auto h = Kokkos::create_mirror_view(p->storage);
    for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = T(0);
    for (int n = 0; n < 27; ++n)
      for (int c = 0; c < int(coarse.cells()); ++c) {
        h(PdfField<T, Mem>::guard + n * p->stride + c) = T(D3Q27::w(n) * 0.05 * d(gen));
        fieldScale = std::max(fieldScale, std::abs(double(h(PdfField<T, Mem>::guard + n * p->stride + c))));
      }
    Kokkos::deep_copy(p->storage, h);
  }
  const auto rp = ringCells(coarse, nest);
  Kokkos::View<int*, Mem> parents("parents", rp.size());
  auto hr = Kokkos::create_mirror_view(parents);
  for (std::size_t i = 0; i < rp.size(); ++i) hr(i) = rp[i];
  Kokkos::deep_copy(parents, hr);
  using Lanes = ExplodeRescaled<T, Mem, W>;
  const auto runs = wingbeat::kernels::toDevice<Mem>("runs", ringRuns(coarse, nest, W));
  Kokkos::parallel_for("test::explodeLanes", Kokkos::RangePolicy<Exec>(0, Lanes::items(runs)),
                       Lanes{now.f, next.f, lanes.f, runs, coarse, fine, nest, T(theta), T(scale)});
  Kokkos::parallel_for("test::explodeReference", Kokkos::RangePolicy<Exec>(0, rp.size()),
                       wingbeat::test::ExplodeRescaledReference<T, Mem>{now.f, next.f, ref.f, parents, coarse, fine, nest,
                                                                        T(theta), T(scale)});
  Kokkos::fence();
  double written = 0;
  const double err = maxDifference(lanes.storage, ref.storage, written);
  EXPECT_GT(written, 0.1 * fieldScale);  // the ghosts were written
  return err / fieldScale;
}

}  // namespace

TEST(ExplodeLanes, FloatEqualsPerChildFormToRoundOff) {
  EXPECT_LT(laneVsReferenceError<float>(0.0, 0.44), 1e-6);
  EXPECT_LT(laneVsReferenceError<float>(0.5, 0.44), 1e-6);
  EXPECT_LT(laneVsReferenceError<float>(0.5, 1.0), 1e-6);
}

TEST(ExplodeLanes, DoubleEqualsPerChildFormToRoundOff) {
  EXPECT_LT(laneVsReferenceError<double>(0.0, 0.44), 1e-13);
  EXPECT_LT(laneVsReferenceError<double>(0.5, 0.44), 1e-13);
  EXPECT_LT(laneVsReferenceError<double>(0.5, 1.0), 1e-13);
}

// The ring has x-runs of 7 (y, z faces) and y-runs of 4 (x faces): full and partial work items.
TEST(ExplodeLanes, EveryLaneCountGivesThePerChildForm) {
  EXPECT_LT((laneVsReferenceError<double, 1>(0.5, 0.44)), 1e-13);
  EXPECT_LT((laneVsReferenceError<double, 4>(0.5, 0.44)), 1e-13);
  EXPECT_LT((laneVsReferenceError<double, 16>(0.5, 0.44)), 1e-13);
}

// ringRuns lists every ring parent exactly once, the runs along y (x faces) first.
TEST(ExplodeLanes, RunsCoverTheRingOnce) {
  const Box coarse{12, 10, 9};
  const Nest nest = wingbeat::test::nestOf({3, 3, 3}, {5, 4, 3});
  const std::vector<int> runs = ringRuns(coarse, nest, 4), ring = ringCells(coarse, nest);
  std::vector<int> seen(std::size_t(coarse.cells()), 0);
  bool rows = false;
  for (std::size_t r = 0; r < runs.size(); r += 3) {
    const int first = runs[r], count = runs[r + 1], step = runs[r + 2];
    EXPECT_TRUE(count >= 1 && count <= 4);
    EXPECT_TRUE(step == 1 || step == coarse.nx);
    EXPECT_FALSE(rows && step != 1) << "runs along y come first";
    rows = rows || step == 1;
    for (int l = 0; l < count; ++l) ++seen[std::size_t(first + l * step)];
  }
  int total = 0;
  for (const int c : ring) EXPECT_EQ(seen[std::size_t(c)], 1) << "parent " << c;
  for (const int s : seen) total += s;
  EXPECT_EQ(total, int(ring.size()));
}

// quadraticChildren of the stencil values p(d_s) gives p(o_k) at every child, for p in
// {1, x, y, z, x^2, y^2, z^2, xy, xz, yz}: the profile is exact for quadratics.
TEST(ExplodeLanes, ChildrenOfAQuadraticAreExact) {
  for (int m = 0; m < 10; ++m) {
    const auto mono = [m](const double x[3]) {
      const int i[10][2] = {{-1, -1}, {0, -1}, {1, -1}, {2, -1}, {0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
      return (i[m][0] < 0 ? 1.0 : x[i[m][0]]) * (i[m][1] < 0 ? 1.0 : x[i[m][1]]);
    };
    double v[QuadraticStencilPoints::count], out[8];
    for (int p = 0; p < QuadraticStencilPoints::count; ++p) {
      int d[3];
      QuadraticStencilPoints::offset(p, d);
      const double x[3] = {double(d[0]), double(d[1]), double(d[2])};
      v[p] = mono(x);
    }
    quadraticChildren<double>(v, out);
    for (int k = 0; k < 8; ++k) {
      double o[3];
      for (int a = 0; a < 3; ++a) o[a] = QuadraticStencilPoints::childOffset(k, a);
      EXPECT_NEAR(out[k], mono(o), 1e-15) << "child " << k << " monomial " << m;
    }
  }
}

namespace {

/// RestrictLanes against Restrict (the per-cell form) on a random fine field; the covered
/// x extent 11 leaves a partial last chunk.
template <class T>
double restrictLanesError(double scale) {
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  const Box coarse{17, 9, 8};
  const Nest nest = wingbeat::test::nestOf({3, 2, 3}, {11, 4, 3});
  const Box fine = nest.fineBlock();
  PdfField<T, Mem> f("fine", fine), lanes("lanes", coarse), ref("ref", coarse);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  auto h = Kokkos::create_mirror_view(f.storage);
  for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = T(0);
  for (int n = 0; n < 27; ++n)
    for (int c = 0; c < int(fine.cells()); ++c) h(PdfField<T, Mem>::guard + n * f.stride + c) = T(D3Q27::w(n) * 0.05 * d(gen));
  Kokkos::deep_copy(f.storage, h);
  const double fieldScale = 0.05 * D3Q27::w(D3Q27::rest);
  Kokkos::parallel_for("test::restrictLanes",
                       Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>({0, nest.lo[1], nest.lo[2]},
                                                                    {RestrictLanes<T, Mem>::chunks(nest), nest.lo[1] + nest.nc[1],
                                                                     nest.lo[2] + nest.nc[2]}),
                       RestrictLanes<T, Mem>{f.f, lanes.f, coarse, fine, nest, T(scale)});
  Kokkos::parallel_for("test::restrictReference",
                       Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>({nest.lo[0], nest.lo[1], nest.lo[2]},
                                                                    {nest.lo[0] + nest.nc[0], nest.lo[1] + nest.nc[1],
                                                                     nest.lo[2] + nest.nc[2]}),
                       Restrict<T, Mem>{f.f, ref.f, coarse, fine, nest, T(scale)});
  Kokkos::fence();
  double written = 0;
  const double err = maxDifference(lanes.storage, ref.storage, written);
  EXPECT_GT(written, 1e-3 * fieldScale);  // the covered cells were written
  return err / fieldScale;
}

}  // namespace

TEST(RestrictLanes, EqualsPerCellFormToRoundOff) {
  EXPECT_LT(restrictLanesError<float>(1.0 / 0.44), 1e-6);
  EXPECT_LT(restrictLanesError<float>(1.0), 1e-6);
  EXPECT_LT(restrictLanesError<double>(1.0 / 0.44), 1e-13);
}

namespace {

/// RestrictPointLanes against RestrictPoint (the per-cell form) on random `mean` and `coarse`
/// fields; the covered x extent 11 leaves a partial last chunk, and every face of the covered
/// block has uncovered neighbours.
template <class T>
double restrictPointLanesError() {
  using Exec = Kokkos::DefaultExecutionSpace;
  using Mem = Exec::memory_space;
  const Box coarse{17, 9, 8};
  const Nest nest = wingbeat::test::nestOf({3, 2, 3}, {11, 4, 3});
  PdfField<T, Mem> mean("mean", coarse), lanes("lanes", coarse), ref("ref", coarse);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (PdfField<T, Mem>* p : {&mean, &lanes}) {
    auto h = Kokkos::create_mirror_view(p->storage);
    for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = T(0);
    for (int n = 0; n < 27; ++n)
      for (int c = 0; c < int(coarse.cells()); ++c) h(PdfField<T, Mem>::guard + n * p->stride + c) = T(D3Q27::w(n) * 0.05 * d(gen));
    Kokkos::deep_copy(p->storage, h);
  }
  Kokkos::deep_copy(ref.storage, lanes.storage);
  const double fieldScale = 0.05 * D3Q27::w(D3Q27::rest);
  Kokkos::parallel_for("test::restrictPointLanes",
                       Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>({0, nest.lo[1], nest.lo[2]},
                                                                    {RestrictPointLanes<T, Mem>::chunks(nest), nest.lo[1] + nest.nc[1],
                                                                     nest.lo[2] + nest.nc[2]}),
                       RestrictPointLanes<T, Mem>{mean.f, lanes.f, coarse, nest});
  Kokkos::parallel_for("test::restrictPointReference",
                       Kokkos::MDRangePolicy<Exec, Kokkos::Rank<3>>({nest.lo[0], nest.lo[1], nest.lo[2]},
                                                                    {nest.lo[0] + nest.nc[0], nest.lo[1] + nest.nc[1],
                                                                     nest.lo[2] + nest.nc[2]}),
                       RestrictPoint<T, Mem>{mean.f, ref.f, coarse, nest});
  Kokkos::fence();
  double written = 0;
  const double err = maxDifference(lanes.storage, ref.storage, written);
  EXPECT_GT(written, 1e-3 * fieldScale);
  return err / fieldScale;
}

}  // namespace

TEST(RestrictLanes, PointValuesEqualPerCellFormToRoundOff) {
  EXPECT_LT(restrictPointLanesError<float>(), 1e-6);
  EXPECT_LT(restrictPointLanesError<double>(), 1e-13);
}
