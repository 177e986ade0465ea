// Implements: the fused pull-stream + collide step of the A-B (two-copy) scheme,
//   f~_i(x, t+1) = C[ f~_j(x - c_j, t) ]_i,
// with periodic wrap on all faces; cells next to walls or bodies are recomputed afterwards
// by the boundary kernels from the same source copy (see docs/DESIGN.md).
// Two launch shapes share one collision template:
//  - host spaces: one work item per x-row, rows processed in SIMD packs (Pack<T>), the
//    row ends scalar with wrap;
//  - other spaces (CUDA, HIP, ...): one work item per cell over an MDRange.
// An absorbing layer (kernels/boundary/Sponge.hpp, SpongeProfile) is applied after the
// collision of the cells it covers. Bytes moved per cell update: 27 sizeof(T) read + 27
// sizeof(T) written.
// Units: lattice. Test: tests/kernels/test_StreamCollide.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <string>
#include <type_traits>
#include "kernels/lattice/D3Q27.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/lattice/SimdPack.hpp"
#include "kernels/lattice/Unroll.hpp"
#include "kernels/collision/CollisionOperator.hpp"
#include "kernels/boundary/Sponge.hpp"

namespace wingbeat::kernels {

KOKKOS_INLINE_FUNCTION int wrapIndex(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

/// Per-cell functor (any backend).
template <class T, class Op, class MemSpace>
struct StreamCollideCell {
  using view_type = typename PdfField<T, MemSpace>::view_type;
  view_type src, dst;
  Box box;
  CollisionParams<T> params;
  SpongeProfile<T, MemSpace> sponge = {};

  KOKKOS_INLINE_FUNCTION void operator()(int x, int y, int z) const {
    T f[27];
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) {
      const int xs = wrapIndex(x - D3Q27::cx(n), box.nx);
      const int ys = wrapIndex(y - D3Q27::cy(n), box.ny);
      const int zs = wrapIndex(z - D3Q27::cz(n), box.nz);
      f[n] = src(box.index(xs, ys, zs), n);
    }
    Op::template collide<T, T>(f, params);
    if (sponge.on) {
      const T s = sponge.sigma(x, y, z);
      if (s != T(0)) sponge.relax(f, s);
    }
    const int c = box.index(x, y, z);
    WINGBEAT_UNROLL
    for (int n = 0; n < 27; ++n) dst(c, n) = f[n];
  }
};

#if defined(WINGBEAT_HAVE_HOST_PACKS)
/// The absorbing layer on the W cells x0.. of row (y, z) (packs f), lanes with sigma 0 unchanged.
template <class T, class P>
inline void spongeRelaxPack(const SpongeProfile<T, Kokkos::HostSpace>& sp, P* f, int x0, int y, int z) {
  if (!sp.on) return;
  constexpr int W = Pack<T>::width;
  const T* sx = sp.axis[0].data();
  const T syz = sp.axis[1](y) > sp.axis[2](z) ? sp.axis[1](y) : sp.axis[2](z);
  P s;
  bool any = false;
  for (int l = 0; l < W; ++l) {
    s[l] = sx[x0 + l] > syz ? sx[x0 + l] : syz;
    any = any || s[l] != T(0);
  }
  if (any) sp.relax(f, s);
}

/// Per-row functor for host execution spaces: SIMD packs along x.
template <class T, class Op>
struct StreamCollideRow {
  using P = typename Pack<T>::type;
  static constexpr int W = Pack<T>::width;
  const T* src;
  T* dst;
  std::size_t stride;  // distance between direction planes (elements)
  Box box;
  CollisionParams<T> params;
  SpongeProfile<T, Kokkos::HostSpace> sponge = {};
  const int* rows = nullptr;  ///< rows (y + ny z) to update, one per work item; null: work item = row

