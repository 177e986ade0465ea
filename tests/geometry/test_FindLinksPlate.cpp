// Tests: geometry/FindLinks.hpp for the zero-thickness plate. References computed
// independently on the host:
//  - axis-aligned square plate at a fractional offset: the link set equals a brute-force
//    enumeration over the whole block (lattice coordinates), q to 1e-12, links on both
//    sides, every crossing gives a pair (x_f, i), (x_f + c_i, opposite(i)) with
//    |q + q' - 1| < 1e-12, kLinkSecondNode equals its definition;
//  - a plate whose plane passes exactly through a layer of nodes: those nodes belong to the
//    - side (q = kMinLinkQ, partner q' = 1), no node has links towards both sides;
//  - the Eristalis planform, rotated and moving with (V, ω) about a point x_O != O: the
//    brute-force count (Eigen transform + host point-in-polygon) matches, every cut point
//    lies on the plate plane (|x_b| < 1e-9 dx) and inside the outline, and the wall
//    velocity equals (V + ω × (x_cut - x_O)) dt/dx to 1e-14; visited nodes = band grown by one;
//  - the smeared outline (partial links near the edge): weights against a host signed
//    distance, equal at both ends of a crossing, weighted count = blocked area.
#include <gtest/gtest.h>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include "geometry/FindLinks.hpp"
#include "geometry/HostLinks.hpp"
#include "geometry/Planform.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Shape.hpp"
#include "kernels/lattice/D3Q27.hpp"

using namespace wingbeat::geometry;
using wingbeat::kernels::BoundaryLinks;
using wingbeat::kernels::Box;
using D = wingbeat::kernels::D3Q27;

namespace {

std::map<std::pair<int, int>, HostLink> byKey(const std::vector<HostLink>& v) {
  std::map<std::pair<int, int>, HostLink> m;
  for (const auto& l : v) m[{l.cell, l.dir}] = l;
  return m;
}

/// Brute force for a plate in the lattice plane X = px (cells), rectangle y0..y1, z0..z1;
/// nodes with i <= px are on the - side.
std::map<std::pair<int, int>, std::pair<double, int>> bruteAxisPlate(const Box& box, double px, double y0, double y1,
                                                                    double z0, double z1) {
  std::map<std::pair<int, int>, std::pair<double, int>> out;
  auto plus = [&](int i) { return double(i) > px; };
  auto cutT = [&](int i, int j, int k, int cx, int cy, int cz, double& t) {  // from node, t in [0,1]
    if (plus(i) == plus(i + cx)) return false;
    t = (px - i) / cx;
    const double y = j + t * cy, z = k + t * cz;
    return y >= y0 && y <= y1 && z >= z0 && z <= z1;
  };
  for (int k = 0; k < box.nz; ++k)
    for (int j = 0; j < box.ny; ++j)
      for (int i = 0; i < box.nx; ++i)
        for (int n = 0; n < 27; ++n) {
          if (n == D::rest) continue;
          const int cx = D::cx(n), cy = D::cy(n), cz = D::cz(n);
          double t;
          if (!cutT(i, j, k, cx, cy, cz, t)) continue;
          int flags = 0;
          const int mi = i - cx, mj = j - cy, mk = k - cz;
          double tm;
          if (mi >= 0 && mi < box.nx && mj >= 0 && mj < box.ny && mk >= 0 && mk < box.nz &&
              !cutT(mi, mj, mk, cx, cy, cz, tm))
            flags = wingbeat::kernels::kLinkSecondNode;
          out[{box.index(i, j, k), n}] = {std::max(t, kMinLinkQ), flags};
        }
  return out;
}

template <class ExecSpace>
std::vector<HostLink> runPlate(const Shape& s, const RigidMotion& m, const LatticeFrame& f, int capacity,
                               long long* visitedOut = nullptr, Band* bandOut = nullptr, double blendCells = 0.0) {
  using Mem = typename ExecSpace::memory_space;
  ExecSpace space;
  BoundaryLinks<Mem> links(capacity, "wingbeat::test.links");
  FindLinksOptions<Mem> opt;
  opt.visited = Kokkos::View<unsigned long long, Mem>("wingbeat::test.visited");
  opt.plateEdgeBlend_cells = blendCells;
  const Band band = s.band(m.pose, f);
  resetLinks(space, links);
  findLinks(space, s.toDevice<Mem>(), m.pod(), f, 1, band, links, opt);
  space.fence();
  bool over = true;
  auto got = copyLinksToHost(links, &over);
  EXPECT_FALSE(over);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), opt.visited);
  if (visitedOut) *visitedOut = (long long)v();
  if (bandOut) *bandOut = band;
  return got;
}

