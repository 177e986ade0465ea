// Implements: host SIMD packs (GCC/Clang vector extensions) so one collision template
// runs on W cells at once on CPUs; on device backends the same template is instantiated
// with the plain scalar (W = 1). Units: none. Test: tests/kernels/test_Collision.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cstring>
#include <type_traits>
#include <utility>

namespace wingbeat::kernels {

/// Pack<S>::type is a native vector of S as wide as the target's widest SIMD register
/// (AVX-512: 64 B, AVX2: 32 B, else 16 B); width = lanes.
template <class S> struct Pack;

#if defined(__AVX512F__)
inline constexpr int kSimdBytes = 64;
#elif defined(__AVX__)
inline constexpr int kSimdBytes = 32;
#else
inline constexpr int kSimdBytes = 16;
#endif

#if defined(__GNUC__) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
#define WINGBEAT_HAVE_HOST_PACKS 1
template <> struct Pack<float> {
  typedef float type __attribute__((vector_size(kSimdBytes)));
  static constexpr int width = kSimdBytes / 4;
};
template <> struct Pack<double> {
  typedef double type __attribute__((vector_size(kSimdBytes)));
  static constexpr int width = kSimdBytes / 8;
};

/// Unaligned load/store of one pack (compiles to a single vector move).
template <class S>
inline typename Pack<S>::type packLoad(const S* p) {
  typename Pack<S>::type v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
template <class S>
inline void packStore(S* p, const typename Pack<S>::type& v) {
  std::memcpy(p, &v, sizeof(v));
}
#endif

/// W values of S with element-wise arithmetic: the portable form of Lanes (device compilers).
template <class S, int W>
struct LaneArray {
  S v[W];
  KOKKOS_INLINE_FUNCTION S& operator[](int l) { return v[l]; }
  KOKKOS_INLINE_FUNCTION const S& operator[](int l) const { return v[l]; }
  KOKKOS_INLINE_FUNCTION LaneArray& operator+=(const LaneArray& o) {
    for (int l = 0; l < W; ++l) v[l] += o.v[l];
    return *this;
  }
  KOKKOS_INLINE_FUNCTION friend LaneArray operator+(LaneArray a, const LaneArray& b) { return a += b; }
  KOKKOS_INLINE_FUNCTION friend LaneArray operator-(LaneArray a, const LaneArray& b) {
    for (int l = 0; l < W; ++l) a.v[l] -= b.v[l];
    return a;
  }
  KOKKOS_INLINE_FUNCTION friend LaneArray operator*(LaneArray a, const LaneArray& b) {
    for (int l = 0; l < W; ++l) a.v[l] *= b.v[l];
    return a;
  }
  KOKKOS_INLINE_FUNCTION friend LaneArray operator*(S s, LaneArray a) {
    for (int l = 0; l < W; ++l) a.v[l] *= s;
    return a;
  }
};

/// Lanes<S, W>::type holds W values of S: a native W-wide vector on CPUs (W > 1), S for
/// W = 1, LaneArray elsewhere. For kernels whose lanes are neighbouring cells (x-runs).
template <class S, int W, bool Vector = (W > 1)>
struct Lanes {
  using type = S;
};
template <class S, int W>
struct Lanes<S, W, true> {
#if defined(WINGBEAT_HAVE_HOST_PACKS)
  typedef S type __attribute__((vector_size(W * sizeof(S))));
#else
  using type = LaneArray<S, W>;
#endif
};

/// Lane l of a Lanes value (W = 1: the value itself).
template <class V>
KOKKOS_INLINE_FUNCTION auto getLane(const V& v, int l) {
  if constexpr (std::is_arithmetic_v<V>)
    return v;
  else
    return v[l];
}
template <class V, class S>
KOKKOS_INLINE_FUNCTION void setLane(V& v, int l, S x) {
  if constexpr (std::is_arithmetic_v<V>)
    v = x;
  else
    v[l] = x;
}

/// W consecutive values from p as one Lanes value (a single vector move on CPUs).
template <class S, int W>
KOKKOS_INLINE_FUNCTION typename Lanes<S, W>::type lanesLoad(const S* p) {
  typename Lanes<S, W>::type v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}
template <class S, int W>
KOKKOS_INLINE_FUNCTION void lanesStore(S* p, const typename Lanes<S, W>::type& v) {
  std::memcpy(p, &v, sizeof(v));
}


/// p[2 l] = a[l], p[2 l + 1] = b[l] for the W lanes: 2 W consecutive values (an interleave
/// and two vector stores on CPUs).
template <class S, int W>
KOKKOS_INLINE_FUNCTION void interleaveStore(S* p, const typename Lanes<S, W>::type& a, const typename Lanes<S, W>::type& b) {
#if defined(WINGBEAT_HAVE_HOST_PACKS)
  if constexpr (W > 1) {
    using V = typename Lanes<S, W>::type;
    [&]<int... I>(std::integer_sequence<int, I...>) {
      lanesStore<S, W>(p, V(__builtin_shufflevector(a, b, (I / 2 + (I % 2) * W)...)));
      lanesStore<S, W>(p + W, V(__builtin_shufflevector(a, b, (W / 2 + I / 2 + (I % 2) * W)...)));
    }(std::make_integer_sequence<int, W>{});
    return;
  }
#endif
  for (int l = 0; l < W; ++l) {
    p[2 * l] = getLane(a, l);
    p[2 * l + 1] = getLane(b, l);
  }
}

/// out[l] = p[2 l] + p[2 l + 1] for the W lanes: the sum of each pair of 2 W consecutive values
/// (two vector loads and an even/odd de-interleave on CPUs).
template <class S, int W>
KOKKOS_INLINE_FUNCTION typename Lanes<S, W>::type pairSums(const S* p) {
#if defined(WINGBEAT_HAVE_HOST_PACKS)
  if constexpr (W > 1) {
    using V = typename Lanes<S, W>::type;
    const V a = lanesLoad<S, W>(p), b = lanesLoad<S, W>(p + W);
    return [&]<int... I>(std::integer_sequence<int, I...>) {
      return V(__builtin_shufflevector(a, b, (2 * I)...)) + V(__builtin_shufflevector(a, b, (2 * I + 1)...));
    }(std::make_integer_sequence<int, W>{});
  }
#endif
  if constexpr (W == 1) {
    return p[0] + p[1];
  } else {
    typename Lanes<S, W>::type v;
    for (int l = 0; l < W; ++l) v[l] = p[2 * l] + p[2 * l + 1];
    return v;
  }
}

}  // namespace wingbeat::kernels
