// Implements: see ClosedMeshBody.hpp.
#include "geometry/ClosedMeshBody.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include "geometry/FindLinks.hpp"
#include "kernels/lattice/D3Q27.hpp"

namespace wingbeat::geometry {
namespace {

struct P2 {
  double y, z;
};

bool lexLess(const P2& a, const P2& b) { return a.y < b.y || (a.y == b.y && a.z < b.z); }

/// Orientation of p relative to the directed edge u -> v (> 0: p on the left), evaluated in a
/// canonical vertex order so that an edge and its twin give exactly opposite values.
double edgeFunction(const P2& u, const P2& v, const P2& p) {
  const bool swap = lexLess(v, u);
  const P2& a = swap ? v : u;
  const P2& b = swap ? u : v;
  const double e = (b.y - a.y) * (p.z - a.z) - (b.z - a.z) * (p.y - a.y);
  return swap ? -e : e;
}

/// Ownership of a point lying exactly on edge u -> v of a counter-clockwise triangle: the
/// point perturbed by (eps, eps²) is inside iff -dz eps + dy eps² > 0.
bool ownsEdge(const P2& u, const P2& v) {
  const double dy = v.y - u.y, dz = v.z - u.z;
  return dz < 0 || (dz == 0 && dy > 0);
}

/// Moeller-Trumbore: segment o + t d, t in [0, 1], against triangle (a, b, c); inclusive
/// with a small tolerance.
bool segmentTriangle(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, const Eigen::Vector3d& c, double& t) {
  const double eps = 1e-12;
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d pv = d.cross(e2);
  const double det = e1.dot(pv);
  if (std::fabs(det) < 1e-300) return false;
  const double inv = 1.0 / det;
  const Eigen::Vector3d tv = o - a;
  const double u = tv.dot(pv) * inv;
  if (u < -eps || u > 1 + eps) return false;
  const Eigen::Vector3d qv = tv.cross(e1);
  const double v = d.dot(qv) * inv;
  if (v < -eps || u + v > 1 + eps) return false;
  t = e2.dot(qv) * inv;
  return t >= -eps && t <= 1 + eps;
}

/// Index of node (i, j, k) in the lexicographic order of `cls`.
std::size_t localIndex(const Band& cls, int i, int j, int k) {
  const int bx = cls.hi[0] - cls.lo[0], by = cls.hi[1] - cls.lo[1];
  return std::size_t(i - cls.lo[0]) + std::size_t(bx) * (std::size_t(j - cls.lo[1]) + std::size_t(by) * (k - cls.lo[2]));
}

/// Per (j, k) row of `cls` (index j - lo + by (k - lo)): the x of every crossing of the +x ray
/// through the row with the mesh (vertices P in lattice node coordinates), unsorted.
std::vector<std::vector<double>> rowCrossings(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P,
                                              const Band& cls) {
  const int by = cls.hi[1] - cls.lo[1], bz = cls.hi[2] - cls.lo[2];
  std::vector<std::vector<double>> rows(std::size_t(by) * bz);
  for (const auto& t : mesh.triangles) {
    P2 a{P[t[0]].y(), P[t[0]].z()}, b{P[t[1]].y(), P[t[1]].z()}, c{P[t[2]].y(), P[t[2]].z()};
    double xa = P[t[0]].x(), xb = P[t[1]].x(), xc = P[t[2]].x();
    const double area2 = (b.y - a.y) * (c.z - a.z) - (b.z - a.z) * (c.y - a.y);
    if (area2 == 0.0) continue;  // edge-on: its neighbours decide
    if (area2 < 0) {
      std::swap(b, c);
      std::swap(xb, xc);
    }
    const int j0 = std::max(cls.lo[1], int(std::ceil(std::min({a.y, b.y, c.y}))));
    const int j1 = std::min(cls.hi[1] - 1, int(std::floor(std::max({a.y, b.y, c.y}))));
    const int k0 = std::max(cls.lo[2], int(std::ceil(std::min({a.z, b.z, c.z}))));
    const int k1 = std::min(cls.hi[2] - 1, int(std::floor(std::max({a.z, b.z, c.z}))));
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j) {
        const P2 p{double(j), double(k)};
        const double wa = edgeFunction(b, c, p), wb = edgeFunction(c, a, p), wc = edgeFunction(a, b, p);
        const bool in = (wa > 0 || (wa == 0 && ownsEdge(b, c))) && (wb > 0 || (wb == 0 && ownsEdge(c, a))) &&
                        (wc > 0 || (wc == 0 && ownsEdge(a, b)));
        if (!in) continue;
        const double x = (wa * xa + wb * xb + wc * xc) / (wa + wb + wc);
        rows[std::size_t(j - cls.lo[1]) + std::size_t(by) * (k - cls.lo[2])].push_back(x);
      }
  }
  return rows;
}

/// Triangles near each node of `band` (key: localIndex in `cls`): those whose bounds meet the
/// cube [p - 1, p + 1].
std::unordered_map<std::size_t, std::vector<int>> trianglesNear(const TriangleMesh& mesh,
                                                                const std::vector<Eigen::Vector3d>& P,
                                                                const Band& band, const Band& cls) {
  std::unordered_map<std::size_t, std::vector<int>> near;
  for (int ti = 0; ti < int(mesh.triangles.size()); ++ti) {
    const auto& t = mesh.triangles[ti];
    int l[3], h[3];
    for (int d = 0; d < 3; ++d) {
      const double mn = std::min({P[t[0]][d], P[t[1]][d], P[t[2]][d]});
      const double mx = std::max({P[t[0]][d], P[t[1]][d], P[t[2]][d]});
      l[d] = std::max(band.lo[d], int(std::ceil(mn - 1.0 - 1e-9)));
      h[d] = std::min(band.hi[d] - 1, int(std::floor(mx + 1.0 + 1e-9)));
    }
    for (int k = l[2]; k <= h[2]; ++k)
      for (int j = l[1]; j <= h[1]; ++j)
        for (int i = l[0]; i <= h[0]; ++i) near[localIndex(cls, i, j, k)].push_back(ti);
  }
  return near;
}

/// Nearest hit tBest in [0, 1] of segment o + t d among the triangles `tris`; false if none.
bool nearestCut(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P, const std::vector<int>& tris,
                const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& tBest) {
  bool any = false;
  tBest = 2.0;
  for (int ti : tris) {
    const auto& t = mesh.triangles[ti];
    double tt;
    if (segmentTriangle(o, d, P[t[0]], P[t[1]], P[t[2]], tt) && tt < tBest) {
      tBest = tt;
      any = true;
    }
  }
  return any;
}

}  // namespace

