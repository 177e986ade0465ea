// Tests: kernels/parallel/HaloPack.hpp — the crossing set of a z face is the 9 directions with
// c_z = sign; pack copies exactly the leaving populations of the two own boundary planes, per
// face direction-major; after the halves are swapped (what a periodic exchange with oneself
// does), unpack writes them into the two ghost planes and leaves every other population alone;
// a segment moves exactly its rectangle's populations of its direction set, at its buffer
// offset (a whole-plane segment all 27 of that plane).
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <set>
#include <utility>
#include "kernels/parallel/HaloPack.hpp"

using namespace wingbeat::kernels;

namespace {
using Exec = Kokkos::DefaultExecutionSpace;
using Mem = Exec::memory_space;
/// Every population of `src` distinct (1, 2, ...), every one of `dst` -1.
void fillDistinct(PdfField<double, Mem>& src, PdfField<double, Mem>& dst) {
  auto h = Kokkos::create_mirror_view(src.storage);
  for (std::size_t i = 0; i < h.extent(0); ++i) h(i) = 1.0 + double(i);
  Kokkos::deep_copy(src.storage, h);
  Kokkos::deep_copy(dst.storage, -1.0);
}
/// Host copies of a source and a destination field, read as (cell, direction).
struct HostFields {
  Kokkos::View<double*, Kokkos::HostSpace> s, d;
  std::size_t stride = 0;
  HostFields(const PdfField<double, Mem>& src, const PdfField<double, Mem>& dst)
      : s("src", src.storage.extent(0)), d("dst", dst.storage.extent(0)), stride(src.stride) {
    Kokkos::deep_copy(s, src.storage);
    Kokkos::deep_copy(d, dst.storage);
  }
  double src(int cell, int n) const { return s(PdfField<double, Mem>::guard + n * stride + cell); }
  double dst(int cell, int n) const { return d(PdfField<double, Mem>::guard + n * stride + cell); }
};
}  // namespace

TEST(HaloPack, CrossingDirectionsOfEachFace) {
  for (int sign : {-1, 1}) {
    const auto z = ZCrossing::of(sign);
    std::set<int> dirs(z.dir, z.dir + 9);
    EXPECT_EQ(dirs.size(), 9u);
    for (int n : dirs) EXPECT_EQ(D3Q27::cz(n), sign) << n;
  }
}

TEST(HaloPack, PackThenUnpackMovesOnlyTheCrossingPopulations) {
  const Box b{5, 3, 4};
  const int plane = b.nx * b.ny;
  PdfField<double, Mem> src("src", b), dst("dst", b);
  fillDistinct(src, dst);
  const std::int64_t face = haloLength(b);
  Kokkos::View<double*, Mem> buf("buf", haloFacesLength(b)), swapped("swapped", haloFacesLength(b));
  ASSERT_EQ(buf.extent(0), std::size_t(2 * 9 * plane));
  packHaloFaces<double>(Exec{}, src, 1, 2, buf);  // own planes 1 and 2, ghosts 0 and 3
  Kokkos::fence();
  Kokkos::deep_copy(Kokkos::subview(swapped, std::make_pair(std::int64_t(0), face)),
                    Kokkos::subview(buf, std::make_pair(face, 2 * face)));
  Kokkos::deep_copy(Kokkos::subview(swapped, std::make_pair(face, 2 * face)),
                    Kokkos::subview(buf, std::make_pair(std::int64_t(0), face)));
  unpackHaloFaces<double>(Exec{}, dst, 0, 3, swapped);
  Kokkos::fence();
  const HostFields h(src, dst);
  int bad = 0;
  for (int z = 0; z < b.nz; ++z)
    for (int c = 0; c < plane; ++c)
      for (int n = 0; n < 27; ++n) {
        const int cz = D3Q27::cz(n);
        double want = -1.0;
        if (z == 0 && cz == 1) want = h.src(c + plane * 2, n);
        if (z == 3 && cz == -1) want = h.src(c + plane * 1, n);
        bad += h.dst(c + plane * z, n) != want;
      }
  EXPECT_EQ(bad, 0);
  // direction-major faces: entry k plane + c is direction dir[k] of cell c, lower face first
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, buf);
  const auto down = ZCrossing::of(-1), up = ZCrossing::of(1);
  for (int k = 0; k < 9; ++k)
    for (int c = 0; c < plane; ++c) {
      ASSERT_EQ(hb(k * plane + c), h.src(c + plane * 1, down.dir[k]));
      ASSERT_EQ(hb(face + k * plane + c), h.src(c + plane * 2, up.dir[k]));
    }
}

TEST(HaloPack, WholePlaneSegmentMovesEveryPopulationOfItsPlaneOnly) {
  const Box b{4, 3, 5};
  const int plane = b.nx * b.ny;
  PdfField<double, Mem> src("src", b), dst("dst", b);
  fillDistinct(src, dst);
  const PlaneSegment out{3, 0, b.nx, 0, b.ny, ZCrossing::allDirections()};
  PlaneSegment in = out;
  in.z = 4;
  ASSERT_EQ(out.length(), 27 * plane);
  Kokkos::View<double*, Mem> buf("buf", out.length());
  copySegment<true, double>(Exec{}, src, out, buf, 0);
  Kokkos::fence();
  copySegment<false, double>(Exec{}, dst, in, buf, 0);
  Kokkos::fence();
  const HostFields h(src, dst);
  int bad = 0;
  for (int z = 0; z < b.nz; ++z)
    for (int c = 0; c < plane; ++c)
      for (int n = 0; n < 27; ++n) bad += h.dst(c + plane * z, n) != (z == 4 ? h.src(c + plane * 3, n) : -1.0);
  EXPECT_EQ(bad, 0);
}

TEST(HaloPack, SegmentsCopyARectangleInTheirDirections) {
  const Box b{6, 5, 3};
  PdfField<double, Mem> src("src", b), dst("dst", b);
  fillDistinct(src, dst);
  const PlaneSegment out{1, 2, 5, 1, 3, ZCrossing::notCrossing(-1)};  // 3 x 2 cells, 18 directions
  ASSERT_EQ(out.length(), 18 * 6);
  PlaneSegment in = out;
  in.z = 2;
  Kokkos::View<double*, Mem> buf("buf", 4 + out.length());
  copySegment<true, double>(Exec{}, src, out, buf, 4);
  copySegment<false, double>(Exec{}, dst, in, buf, 4);
  Kokkos::fence();
  const HostFields h(src, dst);
  int bad = 0;
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x)
        for (int n = 0; n < 27; ++n) {
          const bool inside = z == 2 && x >= 2 && x < 5 && y >= 1 && y < 3 && D3Q27::cz(n) != -1;
          bad += h.dst(b.index(x, y, z), n) != (inside ? h.src(b.index(x, y, 1), n) : -1.0);
        }
  EXPECT_EQ(bad, 0);
}
