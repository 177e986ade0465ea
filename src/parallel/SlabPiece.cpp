// Implements: src/parallel/SlabPiece.hpp.
#include "src/parallel/SlabPiece.hpp"
#include <algorithm>
#include <stdexcept>
#include <string>

namespace wingbeat::parallel {

output::LevelSampling slabPiece(const output::LevelSampling& global, const Slab& slab, int localOffset, int axis) {
  const int a = axis, s = global.stride, first = global.first[a], end = slab.first + slab.planes;
  if (slab.first > first && (slab.first - first) % s != 0)
    throw std::logic_error("slabPiece: the slab starting at plane " + std::to_string(slab.first) +
                           " cuts an output cell of stride " + std::to_string(s));
  const int k0 = std::clamp((std::max(slab.first, first) - first + s - 1) / s, 0, global.count[a]);
  const int k1 = std::clamp(end > first ? (end - first) / s : 0, k0, global.count[a]);
  output::LevelSampling p = global;
  p.count[a] = k1 - k0;
  p.first[a] = first + k0 * s - localOffset;
  p.globalFirst[a] = global.globalFirst[a] + k0;
  p.corner_m[a] = global.corner_m[a] + global.spacing_m * k0;
  return p;
}

}  // namespace wingbeat::parallel
