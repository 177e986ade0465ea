// Implements: moving bodies on the finest level of a nested hierarchy (src/flow/NestedBodyFlow.hpp)
// decomposed into slabs along y or z over the ranks of an MPI communicator. Each rank advances
// its local hierarchy, its own cells plus overlap planes on every level
// (src/parallel/HierarchySlices.hpp says how wide and why), with the single-process kernels, and
// copies every level's overlap from the neighbours that own it, all 27 populations (so a level's
// own step updates only the owned planes: whatever it computed in the overlap would be
// overwritten; GridHierarchy::setStepPlanes):
//   - whole planes after every own step of the level, overlapped with it: the step updates the
//     planes the neighbours keep first, their copy is posted (MPI_Isend / MPI_Irecv), the step
//     updates the other owned planes, then the copy is waited for and unpacked;
//   - the covered rectangle (the cells a restriction writes) after every restriction into the
//     level (GridHierarchy::afterLevelUpdate), so the explosion reads the neighbour's coarse
//     parents and the restriction its fine children as one process would;
//   - on the finest level also between the bodies' refill and their bounce-back values
//     (MovingBodies::setAfterRefill), the rectangle of the bodies' bands at t_n + 2 cells along
//     the two uncut axes (the refill changes nothing else): the refill and the links are
//     computed on the owned planes only (MovingBodies::setOwnedPlanes), masks on every local
//     plane.
// Each copy is one box of the local block per neighbour and direction of transfer (the overlap
// planes along the cut axis times the rectangle across it), packed and unpacked by device
// kernels (kernels/parallel/HaloPack.hpp, copyBox).
// The link and refill sums go through one MPI_Allreduce per finest step, so every rank holds
// the whole body's loads and integrates the same pitch ODE from them (src/run/FlappingRun.cpp
// checks theta across ranks at the end). Without bodies the owned populations are the
// single-process ones bit for bit (wingbeat_mpi nested, src/parallel/mpi/MpiNestedCheck.hpp);
// with bodies the load sums are added in another order, so loads and theta agree to round-off.
// The absorbing layer is the whole block's cut to the local planes (src/parallel/SpongeSlab.hpp).
// A flow snapshot is written in pieces, one per rank and level, each computed from the rank's
// own planes and its overlap; at a stride s the cuts lie on multiples of s level-0 planes, so
// no cut splits an output cell of any level (HierarchySlices.hpp, nestedSlabs). One
// rank: the local hierarchy is the whole one and nothing is exchanged (the same bits as
// NestedBodyFlow).
// Halo values per refresh of level l: 27 x (its rectangle across the cut axis) x (overlap planes
// on both sides).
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
  /// cost-balanced over the ranks of `comm`, along `cutAxis` (1: y, 2: z; < 0: nestedCut's
  /// choice), cut on multiples of `granule` level-0 planes (the snapshots' stride). Throws
  /// std::invalid_argument (HierarchySlices.hpp) for a hierarchy these ranks cannot split, and
  /// when a body is not inside the finest level.
  SlabHierarchyFlow(MPI_Comm comm, const kernels::refinement::HierarchySpec& spec, const Eigen::Vector3d& origin0_m,
                    double dx0_m, double dt0_s, double rho0_kgm3, std::vector<BodySpec> bodies,
                    const PlateTreatment& plates = {}, int cutAxis = -1, int granule = 1)
      : comm_(comm), global_(spec), wholeFinest_(Local::finestFrameOf(spec, origin0_m, dx0_m, dt0_s)),
        slice_(sliceOf(comm, spec, cutAxis, granule)), origin0_(localOrigin(origin0_m, dx0_m, slice_)),
        local_(slice_.spec, origin0_, dx0_m, dt0_s, rho0_kgm3,
               Local::inside(spec, origin0_m, dx0_m, dt0_s, std::move(bodies)), plates, false),
        exchange_(comm, slice_.lower < 0 ? MPI_PROC_NULL : slice_.lower,
                  slice_.upper < 0 ? MPI_PROC_NULL : slice_.upper) {
    auto& h = local_.hierarchy();
    const int L = h.finest(), a = slice_.axis;
    if (spec.sponge.cells > 0)
      h.setSpongeProfile(spongeOfPlanes<T, Mem>(levelZeroBox(spec), spec.faces, spec.sponge, slice_.levels[0].lo,
                                                slice_.levels[0].hi - slice_.levels[0].lo, a));
    auto& bodiesOfBlock = local_.bodies();
    const auto own = ownedBlockPlanes(L);
    bodiesOfBlock.setOwnedPlanes(own.first, own.second, a);
    if (!decomposed()) return;
    for (int l = 0; l <= L; ++l) {
      allocate(l);
      const auto planes = ownedBlockPlanes(l);  // the overlap is copied after every step
      h.setStepPlanes(l, a, planes.first, planes.second, sentBlockPlanes(l));
    }
    // after an own step: the sent planes first, their copy in flight while the rest is stepped
    h.afterFirstRows = [this](int l, const auto& state) { beginRefresh(l, whole(l), state); };
    h.afterLevelUpdate = [this](int l, bool restriction) {
      if (restriction) refresh(l, covered(l));
      else if (inFlight_ == l) finishRefresh(l, whole(l));
      else refresh(l, whole(l));  // (a whole-block step: no split, e.g. a device back-end)
    };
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
  /// The cut axis (1: y, 2: z).
  int cutAxis() const { return slice_.axis; }
  /// The offset along the cut axis of this rank's block indices of level l in the whole level's
  /// block indices (the other two are the same).
  int blockOffset(int l) const { return slice_.levels[std::size_t(l)].lo; }
  /// The planes of level l's local block that this rank owns, [first, second) in local block
  /// indices along the cut axis: its cells' planes, and the ghost ring's where the level ends
  /// on this rank (empty when the rank owns no cell of the level).
  std::pair<int, int> ownedBlockPlanes(int l) const {
    const auto& h = local_.hierarchy();
    const auto& s = slice_.levels[std::size_t(l)];
    if (s.ownHi <= s.ownLo) return {0, 0};
    const int n = global_.levels[std::size_t(l)].n[slice_.axis], pad = h.pad(l);
    const int end = extent(h.block(l), slice_.axis);
    return {s.ownLo == 0 ? 0 : pad + s.ownLo - s.lo, s.ownHi == n ? end : pad + s.ownHi - s.lo};
  }
  /// Initialises every level from field(pos, rho, u, grad) as GridHierarchy::initialise, pos in
  /// the whole hierarchy's level-0 cell units (collective).
  template <class F>
  void initialise(F&& field) {
    const double shift = slice_.levels[0].lo;
    local_.hierarchy().initialise([&](const double* pos, double& rho, double* u, double* g) {
      double p[3] = {pos[0], pos[1], pos[2]};
      p[slice_.axis] += shift;
      field(p, rho, u, g);
    });
  }
  /// This rank's pieces of a flow snapshot of every level (src/parallel/SlabPiece.hpp: the
  /// output cells of its own planes), frame0 placing level 0 of the whole hierarchy;
  /// none when the sampling of the whole grid is empty (the same on every rank). Between
  /// level-0 steps (levelsAligned), when every overlap holds its owner's values.
  std::vector<output::ImageLevel> snapshotPieces(const geometry::LatticeFrame& frame0, double rho0_kgm3,
                                                 const output::SamplingOptions& sampling) const {
    kernels::PhaseScope timed(kernels::Phase::Output);
    std::vector<output::ImageLevel> out;
    for (const auto& s : output::planSampling(levelGeometries(global_, frame0), sampling)) {
      const auto& v = slice_.levels[std::size_t(s.level)];
      const auto piece = slabPiece(s, Slab{v.ownLo, v.ownHi - v.ownLo}, v.lo, slice_.axis);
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
  static int extent(const kernels::Box& b, int axis) { return axis == 0 ? b.nx : axis == 1 ? b.ny : b.nz; }
  static int ranksOf(MPI_Comm comm) {
    int n = 1;
    MPI_Comm_size(comm, &n);
    return n;
  }
  static HierarchySlice sliceOf(MPI_Comm comm, const kernels::refinement::HierarchySpec& spec, int axis,
                                int granule) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    return sliceHierarchy(spec, nestedCut(spec, ranksOf(comm), axis, granule)).at(std::size_t(rank));
  }
  bool decomposed() const { return slice_.lower >= 0 || slice_.upper >= 0; }
  /// Level-0 position of the local level-0 cell (0, 0, 0): the whole one's, moved to the first
  /// local plane.
  static Eigen::Vector3d localOrigin(const Eigen::Vector3d& o, double dx0, const HierarchySlice& s) {
    Eigen::Vector3d p = o;
    p[s.axis] += dx0 * s.levels[0].lo;
    return p;
  }

  /// The part of a level's block planes across the cut axis that a refresh copies: a band whose
  /// range along the cut axis is not used (the same on every rank).
  using Rect = geometry::Band;
  /// Values per plane of `r` (27 per cell) across the cut axis.
  std::int64_t planeValues(const Rect& r) const {
    std::int64_t n = 27;
    for (int a = 0; a < 3; ++a)
      if (a != slice_.axis) n *= r.hi[a] > r.lo[a] ? r.hi[a] - r.lo[a] : 0;
    return n;
  }
  Rect whole(int l) const {
    const auto& b = local_.hierarchy().block(l);
    return {{0, 0, 0}, {b.nx, b.ny, b.nz}};
  }
  /// The cells of level l covered by level l + 1 (those a restriction writes).
  Rect covered(int l) const {
    const auto& child = slice_.spec.levels[std::size_t(l + 1)];
    const int pad = local_.hierarchy().pad(l);
    Rect r;
    for (int a = 0; a < 3; ++a) {
      r.lo[a] = pad + child.origin[a];
      r.hi[a] = r.lo[a] + child.n[a] / 2;
    }
    return r;
  }
  /// The bodies' bands at the finest time t_n in the finest block, + 2 cells across the cut
  /// axis (the refill changes cells of the band only; as SlabBodyFlow::nearBodies). The bands
  /// are taken in the whole finest level, so every rank gets the same rectangle, also a rank the
  /// bodies do not reach (the indices across the cut axis are the same in the whole and the
  /// local block).
  Rect nearBodies() {
    const double t = double(local_.hierarchy().finestSteps()) * wholeFinest_.dt_s;
    const auto b = local_.bodies().nearBandsAt(t, wholeFinest_, 2, slice_.axis);
    return b.empty() ? Rect{} : b;
  }

  void allocate(int l) {
    const auto& s = slice_.levels[std::size_t(l)];
    const auto p = planeValues(whole(l));
    Level v;
    v.send = Buffer("wingbeat::nestedHaloSend", std::size_t(p * (s.toLower + s.toUpper)));
    v.recv = Buffer("wingbeat::nestedHaloRecv", std::size_t(p * (s.fromLower() + s.fromUpper())));
    v.sendHost = Kokkos::create_mirror_view(v.send);
    v.recvHost = Kokkos::create_mirror_view(v.recv);
    halo_.push_back(std::move(v));
  }

  /// The planes of level l's local block (along the cut axis) that the neighbours keep in their
  /// overlaps: the owned ones next to each cut.
  std::vector<std::pair<int, int>> sentBlockPlanes(int l) const {
    const auto& s = slice_.levels[std::size_t(l)];
    const int shift = local_.hierarchy().pad(l) - s.lo;
    return {{s.ownLo + shift, s.ownLo + s.toLower + shift}, {s.ownHi - s.toUpper + shift, s.ownHi + shift}};
  }

  /// Copies rectangle r of global level-l planes [k0, k1) along the cut axis between `state`
  /// (a state of level l) and buffer[at, ...), one box; returns the end.
  template <bool Pack, class Field>
  std::int64_t copyPlanes(int l, const Field& state, const Rect& r, int k0, int k1, const Buffer& buffer,
                          std::int64_t at) {
    auto& h = local_.hierarchy();
    const int a = slice_.axis, shift = h.pad(l) - slice_.levels[std::size_t(l)].lo;
    kernels::BoxSegment seg{{r.lo[0], r.lo[1], r.lo[2]}, {r.hi[0], r.hi[1], r.hi[2]},
                            kernels::ZCrossing::allDirections()};
    seg.lo[a] = k0 + shift;
    seg.hi[a] = k1 + shift;
    if (k1 <= k0) return at;
    kernels::copyBox<Pack, T>(h.space(), state, seg, buffer, at);
    return at + seg.length();
  }

  /// Rectangle r of level l's overlap planes from the neighbours that own them (collective).
  void refresh(int l, const Rect& r) {
    beginRefresh(l, r, local_.hierarchy().state(l));
    finishRefresh(l, r);
  }
  /// Packs rectangle r of the sent planes of `state` (level l) and starts their transfer.
  template <class Field>
  void beginRefresh(int l, const Rect& r, const Field& state) {
    kernels::PhaseScope timed(kernels::Phase::Halo);
    const auto& s = slice_.levels[std::size_t(l)];
    auto& v = halo_[std::size_t(l)];
    const auto p = planeValues(r);
    const auto sent = p * (s.toLower + s.toUpper);
    const auto lower = copyPlanes<true>(l, state, r, s.ownLo, s.ownLo + s.toLower, v.send, 0);
    copyPlanes<true>(l, state, r, s.ownHi - s.toUpper, s.ownHi, v.send, lower);
    local_.hierarchy().fence();
    Kokkos::deep_copy(Kokkos::subview(v.sendHost, std::make_pair(std::int64_t(0), sent)),
                      Kokkos::subview(v.send, std::make_pair(std::int64_t(0), sent)));
    exchange_.begin(v.sendHost.data(), int(p * s.toLower), v.sendHost.data() + p * s.toLower, int(p * s.toUpper),
                    v.recvHost.data(), int(p * s.fromLower()), v.recvHost.data() + p * s.fromLower(),
                    int(p * s.fromUpper()), mpiType<T>());
    haloValuesTotal_ += sent;
    inFlight_ = l;
  }
  /// Waits for the transfer of beginRefresh(l, r, ...) and writes it into level l's overlap
  /// planes of its current state.
  void finishRefresh(int l, const Rect& r) {
    kernels::PhaseScope timed(kernels::Phase::Halo);
    const auto& s = slice_.levels[std::size_t(l)];
    auto& v = halo_[std::size_t(l)];
    const auto received = planeValues(r) * (s.fromLower() + s.fromUpper());
    exchange_.finish();
    inFlight_ = -1;
    Kokkos::deep_copy(Kokkos::subview(v.recv, std::make_pair(std::int64_t(0), received)),
                      Kokkos::subview(v.recvHost, std::make_pair(std::int64_t(0), received)));
    const auto& state = local_.hierarchy().state(l);
    const auto below = copyPlanes<false>(l, state, r, s.lo, s.ownLo, v.recv, 0);
    copyPlanes<false>(l, state, r, s.ownHi, s.hi, v.recv, below);
    local_.hierarchy().fence();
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
  int inFlight_ = -1;  ///< the level whose refresh beginRefresh started (-1: none)
};

}  // namespace wingbeat::parallel