/// The block and pose of the rotated Eristalis planform tests (c̄ = 7.2 cells).
LatticeFrame planformFrame() {
  LatticeFrame f;
  f.origin_m[0] = -16e-3;
  f.origin_m[1] = -15.5e-3;
  f.origin_m[2] = -16.2e-3;
  f.dx_m = 0.5e-3;
  f.dt_s = 2e-5;
  f.box = Box{64, 64, 64};
  return f;
}
Pose planformPose() { return Pose::fromEulerZYX(0.5, 0.9, 0.2, Eigen::Vector3d(0.11e-3, -0.07e-3, 0.03e-3)); }

void checkPairs(const std::vector<HostLink>& got, const Box& box, double tol, double qOnPlate = -1) {
  const auto m = byKey(got);
  int minus = 0, plus = 0;
  for (const auto& l : got) {
    const int i = l.cell % box.nx, j = (l.cell / box.nx) % box.ny, k = l.cell / (box.nx * box.ny);
    const int cx = D::cx(l.dir), cy = D::cy(l.dir), cz = D::cz(l.dir);
    (cx > 0 ? minus : plus) += 1;
    const int pi = i + cx, pj = j + cy, pk = k + cz;
    if (pi < 0 || pi >= box.nx || pj < 0 || pj >= box.ny || pk < 0 || pk >= box.nz) continue;
    auto it = m.find({box.index(pi, pj, pk), D::opposite(l.dir)});
    ASSERT_NE(it, m.end()) << "no partner for cell " << l.cell << " dir " << l.dir;
    const bool onPlate = l.q == kMinLinkQ || it->second.q == kMinLinkQ;
    const double sum = (onPlate && qOnPlate >= 0) ? 1.0 + kMinLinkQ : 1.0;
    EXPECT_NEAR(l.q + it->second.q, sum, tol);
  }
  EXPECT_GT(minus, 0);
  EXPECT_GT(plus, 0);
}

}  // namespace

template <class ExecSpace>
void axisAlignedPlate() {
  LatticeFrame f;
  f.origin_m[0] = 0.4e-3;
  f.origin_m[1] = -0.8e-3;
  f.origin_m[2] = 1.3e-3;
  f.dx_m = 1e-4;
  f.dt_s = 1e-6;
  f.box = Box{26, 28, 27};
  const double px = 12.37, py = 6.23, pz = 7.71, L = 13.7;  // cells
  const Pose pose{Eigen::Matrix3d::Identity(), f.node_m(0, 0, 0) + f.dx_m * Eigen::Vector3d(px, py, pz)};
  const double Lm = L * f.dx_m;
  const Shape s = Shape::plate(std::vector<Point2>{{0, 0}, {Lm, 0}, {Lm, Lm}, {0, Lm}});
  long long visited = 0;
  Band band;
  const auto got = runPlate<ExecSpace>(s, RigidMotion(pose), f, 20000, &visited, &band);
  const auto expect = bruteAxisPlate(f.box, px, py, py + L, pz, pz + L);
  ASSERT_GT(expect.size(), 1000u);
  EXPECT_EQ(got.size(), expect.size());
  for (const auto& l : got) {
    auto it = expect.find({l.cell, l.dir});
    ASSERT_NE(it, expect.end()) << "unexpected link " << l.cell << " " << l.dir;
    EXPECT_NEAR(l.q, it->second.first, 1e-12);
    EXPECT_EQ(l.flags, it->second.second) << l.cell << " " << l.dir;
    EXPECT_EQ(l.body, 1);
  }
  checkPairs(got, f.box, 1e-12);
  EXPECT_EQ(visited, grownInside(band, f.box).cells());  // + side links come from - side neighbours
  EXPECT_LT(band.cells() * 3, f.box.cells());  // a thin slab around the plate
}
TEST(GeometryFindLinks, AxisAlignedPlateBothSidesAndPairs) { axisAlignedPlate<Kokkos::DefaultExecutionSpace>(); }

