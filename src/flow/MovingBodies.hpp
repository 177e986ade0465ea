// Implements: the moving rigid bodies of one lattice block, step by step, independent of how
// the block is advanced (uniform lattice: src/flow/UniformBodyFlow.hpp; finest level of a refined
// hierarchy: src/flow/NestedBodyFlow.hpp):
//   1. each body's pose and rigid motion at t_n (host callback, SI);
//   2. closed bodies: solid mask update over the body's band (one mask shared by all bodies,
//      so in the two-pose form: only cells inside this body at its previous pose can become
//      uncovered; an inverted body's band is the whole block), refill of uncovered cells and
//      the momentum they exchange with the body (kernels/boundary/Reconstruction.hpp); plates: nodes swept
//      across the plate rebuilt on their new side;
//   3. link-surface intersection on the device (geometry/FindLinks.hpp; the second node of a
//      link wraps across faces that are periodic on both sides);
//      Plate outlines are smeared over PlateTreatment::edgeBlend_cells (partial links,
//      geometry/FindLinks.hpp), and the swept momentum is spread over
//      PlateTreatment::sweptSpreadSteps steps, so that neither an edge nor the plane passing a
//      lattice layer makes the load jump;
//   4. interpolated bounce-back values and momentum-exchange loads
//      (kernels/boundary/InterpolatedBounceBack.hpp); scatter() writes them where the pull step reads.
// Loads are returned in SI: force [N] and moment about the body's reference point x_O [N m]
// in the lattice (inertial) frame, plus the part normal to the body's plane (plates).
// Everything but the tiny load reduction and the link-overflow flag stays on the device.
// Decomposed blocks (src/parallel/mpi/SlabBodyFlow.hpp): setOwnedPlanes() limits the refill and
// the links to the planes this process owns (its ghost planes get masks and plate sides only),
// setAfterRefill() lets it refresh its ghost planes between the refill and the bounce-back values
// (those read refilled neighbour cells), and setLoadReduction() sums the per-process link and
// refill sums over processes before the swept-load spreading, so every process holds the whole
// body's loads.
// Memory: 2 B per block cell (masks) + 1 B per cell with plates + 16 B + sizeof(T) per link.
// Test: tests/validation/test_MovingBodies.cpp (through UniformBodyFlow)
#pragma once
#include <Eigen/Dense>
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <array>
#include <climits>
#include <functional>
#include <utility>
#include <string>
#include <vector>
#include "geometry/FindLinks.hpp"
#include "geometry/PlateSide.hpp"
#include "geometry/Pose.hpp"
#include "geometry/Shape.hpp"
#include "geometry/SolidMask.hpp"
#include "kernels/boundary/Reconstruction.hpp"
#include "kernels/boundary/InterpolatedBounceBack.hpp"
#include "kernels/lattice/PdfField.hpp"
#include "kernels/lattice/PhaseTimer.hpp"

