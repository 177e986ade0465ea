// Implements: the C++20 concept every collision operator satisfies (after OpenLB's
// dynamics concepts): a name and a static collide() on the 27 populations of one cell,
// stored as deviations from the lattice weights (f~_i = f_i - w_i). S is the scalar type,
// V the value type (S itself, or a host SIMD pack of S). Units: lattice.
#pragma once
#include <concepts>
#include "kernels/collision/CollisionParams.hpp"

namespace wingbeat::kernels {

template <class Op>
concept CollisionOperator = requires(float* fs, double* fd, const CollisionParams<float>& pf,
                                     const CollisionParams<double>& pd) {
  { Op::name } -> std::convertible_to<const char*>;
  Op::template collide<float, float>(fs, pf);
  Op::template collide<double, double>(fd, pd);
};

}  // namespace wingbeat::kernels
