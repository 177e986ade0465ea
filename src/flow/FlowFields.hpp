// Implements: the SI flow fields of a snapshot, computed on the device from the stored
// (post-collision) populations of one or more levels (Kokkos kernels, any backend), then
// copied to the host once per level:
//   rho = 1 + sum f~_i,  u = (sum c_i f~_i - F/2)/rho  (as kernels/lattice/Macroscopic.hpp),
//   gauge pressure p = c_s^2 (rho - 1) in lattice units -> rho0 c_s^2 (dx/dt)^2 (rho - 1) [Pa],
//   G_ab = du_a/dx_b by second-order central differences, second-order one-sided where a
//   neighbour is outside the level's active region or inside a solid (first order / zero
//   when fewer nodes exist), periodic wrap on axes flagged periodic;
//   vorticity w = curl u [1/s],  Q = (|Omega|^2 - |S|^2)/2 = -tr(G G)/2 [1/s^2]
//   (Hunt, Wray & Moin 1988).
// Lattice units inside the kernels; the host applies the SI factors (UnitConverter):
// u dx/dt, p as above, w / dt, Q / dt^2. With a stride s (output/LevelSampling.hpp) each
// output cell is the mean of its s^3 fluid nodes; a cell with no fluid node is flagged solid.
// Scratch on the device while it runs: 33 B per node of the sampled region plus a one-node
// halo (drho, u in double; fluid flag) and 33 B per output cell. Solid nodes (bit `solidBit`
// of the mask, geometry/SolidMask.hpp) are left out of the differences and the means; a
// zero-thickness plate has none, so differences across a plate mix its two sides.
// Units: lattice inside, SI out. Test: tests/output/test_VtkOutput.cpp (FlowFields.*)
#pragma once
#include <Kokkos_Core.hpp>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>
#include "geometry/LatticeFrame.hpp"
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/lattice/Unroll.hpp"
#include "kernels/refinement/GridHierarchy.hpp"
#include "output/ImageLevel.hpp"
#include "output/LevelSampling.hpp"
#include "src/flow/UnitConverter.hpp"
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat {

struct FlowFieldOptions {
  std::array<bool, 3> periodic{false, false, false};  ///< wrap differences (level 0 of a periodic box)
  std::array<double, 3> force_lu{0, 0, 0};            ///< body force of the collision, lattice units
};

namespace detail {

/// drho, u (lattice units) and a fluid flag over the sampled region plus a one-node halo.
template <class T, class Mem>
struct FlowMacroKernel {
  typename kernels::PdfField<T, Mem>::view_type f;
  Kokkos::View<double**, Kokkos::LayoutLeft, Mem> macro;  // (temp node, 4): drho, ux, uy, uz
  Kokkos::View<std::uint8_t*, Mem> fluid;
  Kokkos::View<const std::uint8_t*, Mem> solid;
  std::uint8_t solidBit;
  kernels::Box block, temp;
  int lo[3], n[3], off[3];
  bool periodic[3];
  double force[3];

  KOKKOS_INLINE_FUNCTION void operator()(int i, int j, int k) const {
    int q[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) q[a] = ((q[a] % n[a]) + n[a]) % n[a];
    const int c = block.index(q[0] + off[0], q[1] + off[1], q[2] + off[2]);
    const int t = temp.index(i, j, k);
    double drho = 0, jx = 0, jy = 0, jz = 0;
    WINGBEAT_UNROLL
    for (int m = 0; m < 27; ++m) {
      const double v = f(c, m);
      drho += v;
      jx += kernels::D3Q27::cx(m) * v;
      jy += kernels::D3Q27::cy(m) * v;
      jz += kernels::D3Q27::cz(m) * v;
    }
    const double rho = 1.0 + drho;
    macro(t, 0) = drho;
    macro(t, 1) = (jx - 0.5 * force[0]) / rho;
    macro(t, 2) = (jy - 0.5 * force[1]) / rho;
    macro(t, 3) = (jz - 0.5 * force[2]) / rho;
    fluid(t) = (solid.extent(0) > 0 && (solid(c) & solidBit)) ? 0 : 1;
  }
};

/// Per output cell: mean over its stride^3 fluid nodes of u, drho, curl u, Q (lattice units).
template <class Mem>
struct FlowFieldsKernel {
  Kokkos::View<const double**, Kokkos::LayoutLeft, Mem> macro;
  Kokkos::View<const std::uint8_t*, Mem> fluid;
  Kokkos::View<float**, Kokkos::LayoutLeft, Mem> out;  // (cell, 8): u(3), drho, w(3), Q
  Kokkos::View<std::uint8_t*, Mem> solidOut;
  kernels::Box temp, cells;
  int start[3];  // temp coordinates of the first sampled node
  int stride;

  KOKKOS_INLINE_FUNCTION bool has(const int t[3], int axis, int d) const {
    int u[3] = {t[0], t[1], t[2]};
    u[axis] += d;
    const int ext[3] = {temp.nx, temp.ny, temp.nz};
    if (u[axis] < 0 || u[axis] >= ext[axis]) return false;
    return fluid(temp.index(u[0], u[1], u[2])) != 0;
  }
  KOKKOS_INLINE_FUNCTION double val(const int t[3], int axis, int d, int comp) const {
    int u[3] = {t[0], t[1], t[2]};
    u[axis] += d;
    return macro(temp.index(u[0], u[1], u[2]), comp);
  }
  /// d(comp)/dx_axis at node t, lattice units.
  KOKKOS_INLINE_FUNCTION double derivative(const int t[3], int axis, int comp) const {
    const bool m1 = has(t, axis, -1), p1 = has(t, axis, 1);
    const double v0 = val(t, axis, 0, comp);
    if (m1 && p1) return 0.5 * (val(t, axis, 1, comp) - val(t, axis, -1, comp));
    if (p1 && has(t, axis, 2)) return 0.5 * (-3.0 * v0 + 4.0 * val(t, axis, 1, comp) - val(t, axis, 2, comp));
    if (m1 && has(t, axis, -2)) return 0.5 * (3.0 * v0 - 4.0 * val(t, axis, -1, comp) + val(t, axis, -2, comp));
    if (p1) return val(t, axis, 1, comp) - v0;
    if (m1) return v0 - val(t, axis, -1, comp);
    return 0.0;
  }

  KOKKOS_INLINE_FUNCTION void operator()(int I, int J, int K) const {
    double acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    int nf = 0;
    for (int dk = 0; dk < stride; ++dk)
      for (int dj = 0; dj < stride; ++dj)
        for (int di = 0; di < stride; ++di) {
          const int t[3] = {start[0] + I * stride + di, start[1] + J * stride + dj, start[2] + K * stride + dk};
          const int ti = temp.index(t[0], t[1], t[2]);
          if (!fluid(ti)) continue;
          ++nf;
          double G[3][3];  // G[a][b] = du_a/dx_b
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) G[a][b] = derivative(t, b, 1 + a);
          for (int a = 0; a < 3; ++a) acc[a] += macro(ti, 1 + a);
          acc[3] += macro(ti, 0);
          acc[4] += G[2][1] - G[1][2];
          acc[5] += G[0][2] - G[2][0];
          acc[6] += G[1][0] - G[0][1];
          double trGG = 0;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) trGG += G[a][b] * G[b][a];
          acc[7] += -0.5 * trGG;
        }
    const int c = cells.index(I, J, K);
    for (int m = 0; m < 8; ++m) out(c, m) = float(nf > 0 ? acc[m] / nf : 0.0);
    solidOut(c) = nf > 0 ? 0 : 1;
  }
};

}  // namespace detail

