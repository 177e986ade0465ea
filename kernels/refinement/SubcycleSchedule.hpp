// Implements: the recursive sub-cycling of a nested hierarchy (each level l+1 takes two steps
// per step of level l), linearised once into a list of actions for one level-0 step, so that a
// coupled driver can advance one finest step at a time. Two orders, one per interface scheme:
// - Rohde et al. 2006: one step of level l = explode into l+1, two steps of l+1, own step;
// - rescaled (Dupuis & Chopard 2003, Lagrava et al. 2012): one step of level l (its sub-step
//   `sub` of the parent's step) = ghosts from the parent at t + sub/2, restrict l+1 into the
//   covered cells, own step, two steps of l+1. The restrictions at the start of a level-0 step
//   are left out: the hierarchy does them at the end of the previous one (or when initialised).
// Host only.
// Test: tests/kernels/test_SubcycleSchedule.cpp
#pragma once
#include <vector>
#include "kernels/refinement/InterfaceScheme.hpp"

namespace wingbeat::kernels::refinement {

/// One entry of the linearised order: explode level -> level+1 (for its sub-step `sub`),
/// restrict level+1 -> level, or own step of `level` (sub = 0 / 1: first / second of the two
/// steps per parent step).
struct SubcycleAction {
  enum Kind { Own, Explode, Restrict };
  int level = 0, sub = 1;
  Kind kind = Own;
};

class SubcycleSchedule {
 public:
  SubcycleSchedule() = default;
  SubcycleSchedule(int levels, InterfaceScheme scheme) : levels_(levels) {
    if (scheme == InterfaceScheme::Rohde)
      rohde(0, 1);
    else
      rescaled(0, 0, true);
    for (int i = 0; i < size(); ++i)
      if (actions_[i].kind == SubcycleAction::Own && actions_[i].level == levels - 1) lastFinest_ = i;
  }
  int size() const { return int(actions_.size()); }
  const SubcycleAction& operator[](int i) const { return actions_[i]; }
  /// Index of the last finest-level own step; the actions after it close the coarser levels.
  int lastFinest() const { return lastFinest_; }

 private:
  void rohde(int l, int sub) {
    if (l + 1 < levels_) {
      actions_.push_back({l, 0, SubcycleAction::Explode});
      rohde(l + 1, 0);
      rohde(l + 1, 1);
    }
    actions_.push_back({l, sub, SubcycleAction::Own});
  }
  void rescaled(int l, int sub, bool first) {
    if (l > 0) actions_.push_back({l - 1, sub, SubcycleAction::Explode});
    if (l + 1 < levels_ && !first) actions_.push_back({l, sub, SubcycleAction::Restrict});
    actions_.push_back({l, sub, SubcycleAction::Own});
    if (l + 1 < levels_) {
      rescaled(l + 1, 0, first);
      rescaled(l + 1, 1, false);
    }
  }

  int levels_ = 1;
  std::vector<SubcycleAction> actions_;
  int lastFinest_ = 0;
};

}  // namespace wingbeat::kernels::refinement
