// Implements: moving bodies on the finest level of a nested hierarchy (src/flow/NestedBodyFlow.hpp)
// decomposed into z slabs over the ranks of an MPI communicator. Each rank advances its local
// hierarchy, its own cells plus overlap planes on every level (src/parallel/HierarchySlices.hpp
// says how wide and why), with the single-process kernels, and copies every level's overlap from
// the neighbours that own it, all 27 populations (so a level's own step updates only the owned
// planes: whatever it computed in the overlap would be overwritten; GridHierarchy::setStepPlanes):
//   - whole planes after every own step of the level, and the covered rectangle (the cells a
//     restriction writes) after every restriction into it (GridHierarchy::afterLevelUpdate), so
//     the explosion reads the neighbour's coarse parents and the restriction its fine children
//     as one process would;
//   - on the finest level also between the bodies' refill and their bounce-back values
//     (MovingBodies::setAfterRefill), the rectangle of the bodies' bands at t_n + 2 cells in x
//     and y (the refill changes nothing else): the refill and the links are computed on the
//     owned planes only (MovingBodies::setOwnedPlanes), masks on every local plane.
// The link and refill sums go through one MPI_Allreduce per finest step, so every rank holds
// the whole body's loads and integrates the same pitch ODE from them (src/run/FlappingRun.cpp
// checks theta across ranks at the end). Without bodies the owned populations are the
// single-process ones bit for bit (wingbeat_mpi nested, src/parallel/mpi/MpiNestedCheck.hpp);
// with bodies the load sums are added in another order, so loads and theta agree to round-off.
// The absorbing layer is the whole block's cut to the local planes (src/parallel/SpongeSlab.hpp).
// A flow snapshot is written in pieces, one per rank and level, each computed from the rank's
// own planes and its overlap (stride 1: an output cell is one node, so no cut splits one). One
// rank: the local hierarchy is the whole one and nothing is exchanged (the same bits as
// NestedBodyFlow).
// Halo values per refresh of level l: 27 x (its rectangle) x (overlap planes on both sides).
// Units: SI at the interface, lattice inside. Test: tests/parallel (ctest label mpi).
#pragma once
#include <mpi.h>
#include <Eigen/Dense>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>
#include "kernels/lattice/PhaseTimer.hpp"
#include "kernels/parallel/HaloPack.hpp"
#include "src/flow/FlowFields.hpp"
#include "src/flow/NestedBodyFlow.hpp"
#include "src/parallel/HierarchySlices.hpp"
#include "src/parallel/SlabPiece.hpp"
#include "src/parallel/SpongeSlab.hpp"
#include "src/parallel/mpi/HaloExchange.hpp"

namespace wingbeat::parallel {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class SlabHierarchyFlow {
 public:
  using Mem = typename ExecSpace::memory_space;
  using Local = NestedBodyFlow<T, ExecSpace>;
  using Hierarchy = typename Local::Hierarchy;
  using Buffer = Kokkos::View<T*, Mem>;

