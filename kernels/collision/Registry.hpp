// Implements: run-time selection of a collision operator. Adding an operator = one header
// plus one line in each list below (and its test).
#pragma once
#include <stdexcept>
#include <string>
#include "kernels/collision/Bgk.hpp"
#include "kernels/collision/Cumulant.hpp"

namespace wingbeat::kernels {

enum class CollisionKind { Bgk, Cumulant };

inline CollisionKind collisionFromName(const std::string& s) {
  if (s == Bgk::name) return CollisionKind::Bgk;
  if (s == Cumulant::name) return CollisionKind::Cumulant;
  throw std::invalid_argument("unknown collision operator '" + s + "' (known: bgk, cumulant)");
}

inline const char* collisionName(CollisionKind k) {
  switch (k) {
    case CollisionKind::Bgk: return Bgk::name;
    case CollisionKind::Cumulant: return Cumulant::name;
  }
  return "?";
}

/// Calls f(Op{}) with the operator type selected by k.
template <class F>
decltype(auto) withCollision(CollisionKind k, F&& f) {
  switch (k) {
    case CollisionKind::Bgk: return f(Bgk{});
    case CollisionKind::Cumulant: break;
  }
  return f(Cumulant{});
}

}  // namespace wingbeat::kernels
