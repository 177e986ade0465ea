// Implements: a STATIC closed triangle-mesh body (validation geometry). Inside test and link
// cutting run on the HOST, once, at set-up; the result is uploaded as StaticLinks and
// appended to the per-step link list on the device. Moving meshes are not supported.
//  - inside: parity of crossings of the lattice line through each (j, k) row along +x with
//    the mesh (Jordan curve theorem in 3D); the crossing test projects each triangle onto the
//    (y, z) lattice plane and owns points on its edges by a simulation-of-simplicity rule
//    (the sample point is perturbed by (eps, eps²)), with edge functions evaluated in a
//    canonical vertex order, so rays through shared edges or vertices are counted once.
//    A node counts as inside when an odd number of crossings lie strictly below it in x.
//  - links: from nodes outside to nodes inside (as for analytic closed bodies), q from the
//    nearest Moeller-Trumbore (1997) segment-triangle hit among triangles near the node,
//    clamped to [kMinLinkQ, 1]; kLinkSecondNode as in findLinks. Wall velocity from the
//    (constant) rigid motion.
// Units: mesh in body metres; links in lattice units. Test: tests/geometry/test_ClosedMesh.cpp
#pragma once
#include <cstdint>
#include <vector>
#include "geometry/LatticeFrame.hpp"
#include "geometry/Pose.hpp"
#include "geometry/StaticLinks.hpp"
#include "geometry/TriangleMesh.hpp"

namespace wingbeat::geometry {

class ClosedMeshBody {
 public:
  /// Throws std::runtime_error if the mesh is not closed.
  ClosedMeshBody(const TriangleMesh& mesh, const RigidMotion& motion, const LatticeFrame& frame, int bodyId,
                 int margin = 2);

  const Band& band() const { return band_; }
  const std::vector<HostLink>& links() const { return links_; }
  /// Block cell indices of the nodes inside the body.
  const std::vector<int>& solidCells() const { return solidCells_; }
  /// Classification of node (i, j, k) (also one layer beyond the block); nodes outside the
  /// band are outside.
  bool insideNode(int i, int j, int k) const;
  /// Links whose cut was not found by the triangle test (round-off at edges; q = 0.5 used).
  int fallbackLinks() const { return fallback_; }

  template <class MemSpace>
  StaticLinks<MemSpace> upload(const std::string& label = "wingbeat::meshLinks") const {
    return StaticLinks<MemSpace>(links_, solidCells_, label);
  }

 private:
  /// inside_ over cls_ and solidCells_ from the row crossings (vertices P in lattice nodes).
  void classifyInside(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P);
  /// links_ from the outside nodes of the band to their inside neighbours.
  void addLinks(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& P, const RigidMotion& motion,
                const LatticeFrame& frame, int bodyId);

  Band band_;  // nodes of the block near the body
  Band cls_;   // classified nodes: band_ plus one layer beyond the block where band_ touches it
  kernels::Box box_;
  std::vector<std::uint8_t> inside_;  // over the band, band-local lexicographic index
  std::vector<HostLink> links_;
  std::vector<int> solidCells_;
  int fallback_ = 0;
};

}  // namespace wingbeat::geometry
