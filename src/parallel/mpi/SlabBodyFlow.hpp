// Implements: the uniform-grid flow with moving bodies (src/flow/UniformBodyFlow.hpp) decomposed
// into z slabs over the ranks of an MPI communicator (src/parallel/SlabSplit.hpp), each rank one
// Kokkos process advancing its own planes. A rank stores its planes plus a ghost plane on each
// side that has a neighbour rank (none on a real box face). One finest step:
//   1. prepare(): the ghost planes receive the neighbours' boundary planes: the 9 populations
//      that the pull step takes across the face on the whole plane, and the other 18 near the
//      bodies (the bodies' bands at t_n in the whole block, + 2 cells in x and y), where the
//      refill and the interpolated bounce-back read whole neighbour cells; the bodies
//      move: masks and plate sides on every local plane, refill and links on the owned planes
//      only (MovingBodies::setOwnedPlanes); the link and refill sums go through one
//      MPI_Allreduce, so every rank holds the whole body's loads and integrates the same pitch
//      ODE from them (the reduction gives every rank the same bits; src/run/FlappingRun.cpp
//      checks theta across ranks at the end). Between the refill and the bounce-back values
//      the ghosts receive the refilled cells, all 27 populations near the bodies (the refill
//      changes nothing else; MovingBodies::setAfterRefill): the bounce-back of a link next to
//      the cut reads cells that the neighbour has just refilled;
//   2. advance(): bounce-back values into the source copy, the pull stream-collide of the local
//      block, swap. With the host row kernels (UniformLattice::stepsPlanes) the two planes next
//      to the neighbours go first; their 9 crossing populations are then posted (non-blocking)
//      and travel while the other own planes are updated; prepare() of the next step waits for
//      them and exchanges only the other 18 near the bodies. The ghost planes themselves are
//      not updated (the exchange overwrites them before anything reads them). Without the row
//      kernels the whole block is updated (ghosts from a wrap) and prepare() exchanges both parts
//      at once.
// The box faces and the absorbing layer are the single-process ones: a ghost side of the local
// block is a periodic face there, and the layer's per-axis profile is the global one cut to
// the local planes. One rank: no ghosts, the same operations as UniformBodyFlow, so the same
// bits. With several ranks the load sums are added in another order: loads and theta agree
// with one rank to round-off. Halo values per neighbour and step: 9 nx ny + 45 per cell of the
// bodies' rectangle (whole planes, 27 nx ny, once more before a divergence scan). Units: SI at the
// interface, lattice inside. A flow snapshot is written in pieces, one per rank: the slabs are cut
// on multiples of the snapshot's stride (`granule`), so each output cell lies on one rank, which
// computes it from its own planes after a whole-plane exchange (src/parallel/SlabPiece.hpp).
// Test: tests/parallel (ctest label mpi).
#pragma once
#include <mpi.h>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>
#include "kernels/lattice/PhaseTimer.hpp"
#include "kernels/parallel/HaloPack.hpp"
#include "src/flow/FlowFields.hpp"
#include "src/flow/UniformBodyFlow.hpp"
#include "src/parallel/SlabPiece.hpp"
#include "src/parallel/SlabSplit.hpp"
#include "src/parallel/SpongeSlab.hpp"
#include "src/parallel/mpi/HaloExchange.hpp"

namespace wingbeat::parallel {

/// Where one rank's slab sits in the global block: its planes, its ghosts and neighbours.
struct SlabPlacement {
  Slab slab;
  int ghostBelow = 0, ghostAbove = 0;  ///< 1 where a neighbour rank holds the next plane
  int lower = MPI_PROC_NULL, upper = MPI_PROC_NULL;
  int ranks = 1, rank = 0;
  /// Local plane of global plane 0 is -offset: local z = global z - offset.
  int offset() const { return slab.first - ghostBelow; }
  int localPlanes() const { return slab.planes + ghostBelow + ghostAbove; }

