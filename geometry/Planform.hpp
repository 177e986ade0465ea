// Implements: a wing planform, a zero-thickness flat plate in the body y-z plane (x = 0),
// from a chord law (BENCHMARK_WING.md), a user polygon (CSV) or a flat triangle mesh
// (STL/OBJ; converted through its single boundary loop). It keeps an outline polygon
// (counter-clockwise in (y, z), normal +x; 2n+1 vertices for chord laws), a triangulation
// (for VTK output) and the exact area moments about O, from which it reports
//   S, R (= largest y, span measured from O), c̄ = S/R, c_max, r̂1 = S_y/(S R),
//   r̂2 = sqrt(S_yy/(S R²))   (r̂_k^k = ∫c y^k dy/(S R^k)).
// For chord laws the moments come from quadrature of the law itself (not from the outline
// polygon, a piecewise-linear approximation whose area is 3e-5 (relative) too small at
// n = 200 cosine-spaced stations; the device plate uses that polygon). Units: metres. Test: tests/geometry/test_ChordLaw.cpp, test_PolygonCsv.cpp,
// test_MeshIo.cpp
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>
#include "geometry/AreaMoments.hpp"
#include "geometry/ChordLaw.hpp"
#include "geometry/TriangleMesh.hpp"

namespace wingbeat::geometry {

struct PlanformProperties {
  double area_m2 = 0, span_m = 0, meanChord_m = 0, maxChord_m = 0, r1hat = 0, r2hat = 0;
};

class Planform {
 public:
  /// Chord law sampled at n + 1 cosine-spaced stations along each edge.
  static Planform fromChordLaw(const ChordLaw& law, int stationsPerEdge = 200);
  /// "eristalis" or "honeybee".
  static Planform named(const std::string& name, int stationsPerEdge = 200);
  /// Any simple polygon in (y, z), metres; oriented counter-clockwise here.
  static Planform fromPolygon(std::vector<Point2> outline, const std::string& name = "polygon");
  static Planform fromCsv(const std::string& path, double metresPerUnit = 1e-3);
  /// A flat mesh lying in the body plane x = 0 (within relTol of its size) with exactly one
  /// boundary loop. Closed meshes are rejected (they are closed bodies: ClosedMeshBody).
  static Planform fromFlatMesh(const TriangleMesh& mesh, double relTol = 1e-9);
  /// By extension: .csv (polygon), .stl/.obj (flat mesh); otherwise a chord-law name.
  static Planform load(const std::string& pathOrName, double metresPerUnit = 1e-3);

  const std::string& name() const { return name_; }
  const std::vector<Point2>& outline() const { return outline_; }
  const std::vector<Point2>& triangulationVertices() const { return triVertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const AreaMoments& moments() const { return moments_; }
  const std::optional<ChordLaw>& chordLaw() const { return law_; }
  PlanformProperties properties() const;
  /// Chord at station y: the law itself where there is one, else the outline's chord.
  double chordAt(double y_m) const;

 private:
  std::string name_;
  std::vector<Point2> outline_;
  std::vector<Point2> triVertices_;
  std::vector<std::array<int, 3>> triangles_;
  AreaMoments moments_;
  std::optional<ChordLaw> law_;
  double maxChord_m_ = 0;
};

}  // namespace wingbeat::geometry
