// Implements: the body shapes that link search understands, on the host (Shape) and as a
// device POD (DeviceShape, its plate polygon in a View), in body-frame metres:
//   Sphere    |x - c|² <= r²                                     (closed ball: a node on
//   Cylinder  |(x - c) - ((x - c)·e) e|² <= r²  and, if finite,   the surface is solid)
//             |(x - c)·e| <= L/2  (c = centre of the axis segment, e unit axis)
//   inverted  (sphere, cylinder) the complement: fluid inside, solid outside, e.g. the outer
//             wall of a cylindrical Couette cell (VALIDATION.md A.3); a node on the surface
//             is still solid (|x - c|² >= r² for a sphere). Its band is the whole block.
//   Plate     zero-thickness polygon in the plane x_b = 0, vertices (y, z); side rule:
//             a point is on the + side iff x_b > 0, so x_b = 0 counts as the - side
//             (the plate is taken at x_b = +0).
// Segment queries (device): the interval of a line inside the quadric for closed shapes
// (ray-quadric roots in the cancellation-free form; the solid entry is its first root, or for
// an inverted shape its second), and the plate crossing of a segment from a - side point a
// to a + side point b, t = -a_x/(b_x - a_x), always evaluated in that (a, b) order so that
// both end nodes of a crossing get bit-identical answers; then an even-odd point-in-polygon
// test of the crossing point in (y, z). Units: metres (body frame).
// Test: tests/geometry/test_FindLinksSphere.cpp, tests/geometry/test_FindLinksPlate.cpp,
// tests/geometry/test_FindLinksInverted.cpp
#pragma once
#include <Eigen/Dense>
#include <Kokkos_Core.hpp>
#include <string>
#include <vector>
#include "geometry/AreaMoments.hpp"
#include "geometry/LatticeFrame.hpp"
#include "geometry/Pose.hpp"
#include "kernels/lattice/Math.hpp"

namespace wingbeat::geometry {

class Planform;

enum class ShapeKind : int { Sphere = 0, Cylinder = 1, Plate = 2 };

template <class MemSpace>
struct DeviceShape {
  using PolygonView = Kokkos::View<const double**, Kokkos::LayoutRight, MemSpace>;
  ShapeKind kind = ShapeKind::Sphere;
  double centre[3] = {0, 0, 0};  ///< sphere centre; cylinder axis midpoint (any axis point if infinite)
  double radius = 0;
  double axis[3] = {0, 1, 0};    ///< cylinder unit axis
  double halfLength = 0;         ///< cylinder L/2; <= 0: infinite
  PolygonView polygon;           ///< plate: (n, 2) vertices (y, z)
  int nVertices = 0;
  double yMin = 0, yMax = 0, zMin = 0, zMax = 0;  ///< plate polygon bounds
  bool inverted = false;         ///< closed shapes: fluid inside, solid outside (the complement)

  KOKKOS_INLINE_FUNCTION bool closed() const { return kind != ShapeKind::Plate; }
  KOKKOS_INLINE_FUNCTION static bool plusSide(const double x[3]) { return x[0] > 0.0; }

  /// Whether x is in the quadric region itself (not inverted); `strict` excludes the surface.
  KOKKOS_INLINE_FUNCTION bool inRegion(const double x[3], bool strict) const {
    const double w[3] = {x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]};
    const double rr = radius * radius;
    if (kind == ShapeKind::Sphere) {
      const double d2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
      return strict ? d2 < rr : d2 <= rr;
    }
    if (kind == ShapeKind::Cylinder) {
      const double s = w[0] * axis[0] + w[1] * axis[1] + w[2] * axis[2];
      const double u[3] = {w[0] - s * axis[0], w[1] - s * axis[1], w[2] - s * axis[2]};
      const double d2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
      if (strict ? d2 >= rr : d2 > rr) return false;
      if (halfLength <= 0.0) return true;
      return strict ? (s < halfLength && -s < halfLength) : (s <= halfLength && -s <= halfLength);
    }
    return false;
  }

  /// Whether x is solid (the surface counts as solid, also for inverted shapes).
  KOKKOS_INLINE_FUNCTION bool inside(const double x[3]) const {
    return inverted ? !inRegion(x, true) : inRegion(x, false);
  }

