// Implements: an indexed triangle surface mesh (body frame, metres) and its topology:
// closedness (every edge shared by exactly two triangles with opposite orientation, i.e. a
// closed oriented 2-manifold), boundary loops (edges used once, chained), flatness (all
// vertices on one plane), enclosed volume (divergence theorem) and orientation fix-up.
// Units: metres. Test: tests/geometry/test_MeshIo.cpp
#pragma once
#include <Eigen/Dense>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace wingbeat::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;    ///< metres, body frame
  std::vector<std::array<int, 3>> triangles;
  std::string source;                       ///< file it came from (for messages)

  /// Appends a triangle given by coordinates, merging vertices with identical coordinates
  /// (exact match: STL stores each facet's corners separately).
  void addTriangleWelded(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

  double area_m2() const;
  /// Closed, oriented 2-manifold: every undirected edge used exactly twice, once each way.
  bool isClosed() const;
  /// Loops of boundary edges (used by one triangle), each a vertex-index cycle following
  /// the triangles' orientation. Throws std::runtime_error on non-manifold boundaries.
  std::vector<std::vector<int>> boundaryLoops() const;
  /// All vertices within relTol * (bounding-box diagonal) of one plane; returns the unit
  /// normal (sign: that of the area-weighted triangle normals) and offset n.x = d.
  bool isFlat(double relTol = 1e-9, Eigen::Vector3d* normal = nullptr, double* offset = nullptr) const;
  /// Signed enclosed volume (positive for outward-oriented closed meshes).
  double signedVolume_m3() const;
  /// Flips all triangles if the signed volume is negative (closed meshes).
  void orientOutward();
  void boundingBox(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

 private:
  std::map<std::array<double, 3>, int> weldIndex_;  // exact-coordinate welding
 public:
  /// Drops the welding index (call after the last addTriangleWelded; saves memory).
  void finishWelding() { weldIndex_.clear(); }
};

}  // namespace wingbeat::geometry
