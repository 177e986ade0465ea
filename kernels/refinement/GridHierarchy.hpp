// Implements: a static hierarchy of L nested blocks (1 <= L <= 6), level l+1 refining a box of
// whole level-l cells by 2 in space and time, advanced by recursive sub-cycling
// (SubcycleSchedule.hpp) with the relaxation rate of each level from tauForLevel (acoustic
// scaling, LevelScaling.hpp). Two couplings (InterfaceScheme, launches in InterfaceSteps.hpp):
// rescaled, the default (Dupuis & Chopard 2003 / Lagrava et al. 2012, LagravaInterface.hpp),
// or Rohde et al. 2006 (RohdeInterface.hpp). The sub-cycling order is linearised once so that
// a coupled driver can advance one finest step at a time (stepFinest). Level 0 carries the
// face boundaries and an optional sponge through the stage the uniform grid uses too
// (kernels/boundary/FaceStep.hpp). Each level (HierarchyLevel.hpp) owns its two PdfFields (A-B
// pull) and runs the project's bulk streamCollide over its block (on the host, rescaled
// scheme: without the rows of its ghost ring, stepRows); the interface kernels then overwrite
// the ghost ring and (Rohde) the coarse ring. Hooks: after every finest-level
// step and after every coarse (level-0) step, host std::function; stepFinest's callback before
// a finest step (bodies). Memory per level: 2 x 27 sizeof(T) per block cell + 4 B per listed
// ghost/ring/wall cell (+ sizeof(T) per level-0 coordinate for the sponge profile). Work per
// coarse step: 2^l cell updates of level l's block (rescaled, l > 0: less its ghost-ring rows),
// plus (Rohde) the re-collided ring cells and the wall cells. Units: lattice (each level in its own units; positions for initialisation in
// level-0 cell units, level-0 cell i centred at i).
// Test: tests/kernels/test_RefinementKernels.cpp, tests/validation/test_RefinementTaylorGreen.cpp
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>
#include "kernels/boundary/FaceBoundary.hpp"
#include "kernels/boundary/FaceStep.hpp"
#include "kernels/boundary/Sponge.hpp"
#include "kernels/collision/Registry.hpp"
#include "kernels/lattice/DeviceIndexList.hpp"
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/lattice/PhaseTimer.hpp"
#include "kernels/refinement/HierarchyLevel.hpp"
#include "kernels/refinement/HierarchySpec.hpp"
#include "kernels/refinement/InterfaceSteps.hpp"
#include "kernels/refinement/SubcycleSchedule.hpp"
#include "kernels/stream/StreamCollide.hpp"

namespace wingbeat::kernels::refinement {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class GridHierarchy {
 public:
  using mem_space = typename ExecSpace::memory_space;
  using field_type = PdfField<T, mem_space>;
  using IndexView = Kokkos::View<int*, mem_space>;
  static constexpr int maxLevels = maxHierarchyLevels;

  explicit GridHierarchy(const HierarchySpec& spec) : spec_(spec) {
    checkHierarchySpec(spec);
    const int L = int(spec.levels.size());
    for (int l = 0; l < L; ++l) levels_.push_back(Level::make(spec, l, l > 0 ? &levels_[l - 1] : nullptr));
    for (int l = 0; l + 1 < L; ++l) levels_[l].attach(spec.levels[l + 1], levels_[l + 1], spec.interface);
    const Box& b0 = levels_[0].block;
    levels_[0].walls = toDevice<mem_space>("wingbeat::refinement::wallCells", wallCells(b0, spec.faces));
    faceStep_ = FaceStep<T, ExecSpace>(b0, spec.faces, FaceProfiles<T, mem_space>::make(b0, spec.faces));
    sponge_ = makeSpongeProfile<T, mem_space>(b0, spec.faces, spec.sponge);
    schedule_ = SubcycleSchedule(L, spec.interface);
    stepPlanes_.resize(std::size_t(L));
    for (int l = 1; l < L; ++l)
      stepPlanes_[std::size_t(l)].rest = {toDevice<mem_space>("wingbeat::refinement::stepRows", stepRows(l)), {}};
  }