namespace detail {

/// The macroscopic kernel over the sampled nodes plus one node of neighbours (for the
/// gradients), clipped to the active region on non-periodic axes; allocates its buffers.
template <class T, class Mem>
FlowMacroKernel<T, Mem> macroKernel(const kernels::PdfField<T, Mem>& pdf, const std::array<int, 3>& activeOffset,
                                    const std::array<int, 3>& activeN, const output::LevelSampling& s,
                                    const FlowFieldOptions& opt, Kokkos::View<const std::uint8_t*, Mem> solid,
                                    std::uint8_t solidBit) {
  FlowMacroKernel<T, Mem> mk;
  int hi[3];
  for (int a = 0; a < 3; ++a) {
    mk.lo[a] = s.first[a] - 1;
    hi[a] = s.first[a] + s.stride * s.count[a] + 1;
    mk.periodic[a] = opt.periodic[a];
    if (!opt.periodic[a]) {
      mk.lo[a] = std::max(mk.lo[a], 0);
      hi[a] = std::min(hi[a], activeN[a]);
    }
    mk.n[a] = activeN[a];
    mk.off[a] = activeOffset[a];
    mk.force[a] = opt.force_lu[a];
  }
  mk.temp = kernels::Box{hi[0] - mk.lo[0], hi[1] - mk.lo[1], hi[2] - mk.lo[2]};
  mk.block = pdf.box;
  mk.f = pdf.f;
  mk.solid = solid;
  mk.solidBit = solidBit;
  mk.macro = Kokkos::View<double**, Kokkos::LayoutLeft, Mem>("wingbeat::flowFields::macro", mk.temp.cells(), 4);
  mk.fluid = Kokkos::View<std::uint8_t*, Mem>("wingbeat::flowFields::fluid", mk.temp.cells());
  return mk;
}

/// The sampled fields (lattice units, 8 per cell: u, pressure, vorticity, Q) from the macroscopic buffers.
template <class T, class Mem>
FlowFieldsKernel<Mem> fieldsKernel(const FlowMacroKernel<T, Mem>& mk, const output::LevelSampling& s) {
  FlowFieldsKernel<Mem> fk;
  fk.macro = mk.macro;
  fk.fluid = mk.fluid;
  fk.temp = mk.temp;
  fk.cells = kernels::Box{s.count[0], s.count[1], s.count[2]};
  fk.stride = s.stride;
  for (int a = 0; a < 3; ++a) fk.start[a] = s.first[a] - mk.lo[a];
  fk.out = Kokkos::View<float**, Kokkos::LayoutLeft, Mem>("wingbeat::flowFields::out", s.cells(), 8);
  fk.solidOut = Kokkos::View<std::uint8_t*, Mem>("wingbeat::flowFields::solid", s.cells());
  return fk;
}

/// The sampled fields to the host, lattice units -> SI.
template <class Mem>
void fieldsToSI(const FlowFieldsKernel<Mem>& fk, bool withSolid, const UnitConverter& units, output::ImageLevel& level) {
  const output::LevelSampling& s = level.sampling;
  auto out = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fk.out);
  level.allocate(withSolid);
  if (withSolid) {
    auto so = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), fk.solidOut);
    for (std::int64_t c = 0; c < s.cells(); ++c) level.solid[std::size_t(c)] = so(c);
  }
  const double uS = units.dx_m / units.dt_s, pS = units.pressureToSI(1.0), wS = 1.0 / units.dt_s, qS = wS * wS;
  for (std::int64_t c = 0; c < s.cells(); ++c) {
    const std::size_t i = std::size_t(c);
    for (int a = 0; a < 3; ++a) {
      level.velocity_mps[3 * i + a] = float(out(c, a) * uS);
      level.vorticity_ps[3 * i + a] = float(out(c, 4 + a) * wS);
    }
    level.pressure_Pa[i] = float(out(c, 3) * pS);
    level.qCriterion_ps2[i] = float(out(c, 7) * qS);
  }
}

}  // namespace detail

