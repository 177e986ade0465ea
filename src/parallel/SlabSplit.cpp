#include "src/parallel/SlabSplit.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wingbeat::parallel {

std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks) {
  const int n = int(planeCost.size());
  if (ranks < 1) throw std::invalid_argument(fmt::format("{} ranks: need at least 1", ranks));
  if (ranks > n)
    throw std::invalid_argument(fmt::format(
        "{} ranks for a block of {} planes along the split axis: each rank needs at least one plane, so at most "
        "{} ranks; run with fewer ranks (mpirun -np {}) or a larger block",
        ranks, n, n, n));
  std::vector<double> prefix(n + 1, 0.0);  // prefix[i] = cost of planes 0 .. i-1
  for (int i = 0; i < n; ++i) {
    if (!(planeCost[i] > 0.0)) throw std::invalid_argument(fmt::format("plane {} has cost {}: must be > 0", i, planeCost[i]));
    prefix[i + 1] = prefix[i] + planeCost[i];
  }
  std::vector<int> cut(ranks + 1, 0);
  cut[ranks] = n;
  for (int k = 1; k < ranks; ++k) {
    const double target = prefix[n] * k / ranks;
    // nearest plane boundary to the target, leaving one plane to each slab before and after
    int best = cut[k - 1] + 1;
    for (int i = best; i <= n - (ranks - k); ++i)
      if (std::abs(prefix[i] - target) < std::abs(prefix[best] - target)) best = i;
    cut[k] = best;
  }
  std::vector<Slab> out(ranks);
  for (int k = 0; k < ranks; ++k) out[k] = {cut[k], cut[k + 1] - cut[k], prefix[cut[k + 1]] - prefix[cut[k]]};
  return out;
}

std::vector<Slab> costBalancedSlabs(const std::vector<double>& planeCost, int ranks, int granule) {
  if (granule < 1) throw std::invalid_argument(fmt::format("slab granule {}: must be >= 1", granule));
  if (granule == 1) return costBalancedSlabs(planeCost, ranks);
  const int n = int(planeCost.size()), granules = (n + granule - 1) / granule;
  if (ranks > granules)
    throw std::invalid_argument(fmt::format(
        "{} ranks for a block of {} planes cut on whole groups of {} planes (one output cell of the flow "
        "snapshots): at most {} ranks; run with fewer ranks, a smaller output.vtk_stride or a larger block",
        ranks, n, granule, granules));
  std::vector<double> cost(std::size_t(granules), 0.0);
  for (int i = 0; i < n; ++i) cost[std::size_t(i / granule)] += planeCost[std::size_t(i)];
  auto slabs = costBalancedSlabs(cost, ranks);
  for (auto& s : slabs) {
    const int end = std::min(n, (s.first + s.planes) * granule);
    s.first *= granule;
    s.planes = end - s.first;
  }
  return slabs;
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