template <class ExecSpace>
void plateThroughNodes() {
  LatticeFrame f;
  f.dx_m = 1.0 / 8192;  // exactly representable, so the plate plane hits node layer i = 12 exactly
  f.dt_s = 1e-6;
  f.box = Box{24, 24, 24};
  const double px = 12, py = 5.37, pz = 6.61, L = 11.3;
  const Pose pose{Eigen::Matrix3d::Identity(), f.dx_m * Eigen::Vector3d(px, py, pz)};
  const double Lm = L * f.dx_m;
  const Shape s = Shape::plate(std::vector<Point2>{{0, 0}, {Lm, 0}, {Lm, Lm}, {0, Lm}});
  const auto got = runPlate<ExecSpace>(s, RigidMotion(pose), f, 20000);
  const auto expect = bruteAxisPlate(f.box, px, py, py + L, pz, pz + L);
  EXPECT_EQ(got.size(), expect.size());
  std::map<int, int> sideOfCell;  // +1: links towards +x
  int onPlate = 0;
  for (const auto& l : got) {
    auto it = expect.find({l.cell, l.dir});
    ASSERT_NE(it, expect.end());
    EXPECT_NEAR(l.q, it->second.first, 1e-12);
    const int i = l.cell % f.box.nx, cx = D::cx(l.dir);
    const int s1 = cx > 0 ? 1 : -1;
    auto [pos, fresh] = sideOfCell.emplace(l.cell, s1);
    EXPECT_EQ(pos->second, s1) << "cell " << l.cell << " has links towards both sides";
    if (i == 12) {
      EXPECT_EQ(cx, 1);  // nodes on the plate belong to the - side
      EXPECT_EQ(l.q, kMinLinkQ);
      ++onPlate;
    }
    if (i == 13) {
      EXPECT_EQ(l.q, 1.0);
    }
    EXPECT_TRUE(i == 12 || i == 13) << "links only between layers 12 and 13";
  }
  EXPECT_GT(onPlate, 500);
  checkPairs(got, f.box, 1e-12, kMinLinkQ);
}
TEST(GeometryFindLinks, PlateThroughNodesHasConsistentSides) { plateThroughNodes<Kokkos::DefaultExecutionSpace>(); }

template <class ExecSpace>
void movingRotatedPlanform() {
  const LatticeFrame f = planformFrame();
  const Planform wing = Planform::named("eristalis");
  const Shape s = Shape::plate(wing);
  const Pose pose = planformPose();
  RigidMotion m(pose, Eigen::Vector3d(1.5, -0.7, 0.4), Eigen::Vector3d(300.0, -150.0, 600.0));
  m.reference_m = pose.translation_m + Eigen::Vector3d(1e-3, -2e-3, 0.5e-3);
  long long visited = 0;
  Band band;
  const auto got = runPlate<ExecSpace>(s, m, f, 60000, &visited, &band);
  EXPECT_EQ(visited, grownInside(band, f.box).cells());

  // brute force over the whole block with the Eigen transform and the host polygon test
  const auto& outline = wing.outline();
  long long expected = 0;
  const Box& b = f.box;
  for (int k = 0; k < b.nz; ++k)
    for (int j = 0; j < b.ny; ++j)
      for (int i = 0; i < b.nx; ++i) {
        const Eigen::Vector3d x0 = pose.toBody(f.node_m(i, j, k));
        for (int n = 0; n < 27; ++n) {
          if (n == D::rest) continue;
          const Eigen::Vector3d x1 = pose.toBody(f.node_m(i + D::cx(n), j + D::cy(n), k + D::cz(n)));
          if ((x0.x() > 0) == (x1.x() > 0)) continue;
          const double t = x0.x() / (x0.x() - x1.x());
          const Eigen::Vector3d xc = x0 + t * (x1 - x0);
          expected += pointInPolygon(outline, Point2(xc.y(), xc.z()));
        }
      }
  ASSERT_GT(expected, 1000);
  EXPECT_EQ((long long)got.size(), expected);
  double worstX = 0, worstU = 0;
  for (const auto& l : got) {
    const int i = l.cell % b.nx, j = (l.cell / b.nx) % b.ny, k = l.cell / (b.nx * b.ny);
    const Eigen::Vector3d c(D::cx(l.dir), D::cy(l.dir), D::cz(l.dir));
    const Eigen::Vector3d Xc = f.node_m(i, j, k) + f.dx_m * l.q * c;
    const Eigen::Vector3d xb = pose.toBody(Xc);
    worstX = std::max(worstX, std::fabs(xb.x()));
    EXPECT_TRUE(pointInPolygon(outline, Point2(xb.y(), xb.z())) || l.q == kMinLinkQ);
    const Eigen::Vector3d u = (m.velocity_mps + m.omega_radps.cross(Xc - m.reference_m)) * f.dt_s / f.dx_m;
    for (int d = 0; d < 3; ++d) worstU = std::max(worstU, std::fabs(l.uw[d] - u[d]));
  }
  EXPECT_LT(worstX, 1e-9 * f.dx_m);
  EXPECT_LT(worstU, 1e-14);
  checkPairs(got, f.box, 1e-12);
}
TEST(GeometryFindLinks, RotatedMovingPlanformWallVelocity) { movingRotatedPlanform<Kokkos::DefaultExecutionSpace>(); }

