// Tests: geometry/ChordLaw.hpp, geometry/Planform.hpp, geometry/Quadrature.hpp against the
// tables of docs spec BENCHMARK_WING.md (chords to 1e-3 mm, c_max and r̂ to ±0.002,
// S = 54.0 mm² to ±0.01 mm², R = 15 mm) and the outline/triangulation consistency.
#include <gtest/gtest.h>
#include <cmath>
#include "geometry/ChordLaw.hpp"
#include "geometry/Planform.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/Quadrature.hpp"

using namespace wingbeat::geometry;

namespace {
struct Table {
  const char* name;
  double cmax_mm, r1, r2;
  double chord_mm[21];
};
// BENCHMARK_WING.md, stations eta = 0, 0.05, ..., 1
const Table kTables[2] = {
    {"eristalis", 4.347, 0.489, 0.554,
     {2.216, 2.707, 3.095, 3.410, 3.668, 3.878, 4.046, 4.176, 4.268, 4.325, 4.347, 4.332, 4.279, 4.186, 4.046,
      3.854, 3.597, 3.256, 2.790, 2.098, 0.000}},
    {"honeybee", 4.709, 0.508, 0.566,
     {1.410, 1.970, 2.470, 2.918, 3.315, 3.664, 3.964, 4.216, 4.418, 4.569, 4.666, 4.708, 4.689, 4.605, 4.450,
      4.212, 3.879, 3.427, 2.814, 1.940, 0.000}},
};
}  // namespace

TEST(GeometryQuadrature, TanhSinhHandlesEndpointSingularity) {
  // ∫_0^1 (1-x)^0.45 dx = 1/1.45 ; ∫_0^1 sqrt(x) dx = 2/3
  EXPECT_NEAR(integrateTanhSinh([](double x) { return std::pow(1 - x, 0.45); }, 0, 1), 1 / 1.45, 1e-13);
  EXPECT_NEAR(integrateTanhSinh([](double x) { return std::sqrt(x); }, 0, 1), 2.0 / 3.0, 1e-13);
  // Beta function B(1.55, 1.45) = Γ(1.55)Γ(1.45)/Γ(3)
  const double B = std::tgamma(1.55) * std::tgamma(1.45) / std::tgamma(3.0);
  EXPECT_NEAR(integrateTanhSinh([](double x) { return std::pow(x, 0.55) * std::pow(1 - x, 0.45); }, 0, 1), B, 1e-13);
}

TEST(GeometryChordLaw, ChordsAtTabulatedStations) {
  for (const auto& t : kTables) {
    const ChordLaw law = ChordLaw::named(t.name);
    for (int s = 0; s <= 20; ++s) {
      const double y = 0.05 * s * 15e-3;
      EXPECT_NEAR(law.chord(y) * 1e3, t.chord_mm[s], 1e-3) << t.name << " eta=" << 0.05 * s;
    }
  }
}

TEST(GeometryChordLaw, PropertiesMatchTable) {
  for (const auto& t : kTables) {
    const Planform p = Planform::named(t.name);
    const auto pr = p.properties();
    EXPECT_NEAR(pr.area_m2 * 1e6, 54.0, 0.01) << t.name;
    EXPECT_NEAR(pr.span_m * 1e3, 15.0, 1e-12) << t.name;
    EXPECT_NEAR(pr.meanChord_m * 1e3, 3.6, 0.001) << t.name;
    EXPECT_NEAR(pr.maxChord_m * 1e3, t.cmax_mm, 0.002) << t.name;
    EXPECT_NEAR(pr.r1hat, t.r1, 0.002) << t.name;
    EXPECT_NEAR(pr.r2hat, t.r2, 0.002) << t.name;
    // and to the 3 significant figures of the table
    EXPECT_NEAR(pr.r1hat, t.r1, 0.0005) << t.name;
    EXPECT_NEAR(pr.r2hat, t.r2, 0.0005) << t.name;
    EXPECT_NEAR(pr.maxChord_m * 1e3, t.cmax_mm, 0.0005) << t.name;
  }
}

TEST(GeometryChordLaw, MaxChordIsTheMaximum) {
  for (const auto& t : kTables) {
    const ChordLaw law = ChordLaw::named(t.name);
    const double cmax = law.maxChord_m();
    for (int s = 0; s <= 10000; ++s) EXPECT_LE(law.chord(s * 1.5e-6), cmax * (1 + 1e-15));
  }
}

TEST(GeometryChordLaw, OutlineAndTriangulationAgreeWithLaw) {
  for (const auto& t : kTables) {
    const Planform p = Planform::named(t.name, 200);
    EXPECT_EQ(p.outline().size(), 401u);
    EXPECT_GT(signedArea(p.outline()), 0.0) << "outline must be counter-clockwise in (y, z)";
    const double S = p.properties().area_m2;
    EXPECT_NEAR(signedArea(p.outline()) / S, 1.0, 1e-4) << t.name;
    const AreaMoments tm = trianglesMoments(p.triangulationVertices(), p.triangles());
    EXPECT_NEAR(tm.S_m2, signedArea(p.outline()), 1e-12 * S);
    for (const auto& tri : p.triangles()) {
      const auto &a = p.triangulationVertices()[tri[0]], &b = p.triangulationVertices()[tri[1]],
                 &c = p.triangulationVertices()[tri[2]];
      EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.0);
    }
    // leading edge straight at z_LE = 0.035 mm, trailing edge z_LE + c(y)
    for (const auto& v : p.outline()) {
      const double z = v.y();
      const bool le = std::fabs(z - 0.035e-3) < 1e-15;
      const bool te = std::fabs(z - (0.035e-3 + p.chordAt(v.x()))) < 1e-15;
      EXPECT_TRUE(le || te);
    }
    EXPECT_TRUE(isSimplePolygon(p.outline()));
  }
}

TEST(GeometryChordLaw, UnknownNameThrows) {
  EXPECT_THROW(ChordLaw::named("dragonfly"), std::invalid_argument);
  EXPECT_NO_THROW(ChordLaw::named("HoneyBee"));
}