  /// Cuts on multiples of `granule` planes. Throws std::invalid_argument (from
  /// costBalancedSlabs) when the ranks outnumber the planes or their groups.
  static SlabPlacement of(MPI_Comm comm, const kernels::Box& global, bool periodicZ, int granule) {
    SlabPlacement s;
    MPI_Comm_size(comm, &s.ranks);
    MPI_Comm_rank(comm, &s.rank);
    s.slab = costBalancedSlabs(uniformPlaneCost(global.nz, global.nx, global.ny), s.ranks, granule)
                 .at(std::size_t(s.rank));
    if (s.ranks == 1) return s;
    const bool below = s.rank > 0 || periodicZ, above = s.rank < s.ranks - 1 || periodicZ;
    s.ghostBelow = below ? 1 : 0;
    s.ghostAbove = above ? 1 : 0;
    if (below) s.lower = (s.rank + s.ranks - 1) % s.ranks;
    if (above) s.upper = (s.rank + 1) % s.ranks;
    return s;
  }
};

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class SlabBodyFlow {
 public:
  using Mem = typename ExecSpace::memory_space;
  using Local = UniformBodyFlow<T, ExecSpace>;
  using Lattice = typename Local::Lattice;
  using Buffer = Kokkos::View<T*, Mem>;

  SlabBodyFlow(MPI_Comm comm, const geometry::LatticeFrame& global, const kernels::FaceSet& faces,
               kernels::CollisionKind collision, double tau, double rho0_kgm3, std::vector<BodySpec> bodies,
               const PlateTreatment& plates = {}, int granule = 1)
      : comm_(comm), global_(global), globalFaces_(faces),
        place_(SlabPlacement::of(comm, global.box, faces.kind[4] == kernels::FaceKind::Periodic, granule)),
        local_(localFrame(global, place_), localFaces(faces, place_), collision, tau, rho0_kgm3, std::move(bodies),
               plates),
        exchange_(comm, place_.lower, place_.upper) {
    auto& bodiesOfBlock = local_.bodies();
    bodiesOfBlock.setOwnedPlanes(place_.ghostBelow, place_.ghostBelow + place_.slab.planes);
    if (place_.ranks > 1) {
      bodiesOfBlock.setAfterRefill([this](auto&) { exchangeGhosts(Stage::AfterRefill); });
      bodiesOfBlock.setLoadReduction([c = comm_](double* v, int n) {
        if (MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_SUM, c) != MPI_SUCCESS)
          throw std::runtime_error("MPI_Allreduce of the body loads failed");
      });
    }
    const auto& box = local_.frame().box;
    const auto n = std::size_t(2) * 27 * box.nx * box.ny;  // both faces, whole cells at most
    send_ = Buffer("wingbeat::slabSend", n);
    recv_ = Buffer("wingbeat::slabRecv", n);
    sendHost_ = Kokkos::create_mirror_view(send_);
    recvHost_ = Kokkos::create_mirror_view(recv_);
    parts_ = boundaryPlanesFirst(boundaryParts_);
  }

  const SlabPlacement& placement() const { return place_; }
  Lattice& lattice() { return local_.lattice(); }
  const geometry::LatticeFrame& frame() const { return local_.frame(); }
  double time_s() const { return local_.time_s(); }
  const std::vector<BodyLoadsSI>& loads() const { return local_.loads(); }
  /// Bytes this rank sent in its last step's exchanges (it received as many).
  std::int64_t haloBytesSentLastStep() const { return haloValues_ * std::int64_t(sizeof(T)); }
  /// Bytes this rank sent in every exchange so far: the steps' and the ghost refreshes before
  /// the divergence scans and the snapshots.
  std::int64_t haloBytesSent() const { return haloValuesTotal_ * std::int64_t(sizeof(T)); }

  /// The global absorbing layer, cut to this rank's planes.
  void setSponge(const kernels::SpongeSpec& spec) {
    local_.setSpongeProfile(spongeOfPlanes<T, Mem>(global_.box, globalFaces_, spec, place_.offset(), place_.localPlanes()));
  }

  void initialiseUniform(const Eigen::Vector3d& u_mps) { local_.initialiseUniform(u_mps); }

  ~SlabBodyFlow() {
    try {
      completePending();
    } catch (...) {  // a failed wait at the end of a run: nothing left to receive into
    }
  }
  SlabBodyFlow(const SlabBodyFlow&) = delete;
  SlabBodyFlow& operator=(const SlabBodyFlow&) = delete;