  int levels() const { return int(levels_.size()); }
  int finest() const { return levels() - 1; }
  /// Block of level l (active region plus, for l > 0, a ghost ring of Nest::ghost cells).
  const Box& block(int l) const { return levels_[l].block; }
  /// Offset of the active region inside the block (0 on level 0, Nest::ghost otherwise).
  int pad(int l) const { return levels_[l].pad; }
  const LevelBox& levelBox(int l) const { return spec_.levels[l]; }
  const HierarchySpec& spec() const { return spec_; }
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
  /// Hook afterLevelUpdate(l, restriction) after every own step of level l (its new state
  /// current; restriction = false) and after every restriction into level l (which writes its
  /// covered cells only; restriction = true): a decomposed hierarchy refreshes level l's overlap
  /// planes there (src/parallel/mpi/SlabHierarchyFlow.hpp).
  std::function<void(int, bool)> afterLevelUpdate;
  /// Restricts every own step of level l to its block planes lo <= c < hi along `axis` (1: y,
  /// 2: z; the step's rows run along x) (host row kernels; elsewhere the whole block is
  /// stepped): a decomposed hierarchy steps only the planes it owns, since it copies the others
  /// from their owners after every step (src/parallel/mpi/SlabHierarchyFlow.hpp). The rows of
  /// the planes in `first` (ranges [a, b)) are stepped first, then afterFirstRows runs, then
  /// the other rows: the owner sends those planes while it steps the rest. Per cell the
  /// arithmetic of the whole step. Rows of the ghost ring stay out either way (stepRows).
  void setStepPlanes(int l, int axis, int lo, int hi, const std::vector<std::pair<int, int>>& first = {}) {
    if (axis != 1 && axis != 2) throw std::invalid_argument("setStepPlanes: the planes are normal to y or z");
    StepPlanes& s = stepPlanes_.at(std::size_t(l));
    s = {true, {}, {}};
    if (l == 0 && !faceStep_.stepsPlanes()) return;
    const Box& b = levels_[l].block;
    const auto at = [&](int row) { return axis == 1 ? row % b.ny : row / b.ny; };
    const auto isFirst = [&](int row) {
      for (const auto& [a, e] : first)
        if (at(row) >= a && at(row) < e) return true;
      return false;
    };
    std::vector<int> all[2] = {};
    if (l > 0) all[0] = stepRows(l);
    else std::tie(all[0], all[1]) = faceStep_.hostRows();
    std::vector<int> head[2], tail[2];
    for (int k = 0; k < 2; ++k)
      for (int row : all[k])
        if (at(row) >= lo && at(row) < hi) (isFirst(row) ? head[k] : tail[k]).push_back(row);
    s.first = {toDevice<mem_space>("wingbeat::refinement::firstRows", head[0]),
               toDevice<mem_space>("wingbeat::refinement::firstRows", head[1])};
    s.rest = {toDevice<mem_space>("wingbeat::refinement::stepRows", tail[0]),
              toDevice<mem_space>("wingbeat::refinement::stepRows", tail[1])};
  }
  /// Hook of a split own step (setStepPlanes with `first` planes): afterFirstRows(l, state)
  /// once the first planes of level l hold their new values in `state` (not yet current).
  std::function<void(int, const field_type&)> afterFirstRows;
  /// Replaces level 0's absorbing layer (a decomposed level 0 takes the whole block's, cut to its
  /// planes).
  void setSpongeProfile(const SpongeProfile<T, mem_space>& profile) { sponge_ = profile; }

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
      const SubcycleAction& a = schedule_[cursor_++];
      if (a.kind == SubcycleAction::Explode) {
        explode(a.level, a.sub);
      } else if (a.kind == SubcycleAction::Restrict) {
        restrict(a.level);
      } else {
        ownStep(a.level, a.sub, beforeStream);
        if (a.level == L) break;
      }
    }
    if (cursor_ > schedule_.lastFinest()) {
      while (cursor_ < schedule_.size()) {
        const SubcycleAction& a = schedule_[cursor_++];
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
    LevelStats s = countsOf(spec_, l);
    const std::int64_t lists = v.ghost.extent(0) + v.ring.extent(0) + v.walls.extent(0);
    s.bytes = 2 * std::int64_t(v.a.storage.extent(0)) * sizeof(T) + 4 * lists +
              (l == 0 && sponge_.on ? std::int64_t((v.block.nx + v.block.ny + v.block.nz) * sizeof(T)) : 0);
    return s;
  }
  /// Level l's cell counts and updates per level-0 step from a checked spec alone (no
  /// allocation; bytes left 0): what stats(l) reports of a hierarchy built from it.
  static LevelStats countsOf(const HierarchySpec& spec, int l) {
    const LevelBox& lb = spec.levels[l];
    const int pad = l == 0 ? 0 : Nest::ghost, L = int(spec.levels.size());
    const Box block{lb.n[0] + 2 * pad, lb.n[1] + 2 * pad, lb.n[2] + 2 * pad};
    LevelStats s;
    s.level = l;
    s.tau = tauForLevel(spec.tau0, l);
    s.blockCells = block.cells();
    s.activeCells = std::int64_t(lb.n[0]) * lb.n[1] * lb.n[2];
    s.ownCells = s.activeCells;
    std::int64_t extra = l == 0 ? std::int64_t(wallCells(block, spec.faces).size()) : 0;
    if (l + 1 < L) {
      const LevelBox& cb = spec.levels[l + 1];
      Nest nest;
      for (int a = 0; a < 3; ++a) nest.lo[a] = pad + cb.origin[a], nest.nc[a] = cb.n[a] / 2;
      s.ownCells -= std::int64_t(nest.nc[0]) * nest.nc[1] * nest.nc[2];
      if (spec.interface == InterfaceScheme::Rohde) extra += std::int64_t(ringCells(block, nest).size());
    }
    const int skip = steppedRowsSkipGhosts(spec, l) ? 2 * pad : 0;  // rows of the ghost ring (stepRows)
    const std::int64_t stepped = std::int64_t(block.nx) * (block.ny - skip) * (block.nz - skip);
    s.updatesPerCoarseStep = (std::int64_t(1) << l) * (stepped + extra);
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
  using Level = HierarchyLevel<T, mem_space>;

  bool rohde() const { return spec_.interface == InterfaceScheme::Rohde; }
  /// The rescaled scheme rebuilds every ghost cell of a finer level (explosion) before each of
  /// its steps and reads none of their stepped values, so the host row kernels leave out the
  /// rows (y, z) in the ghost ring: 17-19 % of a shallow level's rows. Rohde's scheme keeps
  /// them (its inner ghost layer uses the bulk kernel's pull; GhostStream).
  static bool steppedRowsSkipGhosts(const HierarchySpec& spec, int l) {
    return l > 0 && spec.interface != InterfaceScheme::Rohde;
  }
  /// Rows y + ny z of level l > 0's own step: all rows, or (steppedRowsSkipGhosts) the rows
  /// outside the ghost ring. Host row kernels only (device kernels step the block).
  std::vector<int> stepRows(int l) const {
    const Box& b = levels_[l].block;
    const int g = steppedRowsSkipGhosts(spec_, l) ? levels_[l].pad : 0;
    std::vector<int> rows;
    for (int z = g; z < b.nz - g; ++z)
      for (int y = g; y < b.ny - g; ++y) rows.push_back(y + b.ny * z);
    return rows;
  }
  /// Rows of an own step: level 0's interior and face rows (FaceStep), or a finer level's rows
  /// (bulk; face empty).
  struct RowSet {
    IndexView bulk, face;
  };
  template <class Op>
  void stepRowSet(int l, const RowSet& rows) {
    Level& v = levels_[l];
    if (l > 0) {
      kernels::PhaseScope timed(kernels::Phase::Bulk);
      if (rows.bulk.extent(0) > 0)  // (an empty list would mean the whole block)
        streamCollide<T, Op>(space_, v.a, v.b, v.params, {}, rows.bulk);
      return;
    }
    const typename FaceStep<T, ExecSpace>::Rows r{rows.bulk, rows.face};
    {
      kernels::PhaseScope timed(kernels::Phase::Bulk);
      faceStep_.template bulk<Op>(space_, v.a, v.b, v.params, sponge_, r);
    }
    if (!faceStep_.empty()) {
      kernels::PhaseScope timed(kernels::Phase::Faces);
      faceStep_.template run<Op>(space_, v.a, v.b, v.params, sponge_, r);
    }
  }

  /// Rescaled: every level's covered cells from its child, all levels at one time.
  void restrictCovered() {
    for (int l = finest() - 1; l >= 0; --l) restrict(l);
  }
  /// Ghost ring of level l+1 from level l. Rohde: from l's state at t (before l's own step).
  /// Rescaled: l has stepped already (b = t, a = t+1); blend at t + sub/2.
  void explode(int l, int sub) {
    if (rohde())
      explodeRohde<T>(space_, levels_[l], levels_[l + 1], spec_.linearExplosion);
    else
      explodeRescaled<T>(space_, levels_[l], levels_[l + 1], sub);
  }
  /// Rescaled: covered cells of level l (its current state a) from level l+1's current state.
  /// (Rohde restricts inside coalesceRohde, into the copy the own step then makes current.)
  void restrict(int l) {
    restrictRescaled<T>(space_, levels_[l], levels_[l + 1]);
    if (afterLevelUpdate) afterLevelUpdate(l, true);
  }

  /// Own step of level l (children already advanced); sub = 0 / 1: first / second of the two
  /// steps per parent step.
  void ownStep(int l, int sub, const std::function<void(field_type&)>& beforeStream = {}) {
    Level& v = levels_[l];
    const bool child = l + 1 < levels();
    if (l == finest() && beforeStream) beforeStream(v.a);
    withCollision(spec_.collision, [&](auto op) {
      using Op = decltype(op);
      const StepPlanes& planes = stepPlanes_[std::size_t(l)];
      if (l > 0 || (planes.set && faceStep_.stepsPlanes())) {
        if (planes.first.bulk.extent(0) + planes.first.face.extent(0) > 0) {
          stepRowSet<Op>(l, planes.first);
          if (afterFirstRows) afterFirstRows(l, v.b);
        }
        stepRowSet<Op>(l, planes.rest);
      } else {
        {
          kernels::PhaseScope timed(kernels::Phase::Bulk);
          faceStep_.template bulk<Op>(space_, v.a, v.b, v.params, sponge_);
        }
        if (!faceStep_.empty()) {
          kernels::PhaseScope timed(kernels::Phase::Faces);
          faceStep_.template run<Op>(space_, v.a, v.b, v.params, sponge_);
        }
      }
      if (l > 0 && rohde()) {
        // first sub-step: the inner layer keeps the bulk kernel's pull + collide (complete pull)
        ghostStreamRohde<T>(space_, v, spec_.collideInnerGhosts && sub == 0 ? v.outerGhosts : int(v.ghost.extent(0)));
      }
      if (child && rohde()) coalesceRohde<T, Op>(space_, v, levels_[l + 1]);
    });
    std::swap(v.a, v.b);
    if (afterLevelUpdate) afterLevelUpdate(l, false);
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
  /// setStepPlanes of a level (not set: the whole block)
  struct StepPlanes {
    bool set = false;
    RowSet first;  ///< stepped first (then afterFirstRows)
    RowSet rest;   ///< then these
  };
  std::vector<StepPlanes> stepPlanes_;
  SubcycleSchedule schedule_;  ///< one level-0 step, linearised
  int cursor_ = 0;             ///< next action of schedule_
};

}  // namespace wingbeat::kernels::refinement