  /// `spec` and origin0_m describe the whole hierarchy (as for NestedBodyFlow); the slabs are
  /// cost-balanced over the ranks of `comm`. Throws std::invalid_argument (HierarchySlices.hpp)
  /// for a hierarchy these ranks cannot split, and when a body is not inside the finest level.
  SlabHierarchyFlow(MPI_Comm comm, const kernels::refinement::HierarchySpec& spec, const Eigen::Vector3d& origin0_m,
                    double dx0_m, double dt0_s, double rho0_kgm3, std::vector<BodySpec> bodies,
                    const PlateTreatment& plates = {})
      : comm_(comm), global_(spec), wholeFinest_(Local::finestFrameOf(spec, origin0_m, dx0_m, dt0_s)),
        slice_(sliceOf(comm, spec)), origin0_(localOrigin(origin0_m, dx0_m, slice_)),
        local_(slice_.spec, origin0_, dx0_m, dt0_s, rho0_kgm3,
               Local::inside(spec, origin0_m, dx0_m, dt0_s, std::move(bodies)), plates, false),
        exchange_(comm, slice_.lower < 0 ? MPI_PROC_NULL : slice_.lower,
                  slice_.upper < 0 ? MPI_PROC_NULL : slice_.upper) {
    auto& h = local_.hierarchy();
    const int L = h.finest();
    if (spec.sponge.cells > 0)
      h.setSpongeProfile(spongeOfPlanes<T, Mem>(levelZeroBox(spec), spec.faces, spec.sponge, slice_.levels[0].lo,
                                                slice_.levels[0].hi - slice_.levels[0].lo));
    auto& bodiesOfBlock = local_.bodies();
    const auto own = ownedBlockPlanes(L);
    bodiesOfBlock.setOwnedPlanes(own.first, own.second);
    if (!decomposed()) return;
    for (int l = 0; l <= L; ++l) {
      allocate(l);
      const auto planes = ownedBlockPlanes(l);  // the overlap is copied after every step
      h.setStepPlanes(l, planes.first, planes.second);
    }
    h.afterLevelUpdate = [this](int l, bool restriction) { refresh(l, restriction ? covered(l) : whole(l)); };
    bodiesOfBlock.setAfterRefill([this, L](auto&) { refresh(L, nearBodies()); });
    bodiesOfBlock.setLoadReduction([c = comm_](double* v, int n) {
      if (MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, c) != MPI_SUCCESS)
        throw std::runtime_error("MPI_Allreduce of the body loads failed");
    });
  }
  SlabHierarchyFlow(const SlabHierarchyFlow&) = delete;
  SlabHierarchyFlow& operator=(const SlabHierarchyFlow&) = delete;

  const HierarchySlice& slice() const { return slice_; }
  Hierarchy& hierarchy() { return local_.hierarchy(); }
  const Hierarchy& hierarchy() const { return local_.hierarchy(); }
  const std::vector<BodyLoadsSI>& loads() const { return local_.loads(); }
  double time_s() const { return local_.time_s(); }
  bool levelsAligned() const { return local_.levelsAligned(); }
  /// Level-0 position of this rank's level-0 cell (0, 0, 0), SI.
  Eigen::Vector3d localOrigin0_m() const { return origin0_; }
  /// The z offset of this rank's block indices of level l in the whole level's block indices.
  int blockOffsetZ(int l) const { return slice_.levels[std::size_t(l)].lo; }
  /// The planes of level l's local block that this rank owns, [first, second) in local block z:
  /// its cells' planes, and the ghost ring's where the level ends on this rank (empty when the
  /// rank owns no cell of the level).
  std::pair<int, int> ownedBlockPlanes(int l) const {
    const auto& h = local_.hierarchy();
    const auto& s = slice_.levels[std::size_t(l)];
    if (s.ownHi <= s.ownLo) return {0, 0};
    const int n = global_.levels[std::size_t(l)].n[2], pad = h.pad(l);
    return {s.ownLo == 0 ? 0 : pad + s.ownLo - s.lo, s.ownHi == n ? h.block(l).nz : pad + s.ownHi - s.lo};
  }
  /// Initialises every level from field(pos, rho, u, grad) as GridHierarchy::initialise, pos in
  /// the whole hierarchy's level-0 cell units (collective).
  template <class F>
  void initialise(F&& field) {
    const double dz = slice_.levels[0].lo;
    local_.hierarchy().initialise([&](const double* pos, double& rho, double* u, double* g) {
      const double p[3] = {pos[0], pos[1], pos[2] + dz};
      field(p, rho, u, g);
    });
  }
  /// This rank's pieces of a flow snapshot of every level (src/parallel/SlabPiece.hpp: the
  /// output cells of its own planes, stride 1), frame0 placing level 0 of the whole hierarchy;
  /// none when the sampling of the whole grid is empty (the same on every rank). Between
  /// level-0 steps (levelsAligned), when every overlap holds its owner's values.
  std::vector<output::ImageLevel> snapshotPieces(const geometry::LatticeFrame& frame0, double rho0_kgm3,
                                                 const output::SamplingOptions& sampling) const {
    kernels::PhaseScope timed(kernels::Phase::Output);
    std::vector<output::ImageLevel> out;
    for (const auto& s : output::planSampling(levelGeometries(global_, frame0), sampling)) {
      const auto& v = slice_.levels[std::size_t(s.level)];
      const auto piece = slabPiece(s, Slab{v.ownLo, v.ownHi - v.ownLo}, v.lo);
      out.push_back(levelFlowFields(local_.hierarchy(), s.level, piece, frame0, rho0_kgm3));
    }
    return out;
  }
  /// Bytes this rank sent in every exchange so far.
  std::int64_t haloBytesSent() const { return haloValuesTotal_ * std::int64_t(sizeof(T)); }

