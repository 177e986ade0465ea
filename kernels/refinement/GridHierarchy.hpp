// Implements: a static hierarchy of L nested blocks (1 <= L <= 6), level l+1 refining a box of
// whole level-l cells by 2 in space and time, advanced by recursive sub-cycling, with the
// relaxation rate of each level from tauForLevel (acoustic scaling, LevelScaling.hpp). Two
// couplings (InterfaceScheme): Rescaled, the default (one step of level l = ghosts of l from
// its parent at t + sub/2, restrict l+1 into l's covered cells, own step, two steps of l+1;
// Dupuis & Chopard 2003 / Lagrava et al. 2012, kernels/refinement/LagravaInterface.hpp), or
// Rohde et al. 2006 (explode into l+1, two steps of l+1, own step, coalesce;
// kernels/refinement/RohdeInterface.hpp). The recursive order is linearised once so that a
// coupled driver can advance one finest step at a time (stepFinest). Level 0 carries the face
// boundaries (kernels/boundary/FaceBoundary.hpp) and an optional sponge (kernels/boundary/Sponge.hpp).
// Each level owns its two PdfFields (A-B pull) and runs the project's bulk streamCollide over
// its whole block; the interface kernels then overwrite the ghost ring and (Rohde) the coarse
// ring. Hooks: after every finest-level step and after every coarse (level-0) step, host
// std::function; stepFinest's callback before a finest step (bodies).
// Memory per level: 2 x 27 sizeof(T) per block cell + 4 B per listed ghost/ring/wall cell
// (+ sizeof(T) per level-0 coordinate for the sponge profile). Work per coarse step: 2^l block-cell updates of level l,
// plus (Rohde) the re-collided ring cells and the wall cells. Units: lattice (each level in its own units;
// positions for initialisation in level-0 cell units, level-0 cell i centred at i).
// Test: tests/kernels/test_RefinementKernels.cpp, tests/validation/test_RefinementTaylorGreen.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include "kernels/lattice/DeviceIndexList.hpp"
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/stream/StreamCollide.hpp"
#include "kernels/boundary/FaceBoundary.hpp"
#include "kernels/boundary/FaceStep.hpp"
#include "kernels/collision/Registry.hpp"
#include "kernels/refinement/RohdeInterface.hpp"
#include "kernels/refinement/InterfaceScheme.hpp"
#include "kernels/refinement/LevelScaling.hpp"
#include "kernels/refinement/LagravaInterface.hpp"
#include "kernels/boundary/Sponge.hpp"
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat::kernels::refinement {

/// One level's active region. Level 0: n = the whole block, origin ignored. Level l > 0:
/// origin = first covered cell in level-(l-1) active coordinates, n = active cells of level l
/// (even, = 2 x the covered extent). Gap rule: origin >= 2 and origin + n/2 + 2 <= n_parent.
struct LevelBox {
  int origin[3] = {0, 0, 0};
  int n[3] = {1, 1, 1};
};

struct HierarchySpec {
  std::vector<LevelBox> levels;  ///< coarsest first
  FaceSet faces;                 ///< faces of level 0
  SpongeSpec sponge;             ///< on level 0
  CollisionKind collision = CollisionKind::Cumulant;
  double tau0 = 0.8;             ///< relaxation time of level 0
  double omegaBulk = 1.0;        ///< bulk rate, same on every level (cumulant)
  InterfaceScheme interface = InterfaceScheme::Rescaled;
  /// Rohde only: explode with the centroid-preserving linear profile (Explode)
  bool linearExplosion = true;
  /// Rohde only: collide the inner ghost layer in the first fine sub-step (InterfaceKernels.hpp)
  bool collideInnerGhosts = true;
};

struct LevelStats {
  int level = 0;
  std::int64_t blockCells = 0;   ///< cells stored (active + ghost ring)
  std::int64_t activeCells = 0;  ///< cells of the level's active region
  std::int64_t ownCells = 0;     ///< active cells not covered by a finer level
  std::int64_t bytes = 0;        ///< PDF copies + cell lists
  std::int64_t updatesPerCoarseStep = 0;  ///< bulk + re-collided cell updates per level-0 step
  double tau = 0;
};

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class GridHierarchy {
 public:
  using mem_space = typename ExecSpace::memory_space;
  using field_type = PdfField<T, mem_space>;
  using IndexView = Kokkos::View<int*, mem_space>;
  static constexpr int maxLevels = 6;

  explicit GridHierarchy(const HierarchySpec& spec) : spec_(spec) {
    const int L = int(spec.levels.size());
    if (L < 1 || L > maxLevels) throw std::invalid_argument("GridHierarchy: 1 to 6 levels");
    levels_.resize(L);
    for (int l = 0; l < L; ++l) {
      Level& v = levels_[l];
      const LevelBox& lb = spec.levels[l];
      v.pad = l == 0 ? 0 : Nest::ghost;
      v.block = Box{lb.n[0] + 2 * v.pad, lb.n[1] + 2 * v.pad, lb.n[2] + 2 * v.pad};
      for (int a = 0; a < 3; ++a) {
        if (lb.n[a] < 1 || (l > 0 && (lb.n[a] % 2 != 0 || lb.n[a] < 2)))
          throw std::invalid_argument("GridHierarchy: level " + std::to_string(l) + " needs an even extent >= 2");
        if (l > 0) {
          const int np = spec.levels[l - 1].n[a];
          if (lb.origin[a] < 2 || lb.origin[a] + lb.n[a] / 2 + 2 > np)
            throw std::invalid_argument("GridHierarchy: level " + std::to_string(l) +
                                        " must lie 2 parent cells inside its parent (axis " + std::to_string(a) + ")");
          if (l == 1 && spec.sponge.cells > 0 && (lb.origin[a] - 1 < spec.sponge.cells + 1 ||
                                                  lb.origin[a] + lb.n[a] / 2 + 1 > np - spec.sponge.cells - 1))
            throw std::invalid_argument("GridHierarchy: level 1 overlaps the sponge layer");
        }
      }
      v.a = field_type("wingbeat::refinement::pdfA", v.block);
      v.b = field_type("wingbeat::refinement::pdfB", v.block);
      v.tau = tauForLevel(spec.tau0, l);
      v.params.omega = T(1.0 / v.tau);
      v.params.omegaBulk = T(spec.omegaBulk);
      v.origin0[0] = v.origin0[1] = v.origin0[2] = 0.0;
      if (l > 0) {
        for (int a = 0; a < 3; ++a)
          v.origin0[a] = levels_[l - 1].origin0[a] + std::ldexp(double(lb.origin[a]), -(l - 1));
        v.ghost = toDevice<mem_space>("wingbeat::refinement::ghostCells", ghostCells(v.block));
        v.outerGhosts = outerGhostCount(v.block);
      }
    }
    for (int l = 0; l + 1 < L; ++l) {
      Level& v = levels_[l];
      for (int a = 0; a < 3; ++a) {
        v.nest.lo[a] = v.pad + spec.levels[l + 1].origin[a];
        v.nest.nc[a] = spec.levels[l + 1].n[a] / 2;
      }
      if (rohde()) {
        v.ring = toDevice<mem_space>("wingbeat::refinement::ringCells", ringCells(v.block, v.nest));
      } else {
        for (int k = l; k <= l + 1; ++k)
          if (std::abs(levels_[k].tau - 1.0) < 0.02)
            throw std::invalid_argument("GridHierarchy: level " + std::to_string(k) + " has tau = " +
                                        std::to_string(levels_[k].tau) +
                                        "; the rescaled interface needs |tau - 1| >= 0.02 on both sides (a rate-1 "
                                        "collision erases the non-equilibrium); change tau or use interface = rohde");
        v.neqScale = neqScaleCoarseToFine(v.tau, levels_[l + 1].tau);
        v.parents = toDevice<mem_space>("wingbeat::refinement::ringParents", ringCells(v.block, v.nest));
      }
    }
    levels_[0].walls = toDevice<mem_space>("wingbeat::refinement::wallCells", wallCells(levels_[0].block, spec.faces));
    faceStep_ = FaceStep<T, ExecSpace>(levels_[0].block, spec.faces, FaceProfiles<T, mem_space>::make(levels_[0].block, spec.faces));
    sponge_ = makeSpongeProfile<T, mem_space>(levels_[0].block, spec.faces, spec.sponge);
    if (rohde())
      buildRohdeSchedule(0, 1);
    else
      buildRescaledSchedule(0, 0, true);
    for (int i = 0; i < int(schedule_.size()); ++i)
      if (schedule_[i].kind == Action::Own && schedule_[i].level == finest()) lastFinest_ = i;
  }

  int levels() const { return int(levels_.size()); }
  int finest() const { return levels() - 1; }
  /// Block of level l (active region plus, for l > 0, a ghost ring of Nest::ghost cells).
  const Box& block(int l) const { return levels_[l].block; }
  /// Offset of the active region inside the block (0 on level 0, Nest::ghost otherwise).
  int pad(int l) const { return levels_[l].pad; }
  const LevelBox& levelBox(int l) const { return spec_.levels[l]; }
  double tau(int l) const { return levels_[l].tau; }
  CollisionParams<T>& params(int l) { return levels_[l].params; }
  /// Current (post-collision) state of level l.
  field_type& state(int l) { return levels_[l].a; }
  const field_type& state(int l) const { return levels_[l].a; }
  /// Active-region cell (x, y, z) of level l covered by level l+1?
  bool covered(int l, int x, int y, int z) const {
    return l + 1 < levels() && levels_[l].nest.covered(x + pad(l), y + pad(l), z + pad(l));
  }
  /// Centre of block cell (bx, by, bz) of level l in level-0 cell units.
  void cellCentre(int l, int bx, int by, int bz, double pos[3]) const {
    const int b[3] = {bx, by, bz};
    for (int a = 0; a < 3; ++a)
      pos[a] = levels_[l].origin0[a] + std::ldexp(b[a] - pad(l) + 0.5, -l) - 0.5;
  }

  /// Hooks: afterFinestStep(k) after the k-th finest step (k = 1, 2, ...; coarser levels are
  /// mid-step then); afterCoarseStep(k) after the k-th level-0 step (all levels at one time).
  std::function<void(std::int64_t)> afterFinestStep, afterCoarseStep;

  /// One level-0 step = 2^(L-1) finest steps. Does not fence.
  void step() {
    for (int k = 0; k < (1 << finest()); ++k) stepFinest();
  }
  /// Exactly one finest-level step: the recursive sub-cycling order linearised (schedule_),
  /// run up to and including the next finest step; when that was the last finest step of a
  /// level-0 step, the coarser levels' closing steps run too (all levels then at one time).
  /// `beforeStream` (if given) runs on the finest source state right before that step (ghost
  /// ring already exploded): moving-body boundaries write their bounce-back values there
  /// (src/flow/NestedBodyFlow.hpp). Lets a coupled driver advance the wing one finest step at a time.
  void stepFinest(const std::function<void(field_type&)>& beforeStream = {}) {
    const int L = finest();
    for (;;) {
      const Action a = schedule_[cursor_++];
      if (a.kind == Action::Explode) {
        explode(a.level, a.sub);
      } else if (a.kind == Action::Restrict) {
        restrict(a.level);
      } else {
        ownStep(a.level, a.sub, beforeStream);
        if (a.level == L) break;
      }
    }
    if (cursor_ > lastFinest_) {
      while (cursor_ < int(schedule_.size())) {
        const Action a = schedule_[cursor_++];
        ownStep(a.level, a.sub);  // Rohde: closing steps of coarser levels (no explosions follow)
      }
      if (!rohde()) restrictCovered();  // output, and the next level-0 step's first restrictions
      cursor_ = 0;
      ++coarseSteps_;
      if (afterCoarseStep) afterCoarseStep(coarseSteps_);
    }
  }
  std::int64_t coarseSteps() const { return coarseSteps_; }
  std::int64_t finestSteps() const { return finestSteps_; }

  /// Total mass in level-0 volume units, sum over levels of 8^-l sum_{own cells} (1 + drho).
  double totalMass() const {
    double m = 0;
    for (int l = 0; l < levels(); ++l) {
      const Level& v = levels_[l];
      const LevelBox& lb = spec_.levels[l];
      UncoveredMass<T, mem_space> k{v.a.f, v.block, v.nest, l + 1 < levels()};
      double s = 0;
      Kokkos::parallel_reduce("wingbeat::refinement::UncoveredMass",
                              Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3>>(
                                  space_, {v.pad, v.pad, v.pad}, {v.pad + lb.n[0], v.pad + lb.n[1], v.pad + lb.n[2]}),
                              k, s);
      m += std::ldexp(s + double(stats(l).ownCells), -3 * l);
    }
    return m;
  }

  /// Initialise every block cell of every level from a host function of the position (level-0
  /// cell units): field(pos, rho, u[3], grad[9]) with grad du_a/dx_b (index 3a+b) per level-0
  /// cell; velocities are the same on all levels, gradients are converted to level units.
  template <class F>
  void initialise(F&& field) {
    for (int l = 0; l < levels(); ++l) {
      Level& v = levels_[l];
      MacroFields<mem_space> m(v.block.cells(), true);
      auto rho = Kokkos::create_mirror_view(m.rho);
      auto u = Kokkos::create_mirror_view(m.u);
      auto g = Kokkos::create_mirror_view(m.gradU);
      for (int z = 0; z < v.block.nz; ++z)
        for (int y = 0; y < v.block.ny; ++y)
          for (int x = 0; x < v.block.nx; ++x) {
            const int c = v.block.index(x, y, z);
            double pos[3], r = 1, uu[3] = {0, 0, 0}, gg[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
            cellCentre(l, x, y, z, pos);
            field(pos, r, uu, gg);
            rho(c) = r;
            for (int d = 0; d < 3; ++d) u(c, d) = uu[d];
            for (int d = 0; d < 9; ++d) g(c, d) = std::ldexp(gg[d], -l);
          }
      Kokkos::deep_copy(m.rho, rho);
      Kokkos::deep_copy(m.u, u);
      Kokkos::deep_copy(m.gradU, g);
      initFromMacro<T>(space_, v.a, m, v.tau);
      Kokkos::deep_copy(space_, v.b.storage, v.a.storage);
    }
    if (!rohde()) restrictCovered();  // the first step of each level reuses these (schedule)
    space_.fence();
  }

  LevelStats stats(int l) const {
    const Level& v = levels_[l];
    const LevelBox& lb = spec_.levels[l];
    LevelStats s;
    s.level = l;
    s.tau = v.tau;
    s.blockCells = v.block.cells();
    s.activeCells = std::int64_t(lb.n[0]) * lb.n[1] * lb.n[2];
    s.ownCells = s.activeCells;
    if (l + 1 < levels()) s.ownCells -= std::int64_t(v.nest.nc[0]) * v.nest.nc[1] * v.nest.nc[2];
    const std::int64_t lists = v.ghost.extent(0) + v.ring.extent(0) + v.walls.extent(0) +
                               0;
    s.bytes = 2 * std::int64_t(v.a.storage.extent(0)) * sizeof(T) + 4 * lists +
              (l == 0 && sponge_.on ? std::int64_t((v.block.nx + v.block.ny + v.block.nz) * sizeof(T)) : 0);
    s.updatesPerCoarseStep = (std::int64_t(1) << l) * (s.blockCells + std::int64_t(v.ring.extent(0) + v.walls.extent(0)));
    return s;
  }

  void fence() const { space_.fence(); }
  const ExecSpace& space() const { return space_; }

  /// Saves or loads the state (src/run/Checkpoint.hpp): both copies of every level (between
  /// finest steps a coarser level's previous state is still to be read by the rescaled
  /// explosion), the step counters and the position in the linearised sub-cycling order.
  template <class Ar>
  void checkpoint(Ar& ar) {
    for (int l = 0; l < levels(); ++l) {
      ar.view("level" + std::to_string(l) + ".pdfA", levels_[l].a.storage);
      ar.view("level" + std::to_string(l) + ".pdfB", levels_[l].b.storage);
    }
    ar.value("hierarchy.coarseSteps", coarseSteps_);
    ar.value("hierarchy.finestSteps", finestSteps_);
    ar.value("hierarchy.cursor", cursor_);
  }

 private:
  struct Level {
    Box block;
    int pad = 0;
    double tau = 0.5, origin0[3] = {0, 0, 0};
    double neqScale = 1;  // s_cf of the interface to level l+1 (rescaled scheme)
    CollisionParams<T> params;
    field_type a, b;
    Nest nest;          // where level l+1 sits (if any)
    IndexView ghost;    // own ghost ring (l > 0), outer layer first
    int outerGhosts = 0;  // outer-layer cells at the front of `ghost`
    IndexView ring;     // coarse ring of level l+1 (if any; Rohde scheme)
    IndexView parents;  // coarse ring cells of level l+1, parents of its ghosts (if any; rescaled)
    IndexView walls;    // level 0 wall-face cells
  };

  bool rohde() const { return spec_.interface == InterfaceScheme::Rohde; }

  /// One entry of the linearised sub-cycling order: explode level -> level+1 (for its
  /// sub-step `sub`), restrict level+1 -> level, or own step of `level`.
  struct Action {
    enum Kind { Own, Explode, Restrict };
    int level = 0, sub = 1;
    Kind kind = Own;
  };
  /// Rohde: one step of level l = explode into l+1, two steps of l+1, own step.
  void buildRohdeSchedule(int l, int sub) {
    if (l + 1 < levels()) {
      schedule_.push_back(Action{l, 0, Action::Explode});
      buildRohdeSchedule(l + 1, 0);
      buildRohdeSchedule(l + 1, 1);
    }
    schedule_.push_back(Action{l, sub, Action::Own});
  }
  /// Rescaled: one step of level l (its sub-step `sub` of the parent's step) = ghosts from the
  /// parent at t + sub/2, restrict l+1 into the covered cells, own step, two steps of l+1.
  /// The restrictions at the start of a level-0 step (`first`: every ancestor at sub-step 0)
  /// are left out: restrictCovered() did them at the end of the previous one (or initialise).
  void buildRescaledSchedule(int l, int sub, bool first) {
    if (l > 0) schedule_.push_back(Action{l - 1, sub, Action::Explode});
    if (l + 1 < levels() && !first) schedule_.push_back(Action{l, sub, Action::Restrict});
    schedule_.push_back(Action{l, sub, Action::Own});
    if (l + 1 < levels()) {
      buildRescaledSchedule(l + 1, 0, first);
      buildRescaledSchedule(l + 1, 1, false);
    }
  }
  /// Rescaled: every level's covered cells from its child, all levels at one time.
  void restrictCovered() {
    for (int l = finest() - 1; l >= 0; --l) restrict(l);
  }
  /// Ghost ring of level l+1 from level l. Rohde: from l's state at t (before l's own step).
  /// Rescaled: l has stepped already (b = t, a = t+1); blend at t + sub/2.
  void explode(int l, int sub) {
    kernels::PhaseScope timed(kernels::Phase::Explode);
    Level& v = levels_[l];
    Level& f = levels_[l + 1];
    if (rohde()) {
      Explode<T, mem_space> ex{v.a.f, f.a.f, f.ghost, v.block, f.block, v.nest, spec_.linearExplosion};
      Kokkos::parallel_for("wingbeat::refinement::Explode", Kokkos::RangePolicy<ExecSpace>(space_, 0, f.ghost.extent(0)), ex);
      return;
    }
    ExplodeRescaled<T, mem_space> ex{v.b.f, v.a.f, f.a.f, v.parents, v.block, f.block, v.nest, T(0.5 * sub), T(v.neqScale)};
    Kokkos::parallel_for("wingbeat::refinement::ExplodeRescaled",
                         Kokkos::RangePolicy<ExecSpace>(space_, 0, v.parents.extent(0)), ex);
  }
  /// Covered cells of level l (its current state a) from level l+1's current state.
  /// Rescaled: the means with the non-equilibrium scaled by 1 / s_cf into l's b (free then;
  /// RestrictLanes, 8 cells of an x-row per work item), then point values (RestrictPoint).
  /// Rohde: plain means into `into` (output only).
  void restrict(int l, field_type* into = nullptr) {
    kernels::PhaseScope timed(kernels::Phase::Restrict);
    Level& v = levels_[l];
    Level& f = levels_[l + 1];
    const int* lo = v.nest.lo;
    const int* nc = v.nest.nc;
    // x fastest: the children of neighbouring work items are contiguous in the fine field
    const auto covered = Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(space_, {lo[0], lo[1], lo[2]},
                                                                            {lo[0] + nc[0], lo[1] + nc[1], lo[2] + nc[2]});
    if (rohde()) {
      Kokkos::parallel_for("wingbeat::refinement::Restrict", covered,
                           Restrict<T, mem_space>{f.a.f, (into ? *into : v.a).f, v.block, f.block, v.nest, T(1)});
      return;
    }
    using Lanes = RestrictLanes<T, mem_space>;
    Kokkos::parallel_for("wingbeat::refinement::RestrictLanes",
                         Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                             space_, {0, lo[1], lo[2]}, {Lanes::chunks(v.nest), lo[1] + nc[1], lo[2] + nc[2]}),
                         Lanes{f.a.f, v.b.f, v.block, f.block, v.nest, T(1.0 / v.neqScale)});
    Kokkos::parallel_for("wingbeat::refinement::RestrictPoint", covered,
                         RestrictPoint<T, mem_space>{v.b.f, v.a.f, v.block, v.nest});
  }

  /// Own step of level l (children already advanced); sub = 0 / 1: first / second of the two
  /// steps per parent step.
  void ownStep(int l, int sub, const std::function<void(field_type&)>& beforeStream = {}) {
    Level& v = levels_[l];
    const bool child = l + 1 < levels();
    if (l == finest() && beforeStream) beforeStream(v.a);
    withCollision(spec_.collision, [&](auto op) {
      using Op = decltype(op);
      {
        kernels::PhaseScope timed(kernels::Phase::Bulk);
        if (l == 0)
          faceStep_.template bulk<Op>(space_, v.a, v.b, v.params, sponge_);
        else
          streamCollide<T, Op>(space_, v.a, v.b, v.params);
      }
      if (l == 0 && !faceStep_.empty()) {
        kernels::PhaseScope timed(kernels::Phase::Faces);
        faceStep_.template run<Op>(space_, v.a, v.b, v.params, sponge_);
      }
      if (l > 0 && rohde()) {
        // first sub-step: the inner layer keeps the bulk kernel's pull + collide (complete pull)
        const int n = spec_.collideInnerGhosts && sub == 0 ? v.outerGhosts : int(v.ghost.extent(0));
        kernels::PhaseScope timed(kernels::Phase::Explode);
        GhostStream<T, mem_space> gs{v.a.f, v.b.f, v.ghost, v.block};
        Kokkos::parallel_for("wingbeat::refinement::GhostStream", Kokkos::RangePolicy<ExecSpace>(space_, 0, n), gs);
      }
      if (child && rohde()) {
        Level& f = levels_[l + 1];
        kernels::PhaseScope timed(kernels::Phase::Restrict);
        CoalesceCollide<T, Op, mem_space> cc{v.a.f, v.b.f, f.a.f, v.ring, v.block, f.block, v.nest, v.params};
        Kokkos::parallel_for(std::string("wingbeat::refinement::CoalesceCollide<") + Op::name + ">",
                             Kokkos::RangePolicy<ExecSpace>(space_, 0, v.ring.extent(0)), cc);
        restrict(l, &v.b);  // output only
      }
    });
    std::swap(v.a, v.b);
    if (l == finest()) {
      ++finestSteps_;
      if (afterFinestStep) afterFinestStep(finestSteps_);
    }
  }

  HierarchySpec spec_;
  ExecSpace space_{};
  std::vector<Level> levels_;
  SpongeProfile<T, mem_space> sponge_;  ///< level 0's absorbing layer, fused into its collision
  FaceStep<T, ExecSpace> faceStep_;     ///< level 0's face cells (kernels/boundary/FaceStep.hpp)
  std::int64_t coarseSteps_ = 0, finestSteps_ = 0;
  std::vector<Action> schedule_;  ///< one level-0 step, linearised
  int cursor_ = 0;                ///< next action of schedule_
  int lastFinest_ = 0;            ///< index of the last finest step in schedule_
};

}  // namespace wingbeat::kernels::refinement
