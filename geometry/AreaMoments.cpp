// Implements: see AreaMoments.hpp.
#include "geometry/AreaMoments.hpp"
#include <cmath>

namespace wingbeat::geometry {

AreaMoments& AreaMoments::operator+=(const AreaMoments& o) {
  S_m2 += o.S_m2;
  Sy_m3 += o.Sy_m3;
  Sz_m3 += o.Sz_m3;
  Syy_m4 += o.Syy_m4;
  Szz_m4 += o.Szz_m4;
  Syz_m4 += o.Syz_m4;
  return *this;
}

double signedArea(const std::vector<Point2>& p) {
  double a = 0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % n];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

AreaMoments polygonMoments(const std::vector<Point2>& p) {
  AreaMoments m;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double y0 = p[i].x(), z0 = p[i].y();
    const double y1 = p[(i + 1) % n].x(), z1 = p[(i + 1) % n].y();
    const double cr = y0 * z1 - y1 * z0;
    m.S_m2 += cr / 2;
    m.Sy_m3 += (y0 + y1) * cr / 6;
    m.Sz_m3 += (z0 + z1) * cr / 6;
    m.Syy_m4 += (y0 * y0 + y0 * y1 + y1 * y1) * cr / 12;
    m.Szz_m4 += (z0 * z0 + z0 * z1 + z1 * z1) * cr / 12;
    m.Syz_m4 += (y0 * z1 + 2 * y0 * z0 + 2 * y1 * z1 + y1 * z0) * cr / 24;
  }
  if (m.S_m2 < 0) {
    m.S_m2 = -m.S_m2;
    m.Sy_m3 = -m.Sy_m3;
    m.Sz_m3 = -m.Sz_m3;
    m.Syy_m4 = -m.Syy_m4;
    m.Szz_m4 = -m.Szz_m4;
    m.Syz_m4 = -m.Syz_m4;
  }
  return m;
}

AreaMoments trianglesMoments(const std::vector<Point2>& v, const std::vector<std::array<int, 3>>& tris) {
  AreaMoments m;
  for (const auto& t : tris) {
    const Point2 &a = v[t[0]], &b = v[t[1]], &c = v[t[2]];
    const double A = 0.5 * std::fabs((b - a).x() * (c - a).y() - (c - a).x() * (b - a).y());
    const double sy = a.x() + b.x() + c.x(), sz = a.y() + b.y() + c.y();
    // ∫ f g dA = A/12 [Σ f_i g_i + (Σ f_i)(Σ g_i)] for linear f, g on a triangle
    const double yy = a.x() * a.x() + b.x() * b.x() + c.x() * c.x();
    const double zz = a.y() * a.y() + b.y() * b.y() + c.y() * c.y();
    const double yz = a.x() * a.y() + b.x() * b.y() + c.x() * c.y();
    m.S_m2 += A;
    m.Sy_m3 += A * sy / 3;
    m.Sz_m3 += A * sz / 3;
    m.Syy_m4 += A / 12 * (yy + sy * sy);
    m.Szz_m4 += A / 12 * (zz + sz * sz);
    m.Syz_m4 += A / 12 * (yz + sy * sz);
  }
  return m;
}

}  // namespace wingbeat::geometry