  /// Bodies at t_n, loads at t_n summed over the ranks (see the header). Call advance() next.
  void prepare() {
    haloValues_ = pending_ ? crossingValues_ : 0;
    near_ = nearBodies();
    if (pending_) {
      completePending();
      exchangeGhosts(Stage::NearRest);
    } else {
      exchangeGhosts(Stage::BeforeBodies);
    }
    local_.prepare();
  }
  /// The step t_n -> t_n+1; the crossing part of the next exchange is posted on the way (header).
  void advance() {
    if (place_.ranks == 1 || !local_.lattice().stepsPlanes()) return local_.advance();
    local_.advancePlanes(parts_, [this](std::size_t k, auto& next) {
      if (k + 1 == boundaryParts_) postCrossing(next);
    });
  }
  /// The ghost planes again (collective): before a scan of the whole local block.
  void refreshGhosts() {
    completePending();
    exchangeGhosts(Stage::Whole);
  }
  /// This rank's piece of a flow snapshot of the whole grid (src/parallel/SlabPiece.hpp), or
  /// nothing when the sampling of the whole grid is empty (the same on every rank). Collective:
  /// the ghost planes are refreshed first.
  std::optional<output::ImageLevel> snapshotPiece(const UnitConverter& units, const output::SamplingOptions& sampling) {
    refreshGhosts();
    kernels::PhaseScope timed(kernels::Phase::Output);
    const auto plan = output::planSampling({levelGeometry(global_)}, sampling);
    if (plan.empty()) return std::nullopt;
    const auto& b = local_.frame().box;
    const auto piece = slabPiece(plan[0], place_.slab, place_.offset());
    return computeFlowFields<T>(local_.lattice().space(), local_.lattice().state(), {0, 0, 0}, {b.nx, b.ny, b.nz},
                                piece, units);
  }
  /// Saves or loads the state between steps: a posted exchange is completed first, and a
  /// loaded state exchanges both parts in its first prepare().
  template <class Ar>
  void checkpoint(Ar& ar) {
    completePending();
    local_.checkpoint(ar);
  }

 private:
  static geometry::LatticeFrame localFrame(const geometry::LatticeFrame& g, const SlabPlacement& s) {
    geometry::LatticeFrame f = g;
    f.box.nz = s.localPlanes();
    f.origin_m[2] = g.origin_m[2] + g.dx_m * s.offset();
    return f;
  }
  static kernels::FaceSet localFaces(const kernels::FaceSet& g, const SlabPlacement& s) {
    if (s.ranks > 1)
      for (const auto& p : g.profile)
        if (!p.empty()) throw std::invalid_argument("a face velocity profile cannot be split over ranks yet");
    kernels::FaceSet f = g;
    for (int side = 0; side < 2; ++side)
      if (side == 0 ? s.ghostBelow : s.ghostAbove) {
        f.kind[4 + side] = kernels::FaceKind::Periodic;
        for (double& v : f.velocity[4 + side]) v = 0;
      }
    return f;
  }

  /// What an exchange carries: before the bodies move, the 9 crossing populations of the whole
  /// plane and the other 18 near the bodies (or the two apart: Crossing, posted in advance(),
  /// and NearRest); after the refill, all 27 near the bodies; whole planes before a scan of the
  /// block.
  enum class Stage { BeforeBodies, Crossing, NearRest, AfterRefill, Whole };

  /// The bodies' bands at t_n in the whole block, widened by 2 cells in x and y (the refill and
  /// the bounce-back read one cell beyond the band); the same on every rank.
  geometry::Band nearBodies() { return local_.bodies().nearBandsAt(local_.time_s(), global_, 2); }
  /// The segments of one face buffer (at most two; no allocation in the step loop).
  struct FaceSegments {
    kernels::PlaneSegment seg[2];
    int count = 0;
    const kernels::PlaneSegment* begin() const { return seg; }
    const kernels::PlaneSegment* end() const { return seg + count; }
  };
  /// The segments of a face buffer for plane z whose leaving populations have c_z = sign.
  FaceSegments segments(Stage stage, int z, int sign) const {
    using kernels::ZCrossing;
    const auto& box = local_.frame().box;
    const kernels::PlaneSegment plane{z, 0, box.nx, 0, box.ny, ZCrossing::allDirections()};
    kernels::PlaneSegment near{z, near_.lo[0], near_.hi[0], near_.lo[1], near_.hi[1], ZCrossing::allDirections()};
    if (near_.empty()) near.x1 = near.x0;
    if (stage == Stage::Whole) return {{plane}, 1};
    if (stage == Stage::AfterRefill) return {{near}, 1};
    auto crossing = plane, rest = near;
    crossing.dirs = ZCrossing::of(sign);
    rest.dirs = ZCrossing::notCrossing(sign);
    if (stage == Stage::Crossing) return {{crossing}, 1};
    if (stage == Stage::NearRest) return {{rest}, 1};
    return {{crossing, rest}, 2};
  }
  /// Packs (or unpacks) the segments of plane z into buffer[offset, ...); returns the values.
  template <bool Pack>
  std::int64_t copyFace(const ExecSpace& space, const typename Lattice::field_type& state, Stage stage, int z,
                        int sign, const Buffer& buffer, std::int64_t offset) {
    std::int64_t n = 0;
    for (const auto& seg : segments(stage, z, sign)) {
      kernels::copySegment<Pack, T>(space, state, seg, buffer, offset + n);
      n += seg.length();
    }
    return n;
  }