namespace wingbeat {

struct BodyLoadsSI {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Nm = Eigen::Vector3d::Zero();      ///< about x_O, lattice frame
  double normalForce_N = 0;                                 ///< F . n (n = body x axis in the lattice frame)
  Eigen::Vector3d normalMoment_Nm = Eigen::Vector3d::Zero();  ///< moment of the normal part
  /// Part of force_N from covered, uncovered and swept-across nodes (spread over
  /// PlateTreatment::sweptSpreadSteps steps).
  Eigen::Vector3d sweptForce_N = Eigen::Vector3d::Zero();
};

struct BodySpec {
  geometry::Shape shape;
  /// Rigid motion (pose, V, omega, x_O) at time t [s], lattice frame, SI.
  std::function<geometry::RigidMotion(double t_s)> motion;
};

/// How plates meet the lattice (case keys lbm.plate_edge_blend_cells, lbm.swept_spread_steps).
struct PlateTreatment {
  /// Width in cells over which a plate's outline is smeared (geometry/FindLinks.hpp); 0: sharp.
  double edgeBlend_cells = 1.0;
  /// The momentum that covering, uncovering or sweeping across a node exchanges with the body
  /// arrives in bursts (a whole layer of nodes at once when a plate or face is aligned with
  /// the lattice); it is charged spread evenly over this many steps (same impulse, a lag of
  /// (n - 1)/2 steps), its continuous counterpart being in the link sums. 1: not spread.
  int sweptSpreadSteps = 16;
};

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class MovingBodies {
 public:
  using Mem = typename ExecSpace::memory_space;
  using field_type = kernels::PdfField<T, Mem>;

  /// periodic[d]: both faces of axis d periodic (links' second nodes wrap there).
  MovingBodies(const geometry::LatticeFrame& frame, const std::array<bool, 3>& periodic, double rho0_kgm3,
               std::vector<BodySpec> bodies, const ExecSpace& space = ExecSpace{}, const PlateTreatment& plates = {})
      : frame_(frame), space_(space), periodic_(periodic), rho0_(rho0_kgm3), bodies_(std::move(bodies)),
        plates_(plates) {
    if (bodies_.size() > std::size_t(kernels::kMaxBodies)) throw std::invalid_argument("too many bodies");
    if (!(plates_.edgeBlend_cells >= 0) || plates_.sweptSpreadSteps < 1)
      throw std::invalid_argument("MovingBodies: plate edge blend must be >= 0 and swept spreading >= 1 step");
    mask_ = Kokkos::View<std::uint8_t*, Mem>("wingbeat::solidMask", frame.box.cells());
    oldMask_ = Kokkos::View<std::uint8_t*, Mem>("wingbeat::solidMaskOld", frame.box.cells());
    bool anyPlate = false;
    for (const auto& b : bodies_) anyPlate = anyPlate || !b.shape.closed();
    if (anyPlate) plateSide_ = Kokkos::View<std::uint8_t*, Mem>("wingbeat::plateSide", frame.box.cells());
    for (const auto& b : bodies_) {
      device_.push_back(b.shape.template toDevice<Mem>());
      plateEdges_.push_back(geometry::makePlateEdgeGrid(device_.back(), plates_.edgeBlend_cells * frame.dx_m));
    }
    // initial solid cells (not charged to the body)
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const auto m = bodies_[b].motion(0.0);
      geometry::updateSolidMask(space_, device_[b], m.pod(), m.pod(), frame_, bodies_[b].shape.band(m.pose, frame_),
                                mask_);  // marks, uncovers nothing
      previous_.push_back(m);
    }
    Kokkos::parallel_for("wingbeat::ClearUncovered", Kokkos::RangePolicy<ExecSpace>(space_, 0, frame.box.cells()),
                         ClearBit{mask_, std::uint8_t(geometry::kUncovered)});
    Kokkos::deep_copy(oldMask_, mask_);
    growLinks(1 << 14);
    loads_.resize(bodies_.size());
    swept_.assign(bodies_.size() * plates_.sweptSpreadSteps * 6, 0.0);
  }

  const geometry::LatticeFrame& frame() const { return frame_; }
  int linkCount() const { return lastLinkCount_; }
  const std::vector<BodyLoadsSI>& loads() const { return loads_; }
  const Kokkos::View<std::uint8_t*, Mem>& solidMask() const { return mask_; }
  std::size_t bodyCount() const { return bodies_.size(); }

