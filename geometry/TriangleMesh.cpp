// Implements: see TriangleMesh.hpp.
#include "geometry/TriangleMesh.hpp"
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace wingbeat::geometry {

void TriangleMesh::addTriangleWelded(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  auto find = [&](const Eigen::Vector3d& p) {
    const auto [it, inserted] = weldIndex_.try_emplace({p.x(), p.y(), p.z()}, int(vertices.size()));
    if (inserted) vertices.push_back(p);
    return it->second;
  };
  const int ia = find(a), ib = find(b), ic = find(c);
  triangles.push_back({ia, ib, ic});
}

double TriangleMesh::area_m2() const {
  double s = 0;
  for (const auto& t : triangles)
    s += 0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
  return s;
}

namespace {
std::map<std::pair<int, int>, int> directedEdgeCounts(const std::vector<std::array<int, 3>>& tris) {
  std::map<std::pair<int, int>, int> e;
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) ++e[{t[k], t[(k + 1) % 3]}];
  return e;
}
}  // namespace

bool TriangleMesh::isClosed() const {
  if (triangles.empty()) return false;
  const auto e = directedEdgeCounts(triangles);
  for (const auto& [edge, n] : e) {
    if (n != 1) return false;
    auto it = e.find({edge.second, edge.first});
    if (it == e.end() || it->second != 1) return false;
  }
  return true;
}

std::vector<std::vector<int>> TriangleMesh::boundaryLoops() const {
  const auto e = directedEdgeCounts(triangles);
  std::map<int, int> next;  // boundary edge a -> b
  for (const auto& [edge, n] : e) {
    const bool twin = e.count({edge.second, edge.first}) > 0;
    if (twin) continue;
    if (n != 1 || next.count(edge.first))
      throw std::runtime_error("mesh '" + source + "': non-manifold or inconsistently oriented boundary at vertex " +
                               std::to_string(edge.first));
    next[edge.first] = edge.second;
  }
  std::vector<std::vector<int>> loops;
  while (!next.empty()) {
    std::vector<int> loop;
    int v = next.begin()->first;
    const int start = v;
    do {
      auto it = next.find(v);
      if (it == next.end())
        throw std::runtime_error("mesh '" + source + "': open boundary chain at vertex " + std::to_string(v));
      loop.push_back(v);
      v = it->second;
      next.erase(it);
    } while (v != start);
    loops.push_back(std::move(loop));
  }
  return loops;
}

void TriangleMesh::boundingBox(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const {
  lo = Eigen::Vector3d::Constant(1e300);
  hi = Eigen::Vector3d::Constant(-1e300);
  for (const auto& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

bool TriangleMesh::isFlat(double relTol, Eigen::Vector3d* normalOut, double* offsetOut) const {
  if (triangles.empty()) return false;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (const auto& t : triangles) n += (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
  if (n.norm() == 0) return false;
  n.normalize();
  Eigen::Vector3d lo, hi;
  boundingBox(lo, hi);
  const double tol = relTol * (hi - lo).norm();
  const double d = n.dot(vertices[triangles[0][0]]);
  for (const auto& v : vertices)
    if (std::fabs(n.dot(v) - d) > tol) return false;
  if (normalOut) *normalOut = n;
  if (offsetOut) *offsetOut = d;
  return true;
}

double TriangleMesh::signedVolume_m3() const {
  double v = 0;
  for (const auto& t : triangles) v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]])) / 6.0;
  return v;
}

void TriangleMesh::orientOutward() {
  if (signedVolume_m3() < 0)
    for (auto& t : triangles) std::swap(t[1], t[2]);
}

}  // namespace wingbeat::geometry