  /// The own planes [g, g + planes) as plane ranges: the one next to each neighbour first (their
  /// count in `boundary`), then the others (g = ghostBelow).
  std::vector<std::pair<int, int>> boundaryPlanesFirst(std::size_t& boundary) const {
    const int lo = place_.ghostBelow, hi = lo + place_.slab.planes;
    std::vector<std::pair<int, int>> parts;
    if (place_.ghostBelow) parts.push_back({lo, lo + 1});
    if (place_.ghostAbove && (hi - 1 > lo || !place_.ghostBelow)) parts.push_back({hi - 1, hi});
    boundary = parts.size();
    const int m0 = place_.ghostBelow ? lo + 1 : lo, m1 = place_.ghostAbove ? hi - 1 : hi;
    if (m1 > m0) parts.push_back({m0, m1});
    return parts;
  }
  /// Values of one face buffer of `stage`.
  std::int64_t faceValues(Stage stage) const {
    std::int64_t face = 0;
    for (const auto& seg : segments(stage, 0, 1)) face += seg.length();
    return face;
  }
  /// Packs the own boundary planes of `state` and posts their exchange; returns the values sent.
  std::int64_t beginExchange(Stage stage, const typename Lattice::field_type& state) {
    kernels::PhaseScope timed(kernels::Phase::Halo);
    ExecSpace space;
    const int top = place_.localPlanes() - 1;
    const std::int64_t face = faceValues(stage);
    if (place_.ghostBelow) copyFace<true>(space, state, stage, 1, -1, send_, 0);
    if (place_.ghostAbove) copyFace<true>(space, state, stage, top - 1, +1, send_, face);
    space.fence();
    const auto used = std::make_pair(std::int64_t(0), 2 * face);
    Kokkos::deep_copy(Kokkos::subview(sendHost_, used), Kokkos::subview(send_, used));
    exchange_.begin(sendHost_.data(), sendHost_.data() + face, recvHost_.data(), recvHost_.data() + face, int(face),
                    mpiType<T>());
    const std::int64_t sent = face * (place_.ghostBelow + place_.ghostAbove);
    haloValues_ += sent;
    haloValuesTotal_ += sent;
    return sent;
  }
  /// Waits for the exchange of `stage` and unpacks it into the ghost planes of the current state.
  void finishExchange(Stage stage) {
    kernels::PhaseScope timed(kernels::Phase::Halo);
    ExecSpace space;
    const int top = place_.localPlanes() - 1;
    const std::int64_t face = faceValues(stage);
    exchange_.finish();
    const auto used = std::make_pair(std::int64_t(0), 2 * face);
    Kokkos::deep_copy(Kokkos::subview(recv_, used), Kokkos::subview(recvHost_, used));
    const auto& state = local_.lattice().state();
    if (place_.ghostBelow) copyFace<false>(space, state, stage, 0, +1, recv_, 0);
    if (place_.ghostAbove) copyFace<false>(space, state, stage, top, -1, recv_, face);
    space.fence();
  }
  /// Boundary planes to the neighbours, theirs into the ghosts (Stage says which populations).
  void exchangeGhosts(Stage stage) {
    if (place_.ranks == 1) return;
    beginExchange(stage, local_.lattice().state());
    finishExchange(stage);
  }
  /// The crossing part of the next step's exchange from `next` (the new state, still the
  /// stream target), posted from advance() once the boundary planes are updated (the near-body
  /// rectangle is not known before the next prepare()).
  void postCrossing(const typename Lattice::field_type& next) {
    crossingValues_ = beginExchange(Stage::Crossing, next);
    pending_ = true;
  }
  /// Waits for a posted crossing exchange and unpacks it (nothing when none is posted).
  void completePending() {
    if (!pending_) return;
    pending_ = false;
    finishExchange(Stage::Crossing);
  }

  MPI_Comm comm_;
  geometry::LatticeFrame global_;
  kernels::FaceSet globalFaces_;
  SlabPlacement place_;
  Local local_;
  HaloExchange exchange_;
  Buffer send_, recv_;
  typename Buffer::HostMirror sendHost_, recvHost_;
  geometry::Band near_;           ///< nearBodies() of the current step
  std::vector<std::pair<int, int>> parts_;  ///< boundaryPlanesFirst(), fixed by the placement
  std::size_t boundaryParts_ = 0;           ///< its parts next to a neighbour
  bool pending_ = false;          ///< a crossing exchange is posted (advance() to prepare())
  std::int64_t crossingValues_ = 0;  ///< values of the posted crossing exchange
  std::int64_t haloValues_ = 0;   ///< values sent in the current step
  std::int64_t haloValuesTotal_ = 0;  ///< values sent in every exchange so far
};

}  // namespace wingbeat::parallel