  /// Refill and links only in the block's planes lo <= c < hi of axis `axis` (default z, the
  /// block's third axis); the other planes are another process's (their masks and plate sides
  /// are still kept).
  void setOwnedPlanes(int lo, int hi, int axis = 2) {
    ownAxis_ = axis;
    own_[0] = lo;
    own_[1] = hi;
  }
  /// Called in every prepare() on the per-body sums (kLoadValuesPerBody doubles per body,
  /// lattice units); it must replace them by their sum over the processes of the block.
  void setLoadReduction(std::function<void(double*, int)> sum) { reduce_ = std::move(sum); }
  /// Called in every prepare() on the state between the refill and the bounce-back values
  /// (a decomposed block brings its ghost planes up to date there).
  void setAfterRefill(std::function<void(field_type&)> hook) { afterRefill_ = std::move(hook); }
  static constexpr int kLoadValuesPerBody = 16;
  /// bandsAt widened by `margin` cells along the axes other than `cut` and clipped to the
  /// frame's block (the cut axis as it is, so an empty band stays empty): the cells a block
  /// decomposed along `cut` copies near the bodies, since the refill and the bounce-back read
  /// one cell beyond the band (src/parallel/mpi/).
  geometry::Band nearBandsAt(double t_s, const geometry::LatticeFrame& frame, int margin, int cut = 2) const {
    geometry::Band b = bandsAt(t_s, frame);
    const int n[3] = {frame.box.nx, frame.box.ny, frame.box.nz};
    for (int d = 0; d < 3; ++d) {
      if (d == cut) continue;
      b.lo[d] = std::max(0, b.lo[d] - margin);
      b.hi[d] = std::min(n[d], std::max(b.lo[d], b.hi[d] + margin));
    }
    return b;
  }
  /// The cells near the bodies at t_s in `frame` (another block, e.g. the whole of a
  /// decomposed one): the smallest box holding every body's band (Shape::band), empty if none.
  geometry::Band bandsAt(double t_s, const geometry::LatticeFrame& frame) const {
    geometry::Band u;
    bool any = false;
    for (const auto& b : bodies_) {
      const geometry::Band bd = b.shape.band(b.motion(t_s).pose, frame);
      if (bd.empty()) continue;
      for (int d = 0; d < 3; ++d) {
        u.lo[d] = any ? std::min(u.lo[d], bd.lo[d]) : bd.lo[d];
        u.hi[d] = any ? std::max(u.hi[d], bd.hi[d]) : bd.hi[d];
      }
      any = true;
    }
    return u;
  }

  /// Bodies at their pose of t_s: masks, links, bounce-back values and the loads at t_s, from
  /// `state` (the post-collision state the next pull step reads). Call scatter() next.
  void prepare(field_type& state, double t) {
    kernels::PhaseScope timedLoads(kernels::Phase::Loads);  // host work and round trips not timed below
    kernels::BodyLoadFrame lf;
    double extra[kernels::kMaxBodies][6] = {};
    moveBodies(state, t, lf, extra);
    if (afterRefill_) afterRefill_(state);
    findAllLinks();
    kernels::BodyLoads bl[kernels::kMaxBodies];
    {
      kernels::PhaseScope timed(kernels::Phase::BounceBack);  // bounce values and the fused load reduction
      kernels::bounceValues<T>(space_, state, links_, fb_, lf, bl);
    }
    reduceLoads(bl, extra);
    spreadSwept(extra);
    publishLoads(bl, extra);
  }

  /// The bounce-back values of the last prepare() into the source copy `a` of the pull step.
  void scatter(field_type& a) {
    kernels::PhaseScope timed(kernels::Phase::BounceBack);
    kernels::scatterBounceValues<T>(space_, a, links_, fb_);
  }

  Eigen::Vector3d toCells(const Eigen::Vector3d& X_m) const {
    return Eigen::Vector3d((X_m[0] - frame_.origin_m[0]) / frame_.dx_m, (X_m[1] - frame_.origin_m[1]) / frame_.dx_m,
                           (X_m[2] - frame_.origin_m[2]) / frame_.dx_m);
  }

