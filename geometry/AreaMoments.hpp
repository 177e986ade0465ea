// Implements: area moments of a plane region in the body (y, z) plane up to second order,
//   S = ∫dA, S_y = ∫y dA, S_z = ∫z dA, S_yy = ∫y² dA, S_zz = ∫z² dA, S_yz = ∫yz dA,
// exactly for polygons (Green's theorem, e.g. Steger 1996, "On the calculation of arbitrary
// moments of polygons") and triangle sets (exact quadratic integration over each triangle).
// Moments are about the body origin O. Units: metres to the powers shown (m², m³, m⁴).
// Test: tests/geometry/test_PolygonCsv.cpp, tests/geometry/test_MassProperties.cpp
#pragma once
#include <Eigen/Dense>
#include <array>
#include <vector>

namespace wingbeat::geometry {

/// A point of the body y-z plane: (y, z) in metres.
using Point2 = Eigen::Vector2d;

struct AreaMoments {
  double S_m2 = 0, Sy_m3 = 0, Sz_m3 = 0, Syy_m4 = 0, Szz_m4 = 0, Syz_m4 = 0;
  AreaMoments& operator+=(const AreaMoments& o);
};

/// Moments of a simple polygon (either orientation; the result is that of the enclosed
/// region, i.e. the counter-clockwise sum).
AreaMoments polygonMoments(const std::vector<Point2>& polygon);

/// Moments of the union of (non-overlapping) triangles; orientation does not matter.
AreaMoments trianglesMoments(const std::vector<Point2>& vertices,
                             const std::vector<std::array<int, 3>>& triangles);

/// Signed area (positive for counter-clockwise in (y, z), i.e. normal along +x).
double signedArea(const std::vector<Point2>& polygon);

}  // namespace wingbeat::geometry