ClosedMeshBody::ClosedMeshBody(const TriangleMesh& mesh, const RigidMotion& motion, const LatticeFrame& frame,
                               int bodyId, int margin)
    : box_(frame.box) {
  if (!mesh.isClosed())
    throw std::runtime_error(fmt::format("closed mesh body '{}': the mesh is not closed (every edge must be shared "
                                         "by exactly two consistently oriented triangles)",
                                         mesh.source));
  // vertices in lattice node coordinates
  std::vector<Eigen::Vector3d> P;
  P.reserve(mesh.vertices.size());
  const Eigen::Vector3d origin(frame.origin_m[0], frame.origin_m[1], frame.origin_m[2]);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& v : mesh.vertices) {
    const Eigen::Vector3d X = motion.pose.toLattice(v);
    lo = lo.cwiseMin(X);
    hi = hi.cwiseMax(X);
    P.push_back((X - origin) / frame.dx_m);
  }
  band_ = bandFromBounds(lo, hi, frame, margin);
  if (band_.empty()) return;
  // classification also one layer beyond the block where the body reaches it, so that
  // links towards neighbours outside the block exist as for the analytic shapes
  cls_ = band_;
  const int nb[3] = {box_.nx, box_.ny, box_.nz};
  for (int d = 0; d < 3; ++d) {
    if (cls_.lo[d] == 0) cls_.lo[d] = -1;
    if (cls_.hi[d] == nb[d]) cls_.hi[d] = nb[d] + 1;
  }
  classifyInside(mesh, P);
  addLinks(mesh, P, motion, frame, bodyId);
  std::sort(links_.begin(), links_.end(),
            [](const HostLink& a, const HostLink& b) { return a.cell < b.cell || (a.cell == b.cell && a.dir < b.dir); });
}

