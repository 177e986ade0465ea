// Implements: a Nest (kernels/refinement/RohdeInterface.hpp) from its first covered coarse
// cell and covered extent, for the interface tests. Lattice units (coarse block cells).
#pragma once
#include <array>
#include "kernels/refinement/RohdeInterface.hpp"

namespace wingbeat::test {

inline kernels::refinement::Nest nestOf(const std::array<int, 3>& lo, const std::array<int, 3>& nc) {
  kernels::refinement::Nest nest;
  for (int a = 0; a < 3; ++a) {
    nest.lo[a] = lo[a];
    nest.nc[a] = nc[a];
  }
  return nest;
}

}  // namespace wingbeat::test
