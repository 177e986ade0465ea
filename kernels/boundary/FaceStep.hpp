// Implements: the box-face part of one A-B pull step (the rules of kernels/boundary/FaceBoundary.hpp)
// split so that the bulk kernel's SIMD rows do most of it:
//  - rows (fixed y, z) lying on a non-periodic y or z face: every cell of such a row is a
//    face cell; they are pulled and collided W cells at a time (host packs, WallRowStreamCollide),
//    each population by the face rule of its source (bounce-back from the cell's own opposite
//    population, inlet equilibrium, or zero-gradient copy) or from the neighbour row; the two
//    row-end cells, whose sources may also leave through an x face or wrap, take the scalar
//    rule for the populations coming from x (run());
//  - the other rows (bulk()): the bulk kernel where both x faces are periodic, else the same
//    row kernel (its y/z sources are all plain neighbours, its row ends take the x face rule).
// Per cell the same arithmetic as the bulk kernel and WallStreamCollide, so the same values. Faces with a velocity
// profile, and device back-ends, keep the scalar kernel over every face cell.
// The split form can also step a range of z planes at a time (bulk / run with z0, z1; the row
// lists are z-major, so a plane range is a contiguous part of each): a decomposed block
// updates the planes next to its neighbours first, posts their exchange, then the rest
// (src/parallel/mpi/SlabBodyFlow.hpp).
// Units: lattice. Test: tests/kernels/test_FaceStep.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <string>
#include <algorithm>
#include <type_traits>
#include <utility>
#include <vector>
#include "kernels/stream/StreamCollide.hpp"
#include "kernels/boundary/FaceBoundary.hpp"
#include "kernels/lattice/DeviceIndexList.hpp"

namespace wingbeat::kernels {

#if defined(WINGBEAT_HAVE_HOST_PACKS)
template <class T, class Op>
struct WallRowStreamCollide {
  using P = typename Pack<T>::type;
  static constexpr int W = Pack<T>::width;
  WallStreamCollide<T, Op, Kokkos::HostSpace> cell;  ///< the scalar rule (faces, params, sponge)
  const T* src;
  T* dst;
  std::size_t stride;
  Kokkos::View<const int*, Kokkos::HostSpace> rows;  ///< row = y + ny z

  /// Where each direction of row (y, z) pulls from: a base pointer (x = 0 of the source row),
  /// plus a constant `add` (moving wall: 6 w c.u_w; velocity inlet: the whole equilibrium,
  /// `constant`, no pointer) when its source lies beyond a y or z wall face.
  void rowSources(int y, int z, const T* base[27], T add[27], bool constant[27]) const {
    const Box& b = cell.box;
    const std::size_t off = std::size_t(b.nx) * (y + std::size_t(b.ny) * z);
    for (int n = 0; n < 27; ++n) {
      const int cx = D3Q27::cx(n), cy = D3Q27::cy(n), cz = D3Q27::cz(n);
      const int ys = y - cy, zs = z - cz;
      int face = -1;
      if (ys < 0 && cell.wall[2]) face = 2;
      else if (ys >= b.ny && cell.wall[3]) face = 3;
      else if (zs < 0 && cell.wall[4]) face = 4;
      else if (zs >= b.nz && cell.wall[5]) face = 5;
      add[n] = T(0);
      constant[n] = false;
      if (face < 0) {
        base[n] = src + n * stride + std::size_t(b.nx) * (wrapIndex(ys, b.ny) + std::size_t(b.ny) * wrapIndex(zs, b.nz)) - cx;
        continue;
      }
      const T* u = cell.uw[face];
      const T cu = T(cx) * u[0] + T(cy) * u[1] + T(cz) * u[2];
      if (cell.wall[face] == int(FaceKind::Wall)) {
        base[n] = src + D3Q27::opposite(n) * stride + off;
        add[n] = T(6.0 * D3Q27::w(n)) * cu;
      } else if (cell.wall[face] == int(FaceKind::VelocityInlet)) {
        const T usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        add[n] = T(D3Q27::w(n)) * (T(3) * cu + T(4.5) * cu * cu - T(1.5) * usq);
        constant[n] = true;
        base[n] = nullptr;
      } else {
        base[n] = src + n * stride + off;
      }
    }
  }

