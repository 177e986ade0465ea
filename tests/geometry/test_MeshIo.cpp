// Tests: geometry/MeshIo.hpp, geometry/TriangleMesh.hpp, Planform::fromFlatMesh: the same
// flat quad written as ASCII STL, binary STL and OBJ reads back with the same area (exact:
// 10 mm x 3 mm = 30 mm²) and converts to the same planform; a cube is recognised as closed
// with volume 8 mm³; wrong inputs give clear errors.
#include <gtest/gtest.h>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>
#include "geometry/MeshIo.hpp"
#include "geometry/Planform.hpp"

using namespace wingbeat::geometry;
namespace fs = std::filesystem;

namespace {
using Tri = std::array<std::array<float, 3>, 3>;

fs::path tempDir() {
  const fs::path dir = fs::temp_directory_path() / "wingbeat_geometry_tests";
  fs::create_directories(dir);
  return dir;
}
std::string writeAsciiStl(const std::string& name, const std::vector<Tri>& tris) {
  const auto p = tempDir() / name;
  std::ofstream f(p);
  f << "solid test\n";
  for (const auto& t : tris) {
    f << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& v : t) f << "      vertex " << v[0] << " " << v[1] << " " << v[2] << "\n";
    f << "    endloop\n  endfacet\n";
  }
  f << "endsolid test\n";
  return p.string();
}
std::string writeBinaryStl(const std::string& name, const std::vector<Tri>& tris) {
  const auto p = tempDir() / name;
  std::ofstream f(p, std::ios::binary);
  char header[80] = {};
  std::strncpy(header, "solid binary-but-says-solid", 79);  // must still be read as binary
  f.write(header, 80);
  const std::uint32_t n = std::uint32_t(tris.size());
  f.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    f.write(reinterpret_cast<const char*>(normal), 12);
    for (const auto& v : t) f.write(reinterpret_cast<const char*>(v.data()), 12);
    const std::uint16_t attr = 0;
    f.write(reinterpret_cast<const char*>(&attr), 2);
  }
  return p.string();
}
std::string writeObj(const std::string& name, const std::string& text) {
  const auto p = tempDir() / name;
  std::ofstream(p) << text;
  return p.string();
}

// quad in the body plane x = 0: y in [0, 10] mm, z in [0, 3] mm
const std::vector<Tri> kQuad = {Tri{{{0, 0, 0}, {0, 10, 0}, {0, 10, 3}}}, Tri{{{0, 0, 0}, {0, 10, 3}, {0, 0, 3}}}};

std::vector<Tri> cubeTris(float s) {
  const float v[8][3] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}, {0, 0, s}, {s, 0, s}, {s, s, s}, {0, s, s}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::vector<Tri> t;
  for (const auto& tri : f)
    t.push_back(Tri{{{v[tri[0]][0], v[tri[0]][1], v[tri[0]][2]},
                     {v[tri[1]][0], v[tri[1]][1], v[tri[1]][2]},
                     {v[tri[2]][0], v[tri[2]][1], v[tri[2]][2]}}});
  return t;
}
}  // namespace

TEST(GeometryMeshIo, FlatQuadSameAreaInAllFormats) {
  const auto a = readSurfaceMesh(writeAsciiStl("quad_ascii.stl", kQuad));
  const auto b = readSurfaceMesh(writeBinaryStl("quad_binary.stl", kQuad));
  const auto c = readSurfaceMesh(writeObj("quad.obj", "# quad\nv 0 0 0\nv 0 10 0\nv 0 10 3\nv 0 0 3\nf 1 2 3 4\n"));
  for (const auto* m : {&a, &b, &c}) {
    EXPECT_EQ(m->vertices.size(), 4u) << m->source;  // STL corners welded
    EXPECT_EQ(m->triangles.size(), 2u) << m->source;
    EXPECT_NEAR(m->area_m2(), 30e-6, 1e-18) << m->source;
    EXPECT_FALSE(m->isClosed());
    EXPECT_TRUE(m->isFlat());
    const Planform p = Planform::fromFlatMesh(*m);
    const auto pr = p.properties();
    EXPECT_NEAR(pr.area_m2, 30e-6, 1e-18);
    EXPECT_NEAR(pr.span_m, 10e-3, 1e-15);
    EXPECT_NEAR(pr.maxChord_m, 3e-3, 1e-15);
    EXPECT_NEAR(pr.r1hat, 0.5, 1e-12);
    EXPECT_NEAR(pr.r2hat, std::sqrt(1.0 / 3.0), 1e-12);
    EXPECT_EQ(p.outline().size(), 4u);
  }
  // metres instead of millimetres
  const auto m = readStl(writeAsciiStl("quad_m.stl", kQuad), 1.0);
  EXPECT_NEAR(m.area_m2(), 30.0, 1e-12);
}

TEST(GeometryMeshIo, ClosedCubeRecognised) {
  const auto stl = readSurfaceMesh(writeBinaryStl("cube.stl", cubeTris(2.0f)));
  const auto obj = readObj(writeObj("cube.obj",
                                    "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\nv 0 0 2\nv 2 0 2\nv 2 2 2\nv 0 2 2\n"
                                    "f 1 3 2\nf 1 4 3\nf 5/1 6/1 7/1\nf 5 7 8\nf 1//1 2//1 6//1\nf -8 -3 -4\n"
                                    "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n"));
  for (const auto* m : {&stl, &obj}) {
    EXPECT_TRUE(m->isClosed()) << m->source;
    EXPECT_EQ(m->vertices.size(), 8u);
    EXPECT_NEAR(m->signedVolume_m3(), 8e-9, 1e-21);
    EXPECT_NEAR(m->area_m2(), 24e-6, 1e-18);
    EXPECT_TRUE(m->boundaryLoops().empty());
    EXPECT_THROW(Planform::fromFlatMesh(*m), std::runtime_error);
  }
  // an open box (top removed) is not closed
  auto open = cubeTris(2.0f);
  open.erase(open.begin() + 2, open.begin() + 4);
  EXPECT_FALSE(readStl(writeAsciiStl("openbox.stl", open)).isClosed());
}

TEST(GeometryMeshIo, ClearErrors) {
  // flat, but in the plane z = 0 instead of the body plane x = 0
  const std::vector<Tri> wrongPlane = {Tri{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}};
  try {
    Planform::fromFlatMesh(readStl(writeAsciiStl("wrongplane.stl", wrongPlane)));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x = 0"), std::string::npos) << e.what();
  }
  auto msg = [](const std::string& path) -> std::string {
    try {
      readSurfaceMesh(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  const auto badObj = writeObj("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  EXPECT_NE(msg(badObj).find("line 3"), std::string::npos) << msg(badObj);
  EXPECT_NE(msg(badObj).find(badObj), std::string::npos);
  const auto badStl = writeObj("bad.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n");
  EXPECT_NE(msg(badStl).find("line 4"), std::string::npos) << msg(badStl);
  EXPECT_NE(msg(writeObj("junk.stl", "hello")).find("neither"), std::string::npos);
  EXPECT_NE(msg(writeObj("mesh.ply", "ply")).find("extension"), std::string::npos);
}
