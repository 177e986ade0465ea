// Implements: src/flow/layout/NestedLayout.hpp (automatic nested-box placement, SI).
#include "src/flow/layout/NestedLayout.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace wingbeat::flow {
namespace {

std::int64_t floorTo(std::int64_t v, std::int64_t s) { return (v >= 0 ? v / s : -((-v + s - 1) / s)) * s; }
std::int64_t ceilTo(std::int64_t v, std::int64_t s) { return -floorTo(-v, s); }

/// Corners [lo, hi) per level in finest cells.
using Corners = std::vector<std::array<std::int64_t, 3>>;

/// s_l: finest cells per cell of level l (of L).
std::int64_t cellsOf(int L, int l) { return std::int64_t(1) << (L - 1 - l); }

void checkRequest(const LayoutRequest& r) {
  const int L = r.levels;
  if (L < 1 || L > kernels::refinement::GridHierarchy<double>::maxLevels)
    throw std::invalid_argument("placeNestedBoxes: levels must be 1..6");
  if (!(r.finestDx_m > 0)) throw std::invalid_argument("placeNestedBoxes: finestDx_m must be > 0");
  if (r.marginCells < 1) throw std::invalid_argument("placeNestedBoxes: marginCells must be >= 1");
  if (r.rowMultiple < 1 || (r.rowMultiple > 1 && r.rowMultiple % 2 != 0))
    throw std::invalid_argument("placeNestedBoxes: rowMultiple must be 1 or even");
  if (!r.explicitBoxes.empty() && int(r.explicitBoxes.size()) != L)
    throw std::invalid_argument("placeNestedBoxes: give one explicit box per level or none");
}

/// Extent [a0, a1) of level l along axis a in finest cells, before alignment: the explicit
/// box, or the body plus the margin (finest level), or the child grown by 1 + margin own cells;
/// level 0 also reaches the far field and carries the sponge outside it.
std::array<std::int64_t, 2> levelExtent(const LayoutRequest& r, int l, int a, const Corners& lo, const Corners& hi,
                                        double bodyLength) {
  const int L = r.levels;
  const double h = r.finestDx_m;
  std::int64_t a0, a1;
  if (!r.explicitBoxes.empty()) {
    a0 = std::int64_t(std::floor(r.explicitBoxes[l].min_m[a] / h + 1e-9));
    a1 = std::int64_t(std::ceil(r.explicitBoxes[l].max_m[a] / h - 1e-9));
  } else if (l == L - 1) {
    a0 = std::int64_t(std::floor(r.body.min_m[a] / h + 1e-9)) - r.marginCells;
    a1 = std::int64_t(std::ceil(r.body.max_m[a] / h - 1e-9)) + r.marginCells;
  } else {
    const std::int64_t gap = (1 + r.marginCells) * cellsOf(L, l);
    a0 = lo[l + 1][a] - gap;
    a1 = hi[l + 1][a] + gap;
    if (l == 0) {
      const double ff = r.farField_bodyLengths * bodyLength;
      a0 = std::min(a0, std::int64_t(std::floor((r.body.min_m[a] - ff) / h + 1e-9)));
      a1 = std::max(a1, std::int64_t(std::ceil((r.body.max_m[a] + ff) / h - 1e-9)));
    }
  }
  if (l == 0 && L == 1 && r.explicitBoxes.empty()) {
    const double ff = r.farField_bodyLengths * bodyLength;
    a0 = std::min(a0, std::int64_t(std::floor((r.body.min_m[a] - ff) / h + 1e-9)));
    a1 = std::max(a1, std::int64_t(std::ceil((r.body.max_m[a] + ff) / h - 1e-9)));
  }
  if (l == 0) {
    a0 -= r.spongeCells * cellsOf(L, 0);
    a1 += r.spongeCells * cellsOf(L, 0);
  }
  return {a0, a1};
}

/// Grows level l's aligned extent [lo, hi) along x (finest cells) on both sides, by whole
/// parent cells, until its block row (n active cells, plus Nest::ghost on each side for l > 0)
/// is a multiple of r.rowMultiple level-l cells. For l > 0 a parent cell is 2 level cells and
/// the row is even, so with an even multiple the growth is even and splits into two even parts.
void growRow(const LayoutRequest& r, int l, std::int64_t& lo, std::int64_t& hi) {
  const int L = r.levels, m = r.rowMultiple;
  if (m <= 1 || !r.explicitBoxes.empty()) return;
  const std::int64_t s = cellsOf(L, l), pad = l == 0 ? 0 : kernels::refinement::Nest::ghost;
  const std::int64_t row = (hi - lo) / s + 2 * pad, grow = (m - row % m) % m;
  const std::int64_t below = l == 0 ? grow / 2 : floorTo(grow / 2, 2);
  lo -= below * s;
  hi += (grow - below) * s;
}

/// The level boxes, SI boxes and spacings of the aligned corners; refuses a level closer than
/// 2 parent cells to its parent's edge (the gap rule of GridHierarchy).
Layout toLayout(const Corners& lo, const Corners& hi, double h, int L) {
  Layout out;
  out.levels.resize(L);
  out.boxes.resize(L);
  out.dx_m.resize(L);
  for (int l = 0; l < L; ++l) {
    out.dx_m[l] = h * double(cellsOf(L, l));
    for (int a = 0; a < 3; ++a) {
      out.levels[l].n[a] = int((hi[l][a] - lo[l][a]) / cellsOf(L, l));
      out.boxes[l].min_m[a] = double(lo[l][a]) * h;
      out.boxes[l].max_m[a] = double(hi[l][a]) * h;
      if (l > 0) {
        const std::int64_t o = lo[l][a] - lo[l - 1][a];
        out.levels[l].origin[a] = int(o / cellsOf(L, l - 1));
        // gap rule of GridHierarchy: 2 parent cells on each side
        if (o < 2 * cellsOf(L, l - 1) || hi[l - 1][a] - hi[l][a] < 2 * cellsOf(L, l - 1))
          throw std::invalid_argument("placeNestedBoxes: level " + std::to_string(l) +
                                      " must lie at least 2 parent cells inside level " + std::to_string(l - 1));
      }
    }
  }
  for (int a = 0; a < 3; ++a) out.origin_m[a] = out.boxes[0].min_m[a];
  return out;
}

}  // namespace

Layout placeNestedBoxes(const LayoutRequest& r) {
  checkRequest(r);
  const int L = r.levels;
  auto align = [&](int l) { return l == 0 ? cellsOf(L, 0) : cellsOf(L, l - 1); };  // parent cells
  // boxes [lo, hi) in finest cells, finest level first
  Corners lo(L), hi(L);
  double bodyLength = 0;
  for (int a = 0; a < 3; ++a) bodyLength = std::max(bodyLength, r.body.max_m[a] - r.body.min_m[a]);
  for (int l = L - 1; l >= 0; --l) {
    for (int a = 0; a < 3; ++a) {
      const auto [a0, a1] = levelExtent(r, l, a, lo, hi, bodyLength);
      lo[l][a] = floorTo(a0, align(l));
      hi[l][a] = ceilTo(a1, align(l));
      if (a == 0) growRow(r, l, lo[l][a], hi[l][a]);
      if (hi[l][a] - lo[l][a] < 2 * cellsOf(L, l))
        throw std::invalid_argument("placeNestedBoxes: level " + std::to_string(l) + " box is empty");
    }
  }
  return toLayout(lo, hi, r.finestDx_m, L);
}

}  // namespace wingbeat::flow