  /// A point farther than `reach` from the surface cannot have links (quick reject).
  KOKKOS_INLINE_FUNCTION bool farFrom(const double x[3], double reach) const {
    const double w[3] = {x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]};
    if (kind == ShapeKind::Plate) return x[0] > reach || -x[0] > reach;
    if (inverted) {  // far when deep inside the quadric region (outside it is solid: no links either)
      const double ri = radius - reach;
      if (ri <= 0.0) return false;
      if (kind == ShapeKind::Sphere) return w[0] * w[0] + w[1] * w[1] + w[2] * w[2] < ri * ri;
      const double s = w[0] * axis[0] + w[1] * axis[1] + w[2] * axis[2];
      const double u[3] = {w[0] - s * axis[0], w[1] - s * axis[1], w[2] - s * axis[2]};
      if (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] >= ri * ri) return false;
      return halfLength <= 0.0 || (s < halfLength - reach && -s < halfLength - reach);
    }
    if (kind == ShapeKind::Sphere) {
      const double rr = radius + reach;
      return w[0] * w[0] + w[1] * w[1] + w[2] * w[2] > rr * rr;
    }
    const double s = w[0] * axis[0] + w[1] * axis[1] + w[2] * axis[2];
    const double u[3] = {w[0] - s * axis[0], w[1] - s * axis[1], w[2] - s * axis[2]};
    const double rr = radius + reach;
    if (u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > rr * rr) return true;
    return halfLength > 0.0 && (s > halfLength + reach || -s > halfLength + reach);
  }

  /// Closed shapes: the parameter interval [tin, tout] where x0 + t d is in the quadric
  /// region (the solid of a non-inverted shape, the fluid of an inverted one); false if the
  /// line misses the region.
  KOKKOS_INLINE_FUNCTION bool regionInterval(const double x0[3], const double d[3], double& tin,
                                            double& tout) const {
    const double w[3] = {x0[0] - centre[0], x0[1] - centre[1], x0[2] - centre[2]};
    double u0[3] = {w[0], w[1], w[2]}, ud[3] = {d[0], d[1], d[2]};
    double s0 = 0, sd = 0;
    if (kind == ShapeKind::Cylinder) {
      s0 = w[0] * axis[0] + w[1] * axis[1] + w[2] * axis[2];
      sd = d[0] * axis[0] + d[1] * axis[1] + d[2] * axis[2];
      for (int r = 0; r < 3; ++r) {
        u0[r] -= s0 * axis[r];
        ud[r] -= sd * axis[r];
      }
    }
    // quadratic a t² + 2 b t + c <= 0 for the (radial) distance
    const double a = ud[0] * ud[0] + ud[1] * ud[1] + ud[2] * ud[2];
    const double b = u0[0] * ud[0] + u0[1] * ud[1] + u0[2] * ud[2];
    const double c = u0[0] * u0[0] + u0[1] * u0[1] + u0[2] * u0[2] - radius * radius;
    double lo = -1e300, hi = 1e300;
    if (a > 0.0) {
      const double disc = b * b - a * c;
      if (disc < 0.0) return false;
      const double sq = kernels::math::sqrt(disc);
      const double qq = b >= 0.0 ? -(b + sq) : (sq - b);  // -(b + sign(b) sq), no cancellation
      if (qq == 0.0) {
        lo = hi = 0.0;
      } else {
        const double r1 = qq / a, r2 = c / qq;
        lo = r1 < r2 ? r1 : r2;
        hi = r1 < r2 ? r2 : r1;
      }
    } else if (c > 0.0) {
      return false;  // parallel to the axis (or d = 0) and radially outside
    }
    if (kind == ShapeKind::Cylinder && halfLength > 0.0) {
      if (sd == 0.0) {
        if (s0 > halfLength || -s0 > halfLength) return false;
      } else {
        double t0 = (-halfLength - s0) / sd, t1 = (halfLength - s0) / sd;
        if (t0 > t1) {
          const double tmp = t0;
          t0 = t1;
          t1 = tmp;
        }
        lo = lo > t0 ? lo : t0;
        hi = hi < t1 ? hi : t1;
      }
    }
    if (lo > hi) return false;
    tin = lo;
    tout = hi;
    return true;
  }

  /// Closed shapes, x0 fluid and x0 + d solid: the fraction t in [0, 1] of the segment where
  /// it enters the solid (the entry root, or for an inverted shape the exit root of the region).
  KOKKOS_INLINE_FUNCTION double solidEntry(const double x0[3], const double d[3]) const {
    double tin, tout;
    if (!regionInterval(x0, d, tin, tout)) return inverted ? 0.0 : 1.0;  // miss only by round-off
    return inverted ? tout : tin;
  }

  /// Even-odd test of (y, z) against the plate polygon (half-open convention).
  KOKKOS_INLINE_FUNCTION bool inPolygon(double y, double z) const {
    if (y < yMin || y > yMax || z < zMin || z > zMax) return false;
    bool in = false;
    for (int i = 0, j = nVertices - 1; i < nVertices; j = i++) {
      const double yi = polygon(i, 0), zi = polygon(i, 1), yj = polygon(j, 0), zj = polygon(j, 1);
      if ((zi > z) != (zj > z)) {
        const double yc = yi + (z - zi) * (yj - yi) / (zj - zi);
        if (y < yc) in = !in;
      }
    }
    return in;
  }

  /// Squared distance from (y, z) to the polygon edge from vertex j to vertex i (the segment's
  /// nearest point, clamped to its ends); square metres.
  KOKKOS_INLINE_FUNCTION double edgeDistance2(int i, int j, double y, double z) const {
    const double ay = polygon(j, 0), az = polygon(j, 1);
    const double ey = polygon(i, 0) - ay, ez = polygon(i, 1) - az;
    const double ee = ey * ey + ez * ez;
    double t = ee > 0.0 ? ((y - ay) * ey + (z - az) * ez) / ee : 0.0;
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    const double dy = y - ay - t * ey, dz = z - az - t * ez;
    return dy * dy + dz * dz;
  }

  /// Distance from (y, z) to the nearest edge of the plate polygon (point-segment distance,
  /// minimum over the edges); metres.
  KOKKOS_INLINE_FUNCTION double edgeDistance(double y, double z) const {
    double best = 1e300;
    for (int i = 0, j = nVertices - 1; i < nVertices; j = i++) {
      const double d2 = edgeDistance2(i, j, y, z);
      best = d2 < best ? d2 : best;
    }
    return kernels::math::sqrt(best);
  }

  /// Plate with its edges smeared over a band of width w: the blocking weight in [0, 1] of a
  /// crossing at (y, z), 1/2 + s/w clamped, s the signed distance to the outline (+ inside).
  KOKKOS_INLINE_FUNCTION double edgeWeight(double y, double z, double w) const {
    if (y < yMin - w || y > yMax + w || z < zMin - w || z > zMax + w) return 0.0;
    const double d = edgeDistance(y, z);
    const double b = 0.5 + (inPolygon(y, z) ? d : -d) / w;
    return b < 0.0 ? 0.0 : (b > 1.0 ? 1.0 : b);
  }

  /// Plate: a on the - side (a_x <= 0), b on the + side (b_x > 0). Returns whether the
  /// crossing point lies on the plate, and t in [0, 1) measured from a.
  KOKKOS_INLINE_FUNCTION bool plateCrossing(const double a[3], const double b[3], double& t) const {
    double y, z;
    planeCrossing(a, b, t, y, z);
    return inPolygon(y, z);
  }

  /// As plateCrossing, with the edge smeared over width w (> 0): returns the blocking weight
  /// edgeWeight() of the crossing point (0: the segment passes beside the plate).
  KOKKOS_INLINE_FUNCTION double plateCrossingWeight(const double a[3], const double b[3], double w, double& t) const {
    double y, z;
    planeCrossing(a, b, t, y, z);
    return edgeWeight(y, z, w);
  }

  /// Where the segment a (- side) -> b (+ side) meets the plane x_b = 0: t from a, and (y, z).
  KOKKOS_INLINE_FUNCTION static void planeCrossing(const double a[3], const double b[3], double& t, double& y,
                                                   double& z) {
    t = -a[0] / (b[0] - a[0]);
    y = a[1] + t * (b[1] - a[1]);
    z = a[2] + t * (b[2] - a[2]);
  }

  /// Whether the segment p -> p2 is cut by the surface (for the second-node test).
  KOKKOS_INLINE_FUNCTION bool segmentCut(const double p[3], const double p2[3]) const {
    if (kind == ShapeKind::Plate) {
      const bool s0 = plusSide(p), s1 = plusSide(p2);
      if (s0 == s1) return false;
      double t;
      return s0 ? plateCrossing(p2, p, t) : plateCrossing(p, p2, t);
    }
    const double d[3] = {p2[0] - p[0], p2[1] - p[1], p2[2] - p[2]};
    double tin, tout;
    const bool hit = regionInterval(p, d, tin, tout);
    if (inverted) return !(hit && tin < 0.0 && tout > 1.0);  // not wholly inside the open region
    return hit && tin <= 1.0 && tout >= 0.0;
  }
};

