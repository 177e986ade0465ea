#include "src/parallel/ScalingProjection.hpp"
#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include "kernels/lattice/D3Q27.hpp"

namespace wingbeat::parallel {

namespace {

const char* name(Decomposition d) { return d == Decomposition::Slab ? "slab" : "block (not implemented)"; }

double cells(const std::array<int, 3>& b) { return double(b[0]) * b[1] * b[2]; }

/// Values sent per step by a block of `l` cells with `cut` faces cut per axis (0 or 2): every
/// population whose destination lies beyond a cut face, each to the one neighbour holding it
/// (faces 9 per cell, edges 3, corners 1, without double counting). Per direction c:
/// prod l_i - prod (l_i - |c_i| [axis i cut]).
double haloValues(const std::array<double, 3>& l, const std::array<int, 3>& cut) {
  double v = 0;
  for (int n = 0; n < 27; ++n) {
    const int c[3] = {kernels::D3Q27::cx(n), kernels::D3Q27::cy(n), kernels::D3Q27::cz(n)};
    double inside = 1;
    for (int i = 0; i < 3; ++i) inside *= l[i] - (cut[i] > 0 ? std::abs(c[i]) : 0);
    v += l[0] * l[1] * l[2] - inside;
  }
  return v;
}

}  // namespace

ProjectionRow projectRank(const ProjectionAssumptions& a, const std::array<double, 3>& l,
                          const std::array<int, 3>& cut, int messages) {
  ProjectionRow r;
  const double rate = a.rankMlups * 1e6;
  r.cellsPerRank = l[0] * l[1] * l[2];
  double inner = 1;
  for (int i = 0; i < 3; ++i) inner *= std::max(0.0, l[i] - cut[i]);
  const double boundary_s = (r.cellsPerRank - inner) / rate;
  r.haloBytesPerRank = messages > 0 ? haloValues(l, cut) * a.valueBytes : 0.0;
  r.compute_s = r.cellsPerRank / rate;
  r.pack_s = 4 * r.haloBytesPerRank / (rate * a.bytesPerCellMoved);
  r.network_s = messages > 0 ? messages * a.latency_us * 1e-6 + r.haloBytesPerRank / (a.bandwidth_GBs * 1e9) : 0.0;
  r.step_s = r.pack_s + std::max(r.compute_s - boundary_s, r.network_s) + boundary_s;
  r.mlups = r.cellsPerRank / r.step_s / 1e6;
  return r;
}

std::array<int, 3> blockGrid(const std::array<int, 3>& box, int ranks) {
  std::array<int, 3> best{ranks, 1, 1};
  double bestArea = std::numeric_limits<double>::infinity();
  for (int px = 1; px <= ranks; ++px) {
    if (ranks % px) continue;
    for (int py = 1; py <= ranks / px; ++py) {
      if ((ranks / px) % py) continue;
      const int pz = ranks / px / py;
      if (px > box[0] || py > box[1] || pz > box[2]) continue;
      const double area = double(px - 1) * box[1] * box[2] + double(py - 1) * box[0] * box[2] +
                          double(pz - 1) * box[0] * box[1];
      if (area < bestArea) bestArea = area, best = {px, py, pz};
    }
  }
  return best;
}

ProjectionRow projectBox(const ProjectionAssumptions& a, const std::array<int, 3>& box, int ranks, Decomposition d) {
  ProjectionRow r;
  if (ranks == 1) {
    r = projectRank(a, {double(box[0]), double(box[1]), double(box[2])}, {0, 0, 0}, 0);
  } else if (d == Decomposition::Slab) {
    if (ranks > box[2]) {
      r.feasible = false;
    } else {  // the slowest rank holds ceil(nz / P) planes
      const double planes = std::ceil(double(box[2]) / ranks);
      r = projectRank(a, {double(box[0]), double(box[1]), planes}, {0, 0, 2}, 2);
    }
  } else {
    const auto g = blockGrid(box, ranks);
    std::array<double, 3> l;
    std::array<int, 3> cut;
    int neighbours = 1;
    for (int i = 0; i < 3; ++i) {
      l[i] = std::ceil(double(box[i]) / g[i]);
      cut[i] = g[i] > 1 ? 2 : 0;
      neighbours *= g[i] > 1 ? 3 : 1;
    }
    r.feasible = g[0] * g[1] * g[2] == ranks;
    if (r.feasible) r = projectRank(a, l, cut, neighbours - 1);
  }
  r.decomposition = d;
  r.ranks = ranks;
  if (r.feasible) r.mlups = cells(box) / r.step_s / 1e6;
  return r;
}

std::vector<ProjectionRow> projectStrong(const ProjectionAssumptions& a, const std::array<int, 3>& box,
                                         const std::vector<int>& ranks, Decomposition d, const std::string& study) {
  const double one = projectBox(a, box, 1, d).step_s;
  std::vector<ProjectionRow> out;
  for (int p : ranks) {
    auto r = projectBox(a, box, p, d);
    r.study = study;
    if (r.feasible) r.efficiency = one / (p * r.step_s);
    out.push_back(r);
  }
  return out;
}

std::vector<ProjectionRow> projectWeak(const ProjectionAssumptions& a, const std::array<int, 3>& perRank,
                                       const std::vector<int>& ranks, Decomposition d, const std::string& study) {
  std::vector<ProjectionRow> out;
  for (int p : ranks) {
    std::array<int, 3> box = perRank;
    if (d == Decomposition::Slab) {
      box[2] *= p;
    } else {
      const auto g = blockGrid({perRank[0] * p, perRank[1] * p, perRank[2] * p}, p);
      for (int i = 0; i < 3; ++i) box[i] *= g[i];
    }
    auto r = projectBox(a, box, p, d);
    r.study = study;
    if (r.feasible) r.efficiency = r.compute_s / r.step_s;
    out.push_back(r);
  }
  return out;
}

std::string projectionCsv(const ProjectionAssumptions& a, const std::vector<ProjectionRow>& rows) {
  std::string s = fmt::format(
      "# PROJECTION (model, not measured): rank rate {} MLUPS, {} B moved per cell update, {} B per value, "
      "network {} GB/s per rank and direction, latency {} us per message\n",
      a.rankMlups, a.bytesPerCellMoved, a.valueBytes, a.bandwidth_GBs, a.latency_us);
  s += "study,decomposition,ranks,feasible,cells_per_rank,halo_bytes_per_rank,compute_ms,pack_ms,network_ms,step_ms,"
       "mlups,efficiency\n";
  for (const auto& r : rows)
    s += fmt::format("{},{},{},{},{:.0f},{:.0f},{:.4g},{:.4g},{:.4g},{:.4g},{:.4g},{:.3f}\n", r.study,
                     name(r.decomposition), r.ranks, r.feasible ? 1 : 0, r.cellsPerRank, r.haloBytesPerRank,
                     1e3 * r.compute_s, 1e3 * r.pack_s, 1e3 * r.network_s, 1e3 * r.step_s, r.mlups, r.efficiency);
  return s;
}

std::string projectionTable(const ProjectionAssumptions& a, const std::vector<ProjectionRow>& rows) {
  std::string s = fmt::format(
      "PROJECTION (model, not measured): rank rate {} MLUPS, network {} GB/s, latency {} us\n\n"
      "| study | decomposition | ranks | halo MB/rank/step | compute ms | network ms | step ms | MLUPS | efficiency |\n"
      "|---|---|---|---|---|---|---|---|---|\n",
      a.rankMlups, a.bandwidth_GBs, a.latency_us);
  for (const auto& r : rows) {
    if (!r.feasible) {
      s += fmt::format("| {} | {} | {} | – | – | – | – | – | more ranks than planes |\n", r.study, name(r.decomposition),
                       r.ranks);
      continue;
    }
    s += fmt::format("| {} | {} | {} | {:.2f} | {:.3g} | {:.3g} | {:.3g} | {:.0f} | {:.2f} |\n", r.study,
                     name(r.decomposition), r.ranks, r.haloBytesPerRank / 1e6, 1e3 * r.compute_s, 1e3 * r.network_s,
                     1e3 * r.step_s, r.mlups, r.efficiency);
  }
  return s;
}

}  // namespace wingbeat::parallel
