// Implements: a fully periodic uniform D3Q27 lattice decomposed into z slabs over MPI ranks
// (src/parallel/SlabSplit.hpp), each rank one Kokkos process. A rank stores its planes plus one
// ghost plane below and above (local z = 0 and planes + 1) and advances them with the bulk
// pull stream-collide kernel of the single-process lattice (kernels/stream/StreamCollide.hpp,
// same collision, same per-cell arithmetic, so the populations are bit-identical to one
// process). One step:
//   1. pack the c_z = -1 populations of the first own plane and the c_z = +1 ones of the last
//      (kernels/parallel/HaloPack.hpp, one kernel), start the non-blocking exchange
//      (HaloExchange.hpp);
//   2. update the interior rows (own planes 2 .. planes - 1), which read no ghost, in a few
//      chunks with an MPI_Testall between them so the transfer progresses meanwhile;
//   3. wait, unpack into the ghost planes, update the two boundary planes; swap the copies.
// The row split needs the host row kernel; device spaces update every cell after the unpack
// (no overlap). Halo volume per rank and step: 2 x 9 nx ny values sent, as many received.
// Units: lattice; timings in seconds. Test: tests/parallel (ctest label mpi).
#pragma once
#include <mpi.h>
#include <Kokkos_Core.hpp>
#include <array>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>
#include "kernels/collision/Registry.hpp"
#include "kernels/parallel/HaloPack.hpp"
#include "kernels/stream/StreamCollide.hpp"
#include "src/parallel/SlabSplit.hpp"
#include "src/parallel/mpi/HaloExchange.hpp"
#include "src/parallel/mpi/SlabTimes.hpp"

namespace wingbeat::parallel {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class SlabLattice {
 public:
  using mem_space = typename ExecSpace::memory_space;
  using field_type = kernels::PdfField<T, mem_space>;
  using RowView = Kokkos::View<int*, mem_space>;
  using Buffer = Kokkos::View<T*, mem_space>;

  /// `slabs` from costBalancedSlabs over global.nz planes, one per rank of `comm`.
  SlabLattice(MPI_Comm comm, const kernels::Box& global, kernels::CollisionKind collision,
              const std::vector<Slab>& slabs)
      : global_(global), collision_(collision), rank_(rankOf(comm)), slab_(slabs.at(std::size_t(rank_))),
        local_{global.nx, global.ny, slab_.planes + 2}, a_("wingbeat::slabA", local_), b_("wingbeat::slabB", local_),
        exchange_(comm, (rank_ + int(slabs.size()) - 1) % int(slabs.size()), (rank_ + 1) % int(slabs.size())) {
    // the interior in chunks of planes, the exchange progressed between them
    const int inner = std::max(0, slab_.planes - 2), chunks = std::min(kInteriorChunks, std::max(1, inner));
    for (int k = 0; k < chunks; ++k) {
      const int z0 = 2 + inner * k / chunks, z1 = 1 + inner * (k + 1) / chunks;
      interiorRows_.push_back(rowsOfPlanes(z0, z1));
    }
    boundaryRows_ = rowsOfPlanes(1, 1);
    if (slab_.planes > 1) boundaryRows_ = concat(boundaryRows_, slab_.planes);
    send_ = Buffer("wingbeat::haloSend", kernels::haloFacesLength(local_));
    recv_ = Buffer("wingbeat::haloRecv", kernels::haloFacesLength(local_));
    sendHost_ = Kokkos::create_mirror_view(send_);
    recvHost_ = Kokkos::create_mirror_view(recv_);
  }

  const kernels::Box& globalBox() const { return global_; }
  const kernels::Box& localBox() const { return local_; }
  const Slab& slab() const { return slab_; }
  field_type& state() { return a_; }
  const field_type& state() const { return a_; }
  const SlabTimes& times() const { return times_; }
  void resetTimes() { times_ = {}; }
  /// Bytes this rank sends per step (it receives as many).
  std::int64_t haloBytesSentPerStep() const { return 2 * kernels::haloLength(local_) * std::int64_t(sizeof(T)); }