  /// Saves or loads the state carried from step to step (src/run/Checkpoint.hpp): masks and
  /// plate sides, the swept-load ring and each closed body's last motion. Links, bounce-back
  /// values and loads are rebuilt by every prepare() from these and the pose.
  template <class Ar>
  void checkpoint(Ar& ar) {
    ar.view("bodies.mask", mask_);
    ar.view("bodies.maskOld", oldMask_);
    ar.view("bodies.plateSide", plateSide_);
    ar.sequence("bodies.sweptRing", swept_);
    ar.value("bodies.sweptStep", sweptStep_);
    const auto eigen = [&ar](const std::string& name, auto& x) { ar.raw(name, x.data(), sizeof(double) * x.size()); };
    for (std::size_t b = 0; b < previous_.size(); ++b) {
      auto& m = previous_[b];
      const std::string p = "bodies.previous" + std::to_string(b);
      eigen(p + ".rotation", m.pose.rotation);
      eigen(p + ".translation", m.pose.translation_m);
      eigen(p + ".velocity", m.velocity_mps);
      eigen(p + ".omega", m.omega_radps);
      eigen(p + ".reference", m.reference_m);
    }
  }

 private:
  /// Every body to its pose of t_s: band, solid mask or plate side, and the refill of the
  /// nodes it uncovered or swept (their momentum into `extra`, lattice units); the load frame.
  void moveBodies(field_type& state, double t, kernels::BodyLoadFrame& lf, double (&extra)[kernels::kMaxBodies][6]) {
    lf.count = int(bodies_.size());
    motions_.clear();
    bands_.clear();
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      motions_.push_back(bodies_[b].motion(t));
      const auto& m = motions_.back();
      bands_.push_back(bodies_[b].shape.band(m.pose, frame_));
      const Eigen::Vector3d o = toCells(m.reference_m);
      const Eigen::Vector3d n = m.pose.rotation.col(0);
      for (int d = 0; d < 3; ++d) {
        lf.origin[b][d] = o[d];
        lf.normal[b][d] = bodies_[b].shape.closed() ? 0.0 : n[d];
      }
      kernels::PhaseScope timedRefill(kernels::Phase::Refill);
      const kernels::RigidVelocity rv = latticeVelocity(m, o);
      if (bodies_[b].shape.closed())
        refillClosed(state, b, rv, extra[b]);
      else
        refillPlate(state, b, rv, extra[b]);
    }
  }
  /// Closed body b: two-pose solid mask (the mask is shared, so only cells of this body can be
  /// uncovered: an inverted body's band covers the other bodies' solid cells), then refill.
  void refillClosed(field_type& state, std::size_t b, const kernels::RigidVelocity& rv, double* extra) {
    const auto& m = motions_[b];
    const auto& bd = bands_[b];
    copyBand(bd);
    geometry::updateSolidMask(space_, device_[b], previous_[b].pod(), m.pod(), frame_, bd, mask_);
    previous_[b] = m;
    const geometry::Band own = owned(bd);
    kernels::coverUncover<T>(space_, state, Kokkos::View<const std::uint8_t*, Mem>(oldMask_), mask_,
                             std::uint8_t(geometry::kSolid), std::uint8_t(geometry::kUncovered), rv, own.lo, own.hi, extra);
    clearOutsideOwned(bd);
  }
  /// Plate b: nodes swept across it are rebuilt on their new side.
  void refillPlate(field_type& state, std::size_t b, const kernels::RigidVelocity& rv, double* extra) {
    const auto& bd = bands_[b];
    const auto xf = geometry::LatticeTransform::make(motions_[b].pod(), frame_);
    geometry::updatePlateSide(space_, device_[b], xf, frame_, bd, plateSide_, mask_);
    const geometry::Band own = owned(bd);
    kernels::coverUncover<T>(space_, state, Kokkos::View<const std::uint8_t*, Mem>(oldMask_), mask_,
                             std::uint8_t(geometry::kSolid), std::uint8_t(geometry::kUncovered), rv, own.lo, own.hi, extra,
                             geometry::PlateConnected<Mem>{device_[b], xf});
    clearOutsideOwned(bd);
  }
  /// A band limited to the owned planes.
  geometry::Band owned(const geometry::Band& b) const {
    geometry::Band o = b;
    const int a = ownAxis_;
    o.lo[a] = std::max(b.lo[a], own_[0]);
    o.hi[a] = std::max(o.lo[a], std::min(b.hi[a], own_[1]));
    return o;
  }
  /// Clears the uncovered flags that the refill left in the band's planes owned by other
  /// processes (their owners refill those cells).
  void clearOutsideOwned(const geometry::Band& b) {
    const int a = ownAxis_;
    const std::pair<int, int> outside[2] = {{b.lo[a], std::min(b.hi[a], own_[0])},
                                            {std::max(b.lo[a], own_[1]), b.hi[a]}};
    for (const auto& [c0, c1] : outside) {
      geometry::Band part = b;
      part.lo[a] = c0;
      part.hi[a] = c1;
      if (part.empty()) continue;
      auto m = mask_;
      const kernels::Box box = frame_.box;
      Kokkos::parallel_for("wingbeat::ClearForeignUncovered",
                           Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                               space_, {part.lo[0], part.lo[1], part.lo[2]}, {part.hi[0], part.hi[1], part.hi[2]}),
                           KOKKOS_LAMBDA(int i, int j, int k) {
                             const auto c = box.index(i, j, k);
                             m(c) = std::uint8_t(m(c) & ~std::uint8_t(geometry::kUncovered));
                           });
    }
  }
  /// Sums the per-process loads over the processes of the block (setLoadReduction): the
  /// kLoadValuesPerBody sums of each body are gathered into one buffer, reduced, put back.
  void reduceLoads(kernels::BodyLoads* bl, double (&extra)[kernels::kMaxBodies][6]) const {
    if (!reduce_) return;
    constexpr int K = kLoadValuesPerBody;
    double v[kernels::kMaxBodies * K];
    const auto sums = [&](std::size_t b) {
      auto& l = bl[b];
      return std::array<double*, K>{&l.force[0],  &l.force[1],  &l.force[2],  &l.moment[0],       &l.moment[1],
                                    &l.moment[2], &l.normalForce, &l.normalMoment[0], &l.normalMoment[1],
                                    &l.normalMoment[2], &extra[b][0], &extra[b][1], &extra[b][2], &extra[b][3],
                                    &extra[b][4], &extra[b][5]};
    };
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      for (int k = 0; k < K; ++k) v[b * K + k] = *sums(b)[k];
    reduce_(v, int(bodies_.size()) * K);
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      for (int k = 0; k < K; ++k) *sums(b)[k] = v[b * K + k];
  }
  /// Links of every body at its current pose, the list regrown when it overflows.
  void findAllLinks() {
    for (;;) {
      geometry::resetLinks(space_, links_);
      geometry::FindLinksOptions<Mem> opt;
      opt.solidMask = mask_;
      opt.plateEdgeBlend_cells = plates_.edgeBlend_cells;
      for (int d = 0; d < 3; ++d) opt.periodic[d] = periodic_[d];
      {
        kernels::PhaseScope timed(kernels::Phase::Links);
        for (std::size_t b = 0; b < bodies_.size(); ++b) {
          opt.plateEdges = plateEdges_[b];
          geometry::findLinks(space_, device_[b], motions_[b].pod(), frame_, int(b), owned(bands_[b]), links_, opt);
        }
      }
      int count = 0, overflow = 0;
      Kokkos::deep_copy(count, links_.count);
      Kokkos::deep_copy(overflow, links_.overflow);
      lastLinkCount_ = count;
      if (!overflow) return;
      growLinks(2 * count);
    }
  }
  /// Link sums plus the swept charge, lattice units -> N and N m.
  void publishLoads(const kernels::BodyLoads* bl, const double (&extra)[kernels::kMaxBodies][6]) {
    const double fScale = rho0_ * std::pow(frame_.dx_m, 4) / (frame_.dt_s * frame_.dt_s);  // N per lattice force
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      BodyLoadsSI& L = loads_[b];
      for (int d = 0; d < 3; ++d) {
        L.force_N[d] = (bl[b].force[d] + extra[b][d]) * fScale;
        L.sweptForce_N[d] = extra[b][d] * fScale;
        L.moment_Nm[d] = (bl[b].moment[d] + extra[b][3 + d]) * fScale * frame_.dx_m;
        L.normalMoment_Nm[d] = bl[b].normalMoment[d] * fScale * frame_.dx_m;
      }
      L.normalForce_N = bl[b].normalForce * fScale;
    }
  }

  struct ClearBit {
    Kokkos::View<std::uint8_t*, Mem> m;
    std::uint8_t bit;
    KOKKOS_INLINE_FUNCTION void operator()(int c) const { m(c) = std::uint8_t(m(c) & ~bit); }
  };
  /// The rigid velocity field of a body in lattice units about x_O (cells).
  kernels::RigidVelocity latticeVelocity(const geometry::RigidMotion& m, const Eigen::Vector3d& o) const {
    kernels::RigidVelocity rv;
    for (int d = 0; d < 3; ++d) {
      rv.v[d] = m.velocity_mps[d] * frame_.dt_s / frame_.dx_m;
      rv.omega[d] = m.omega_radps[d] * frame_.dt_s;
      rv.origin[d] = o[d];
    }
    return rv;
  }
  /// Replaces this step's swept loads by their mean over the last sweptSpreadSteps steps.
  void spreadSwept(double extra[][6]) {
    const int n = plates_.sweptSpreadSteps;
    const int slot = int(sweptStep_++ % n);
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      for (int d = 0; d < 6; ++d) {
        swept_[(b * n + slot) * 6 + d] = extra[b][d];
        double m = 0;
        for (int k = 0; k < n; ++k) m += swept_[(b * n + k) * 6 + d];
        extra[b][d] = m / n;
      }
  }
  void growLinks(int capacity) {
    links_ = kernels::BoundaryLinks<Mem>(std::max(capacity, 1024), "wingbeat::links");
    fb_ = Kokkos::View<T*, Mem>("wingbeat::linkValues", links_.capacity());
  }
  void copyBand(const geometry::Band& b) {
    if (b.empty()) return;
    auto src = mask_;
    auto dst = oldMask_;
    const kernels::Box box = frame_.box;
    Kokkos::parallel_for("wingbeat::CopyMaskBand",
                         Kokkos::MDRangePolicy<ExecSpace, Kokkos::Rank<3, Kokkos::Iterate::Left>>(
                             space_, {b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}),
                         KOKKOS_LAMBDA(int i, int j, int k) { dst(box.index(i, j, k)) = src(box.index(i, j, k)); });
  }

  geometry::LatticeFrame frame_;
  ExecSpace space_;
  std::array<bool, 3> periodic_;
  double rho0_;
  std::vector<BodySpec> bodies_;
  PlateTreatment plates_;
  std::vector<geometry::DeviceShape<Mem>> device_;
  std::vector<geometry::PlateEdgeGrid<Mem>> plateEdges_;  ///< plates' outline edge lists (links)
  Kokkos::View<std::uint8_t*, Mem> mask_, oldMask_, plateSide_;
  kernels::BoundaryLinks<Mem> links_;
  Kokkos::View<T*, Mem> fb_;
  std::vector<BodyLoadsSI> loads_;
  std::vector<geometry::RigidMotion> motions_;  ///< per-step scratch (kept to avoid reallocation)
  std::vector<geometry::RigidMotion> previous_;  ///< each body's motion at its last mask update
  std::vector<geometry::Band> bands_;
  int lastLinkCount_ = 0;
  std::vector<double> swept_;  ///< (body, slot, 6) ring of the last swept loads
  std::int64_t sweptStep_ = 0;
  int own_[2] = {0, INT_MAX};  ///< owned planes [lo, hi) of the block's axis ownAxis_
  int ownAxis_ = 2;
  std::function<void(double*, int)> reduce_;  ///< sum over processes (decomposed blocks)
  std::function<void(field_type&)> afterRefill_;  ///< ghost update of decomposed blocks
};

}  // namespace wingbeat