  void operator()(int item) const {
    const int row = rows ? rows[item] : item;
    const int y = row % box.ny, z = row / box.ny;
    const int nx = box.nx;
    const T* rowSrc[27];  // rowSrc[n][x] = f_n(x - cx, y - cy, z - cz) for interior x
    for (int n = 0; n < 27; ++n) {
      const int ys = wrapIndex(y - D3Q27::cy(n), box.ny);
      const int zs = wrapIndex(z - D3Q27::cz(n), box.nz);
      rowSrc[n] = src + n * stride + std::size_t(nx) * (ys + std::size_t(box.ny) * zs) - D3Q27::cx(n);
    }
    T* rowDst = dst + std::size_t(nx) * (y + std::size_t(box.ny) * z);
    auto scalarCell = [&](int x) {
      T f[27];
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) {
        const int xs = wrapIndex(x - D3Q27::cx(n), nx);
        f[n] = rowSrc[n][xs + D3Q27::cx(n)];
      }
      Op::template collide<T, T>(f, params);
      if (sponge.on) {
        const T s = sponge.sigma(x, y, z);
        if (s != T(0)) sponge.relax(f, s);
      }
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) rowDst[n * stride + x] = f[n];
    };
    if (nx < W + 1) {
      for (int x = 0; x < nx; ++x) scalarCell(x);
      return;
    }
    // chunks of W cells at x0 = 0, W, 2W, ... and a last one ending at nx (overlapping the
    // previous chunk is harmless: dst is written with identical values). Lanes whose source
    // wraps around the row (x = 0 with cx = +1, x = nx-1 with cx = -1) are patched; the
    // unpatched load may touch one element outside the row, inside the field's guard.
    for (int x0 = 0;; x0 += W) {
      if (x0 + W > nx) x0 = nx - W;
      P f[27];
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) {
        f[n] = packLoad<T>(rowSrc[n] + x0);
        if (D3Q27::cx(n) == 1 && x0 == 0) f[n][0] = rowSrc[n][nx];
        if (D3Q27::cx(n) == -1 && x0 + W == nx) f[n][W - 1] = rowSrc[n][-1];
      }
      Op::template collide<T, P>(f, params);
      spongeRelaxPack(sponge, f, x0, y, z);
      WINGBEAT_UNROLL
      for (int n = 0; n < 27; ++n) packStore<T>(rowDst + n * stride + x0, f[n]);
      if (x0 + W >= nx) break;
    }
  }
};
#endif

/// One bulk step src -> dst over the whole block (host rows: only `rows` when given, the
/// others being computed by the caller). Does not fence.
template <class T, class Op, class ExecSpace = Kokkos::DefaultExecutionSpace>
  requires CollisionOperator<Op>
void streamCollide(const ExecSpace& space, const PdfField<T, typename ExecSpace::memory_space>& src,
                   PdfField<T, typename ExecSpace::memory_space>& dst, const CollisionParams<T>& params,
                   const SpongeProfile<T, typename ExecSpace::memory_space>& sponge = {},
                   const Kokkos::View<const int*, typename ExecSpace::memory_space>& rows = {}) {
  const Box b = src.box;
  const std::string label = std::string("wingbeat::StreamCollide<") + Op::name + ">";
#if defined(WINGBEAT_HAVE_HOST_PACKS)
  if constexpr (std::is_same_v<typename ExecSpace::memory_space, Kokkos::HostSpace>) {
    StreamCollideRow<T, Op> row{src.data(), dst.data(), src.stride, b, params, sponge,
                                rows.extent(0) > 0 ? rows.data() : nullptr};
    const int n = rows.extent(0) > 0 ? int(rows.extent(0)) : b.ny * b.nz;
    Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(space, 0, n), row);
    return;
  }
#endif
  StreamCollideCell<T, Op, typename ExecSpace::memory_space> cell{src.f, dst.f, b, params, sponge};
  Kokkos::parallel_for(label,
                       Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                           space, {0, 0, 0}, {b.nx, b.ny, b.nz}),
                       cell);
}

}  // namespace wingbeat::kernels
