// Tests: geometry/PolygonCsv.hpp, geometry/Polygon.hpp, geometry/AreaMoments.hpp and
// Planform::fromCsv: a rectangle and a triangle give exact (analytic) area and moments;
// malformed files give std::runtime_error naming the file and line.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <string>
#include "geometry/Planform.hpp"
#include "geometry/Polygon.hpp"
#include "geometry/PolygonCsv.hpp"

using namespace wingbeat::geometry;
namespace fs = std::filesystem;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "wingbeat_geometry_tests";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}
std::string errorOf(const std::string& path) {
  try {
    readPolygonCsv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(GeometryPolygonCsv, RectangleExactProperties) {
  // y in [1, 9] mm, z in [0.5, 2.5] mm, clockwise, with a header, a comment and a blank line
  const auto path = writeTemp("rect.csv", "y_mm, z_mm\n1, 0.5\n1, 2.5  # root TE\n\n9, 2.5\n9, 0.5\n");
  const Planform p = Planform::fromCsv(path);
  const auto pr = p.properties();
  const double a = 8e-3, b = 2e-3, y0 = 1e-3, z0 = 0.5e-3, R = 9e-3;
  EXPECT_NEAR(pr.area_m2, a * b, 1e-20);
  EXPECT_NEAR(pr.span_m, R, 1e-15);
  EXPECT_NEAR(pr.meanChord_m, a * b / R, 1e-16);
  EXPECT_NEAR(pr.maxChord_m, b, 1e-16);
  // r̂1 = ∫ b y dy /(S R) = (y1² - y0²)/(2 a R) ; r̂2² = (y1³ - y0³)/(3 a R²)
  EXPECT_NEAR(pr.r1hat, (R * R - y0 * y0) / (2 * a * R), 1e-14);
  EXPECT_NEAR(pr.r2hat, std::sqrt((R * R * R - y0 * y0 * y0) / (3 * a * R * R)), 1e-14);
  const auto& m = p.moments();
  EXPECT_NEAR(m.Sz_m3, a * (std::pow(z0 + b, 2) - z0 * z0) / 2, 1e-20);
  EXPECT_NEAR(m.Szz_m4, a * (std::pow(z0 + b, 3) - std::pow(z0, 3)) / 3, 1e-22);
  EXPECT_NEAR(m.Syz_m4, (R * R - y0 * y0) / 2 * (std::pow(z0 + b, 2) - z0 * z0) / 2, 1e-22);
  EXPECT_GT(signedArea(p.outline()), 0.0);  // re-oriented counter-clockwise
  EXPECT_NEAR(trianglesMoments(p.triangulationVertices(), p.triangles()).S_m2, a * b, 1e-18);
}

TEST(GeometryPolygonCsv, TriangleExactProperties) {
  // right triangle with the root chord at y = 0: (0,0), (0,c), (R,0): c(y) = c (1 - y/R)
  const auto path = writeTemp("tri.csv", "0;0\n0;3\n12;0\n");  // semicolons, mm
  const Planform p = Planform::fromCsv(path);
  const auto pr = p.properties();
  const double c = 3e-3, R = 12e-3;
  EXPECT_NEAR(pr.area_m2, c * R / 2, 1e-18);
  EXPECT_NEAR(pr.span_m, R, 1e-15);
  EXPECT_NEAR(pr.maxChord_m, c, 1e-16);
  EXPECT_NEAR(pr.r1hat, 1.0 / 3.0, 1e-14);           // ∫c(1-η)η dη / (1/2) = 1/3
  EXPECT_NEAR(pr.r2hat, std::sqrt(1.0 / 6.0), 1e-14);  // ∫c(1-η)η² dη / (1/2) = 1/6
  EXPECT_NEAR(p.chordAt(6e-3), 1.5e-3, 1e-16);
  EXPECT_NEAR(p.moments().Syz_m4, R * R * c * c / 24, 1e-24);  // ∫∫ y z over the triangle
}

TEST(GeometryPolygonCsv, MalformedLineNamesFileAndLine) {
  const auto path = writeTemp("bad.csv", "y,z\n0,0\n1,x\n1,1\n");
  const std::string e = errorOf(path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  const auto path2 = writeTemp("bad2.csv", "0,0\n1,0,5\n1,1\n");
  const std::string e2 = errorOf(path2);
  EXPECT_NE(e2.find("line 2"), std::string::npos) << e2;
  const auto path3 = writeTemp("bad3.csv", "0,0\n1,\n1,1\n");
  EXPECT_NE(errorOf(path3).find("line 2"), std::string::npos);
}

TEST(GeometryPolygonCsv, OtherErrors) {
  EXPECT_NE(errorOf("/nonexistent/wing.csv").find("cannot open"), std::string::npos);
  EXPECT_NE(errorOf(writeTemp("two.csv", "0 0\n1 1\n")).find("at least 3"), std::string::npos);
  EXPECT_NE(errorOf(writeTemp("bowtie.csv", "0 0\n2 2\n2 0\n0 3\n")).find("not simple"), std::string::npos);
  const std::string eLine = errorOf(writeTemp("line.csv", "0 0\n1 1\n2 2\n"));
  EXPECT_NE(eLine.find("zero area"), std::string::npos) << eLine;
}

TEST(GeometryPolygon, ChordLengthAndTriangulationOfConcavePolygon) {
  // an L-shape: chord 2 for y in (0,1), 1 for y in (1,3)
  std::vector<Point2> L = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(isSimplePolygon(L));
  EXPECT_DOUBLE_EQ(chordLengthAt(L, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(chordLengthAt(L, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(chordLengthAt(L, 1.0, false), 2.0);
  EXPECT_DOUBLE_EQ(chordLengthAt(L, 1.0, true), 1.0);
  EXPECT_DOUBLE_EQ(maxChord(L), 2.0);
  const auto tris = triangulatePolygon(L);
  EXPECT_EQ(tris.size(), 4u);
  EXPECT_NEAR(trianglesMoments(L, tris).S_m2, 4.0, 1e-14);
  EXPECT_NEAR(trianglesMoments(L, tris).Syy_m4, polygonMoments(L).Syy_m4, 1e-13);
  EXPECT_TRUE(pointInPolygon(L, {0.5, 1.5}));
  EXPECT_FALSE(pointInPolygon(L, {2.0, 1.5}));
}