// Smeared outline (FindLinksOptions::plateEdgeBlend_cells = 1): every crossing within half a
// cell of the outline is a partial link whose weight is 1/2 + s/dx (s the signed distance of
// the crossing point to the outline, computed here on the host), both ends of a crossing carry
// the same weight, and the weighted link count per direction reproduces the blocked area:
// sum_links w = (A/dx^2) sum_i |c_i . n| (each crossing of direction i counted once per end).
template <class ExecSpace>
void smearedOutline() {
  const LatticeFrame f = planformFrame();
  const Planform wing = Planform::named("eristalis");
  const Shape s = Shape::plate(wing);
  const Pose pose = planformPose();
  RigidMotion m(pose);
  const auto sharp = runPlate<ExecSpace>(s, m, f, 60000);
  const auto soft = runPlate<ExecSpace>(s, m, f, 60000, nullptr, nullptr, 1.0);
  const auto& outline = wing.outline();
  auto signedDistance = [&](const Point2& p) {
    double best = 1e300;
    for (std::size_t a = 0, b = outline.size() - 1; a < outline.size(); b = a++) {
      const Point2 e = outline[a] - outline[b];
      const double t = std::clamp((p - outline[b]).dot(e) / e.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (p - outline[b] - t * e).norm());
    }
    return pointInPolygon(outline, p) ? best : -best;
  };
  const Eigen::Vector3d n = pose.rotation.col(0);
  double sumAbs = 0;
  for (int d = 0; d < 27; ++d) sumAbs += std::fabs(D::cx(d) * n.x() + D::cy(d) * n.y() + D::cz(d) * n.z());
  const double expected = wing.properties().area_m2 / (f.dx_m * f.dx_m) * sumAbs;
  double wSoft = 0;
  int partial = 0;
  const auto m2 = byKey(soft);
  const Box& b = f.box;
  for (const auto& l : soft) {
    const double w = wingbeat::kernels::linkWeight(l.flags);
    wSoft += w;
    const int i = l.cell % b.nx, j = (l.cell / b.nx) % b.ny, k = l.cell / (b.nx * b.ny);
    const Eigen::Vector3d c(D::cx(l.dir), D::cy(l.dir), D::cz(l.dir));
    const Eigen::Vector3d xb = pose.toBody(f.node_m(i, j, k) + f.dx_m * l.q * c);
    const double ref = std::clamp(0.5 + signedDistance(Point2(xb.y(), xb.z())) / f.dx_m, 0.0, 1.0);
    EXPECT_NEAR(w, ref, 2e-5);
    if (l.flags & wingbeat::kernels::kLinkPartial) ++partial;
    const int pi = i + D::cx(l.dir), pj = j + D::cy(l.dir), pk = k + D::cz(l.dir);
    auto it = m2.find({b.index(pi, pj, pk), D::opposite(l.dir)});
    ASSERT_NE(it, m2.end());
    EXPECT_EQ(it->second.flags & ~wingbeat::kernels::kLinkSecondNode, l.flags & ~wingbeat::kernels::kLinkSecondNode);
  }
  EXPECT_GT(partial, 500);
  // the sharp outline counts whole links: its error is of the order of the perimeter links
  EXPECT_NEAR(wSoft / expected, 1.0, 0.01) << "sharp " << sharp.size() / expected;
  EXPECT_NEAR(double(sharp.size()) / expected, 1.0, 0.03);
}
TEST(GeometryFindLinks, SmearedOutlineWeightsAndBlockedArea) { smearedOutline<Kokkos::DefaultExecutionSpace>(); }