  /// One time step (fenced at the end).
  void step(const kernels::CollisionParams<T>& p) {
    auto t = clock::now();
    beginExchange();
    lap(t, times_.pack);
    if constexpr (kRowSplit)
      for (const auto& rows : interiorRows_) {
        update(p, rows);
        exchange_.progress();
      }
    lap(t, times_.interior);
    exchange_.finish();
    lap(t, times_.wait);
    unpackGhosts();
    lap(t, times_.unpack);
    if constexpr (kRowSplit) update(p, boundaryRows_);
    else updateAll(p);
    lap(t, times_.boundary);
    std::swap(a_, b_);
    ++times_.steps;
  }

 private:
  using clock = std::chrono::steady_clock;
  /// Interior updates between which MPI may progress the exchange: Open MPI moves a large
  /// (rendezvous) message only inside MPI calls.
  static constexpr int kInteriorChunks = 4;
#if defined(WINGBEAT_HAVE_HOST_PACKS)
  static constexpr bool kRowSplit = std::is_same_v<mem_space, Kokkos::HostSpace>;
#else
  static constexpr bool kRowSplit = false;
#endif

  static int rankOf(MPI_Comm comm) {
    int r = 0;
    MPI_Comm_rank(comm, &r);
    return r;
  }
  static void lap(clock::time_point& t, double& acc) {
    const auto now = clock::now();
    acc += std::chrono::duration<double>(now - t).count();
    t = now;
  }
  /// Rows y + ny z of local planes z0 .. z1 (empty when z1 < z0).
  RowView rowsOfPlanes(int z0, int z1) const {
    std::vector<int> rows;
    for (int z = z0; z <= z1; ++z)
      for (int y = 0; y < local_.ny; ++y) rows.push_back(y + local_.ny * z);
    return toView(rows);
  }
  RowView concat(const RowView& a, int z) const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, a);
    std::vector<int> rows(h.data(), h.data() + h.extent(0));
    for (int y = 0; y < local_.ny; ++y) rows.push_back(y + local_.ny * z);
    return toView(rows);
  }
  static RowView toView(const std::vector<int>& rows) {
    RowView v("wingbeat::slabRows", rows.size());
    auto h = Kokkos::create_mirror_view(v);
    for (std::size_t i = 0; i < rows.size(); ++i) h(i) = rows[i];
    Kokkos::deep_copy(v, h);
    return v;
  }

  /// Packs both faces and posts the exchange: send = [to lower | to upper], recv = [from
  /// lower | from upper].
  void beginExchange() {
    kernels::packHaloFaces<T>(space_, a_, 1, slab_.planes, send_);
    space_.fence();
    Kokkos::deep_copy(sendHost_, send_);
    const std::int64_t face = kernels::haloLength(local_);
    exchange_.begin(sendHost_.data(), sendHost_.data() + face, recvHost_.data(), recvHost_.data() + face, int(face),
                    mpiType<T>());
  }
  void unpackGhosts() {
    Kokkos::deep_copy(recv_, recvHost_);
    kernels::unpackHaloFaces<T>(space_, a_, 0, slab_.planes + 1, recv_);
  }
  /// The bulk kernel on the local rows `rows` (host row kernel only; none when empty).
  void update(const kernels::CollisionParams<T>& p, const RowView& rows) {
    if (rows.extent(0) == 0) return;
    kernels::withCollision(collision_, [&](auto op) {
      kernels::streamCollide<T, decltype(op)>(space_, a_, b_, p, {}, rows);
    });
    space_.fence();
  }
  /// The bulk kernel on every local cell (ghost planes too: their values are never read).
  void updateAll(const kernels::CollisionParams<T>& p) {
    kernels::withCollision(collision_, [&](auto op) { kernels::streamCollide<T, decltype(op)>(space_, a_, b_, p); });
    space_.fence();
  }

  kernels::Box global_;
  kernels::CollisionKind collision_;
  int rank_;
  Slab slab_;
  kernels::Box local_;
  ExecSpace space_{};
  field_type a_, b_;
  std::vector<RowView> interiorRows_;
  RowView boundaryRows_;
  Buffer send_, recv_;
  typename Buffer::HostMirror sendHost_, recvHost_;
  HaloExchange exchange_;
  SlabTimes times_;
};

}  // namespace wingbeat::parallel
