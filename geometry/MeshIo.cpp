// Implements: see MeshIo.hpp.
#include "geometry/MeshIo.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace wingbeat::geometry {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(fmt::format("mesh file '{}': {}", path, what));
}

TriangleMesh readStlBinary(const std::string& path, double s, const std::vector<char>& data) {
  TriangleMesh m;
  m.source = path;
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* rec = data.data() + 84 + 50 * std::size_t(t);
    float f[12];
    std::memcpy(f, rec, sizeof f);  // normal, then three vertices (little-endian floats)
    Eigen::Vector3d v[3];
    for (int k = 0; k < 3; ++k) v[k] = s * Eigen::Vector3d(f[3 + 3 * k], f[4 + 3 * k], f[5 + 3 * k]);
    if (!v[0].allFinite() || !v[1].allFinite() || !v[2].allFinite())
      fail(path, fmt::format("binary STL: non-finite coordinate in triangle {}", t));
    m.addTriangleWelded(v[0], v[1], v[2]);
  }
  m.finishWelding();
  return m;
}

TriangleMesh readStlAscii(const std::string& path, double s, const std::string& text) {
  TriangleMesh m;
  m.source = path;
  std::istringstream in(text);
  std::string line;
  int lineNo = 0;
  std::vector<Eigen::Vector3d> corners;
  int facetLine = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word)) continue;
    std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (word == "facet") {
      if (!corners.empty()) fail(path, fmt::format("line {}: facet before the previous one ended", lineNo));
      facetLine = lineNo;
    } else if (word == "vertex") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) fail(path, fmt::format("line {}: 'vertex' needs three numbers", lineNo));
      corners.push_back(s * Eigen::Vector3d(x, y, z));
    } else if (word == "endfacet") {
      if (corners.size() != 3)
        fail(path, fmt::format("line {}: facet starting at line {} has {} vertices, expected 3", lineNo,
                               facetLine, corners.size()));
      m.addTriangleWelded(corners[0], corners[1], corners[2]);
      corners.clear();
    } else if (word != "solid" && word != "outer" && word != "endloop" && word != "endsolid") {
      fail(path, fmt::format("line {}: unexpected keyword '{}' in ASCII STL", lineNo, word));
    }
  }
  if (!corners.empty()) fail(path, "ASCII STL ends inside a facet");
  m.finishWelding();
  return m;
}

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

}  // namespace

TriangleMesh readStl(const std::string& path, double s) {
  std::ifstream f(path, std::ios::binary);
  if (!f) fail(path, "cannot open");
  std::vector<char> data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() == 84 + 50 * std::size_t(n)) {
      TriangleMesh m = readStlBinary(path, s, data);
      if (m.triangles.empty()) fail(path, "binary STL has no triangles");
      return m;
    }
  }
  std::string text(data.begin(), data.end());
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text.compare(first, 5, "solid") != 0)
    fail(path, "neither a binary STL (size != 84 + 50 n) nor an ASCII STL (no leading 'solid')");
  TriangleMesh m = readStlAscii(path, s, text);
  if (m.triangles.empty()) fail(path, "ASCII STL has no facets");
  return m;
}

TriangleMesh readObj(const std::string& path, double s) {
  std::ifstream f(path);
  if (!f) fail(path, "cannot open");
  TriangleMesh m;
  m.source = path;
  std::string line;
  int lineNo = 0;
  while (std::getline(f, line)) {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    if (!(ls >> word) || word[0] == '#') continue;
    if (word == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z)) fail(path, fmt::format("line {}: 'v' needs three numbers", lineNo));
      m.vertices.push_back(s * Eigen::Vector3d(x, y, z));
    } else if (word == "f") {
      std::vector<int> poly;
      std::string tok;
      while (ls >> tok) {
        const std::string head = tok.substr(0, tok.find('/'));
        int idx = 0;
        try {
          std::size_t used = 0;
          idx = std::stoi(head, &used);
          if (used != head.size()) throw std::invalid_argument("trailing");
        } catch (const std::exception&) {
          fail(path, fmt::format("line {}: bad face index '{}'", lineNo, tok));
        }
        const int nv = int(m.vertices.size());
        const int k = idx > 0 ? idx - 1 : nv + idx;
        if (idx == 0 || k < 0 || k >= nv)
          fail(path, fmt::format("line {}: face index {} out of range (1..{} so far)", lineNo, idx, nv));
        poly.push_back(k);
      }
      if (poly.size() < 3) fail(path, fmt::format("line {}: face with fewer than 3 vertices", lineNo));
      for (std::size_t k = 1; k + 1 < poly.size(); ++k) m.triangles.push_back({poly[0], poly[k], poly[k + 1]});
    }
    // other records (vt, vn, o, g, s, usemtl, mtllib, l) are ignored
  }
  if (m.triangles.empty()) fail(path, "OBJ has no faces");
  return m;
}

TriangleMesh readSurfaceMesh(const std::string& path, double s) {
  const std::string e = lowerExtension(path);
  if (e == ".stl") return readStl(path, s);
  if (e == ".obj") return readObj(path, s);
  fail(path, "unknown mesh extension '" + e + "' (expected .stl or .obj)");
}

}  // namespace wingbeat::geometry
