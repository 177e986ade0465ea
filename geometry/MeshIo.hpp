// Implements: readers for triangle surface meshes: STL (ASCII and binary; binary is
// recognised by its size 84 + 50 n, since some binary files also begin with "solid") and
// Wavefront OBJ ("v" and "f" records; polygons fan-triangulated; v/vt/vn and negative
// indices accepted). Coincident STL corners are welded by exact coordinates.
// Units: file units times `metresPerUnit` (default 1e-3: files in millimetres), body frame.
// Errors: std::runtime_error naming the file (and line, for text formats).
// Test: tests/geometry/test_MeshIo.cpp
#pragma once
#include <string>
#include "geometry/TriangleMesh.hpp"

namespace wingbeat::geometry {

TriangleMesh readStl(const std::string& path, double metresPerUnit = 1e-3);
TriangleMesh readObj(const std::string& path, double metresPerUnit = 1e-3);
/// Chooses the reader from the extension (.stl or .obj, case-insensitive).
TriangleMesh readSurfaceMesh(const std::string& path, double metresPerUnit = 1e-3);

}  // namespace wingbeat::geometry