/// The fields of one level at the sampling `s` (from output::planSampling). `activeOffset`
/// is where active node (0,0,0) sits in the block (GridHierarchy::pad(l); 0 for a uniform
/// lattice), `activeN` the active nodes per axis. `units`: dx, dt, rho0 of this level.
/// `solid`: per block cell, empty for none. Fences (it copies to the host).
template <class T, class ExecSpace>
output::ImageLevel computeFlowFields(const ExecSpace& space,
                                     const kernels::PdfField<T, typename ExecSpace::memory_space>& pdf,
                                     const std::array<int, 3>& activeOffset, const std::array<int, 3>& activeN,
                                     const output::LevelSampling& s, const UnitConverter& units,
                                     const FlowFieldOptions& opt = {},
                                     Kokkos::View<const std::uint8_t*, typename ExecSpace::memory_space> solid = {},
                                     std::uint8_t solidBit = 1) {
  using Policy = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>;
  output::ImageLevel level;
  level.sampling = s;
  if (s.empty()) return level;
  const auto mk = detail::macroKernel(pdf, activeOffset, activeN, s, opt, solid, solidBit);
  Kokkos::parallel_for("wingbeat::FlowMacro", Policy(space, {0, 0, 0}, {mk.temp.nx, mk.temp.ny, mk.temp.nz}), mk);
  const auto fk = detail::fieldsKernel(mk, s);
  Kokkos::parallel_for("wingbeat::FlowFields", Policy(space, {0, 0, 0}, {s.count[0], s.count[1], s.count[2]}), fk);
  detail::fieldsToSI(fk, solid.extent(0) > 0, units, level);
  return level;
}

