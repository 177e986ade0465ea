#include "src/parallel/HierarchySlices.hpp"
#include "kernels/refinement/RohdeInterface.hpp"  // Nest::ghost
#include <fmt/format.h>
#include <algorithm>
#include <string>
#include <cmath>
#include <stdexcept>

namespace wingbeat::parallel {

namespace {

using kernels::refinement::HierarchySpec;
using kernels::refinement::InterfaceScheme;
using kernels::refinement::Nest;

constexpr char axisName[3] = {'x', 'y', 'z'};

/// Level-0 position of level l's first active cell along `axis`, in level-l cells (an integer:
/// P_0 = 0, P_l = 2 (P_(l-1) + origin_l)).
std::vector<int> levelStarts(const HierarchySpec& spec, int axis) {
  std::vector<int> p(spec.levels.size(), 0);
  for (std::size_t l = 1; l < p.size(); ++l) p[l] = 2 * (p[l - 1] + spec.levels[l].origin[axis]);
  return p;
}

void checkAxis(int axis) {
  if (axis != 1 && axis != 2)
    throw std::invalid_argument(fmt::format("a nested hierarchy is cut along y or z, not axis {}", axis));
}

void refuseUnsplittable(const HierarchySpec& spec, int ranks, int axis) {
  if (ranks == 1) return;
  checkAxis(axis);
  const auto& kind = spec.faces.kind;
  if (kind[std::size_t(2 * axis)] == kernels::FaceKind::Periodic ||
      kind[std::size_t(2 * axis + 1)] == kernels::FaceKind::Periodic)
    throw std::invalid_argument(fmt::format(
        "a nested hierarchy with periodic {} faces cannot be cut along {} over ranks", axisName[axis], axisName[axis]));
  if (spec.interface == InterfaceScheme::Rohde)
    throw std::invalid_argument("the Rohde interface cannot be split over ranks; use the rescaled interface");
  for (const auto& p : spec.faces.profile)
    if (!p.empty()) throw std::invalid_argument("a face velocity profile cannot be split over ranks yet");
}

/// The owned and local ranges of every level for owned level-0 planes [A, B) along `axis`.
std::vector<LevelSlice> rangesOf(const HierarchySpec& spec, const std::vector<int>& start, int axis, int A, int B) {
  const int L = int(spec.levels.size()) - 1;
  std::vector<LevelSlice> out(spec.levels.size());
  for (int l = 0; l <= L; ++l) {
    const int n = spec.levels[l].n[axis], o = overlapPlanes(l, L);
    const auto clip = [n](int k) { return std::clamp(k, 0, n); };
    const int a = A * (1 << l) - start[l], b = B * (1 << l) - start[l];
    out[l] = {clip(a - o), clip(b + o), clip(a), clip(b)};
  }
  return out;
}

/// The local spec of one rank: extents and origins of its ranges along `axis`, periodic faces
/// at cuts.
HierarchySpec localSpec(const HierarchySpec& g, const std::vector<LevelSlice>& s, int axis, bool below, bool above) {
  HierarchySpec h = g;
  for (std::size_t l = 0; l < s.size(); ++l) {
    h.levels[l].n[axis] = s[l].hi - s[l].lo;
    if (l > 0) h.levels[l].origin[axis] = g.levels[l].origin[axis] + s[l].lo / 2 - s[l - 1].lo;
  }
  for (int side = 0; side < 2; ++side)
    if (side == 0 ? below : above) {
      const auto face = std::size_t(2 * axis + side);
      h.faces.kind[face] = kernels::FaceKind::Periodic;
      for (double& v : h.faces.velocity[face]) v = 0;
    }
  return h;
}

/// Every level on the rank, and each overlap inside the neighbour's own cells.
void checkSlice(const std::vector<HierarchySlice>& all, int r) {
  const auto& s = all[std::size_t(r)];
  for (std::size_t l = 0; l < s.levels.size(); ++l) {
    const auto& v = s.levels[l];
    if (v.hi - v.lo < (l == 0 ? 1 : 2))
      throw std::invalid_argument(fmt::format(
          "rank {}'s planes {}..{} hold no part of refinement level {}; use fewer ranks", r, s.slab.first,
          s.slab.first + s.slab.planes - 1, l));
    const bool pastUpper = s.upper >= 0 && v.hi > all[std::size_t(s.upper)].levels[l].ownHi;
    const bool pastLower = s.lower >= 0 && v.lo < all[std::size_t(s.lower)].levels[l].ownLo;
    if (pastUpper || pastLower)
      throw std::invalid_argument(fmt::format(
          "rank {}: the overlap of refinement level {} ({} planes of that level) reaches past the {} neighbour's "
          "own planes; each slab needs at least {} level-0 planes; use fewer ranks",
          r, l, overlapPlanes(int(l), int(s.levels.size()) - 1), pastUpper ? "upper" : "lower",
          overlapPlanes(0, int(s.levels.size()) - 1)));
  }
}

}  // namespace

int overlapPlanes(int level, int finest) {
  if (level == finest) return Nest::ghost;
  return 4;  // o_(l+1)/2 + 2 <= 4 with o_(l+1) <= 4, even (header)
}

std::vector<double> nestedPlaneCost(const HierarchySpec& spec, int axis) {
  const auto start = levelStarts(spec, axis);
  const int n0 = spec.levels[0].n[axis], u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<double> cost(std::size_t(n0), 0.0);
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    const auto& n = spec.levels[l].n;
    const int pad = l == 0 ? 0 : Nest::ghost;
    const double plane = std::ldexp(double(n[u] + 2 * pad) * double(n[v] + 2 * pad), int(l));
    for (int k = -pad; k < n[axis] + pad; ++k) {
      const int z0 = int(std::floor(std::ldexp(double(k + start[l]), -int(l))));
      cost[std::size_t(std::clamp(z0, 0, n0 - 1))] += plane;
    }
  }
  return cost;
}

