#include "src/parallel/HierarchySlices.hpp"
#include "kernels/refinement/RohdeInterface.hpp"  // Nest::ghost
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wingbeat::parallel {

namespace {

using kernels::refinement::HierarchySpec;
using kernels::refinement::InterfaceScheme;
using kernels::refinement::Nest;

/// Level-0 position of level l's first active z cell, in level-l cells (an integer: P_0 = 0,
/// P_l = 2 (P_(l-1) + origin_l)).
std::vector<int> levelStarts(const HierarchySpec& spec) {
  std::vector<int> p(spec.levels.size(), 0);
  for (std::size_t l = 1; l < p.size(); ++l) p[l] = 2 * (p[l - 1] + spec.levels[l].origin[2]);
  return p;
}

void refuseUnsplittable(const HierarchySpec& spec, int ranks) {
  if (ranks == 1) return;
  if (spec.faces.kind[4] == kernels::FaceKind::Periodic || spec.faces.kind[5] == kernels::FaceKind::Periodic)
    throw std::invalid_argument("a nested hierarchy with periodic z faces cannot be split over ranks yet");
  if (spec.interface == InterfaceScheme::Rohde)
    throw std::invalid_argument("the Rohde interface cannot be split over ranks; use the rescaled interface");
  for (const auto& p : spec.faces.profile)
    if (!p.empty()) throw std::invalid_argument("a face velocity profile cannot be split over ranks yet");
}

/// The owned and local ranges of every level for owned level-0 planes [A, B).
std::vector<LevelSlice> rangesOf(const HierarchySpec& spec, const std::vector<int>& start, int A, int B) {
  const int L = int(spec.levels.size()) - 1;
  std::vector<LevelSlice> out(spec.levels.size());
  for (int l = 0; l <= L; ++l) {
    const int n = spec.levels[l].n[2], o = overlapPlanes(l, L);
    const auto clip = [n](int k) { return std::clamp(k, 0, n); };
    const int a = A * (1 << l) - start[l], b = B * (1 << l) - start[l];
    out[l] = {clip(a - o), clip(b + o), clip(a), clip(b)};
  }
  return out;
}

/// The local spec of one rank: z extents and origins of its ranges, periodic faces at cuts.
HierarchySpec localSpec(const HierarchySpec& g, const std::vector<LevelSlice>& s, bool below, bool above) {
  HierarchySpec h = g;
  for (std::size_t l = 0; l < s.size(); ++l) {
    h.levels[l].n[2] = s[l].hi - s[l].lo;
    if (l > 0) h.levels[l].origin[2] = g.levels[l].origin[2] + s[l].lo / 2 - s[l - 1].lo;
  }
  for (int side = 0; side < 2; ++side)
    if (side == 0 ? below : above) {
      h.faces.kind[4 + side] = kernels::FaceKind::Periodic;
      for (double& v : h.faces.velocity[4 + side]) v = 0;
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

std::vector<double> nestedPlaneCost(const HierarchySpec& spec) {
  const auto start = levelStarts(spec);
  const int n0 = spec.levels[0].n[2];
  std::vector<double> cost(std::size_t(n0), 0.0);
  for (std::size_t l = 0; l < spec.levels.size(); ++l) {
    const auto& n = spec.levels[l].n;
    const int pad = l == 0 ? 0 : Nest::ghost;
    const double plane = std::ldexp(double(n[0] + 2 * pad) * double(n[1] + 2 * pad), int(l));
    for (int k = -pad; k < n[2] + pad; ++k) {
      const int z0 = int(std::floor(std::ldexp(double(k + start[l]), -int(l))));
      cost[std::size_t(std::clamp(z0, 0, n0 - 1))] += plane;
    }
  }
  return cost;
}

std::vector<Slab> nestedSlabs(const HierarchySpec& spec, int ranks) {
  if (ranks == 1) return costBalancedSlabs(nestedPlaneCost(spec), 1);
  // the cuts inside the finest level's level-0 planes: then every rank owns cells of every level
  const int L = int(spec.levels.size()) - 1;
  const auto start = levelStarts(spec);
  SlabLimits limits;
  limits.minPlanes = overlapPlanes(0, L);
  limits.firstCut = (start[L] >> L) + 1;                        // past the first finest plane
  limits.lastCut = (start[L] + spec.levels[L].n[2] - 1) >> L;  // the last finest plane
  return costBalancedSlabs(nestedPlaneCost(spec), ranks, limits);
}

std::vector<HierarchySlice> sliceHierarchy(const HierarchySpec& spec, const std::vector<Slab>& slabs) {
  const int R = int(slabs.size());
  refuseUnsplittable(spec, R);
  const auto start = levelStarts(spec);
  std::vector<HierarchySlice> all(slabs.size());
  for (int r = 0; r < R; ++r) {
    auto& s = all[std::size_t(r)];
    s.slab = slabs[std::size_t(r)];
    s.lower = r > 0 ? r - 1 : -1;
    s.upper = r + 1 < R ? r + 1 : -1;
    s.levels = rangesOf(spec, start, s.slab.first, s.slab.first + s.slab.planes);
  }
  for (int r = 0; r < R; ++r) {
    checkSlice(all, r);
    auto& s = all[std::size_t(r)];
    for (std::size_t l = 0; l < s.levels.size(); ++l) {
      if (s.lower >= 0) s.levels[l].toLower = all[std::size_t(s.lower)].levels[l].fromUpper();
      if (s.upper >= 0) s.levels[l].toUpper = all[std::size_t(s.upper)].levels[l].fromLower();
    }
    s.spec = localSpec(spec, s.levels, s.lower >= 0, s.upper >= 0);
    try {
      kernels::refinement::checkHierarchySpec(s.spec);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(fmt::format("rank {}'s part of the nested grid: {}; use fewer ranks", r, e.what()));
    }
  }
  return all;
}

}  // namespace wingbeat::parallel