/// Where the nodes of a uniform lattice placed by `frame` sit, for output::planSampling.
inline output::LevelGeometry levelGeometry(const geometry::LatticeFrame& frame) {
  output::LevelGeometry g;
  g.node0_m = {frame.origin_m[0], frame.origin_m[1], frame.origin_m[2]};
  g.dx_m = frame.dx_m;
  g.n = {frame.box.nx, frame.box.ny, frame.box.nz};
  return g;
}

/// Uniform lattice (UniformLattice::state(), UniformBodyFlow::lattice().state()) placed by `frame`:
/// the planned levels (0 or 1 of them). Pass UniformBodyFlow::solidMask() to hide closed bodies.
template <class T, class ExecSpace>
std::vector<output::ImageLevel> flowSnapshot(const ExecSpace& space,
                                             const kernels::PdfField<T, typename ExecSpace::memory_space>& state,
                                             const geometry::LatticeFrame& frame, const UnitConverter& units,
                                             const output::SamplingOptions& sampling, const FlowFieldOptions& opt = {},
                                             Kokkos::View<const std::uint8_t*, typename ExecSpace::memory_space> solid = {}) {
  kernels::PhaseScope timed(kernels::Phase::Output);
  const output::LevelGeometry g = levelGeometry(frame);
  std::vector<output::ImageLevel> out;
  for (const auto& s : output::planSampling({g}, sampling))
    out.push_back(computeFlowFields<T>(space, state, {0, 0, 0}, g.n, s, units, opt, solid));
  return out;
}

/// Placement of every level of a hierarchy whose level 0 is placed by `frame0` (node (i,j,k)
/// of level 0 at origin + dx0 (i,j,k); a level's first active node where
/// GridHierarchy::cellCentre puts it, with the same arithmetic), from the spec alone.
inline std::vector<output::LevelGeometry> levelGeometries(const kernels::refinement::HierarchySpec& spec,
                                                          const geometry::LatticeFrame& frame0) {
  std::vector<output::LevelGeometry> gs;
  double origin[3] = {0, 0, 0};
  for (int l = 0; l < int(spec.levels.size()); ++l) {
    output::LevelGeometry g;
    for (int a = 0; a < 3; ++a) {
      if (l > 0) origin[a] = origin[a] + std::ldexp(double(spec.levels[l].origin[a]), -(l - 1));
      g.node0_m[a] = frame0.origin_m[a] + frame0.dx_m * (origin[a] + std::ldexp(0.5, -l) - 0.5);
      g.n[a] = spec.levels[l].n[a];
    }
    g.dx_m = std::ldexp(frame0.dx_m, -l);
    gs.push_back(g);
  }
  return gs;
}

/// The fields of level l of `h` at the sampling `s` (of its own active region), in SI for
/// level-0 spacing and step dx0, dt0; `opt.periodic` applies to level 0 only.
template <class T, class ExecSpace>
output::ImageLevel levelFlowFields(const kernels::refinement::GridHierarchy<T, ExecSpace>& h, int l,
                                   const output::LevelSampling& s, const geometry::LatticeFrame& frame0,
                                   double rho0_kgm3, const FlowFieldOptions& opt = {}) {
  UnitConverter u;
  u.dx_m = std::ldexp(frame0.dx_m, -l);
  u.dt_s = std::ldexp(frame0.dt_s, -l);
  u.rho0_kgm3 = rho0_kgm3;
  FlowFieldOptions o = opt;
  if (l > 0) o.periodic = {false, false, false};
  const auto& n = h.levelBox(l).n;
  return computeFlowFields<T>(h.space(), h.state(l), {h.pad(l), h.pad(l), h.pad(l)}, {n[0], n[1], n[2]}, s, u, o);
}

/// All levels of a nested hierarchy (levels at one time: call between coarse steps).
/// Level l has dx0 2^-l and dt0 2^-l (acoustic scaling); `opt.periodic` applies to level 0.
template <class T, class ExecSpace>
std::vector<output::ImageLevel> flowSnapshot(const kernels::refinement::GridHierarchy<T, ExecSpace>& h,
                                             const geometry::LatticeFrame& frame0, double rho0_kgm3,
                                             const output::SamplingOptions& sampling, const FlowFieldOptions& opt = {}) {
  kernels::PhaseScope timed(kernels::Phase::Output);
  std::vector<output::ImageLevel> out;
  for (const auto& s : output::planSampling(levelGeometries(h.spec(), frame0), sampling))
    out.push_back(levelFlowFields(h, s.level, s, frame0, rho0_kgm3, opt));
  return out;
}

}  // namespace wingbeat