std::vector<Slab> nestedSlabs(const HierarchySpec& spec, int ranks, int axis, int granule) {
  if (ranks == 1) return costBalancedSlabs(nestedPlaneCost(spec, axis), 1);
  checkAxis(axis);
  // the cuts inside the finest level's level-0 planes: then every rank owns cells of every level
  const int L = int(spec.levels.size()) - 1;
  const auto start = levelStarts(spec, axis);
  SlabLimits limits;
  limits.minPlanes = overlapPlanes(0, L);
  limits.firstCut = (start[L] >> L) + 1;                            // past the first finest plane
  limits.lastCut = (start[L] + spec.levels[L].n[axis] - 1) >> L;  // the last finest plane
  limits.granule = granule;
  try {
    return costBalancedSlabs(nestedPlaneCost(spec, axis), ranks, limits);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("cut along {}: {}", axisName[axis], e.what()));
  }
}

/// Level-0 planes along `axis` that hold finest-level cells.
static int finestSpan(const HierarchySpec& spec, int axis) {
  const int L = int(spec.levels.size()) - 1;
  const auto start = levelStarts(spec, axis);
  return ((start[L] + spec.levels[L].n[axis] - 1) >> L) - (start[L] >> L) + 1;
}

NestedCut nestedCut(const HierarchySpec& spec, int ranks, int axis, int granule) {
  if (axis >= 0) {
    checkAxis(axis);
    NestedCut c{axis, nestedSlabs(spec, ranks, axis, granule)};
    (void)sliceHierarchy(spec, c.slabs, axis);
    return c;
  }
  const int first = finestSpan(spec, 1) > finestSpan(spec, 2) ? 1 : 2, order[2] = {first, 3 - first};
  std::string reason;
  for (int a : order) {
    try {
      return nestedCut(spec, ranks, a, granule);
    } catch (const std::invalid_argument& e) {
      if (reason.empty()) reason = e.what();  // the reason along the axis with room for the most cuts
    }
  }
  throw std::invalid_argument(reason);
}

std::vector<HierarchySlice> sliceHierarchy(const HierarchySpec& spec, const std::vector<Slab>& slabs, int axis) {
  const int R = int(slabs.size());
  refuseUnsplittable(spec, R, axis);
  const auto start = levelStarts(spec, axis);
  std::vector<HierarchySlice> all(slabs.size());
  for (int r = 0; r < R; ++r) {
    auto& s = all[std::size_t(r)];
    s.axis = axis;
    s.slab = slabs[std::size_t(r)];
    s.lower = r > 0 ? r - 1 : -1;
    s.upper = r + 1 < R ? r + 1 : -1;
    s.levels = rangesOf(spec, start, axis, s.slab.first, s.slab.first + s.slab.planes);
  }
  for (int r = 0; r < R; ++r) {
    checkSlice(all, r);
    auto& s = all[std::size_t(r)];
    for (std::size_t l = 0; l < s.levels.size(); ++l) {
      if (s.lower >= 0) s.levels[l].toLower = all[std::size_t(s.lower)].levels[l].fromUpper();
      if (s.upper >= 0) s.levels[l].toUpper = all[std::size_t(s.upper)].levels[l].fromLower();
    }
    s.spec = localSpec(spec, s.levels, axis, s.lower >= 0, s.upper >= 0);
    try {
      kernels::refinement::checkHierarchySpec(s.spec);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("rank {}'s part of the nested grid: {}; use fewer ranks", r, e.what()));
    }
  }
  return all;
}

}  // namespace wingbeat::parallel