void ClosedMeshBody::classifyInside(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P) {
  const int by = cls_.hi[1] - cls_.lo[1];
  inside_.assign(std::size_t(cls_.cells()), 0);
  auto rows = rowCrossings(mesh, P, cls_);
  for (int k = cls_.lo[2]; k < cls_.hi[2]; ++k)
    for (int j = cls_.lo[1]; j < cls_.hi[1]; ++j) {
      auto& r = rows[std::size_t(j - cls_.lo[1]) + std::size_t(by) * (k - cls_.lo[2])];
      std::sort(r.begin(), r.end());
      for (int i = cls_.lo[0]; i < cls_.hi[0]; ++i) {
        const auto below = std::lower_bound(r.begin(), r.end(), double(i)) - r.begin();  // x < i
        if (below % 2 == 1) {
          inside_[localIndex(cls_, i, j, k)] = 1;
          if (band_.contains(i, j, k)) solidCells_.push_back(box_.index(i, j, k));
        }
      }
    }
}

void ClosedMeshBody::addLinks(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P,
                              const RigidMotion& motion, const LatticeFrame& frame, int bodyId) {
  const auto near = trianglesNear(mesh, P, band_, cls_);
  const LatticeTransform xf = LatticeTransform::make(motion.pod(), frame);
  using D = kernels::D3Q27;
  const int bx = cls_.hi[0] - cls_.lo[0], by = cls_.hi[1] - cls_.lo[1];
  for (auto& [idx, tris] : near) {
    const int i = cls_.lo[0] + int(idx % bx), j = cls_.lo[1] + int((idx / bx) % by), k = cls_.lo[2] + int(idx / (std::size_t(bx) * by));
    if (inside_[idx]) continue;
    const Eigen::Vector3d p(i, j, k);
    for (int n = 0; n < 27; ++n) {
      if (n == D::rest) continue;
      const int cx = D::cx(n), cy = D::cy(n), cz = D::cz(n);
      if (!insideNode(i + cx, j + cy, k + cz)) continue;
      const Eigen::Vector3d c(cx, cy, cz);
      double q;
      if (!nearestCut(mesh, P, tris, p, c, q)) {
        q = 0.5;
        ++fallback_;
      }
      q = std::clamp(q, kMinLinkQ, 1.0);
      HostLink L;
      L.cell = box_.index(i, j, k);
      L.dir = n;
      L.q = q;
      L.body = bodyId;
      const double pc[3] = {i + q * cx, j + q * cy, k + q * cz};
      xf.wallVelocity(pc, L.uw);
      const int mi = i - cx, mj = j - cy, mk = k - cz;
      if (mi >= 0 && mi < box_.nx && mj >= 0 && mj < box_.ny && mk >= 0 && mk < box_.nz &&
          !insideNode(mi, mj, mk)) {
        double tm;
        if (!nearestCut(mesh, P, tris, Eigen::Vector3d(mi, mj, mk), c, tm)) L.flags |= kernels::kLinkSecondNode;
      }
      links_.push_back(L);
    }
  }
}

bool ClosedMeshBody::insideNode(int i, int j, int k) const {
  if (!cls_.contains(i, j, k)) return false;
  const int bx = cls_.hi[0] - cls_.lo[0], by = cls_.hi[1] - cls_.lo[1];
  return inside_[std::size_t(i - cls_.lo[0]) + std::size_t(bx) * (std::size_t(j - cls_.lo[1]) + std::size_t(by) * (k - cls_.lo[2]))] != 0;
}

}  // namespace wingbeat::geometry
