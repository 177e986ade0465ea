// Implements: the divergence watch of an LBM run. A device reduction (Kokkos::MaxLoc) over
// every cell of every level scores each cell by
//   score = max(|rho - 1| / kDensityBand, |u| / speedLimit), non-finite populations: +inf,
// with rho = 1 + sum f~_i and u = sum c_i f~_i / rho of the stored state (lattice units). A
// score >= 1 is a hit: the density left the band [1 - kDensityBand, 1 + kDensityBand], the
// lattice speed passed the limit (max(kSpeedLimit, 3 x lbm.max_lattice_speed); a flow at rest
// away from the wing stays far below it), or a value is NaN/inf. The worst cell's populations
// are copied to the host for the diagnosis (position in SI and relative to the hinge O,
// local lattice Mach number |u| sqrt(3), tau). The scan runs in two passes: the largest score
// over chunks of kScanChunk consecutive cells, the directions outer and the cells inner so that
// the compiler keeps the cells in vector lanes (the pass reads the field once, like half a
// stream-collide step); only when that score reaches 1 does a MaxLoc pass find the cell. Both
// passes add the populations in the same order in double, so they score every cell alike.
// Units: lattice inside, SI in the report.
// Test: tests/src/test_Divergence.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include "geometry/LatticeFrame.hpp"
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/stream/UniformLattice.hpp"
#include "kernels/refinement/GridHierarchy.hpp"

namespace wingbeat {

struct FlappingCase;

constexpr double kDensityBand = 0.5;  ///< |rho - 1| allowed (lattice density, rho0 = 1)
constexpr double kSpeedLimit = 0.4;   ///< |u| allowed at least (lattice units, Ma = 0.69)

/// The worst cell of a scan that failed.
struct DivergenceHit {
  int level = 0;
  int cell[3] = {0, 0, 0};  ///< block indices
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< cell centre, SI (lattice frame)
  Eigen::Vector3d fromHinge_m = Eigen::Vector3d::Zero(); ///< relative to the hinge point O
  double rho = 0, speed = 0, tau = 0, speedLimit = 0;
  bool finite = true;
};

/// "diverged at step ... : where, why, which key to change" (for the summary and stderr).
std::string describeDivergence(const DivergenceHit& h, long step, double t_s, double period_s, const FlappingCase& c);

namespace detail {

constexpr int kScanChunk = 64;  ///< cells per work item of the first pass

/// The score of one cell from its density deviation and momentum (lattice units), NaN -> 1e300.
KOKKOS_INLINE_FUNCTION double divergenceScore(double drho, double jx, double jy, double jz, double speedLimit) {
  const double rho = 1.0 + drho;
  const double u = Kokkos::Experimental::sqrt(jx * jx + jy * jy + jz * jz) / Kokkos::Experimental::fabs(rho);
  const double s = Kokkos::Experimental::fmax(Kokkos::Experimental::fabs(drho) / kDensityBand, u / speedLimit);
  return (s == s) && s <= 1e300 ? s : 1e300;
}

/// The largest score of one block (first pass; see the header).
template <class T, class ExecSpace, class View>
double largestScore(const ExecSpace& space, const View& f, std::int64_t cells, double speedLimit) {
  const int chunks = int((cells + kScanChunk - 1) / kScanChunk);
  double worst = 0;
  Kokkos::parallel_reduce(
      "wingbeat::divergenceScanMax", Kokkos::RangePolicy<ExecSpace>(space, 0, chunks),
      KOKKOS_LAMBDA(int chunk, double& m) {
        const std::int64_t c0 = std::int64_t(chunk) * kScanChunk;
        const int nc = int(cells - c0 < kScanChunk ? cells - c0 : kScanChunk);
        double drho[kScanChunk], jx[kScanChunk], jy[kScanChunk], jz[kScanChunk];
        for (int c = 0; c < kScanChunk; ++c) drho[c] = jx[c] = jy[c] = jz[c] = 0;
        for (int n = 0; n < 27; ++n) {
          const T* p = &f(c0, n);
          const double cx = kernels::D3Q27::cx(n), cy = kernels::D3Q27::cy(n), cz = kernels::D3Q27::cz(n);
          for (int c = 0; c < nc; ++c) {
            const double v = p[c];
            drho[c] += v;
            jx[c] += cx * v;
            jy[c] += cy * v;
            jz[c] += cz * v;
          }
        }
        for (int c = 0; c < nc; ++c) m = Kokkos::Experimental::fmax(m, divergenceScore(drho[c], jx[c], jy[c], jz[c], speedLimit));
      },
      Kokkos::Max<double>(worst));
  return worst;
}

/// Score reduction over one block; returns (score, cell) of the worst cell.
template <class T, class ExecSpace, class View>
Kokkos::ValLocScalar<double, int> worstCell(const ExecSpace& space, const View& f, std::int64_t cells,
                                            double speedLimit) {
  using Reducer = Kokkos::MaxLoc<double, int>;
  typename Reducer::value_type best;
  Kokkos::parallel_reduce(
      "wingbeat::divergenceScan", Kokkos::RangePolicy<ExecSpace>(space, 0, cells),
      KOKKOS_LAMBDA(int c, typename Reducer::value_type& b) {
        double drho = 0, j[3] = {0, 0, 0};
        for (int n = 0; n < 27; ++n) {
          const double v = f(c, n);
          drho += v;
          j[0] += kernels::D3Q27::cx(n) * v;
          j[1] += kernels::D3Q27::cy(n) * v;
          j[2] += kernels::D3Q27::cz(n) * v;
        }
        const double s = divergenceScore(drho, j[0], j[1], j[2], speedLimit);
        if (s > b.val) {
          b.val = s;
          b.loc = c;
        }
      },
      Reducer(best));
  return best;
}

/// rho, |u| and finiteness of one cell, on the host.
template <class View>
void cellMoments(const View& f, int cell, DivergenceHit& h) {
  auto col = Kokkos::subview(f, cell, Kokkos::ALL());
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), col);
  double drho = 0, j[3] = {0, 0, 0};
  for (int n = 0; n < 27; ++n) {
    const double v = host(n);
    h.finite = h.finite && std::isfinite(v);
    drho += v;
    j[0] += kernels::D3Q27::cx(n) * v;
    j[1] += kernels::D3Q27::cy(n) * v;
    j[2] += kernels::D3Q27::cz(n) * v;
  }
  h.rho = 1.0 + drho;
  h.speed = std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / std::fabs(h.rho);
}