  void operator()(int i) const {
    const Box& b = cell.box;
    const int row = rows(i), y = row % b.ny, z = row / b.ny, nx = b.nx;
    const std::size_t off = std::size_t(nx) * row;
    const T* base[27];
    T add[27];
    bool constant[27];
    rowSources(y, z, base, add, constant);
    T* rowDst = dst + off;
    if (nx < W + 1) {
      for (int x = 0; x < nx; ++x) cell.cellAt(x, y, z);
      return;
    }
    for (int x0 = 0;; x0 += W) {
      if (x0 + W > nx) x0 = nx - W;
      P f[27];
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) {
        if (constant[n]) {
          f[n] = P{} + add[n];
        } else {
          f[n] = packLoad<T>(base[n] + x0);
          if (add[n] != T(0)) f[n] += add[n];
        }
      }
      // the row ends: populations whose source leaves through an x face or wraps along x
      if (x0 == 0)
        for (int n = 0; n < 27; ++n)
          if (D3Q27::cx(n) == 1) f[n][0] = cell.population(n, 0, y, z);
      if (x0 + W == nx)
        for (int n = 0; n < 27; ++n)
          if (D3Q27::cx(n) == -1) f[n][W - 1] = cell.population(n, nx - 1, y, z);
      Op::template collide<T, P>(f, cell.params);
      spongeRelaxPack(cell.sponge, f, x0, y, z);
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) packStore<T>(rowDst + n * stride + x0, f[n]);
      if (x0 + W >= nx) break;
    }
  }
};
#endif

/// The bulk and face parts of a block's step (header): face rows and the other rows (split),
/// or the bulk kernel and the scalar rule over every face cell.
template <class T, class ExecSpace>
class FaceStep {
 public:
  using mem_space = typename ExecSpace::memory_space;
  using IndexView = Kokkos::View<int*, mem_space>;