namespace {

/// The links of one plate node by the per-node rule (each end of a crossing on its own: the
/// node's own side, canonical - -> + crossing, weight snapped unless the partner node is fluid
/// in the block), with the kernel's own helpers.
void perNodeLinks(const FindLinksKernel<Kokkos::HostSpace>& k, int i, int j, int kk, std::vector<HostLink>& out) {
  const Box& b = k.box;
  const int cell = b.index(i, j, kk);
  if (k.maskedSolid(cell)) return;
  double x0[3];
  k.xf.toBody(i, j, kk, x0);
  if (k.shape.farFrom(x0, k.reach_m)) return;
  for (int n = 0; n < 27; ++n) {
    if (n == D::rest) continue;
    const int c[3] = {D::cx(n), D::cy(n), D::cz(n)};
    double x1[3];
    k.xf.toBody(i + c[0], j + c[1], kk + c[2], x1);
    const bool side0 = DeviceShape<Kokkos::HostSpace>::plusSide(x0);
    if (side0 == DeviceShape<Kokkos::HostSpace>::plusSide(x1)) continue;
    double t;
    double w = side0 ? k.crossingWeight(x1, x0, t) : k.crossingWeight(x0, x1, t);
    const int pi = i + c[0], pj = j + c[1], pk = kk + c[2];
    const bool fluid = pi >= 0 && pi < b.nx && pj >= 0 && pj < b.ny && pk >= 0 && pk < b.nz && !k.maskedSolid(b.index(pi, pj, pk));
    if (w < 1.0 && !fluid) w = w >= 0.5 ? 1.0 : 0.0;
    if (w <= 0.0) continue;
    HostLink l;
    l.cell = cell;
    l.dir = n;
    l.q = std::clamp(side0 ? 1.0 - t : t, kMinLinkQ, 1.0);
    l.flags = (w < 1.0 ? wingbeat::kernels::partialLinkFlags(w) : 0) | k.secondNodeFlag(i, j, kk, c, x0);
    out.push_back(l);
  }
}

}  // namespace

// Each crossing is computed once, by its - side node, for both ends. Against the per-node rule
// on a band that cuts through the plate (nodes outside it get no links, their neighbours
// inside do) and with solid nodes scattered near the plate (smeared outline: a partial link
// whose partner is solid snaps to 0 or 1): the same links, q and flags.
TEST(GeometryFindLinks, BothEndsOfACrossingMatchThePerNodeRule) {
  using Mem = Kokkos::HostSpace;
  using Exec = Kokkos::DefaultHostExecutionSpace;
  const LatticeFrame f = planformFrame();
  const Shape s = Shape::plate(Planform::named("eristalis"));
  const RigidMotion m(planformPose(), Eigen::Vector3d(1.5, -0.7, 0.4), Eigen::Vector3d(300.0, -150.0, 600.0));
  Band band = s.band(m.pose, f);
  band.hi[2] = (band.lo[2] + band.hi[2]) / 2;  // cut through the plate
  band.lo[0] += 3;
  Kokkos::View<std::uint8_t*, Mem> mask("mask", f.box.cells());
  for (int c = 0; c < int(f.box.cells()); c += 7) mask(c) = kSolid;
  FindLinksOptions<Mem> opt;
  opt.solidMask = mask;
  opt.plateEdgeBlend_cells = 1.0;
  BoundaryLinks<Mem> links(60000, "wingbeat::test.links");
  const auto shape = s.toDevice<Mem>();
  resetLinks(Exec{}, links);
  findLinks(Exec{}, shape, m.pod(), f, 0, band, links, opt);
  Exec{}.fence();
  bool over = true;
  const auto got = byKey(copyLinksToHost(links, &over));
  ASSERT_FALSE(over);
  const FindLinksKernel<Mem> k{shape, LatticeTransform::make(m.pod(), f), f.box, links, mask, {},
                               1.7320508075688772 * f.dx_m * (1.0 + 1e-12), 0, {false, false, false},
                               f.dx_m, {}, band};
  std::vector<HostLink> ref;
  for (int z = band.lo[2]; z < band.hi[2]; ++z)
    for (int y = band.lo[1]; y < band.hi[1]; ++y)
      for (int x = band.lo[0]; x < band.hi[0]; ++x) perNodeLinks(k, x, y, z, ref);
  ASSERT_GT(ref.size(), 1000u);
  int partial = 0;
  EXPECT_EQ(got.size(), ref.size());
  for (const auto& l : ref) {
    auto it = got.find({l.cell, l.dir});
    ASSERT_NE(it, got.end()) << "missing link " << l.cell << " " << l.dir;
    EXPECT_EQ(it->second.q, l.q);
    EXPECT_EQ(it->second.flags, l.flags);
    partial += (l.flags & wingbeat::kernels::kLinkPartial) ? 1 : 0;
  }
  EXPECT_GT(partial, 50);
}