  /// Every level at rest density and uniform velocity u [m/s] (collective: the restrictions
  /// refresh the overlaps).
  void initialiseUniform(const Eigen::Vector3d& u_mps) { local_.initialiseUniform(u_mps); }
  /// Bodies at the finest time t_k, loads at t_k summed over the ranks (collective).
  void prepare() { local_.prepare(); }
  /// One finest step and the coarser steps that fall due (collective).
  void advance() { local_.advance(); }
  template <class Ar>
  void checkpoint(Ar& ar) {
    local_.checkpoint(ar);
  }

 private:
  static kernels::Box levelZeroBox(const kernels::refinement::HierarchySpec& s) {
    return {s.levels[0].n[0], s.levels[0].n[1], s.levels[0].n[2]};
  }
  static int ranksOf(MPI_Comm comm) {
    int n = 1;
    MPI_Comm_size(comm, &n);
    return n;
  }
  static HierarchySlice sliceOf(MPI_Comm comm, const kernels::refinement::HierarchySpec& spec) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    return sliceHierarchy(spec, nestedSlabs(spec, ranksOf(comm))).at(std::size_t(rank));
  }
  bool decomposed() const { return slice_.lower >= 0 || slice_.upper >= 0; }
  /// Level-0 position of the local level-0 cell (0, 0, 0): the whole one's, moved to the first
  /// local plane.
  static Eigen::Vector3d localOrigin(const Eigen::Vector3d& o, double dx0, const HierarchySlice& s) {
    Eigen::Vector3d p = o;
    p[2] += dx0 * s.levels[0].lo;
    return p;
  }

  /// A rectangle x0 <= x < x1, y0 <= y < y1 of a level's block planes (the same on every rank).
  struct Rect {
    int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    std::int64_t values() const { return std::int64_t(27) * (x1 - x0) * (y1 - y0); }
  };
  Rect whole(int l) const {
    const auto& b = local_.hierarchy().block(l);
    return {0, b.nx, 0, b.ny};
  }
  /// The cells of level l covered by level l + 1 (those a restriction writes).
  Rect covered(int l) const {
    const auto& child = slice_.spec.levels[std::size_t(l + 1)];
    const int pad = local_.hierarchy().pad(l);
    return {pad + child.origin[0], pad + child.origin[0] + child.n[0] / 2, pad + child.origin[1],
            pad + child.origin[1] + child.n[1] / 2};
  }
  /// The bodies' bands at the finest time t_n in the finest block, + 2 cells in x and y (the
  /// refill changes cells of the band only; as SlabBodyFlow::nearBodies). The bands are taken in
  /// the whole finest level, so every rank gets the same rectangle, also a rank the bodies do
  /// not reach (x and y indices are the same in the whole and the local block).
  Rect nearBodies() {
    const double t = double(local_.hierarchy().finestSteps()) * wholeFinest_.dt_s;
    const auto b = local_.bodies().nearBandsAt(t, wholeFinest_, 2);
    if (b.empty()) return {};
    return {b.lo[0], b.hi[0], b.lo[1], b.hi[1]};
  }

  void allocate(int l) {
    const auto& s = slice_.levels[std::size_t(l)];
    const auto p = whole(l).values();
    Level v;
    v.send = Buffer("wingbeat::nestedHaloSend", std::size_t(p * (s.toLower + s.toUpper)));
    v.recv = Buffer("wingbeat::nestedHaloRecv", std::size_t(p * (s.fromLower() + s.fromUpper())));
    v.sendHost = Kokkos::create_mirror_view(v.send);
    v.recvHost = Kokkos::create_mirror_view(v.recv);
    halo_.push_back(std::move(v));
  }

  /// Copies rectangle r of global level-l planes [k0, k1) between the level's current state and
  /// buffer[at, ...); returns the end.
  template <bool Pack>
  std::int64_t copyPlanes(int l, const Rect& r, int k0, int k1, const Buffer& buffer, std::int64_t at) {
    auto& h = local_.hierarchy();
    const int shift = h.pad(l) - slice_.levels[std::size_t(l)].lo;
    for (int k = k0; k < k1; ++k) {
      const kernels::PlaneSegment seg{k + shift, r.x0, r.x1, r.y0, r.y1, kernels::ZCrossing::allDirections()};
      kernels::copySegment<Pack, T>(h.space(), h.state(l), seg, buffer, at);
      at += seg.length();
    }
    return at;
  }

  /// Rectangle r of level l's overlap planes from the neighbours that own them (collective).
  void refresh(int l, const Rect& r) {
    kernels::PhaseScope timed(kernels::Phase::Halo);
    const auto& s = slice_.levels[std::size_t(l)];
    auto& v = halo_[std::size_t(l)];
    const auto p = r.values();
    const auto sent = p * (s.toLower + s.toUpper), received = p * (s.fromLower() + s.fromUpper());
    const auto lower = copyPlanes<true>(l, r, s.ownLo, s.ownLo + s.toLower, v.send, 0);
    copyPlanes<true>(l, r, s.ownHi - s.toUpper, s.ownHi, v.send, lower);
    local_.hierarchy().fence();
    Kokkos::deep_copy(Kokkos::subview(v.sendHost, std::make_pair(std::int64_t(0), sent)),
                      Kokkos::subview(v.send, std::make_pair(std::int64_t(0), sent)));
    exchange_.begin(v.sendHost.data(), int(p * s.toLower), v.sendHost.data() + p * s.toLower, int(p * s.toUpper),
                    v.recvHost.data(), int(p * s.fromLower()), v.recvHost.data() + p * s.fromLower(),
                    int(p * s.fromUpper()), mpiType<T>());
    exchange_.finish();
    Kokkos::deep_copy(Kokkos::subview(v.recv, std::make_pair(std::int64_t(0), received)),
                      Kokkos::subview(v.recvHost, std::make_pair(std::int64_t(0), received)));
    const auto below = copyPlanes<false>(l, r, s.lo, s.ownLo, v.recv, 0);
    copyPlanes<false>(l, r, s.ownHi, s.hi, v.recv, below);
    local_.hierarchy().fence();
    haloValuesTotal_ += sent;
  }

  struct Level {
    Buffer send, recv;
    typename Buffer::HostMirror sendHost, recvHost;
  };

  MPI_Comm comm_;
  kernels::refinement::HierarchySpec global_;
  geometry::LatticeFrame wholeFinest_;  ///< the finest level of the whole hierarchy
  HierarchySlice slice_;
  Eigen::Vector3d origin0_;  ///< localOrigin of this rank
  Local local_;
  HaloExchange exchange_;
  std::vector<Level> halo_;
  std::int64_t haloValuesTotal_ = 0;
};

}  // namespace wingbeat::parallel