inline void cellIndex(const kernels::Box& b, int c, int out[3]) {
  out[0] = c % b.nx;
  out[1] = (c / b.nx) % b.ny;
  out[2] = c / (b.nx * b.ny);
}

}  // namespace detail

inline double divergenceSpeedLimit(double maxLatticeSpeed) { return std::max(kSpeedLimit, 3 * maxLatticeSpeed); }

/// Scan of a uniform lattice whose node (0,0,0) sits at frame.origin_m.
template <class T, class Lattice>
std::optional<DivergenceHit> scanUniformLattice(const Lattice& lat, const geometry::LatticeFrame& frame,
                                                const Eigen::Vector3d& hinge_m, double tau, double maxLatticeSpeed) {
  const double lim = divergenceSpeedLimit(maxLatticeSpeed);
  const auto& st = lat.state();
  if (!(detail::largestScore<T>(lat.space(), st.f, st.box.cells(), lim) >= 1)) return std::nullopt;
  const auto best = detail::worstCell<T>(lat.space(), st.f, st.box.cells(), lim);
  if (!(best.val >= 1)) return std::nullopt;
  DivergenceHit h;
  h.tau = tau, h.speedLimit = lim;
  detail::cellIndex(st.box, best.loc, h.cell);
  detail::cellMoments(st.f, best.loc, h);
  h.position_m = frame.node_m(h.cell[0], h.cell[1], h.cell[2]);
  h.fromHinge_m = h.position_m - hinge_m;
  return h;
}

/// Scan of every level of a grid hierarchy (level-0 cell (0,0,0) centred at origin0_m).
template <class T, class Hierarchy>
std::optional<DivergenceHit> scanHierarchy(const Hierarchy& g, const Eigen::Vector3d& origin0_m, double dx0_m,
                                           const Eigen::Vector3d& hinge_m, double maxLatticeSpeed) {
  const double lim = divergenceSpeedLimit(maxLatticeSpeed);
  for (int l = 0; l < g.levels(); ++l) {
    const auto& st = g.state(l);
    if (!(detail::largestScore<T>(g.space(), st.f, g.block(l).cells(), lim) >= 1)) continue;
    const auto best = detail::worstCell<T>(g.space(), st.f, g.block(l).cells(), lim);
    if (!(best.val >= 1)) continue;
    DivergenceHit h;
    h.level = l, h.tau = g.tau(l), h.speedLimit = lim;
    detail::cellIndex(g.block(l), best.loc, h.cell);
    detail::cellMoments(st.f, best.loc, h);
    double pos[3];
    g.cellCentre(l, h.cell[0], h.cell[1], h.cell[2], pos);
    for (int a = 0; a < 3; ++a) h.position_m[a] = origin0_m[a] + pos[a] * dx0_m;
    h.fromHinge_m = h.position_m - hinge_m;
    return h;
  }
  return std::nullopt;
}

}  // namespace wingbeat
