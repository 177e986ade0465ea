#include "src/bench/StreamTriad.hpp"
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <chrono>

namespace wingbeat::bench {

StreamResult streamTriad(std::size_t bytesPerArray, int repetitions) {
  using Exec = Kokkos::DefaultExecutionSpace;
  const std::size_t n = bytesPerArray / sizeof(double);
  Kokkos::View<double*> a("wingbeat::stream_a", n), b("wingbeat::stream_b", n), c("wingbeat::stream_c", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(c, 2.0);
  const double s = 3.0;
  double best = 1e30;
  for (int r = 0; r < repetitions + 1; ++r) {
    Kokkos::fence();
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for("wingbeat::StreamTriad", Kokkos::RangePolicy<Exec>(0, n),
                         KOKKOS_LAMBDA(std::size_t i) { a(i) = b(i) + s * c(i); });
    Kokkos::fence();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r > 0) best = std::min(best, t);  // first run warms up (page faults)
  }
  return {3.0 * double(n) * sizeof(double) / best / 1e9, bytesPerArray, repetitions};
}

}  // namespace wingbeat::bench