/// Host description of a shape (body frame, metres).
class Shape {
 public:
  static Shape sphere(const Eigen::Vector3d& centre_m, double radius_m);
  /// Cylinder around the line through `centre_m` along `axis`; length_m <= 0: infinite,
  /// otherwise the finite cylinder with caps, centred at centre_m.
  static Shape cylinder(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& axis, double radius_m,
                        double length_m = 0.0);
  static Shape plate(std::vector<Point2> outline_m);
  static Shape plate(const Planform& planform);
  /// The complement of a sphere or cylinder: fluid inside, solid outside (throws for plates).
  Shape inverted() const;

  ShapeKind kind() const { return kind_; }
  bool closed() const { return kind_ != ShapeKind::Plate; }
  bool isInverted() const { return inverted_; }
  const std::vector<Point2>& polygon() const { return polygon_; }
  /// Lattice-frame axis-aligned bounds of the shape under `pose` (+-inf for infinite cylinders
  /// and for inverted shapes, whose band is then the whole block).
  void latticeBounds(const Pose& pose, Eigen::Vector3d& lo_m, Eigen::Vector3d& hi_m) const;
  /// The band of nodes within `margin` cells of the body (default 2, see findLinks).
  Band band(const Pose& pose, const LatticeFrame& frame, int margin = 2) const {
    Eigen::Vector3d lo, hi;
    latticeBounds(pose, lo, hi);
    return bandFromBounds(lo, hi, frame, margin);
  }

