// Implements: reading a planform outline from CSV: one vertex "y, z" per line in the body
// frame (BENCHMARK_WING.md: y spanwise from O, z chordwise from the hinge line), in file
// units times `metresPerUnit` (default 1e-3: millimetres). Separators: comma, semicolon,
// tab or blanks. A first line that is not two numbers is a header; '#' starts a comment;
// blank lines are skipped; a last vertex repeating the first is dropped. The polygon is
// returned counter-clockwise in (y, z). Errors (std::runtime_error naming the file and,
// where it applies, the line): unreadable file, malformed line, fewer than 3 vertices,
// zero area, self-intersection. Units: metres. Test: tests/geometry/test_PolygonCsv.cpp
#pragma once
#include <string>
#include <vector>
#include "geometry/AreaMoments.hpp"

namespace wingbeat::geometry {

std::vector<Point2> readPolygonCsv(const std::string& path, double metresPerUnit = 1e-3);

/// Checks a polygon (>= 3 vertices, non-zero area, simple), orients it counter-clockwise;
/// throws std::runtime_error mentioning `what` on failure.
void checkAndOrientPolygon(std::vector<Point2>& polygon, const std::string& what);

}  // namespace wingbeat::geometry
