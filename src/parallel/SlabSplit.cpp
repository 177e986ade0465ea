#include "src/parallel/SlabSplit.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace wingbeat::parallel {

std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks) {
  return costBalancedSlabs(planeCost, ranks, SlabLimits{});
}

namespace {

/// The most ranks whose cuts fit: R - 1 cuts m apart in lo .. hi (lo >= m, hi <= n - m).
int mostRanks(int n, const SlabLimits& l) {
  const int m = l.minPlanes, lo = std::max(l.firstCut, m), hi = std::min(l.lastCut, n - m);
  return hi < lo ? 1 : 2 + (hi - lo) / m;
}

/// The split of `limits` with a granule g > 1: the same split over groups of g planes, the
/// limits rounded inwards to whole groups.
std::vector<Slab> inGranules(const std::vector<double>& planeCost, int ranks, const SlabLimits& limits) {
  const int g = limits.granule, n = int(planeCost.size()), groups = (n + g - 1) / g;
  std::vector<double> cost(std::size_t(groups), 0.0);
  for (int i = 0; i < n; ++i) cost[std::size_t(i / g)] += planeCost[std::size_t(i)];
  SlabLimits l;
  l.minPlanes = (limits.minPlanes + g - 1) / g;
  l.firstCut = (limits.firstCut + g - 1) / g;
  l.lastCut = std::min(limits.lastCut / g, (1 << 30) / g);
  std::vector<Slab> slabs;
  try {
    slabs = costBalancedSlabs(cost, ranks, l);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("cut on whole groups of {} planes (one output cell of the flow "
                                            "snapshots; counted in groups below; a smaller output.vtk_stride "
                                            "allows more): {}",
                                            g, e.what()));
  }
  for (auto& s : slabs) {
    const int end = std::min(n, (s.first + s.planes) * g);
    s.first *= g;
    s.planes = end - s.first;
  }
  return slabs;
}

}  // namespace

std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks, const SlabLimits& limits) {
  if (limits.granule < 1) throw std::invalid_argument(fmt::format("slab granule {}: must be >= 1", limits.granule));
  if (limits.granule > 1) return inGranules(planeCost, ranks, limits);
  const int n = int(planeCost.size()), m = limits.minPlanes;
  if (ranks < 1) throw std::invalid_argument(fmt::format("{} ranks: need at least 1", ranks));
  if (m < 1) throw std::invalid_argument(fmt::format("at least {} planes per slab: must be >= 1", m));
  const bool plain = limits.firstCut <= m && limits.lastCut >= n - m;
  const int most = std::min(n / m, mostRanks(n, limits));
  if (ranks > most && plain)
    throw std::invalid_argument(fmt::format(
        "{} ranks for a block of {} planes along the split axis: each rank needs at least {}, so at most "
        "{} ranks; run with fewer ranks (mpirun -np {}) or a larger block",
        ranks, n, m == 1 ? std::string("one plane") : fmt::format("{} planes (the overlaps of the nested grids)", m),
        most, most));
  if (ranks > most)
    throw std::invalid_argument(fmt::format(
        "{} ranks: the cuts must lie in planes {} .. {} (inside the finest level) and leave at least {} planes to "
        "each rank, so at most {} ranks; run with fewer ranks (mpirun -np {}) or a finest level over more planes",
        ranks, std::max(limits.firstCut, m), std::min(limits.lastCut, n - m), m, most, most));
  std::vector<double> prefix(n + 1, 0.0);  // prefix[i] = cost of planes 0 .. i-1
  for (int i = 0; i < n; ++i) {
    if (!(planeCost[i] > 0.0)) throw std::invalid_argument(fmt::format("plane {} has cost {}: must be > 0", i, planeCost[i]));
    prefix[i + 1] = prefix[i] + planeCost[i];
  }
  std::vector<int> cut(ranks + 1, 0);
  cut[ranks] = n;
  for (int k = 1; k < ranks; ++k) {
    const double target = prefix[n] * k / ranks;
    // nearest plane boundary to the target inside the limits, leaving m planes to each slab
    // before and after
    int best = std::max(cut[k - 1] + m, limits.firstCut);
    const int last = std::min(n - m * (ranks - k), limits.lastCut - m * (ranks - 1 - k));
    for (int i = best; i <= last; ++i)
      if (std::abs(prefix[i] - target) < std::abs(prefix[best] - target)) best = i;
    cut[k] = best;
  }
  std::vector<Slab> out(ranks);
  for (int k = 0; k < ranks; ++k) out[k] = {cut[k], cut[k + 1] - cut[k], prefix[cut[k + 1]] - prefix[cut[k]]};
  return out;
}

std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks, int granule) {
  if (granule < 1) throw std::invalid_argument(fmt::format("slab granule {}: must be >= 1", granule));
  const int n = int(planeCost.size()), granules = (n + granule - 1) / granule;
  if (ranks > granules)
    throw std::invalid_argument(fmt::format(
        "{} ranks for a block of {} planes cut on whole groups of {} planes (one output cell of the flow "
        "snapshots): at most {} ranks; run with fewer ranks, a smaller output.vtk_stride or a larger block",
        ranks, n, granule, granules));
  SlabLimits limits;
  limits.granule = granule;
  return costBalancedSlabs(planeCost, ranks, limits);
}

std::vector<double> uniformPlaneCost(int planes, int nx, int ny, int level) {
  return std::vector<double>(std::size_t(planes), double(nx) * ny * std::ldexp(1.0, level));
}

std::string describeSlabs(const std::vector<Slab>& slabs) {
  double total = 0.0;
  for (const auto& s : slabs) total += s.cost;
  std::string out;
  for (std::size_t r = 0; r < slabs.size(); ++r)
    out += fmt::format("  rank {}: {} planes from {} ({:.1f} % of the cost)\n", r, slabs[r].planes, slabs[r].first,
                       100.0 * slabs[r].cost / total);
  return out;
}

}  // namespace wingbeat::parallel