  /// Device copy; the plate polygon is copied into a new View of MemSpace.
  template <class MemSpace>
  DeviceShape<MemSpace> toDevice(const std::string& label = "wingbeat::shape.polygon") const {
    DeviceShape<MemSpace> d = podPart<MemSpace>();
    if (kind_ == ShapeKind::Plate) {
      Kokkos::View<double**, Kokkos::LayoutRight, MemSpace> v(label, polygon_.size(), 2);
      auto h = Kokkos::create_mirror_view(v);
      for (std::size_t i = 0; i < polygon_.size(); ++i) {
        h(i, 0) = polygon_[i].x();
        h(i, 1) = polygon_[i].y();
      }
      Kokkos::deep_copy(v, h);
      d.polygon = v;
    }
    return d;
  }

 private:
  template <class MemSpace>
  DeviceShape<MemSpace> podPart() const {
    DeviceShape<MemSpace> d;
    d.kind = kind_;
    for (int r = 0; r < 3; ++r) {
      d.centre[r] = centre_[r];
      d.axis[r] = axis_[r];
    }
    d.radius = radius_;
    d.halfLength = halfLength_;
    d.nVertices = int(polygon_.size());
    d.yMin = yMin_;
    d.yMax = yMax_;
    d.zMin = zMin_;
    d.zMax = zMax_;
    d.inverted = inverted_;
    return d;
  }
  ShapeKind kind_ = ShapeKind::Sphere;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero(), axis_ = Eigen::Vector3d::UnitY();
  double radius_ = 0, halfLength_ = 0;
  std::vector<Point2> polygon_;
  double yMin_ = 0, yMax_ = 0, zMin_ = 0, zMax_ = 0;
  bool inverted_ = false;
};

}  // namespace wingbeat::geometry