  FaceStep() = default;
  FaceStep(const Box& b, const FaceSet& faces, const FaceProfiles<T, mem_space>& profiles)
      : box_(b), faces_(faces), profiles_(profiles) {
    const auto all = wallCells(b, faces);
    bool anyProfile = false;
    for (int f = 0; f < 6; ++f) anyProfile = anyProfile || profiles.has(f);
    split_ = std::is_same_v<mem_space, Kokkos::HostSpace> && !anyProfile && !all.empty();
#if !defined(WINGBEAT_HAVE_HOST_PACKS)
    split_ = false;
#endif
    count_ = std::int64_t(all.size());
    if (!split_) {
      cells_ = toDevice<mem_space>("wingbeat::wallCells", all);
      return;
    }
    bool w[6];
    for (int k = 0; k < 6; ++k) w[k] = faces.kind[k] != FaceKind::Periodic;
    xFaces_ = w[0] || w[1];
    std::vector<int> faceRows, interior;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y) {
        const bool onFace = (w[2] && y == 0) || (w[3] && y == b.ny - 1) || (w[4] && z == 0) || (w[5] && z == b.nz - 1);
        (onFace ? faceRows : interior).push_back(y + b.ny * z);
      }
    rows_ = toDevice<mem_space>("wingbeat::wallRows", faceRows);
    interior_ = toDevice<mem_space>("wingbeat::interiorRows", interior);
    rowsAt_ = firstRowOfPlanes(faceRows, b);
    interiorAt_ = firstRowOfPlanes(interior, b);
  }

  /// True when bulk / run can step a range of planes (the split form).
  bool stepsPlanes() const { return split_; }
  /// The rows off the y/z faces of planes z0 <= z < z1 (stepsPlanes() only).
  template <class Op>
  void bulk(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
            const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge, int z0, int z1) const {
    const auto rows = planeRows(interior_, interiorAt_, z0, z1);
    if (rows.extent(0) == 0) return;
    if (!xFaces_) streamCollide<T, Op>(space, src, dst, p, sponge, rows);
    else launchRows<Op>(space, src, dst, p, sponge, rows);
  }
  /// The face rows of planes z0 <= z < z1 (after bulk of the same planes; stepsPlanes() only).
  template <class Op>
  void run(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
           const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge, int z0, int z1) const {
    launchRows<Op>(space, src, dst, p, sponge, planeRows(rows_, rowsAt_, z0, z1));
  }

  /// The interior and the face rows (y + ny z, in order) on the host (stepsPlanes() only): a
  /// block cut along y or z steps the subsets it owns (kernels/refinement/GridHierarchy.hpp).
  struct Rows {
    IndexView interior, face;
  };
  std::pair<std::vector<int>, std::vector<int>> hostRows() const {
    const auto copy = [](const IndexView& rows) {
      const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace{}, rows);
      return std::vector<int>(h.data(), h.data() + h.extent(0));
    };
    return {copy(interior_), copy(rows_)};
  }
  /// The interior rows of `rows` (subsets of hostRows).
  template <class Op>
  void bulk(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
            const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge, const Rows& rows) const {
    bulkRows<Op>(space, src, dst, p, sponge, rows.interior);
  }
  /// The face rows of `rows` (after bulk of the same rows).
  template <class Op>
  void run(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
           const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge, const Rows& rows) const {
    launchRows<Op>(space, src, dst, p, sponge, rows.face);
  }

  std::int64_t cellCount() const { return count_; }
  bool empty() const { return count_ == 0; }
  /// The rows off the y/z faces of the step src -> dst (every row when not split).
  template <class Op>
  void bulk(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
            const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge) const {
    if (!split_) {
      streamCollide<T, Op>(space, src, dst, p, sponge);
      return;
    }
    if (interior_.extent(0) == 0) return;
    if (!xFaces_) {
      streamCollide<T, Op>(space, src, dst, p, sponge, interior_);
      return;
    }
    launchRows<Op>(space, src, dst, p, sponge, interior_);
  }

  /// The face part of the step src -> dst (after bulk()).
  template <class Op>
  void run(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
           const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge) const {
    if (count_ == 0) return;
    if (split_) {
      launchRows<Op>(space, src, dst, p, sponge, rows_);
      return;
    }
    WallStreamCollide<T, Op, mem_space> k = scalarRule<Op>(src, dst, p, sponge);
    Kokkos::parallel_for(std::string("wingbeat::WallStreamCollide<") + Op::name + ">",
                         Kokkos::RangePolicy<ExecSpace>(space, 0, cells_.extent(0)), k);
  }

 private:
  template <class Op>
  WallStreamCollide<T, Op, mem_space> scalarRule(const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
                                                 const CollisionParams<T>& p,
                                                 const SpongeProfile<T, mem_space>& sponge) const {
    WallStreamCollide<T, Op, mem_space> k{src.f, dst.f, cells_, box_, {}, {}, p};
    for (int face = 0; face < 6; ++face) {
      k.wall[face] = int(faces_.kind[face]);
      for (int d = 0; d < 3; ++d) k.uw[face][d] = T(faces_.velocity[face][d]);
    }
    k.profiles = profiles_;
    k.sponge = sponge;
    return k;
  }

  template <class Op>
  void bulkRows(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
                const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge, const IndexView& rows) const {
    if (rows.extent(0) == 0) return;
    if (!xFaces_) streamCollide<T, Op>(space, src, dst, p, sponge, rows);
    else launchRows<Op>(space, src, dst, p, sponge, rows);
  }

  template <class Op>
  void launchRows(const ExecSpace& space, const PdfField<T, mem_space>& src, PdfField<T, mem_space>& dst,
                  const CollisionParams<T>& p, const SpongeProfile<T, mem_space>& sponge,
                  const IndexView& rows) const {
#if defined(WINGBEAT_HAVE_HOST_PACKS)
    if constexpr (std::is_same_v<mem_space, Kokkos::HostSpace>) {
      if (rows.extent(0) == 0) return;
      WallRowStreamCollide<T, Op> r{scalarRule<Op>(src, dst, p, sponge), src.data(), dst.data(), src.stride, rows};
      Kokkos::parallel_for(std::string("wingbeat::WallRowStreamCollide<") + Op::name + ">",
                           Kokkos::RangePolicy<ExecSpace>(space, 0, rows.extent(0)), r);
    }
#endif
  }

  /// at[z]: index of the first row of plane >= z in a z-major row list (at[nz] = its size).
  static std::vector<int> firstRowOfPlanes(const std::vector<int>& rows, const Box& b) {
    std::vector<int> at(std::size_t(b.nz) + 1, int(rows.size()));
    for (int i = int(rows.size()) - 1; i >= 0; --i) at[std::size_t(rows[std::size_t(i)] / b.ny)] = i;
    for (int z = b.nz - 1; z >= 0; --z) at[std::size_t(z)] = std::min(at[std::size_t(z)], at[std::size_t(z) + 1]);
    return at;
  }
  static IndexView planeRows(const IndexView& rows, const std::vector<int>& at, int z0, int z1) {
    return Kokkos::subview(rows, std::make_pair(at[std::size_t(z0)], at[std::size_t(z1)]));
  }

  Box box_;
  FaceSet faces_;
  FaceProfiles<T, mem_space> profiles_;
  std::vector<int> rowsAt_, interiorAt_;  ///< firstRowOfPlanes of rows_ and interior_
  bool split_ = false;
  bool xFaces_ = false;  ///< an x face is not periodic: the row ends take the face rule
  std::int64_t count_ = 0;
  IndexView cells_, rows_, interior_;
};

}  // namespace wingbeat::kernels
