// Implements: the STREAM triad a = b + s c (McCalpin 1995) as a Kokkos kernel in the default
// execution space, to measure the sustainable memory bandwidth the roofline refers to.
// Bytes counted per element: 24 (STREAM convention; write-allocate traffic not counted).
#pragma once
#include <cstddef>

namespace wingbeat::bench {

struct StreamResult {
  double bandwidth_GBs = 0;  ///< best of the repetitions, 1e9 bytes/s
  std::size_t arrayBytes = 0;
  int repetitions = 0;
};

StreamResult streamTriad(std::size_t bytesPerArray = std::size_t(256) << 20, int repetitions = 10);

}  // namespace wingbeat::bench
