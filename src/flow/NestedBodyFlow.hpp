// Implements: moving rigid bodies on the finest level of a static refined hierarchy (the
// analogue of the overset body grid of the published study): kernels/refinement/GridHierarchy.hpp
// advances the levels by recursive sub-cycling, and before every finest step the bodies'
// masks, links, bounce-back values and loads are computed on the finest block
// (src/flow/MovingBodies.hpp) at the finest level's time. The bodies must stay inside the finest
// level's active region with their link band (the body + 2 cells; checked at t = 0; keeping
// moving bodies inside is the layout's job, src/flow/layout/NestedLayout.hpp).
// Level 0 carries the face boundaries and the sponge.
// Units: SI at the interface (level-0 dx, dt; finest dx/2^(L-1), dt/2^(L-1)).
// Test: tests/validation/test_RefinedSphere.cpp
#pragma once
#include <Eigen/Dense>
#include <array>
#include <Kokkos_Core.hpp>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>
#include "kernels/lattice/Macroscopic.hpp"
#include "kernels/refinement/GridHierarchy.hpp"
#include "src/flow/MovingBodies.hpp"

namespace wingbeat {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class NestedBodyFlow {
 public:
  using Hierarchy = kernels::refinement::GridHierarchy<T, ExecSpace>;
  using field_type = typename Hierarchy::field_type;

  /// origin0_m: position of level-0 cell (0,0,0)'s centre; dx0_m, dt0_s: level-0 spacing and step.
  /// checkInside = false: the bodies may leave the block (a rank's part of a decomposed hierarchy,
  /// whose caller checks the whole one).
  NestedBodyFlow(const kernels::refinement::HierarchySpec& spec, const Eigen::Vector3d& origin0_m, double dx0_m,
                 double dt0_s, double rho0_kgm3, std::vector<BodySpec> bodies, const PlateTreatment& plates = {},
                 bool checkInside = true)
      : h_(spec), origin0_(origin0_m), dx0_(dx0_m), dt0_(dt0_s),
        coupling_(finestFrameOf(spec, origin0_m, dx0_m, dt0_s), std::array<bool, 3>{false, false, false}, rho0_kgm3,
                  checkInside ? inside(spec, origin0_m, dx0_m, dt0_s, std::move(bodies)) : std::move(bodies),
                  h_.space(), plates) {}
  NestedBodyFlow(const NestedBodyFlow&) = delete;
  NestedBodyFlow& operator=(const NestedBodyFlow&) = delete;

  Hierarchy& hierarchy() { return h_; }
  const Hierarchy& hierarchy() const { return h_; }
  MovingBodies<T, ExecSpace>& bodies() { return coupling_; }
  const geometry::LatticeFrame& finestFrame() const { return coupling_.frame(); }
  const std::vector<BodyLoadsSI>& loads() const { return coupling_.loads(); }
  int linkCount() const { return coupling_.linkCount(); }
  const Kokkos::View<std::uint8_t*, typename ExecSpace::memory_space>& solidMask() const { return coupling_.solidMask(); }
  /// Called with (finest step index k = 0, 1, ..., loads at t_k) before every finest step.
  std::function<void(std::int64_t, const std::vector<BodyLoadsSI>&)> onLoads;

  /// Every level at rest density and uniform velocity u [m/s].
  void initialiseUniform(const Eigen::Vector3d& u_mps) {
    const double s = dt0_ / dx0_;
    h_.initialise([&](const double*, double& rho, double u[3], double*) {
      rho = 1;
      for (int d = 0; d < 3; ++d) u[d] = u_mps[d] * s;
    });
  }
  /// One level-0 step (2^(L-1) finest steps), the bodies posed and their loads computed (and
  /// passed to onLoads) before every finest step.
  void step() {
    for (int k = 0; k < (1 << h_.finest()); ++k) {
      prepare();
      if (onLoads) onLoads(h_.finestSteps(), coupling_.loads());
      advance();
    }
  }
  double time_s() const { return double(h_.coarseSteps()) * dt0_; }

  /// Driver-paced form (as UniformBodyFlow): prepare() poses the bodies at the finest time t_k and
  /// computes the loads at t_k; advance() runs exactly one finest step t_k -> t_k+1 (and the
  /// coarser levels' steps that fall due).
  void prepare() {
    coupling_.prepare(h_.state(h_.finest()), double(h_.finestSteps()) * coupling_.frame().dt_s);
  }
  void advance() {
    h_.stepFinest([this](field_type& a) { coupling_.scatter(a); });
  }
  /// Saves or loads the state between finest steps (src/run/Checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    h_.checkpoint(ar);
    coupling_.checkpoint(ar);
  }
  /// True when every level is at the same time (between level-0 steps).
  bool levelsAligned() const { return h_.finestSteps() % (std::int64_t(1) << h_.finest()) == 0; }

  /// The finest level's frame from the spec alone (its block cell (0, 0, 0) centred as
  /// GridHierarchy::cellCentre places it).
  static geometry::LatticeFrame finestFrameOf(const kernels::refinement::HierarchySpec& spec, const Eigen::Vector3d& o,
                                              double dx0, double dt0) {
    const int L = int(spec.levels.size()) - 1, pad = L > 0 ? kernels::refinement::Nest::ghost : 0;
    const auto& n = spec.levels[L].n;
    geometry::LatticeFrame f;
    f.box = kernels::Box{n[0] + 2 * pad, n[1] + 2 * pad, n[2] + 2 * pad};
    for (int d = 0; d < 3; ++d) {
      double origin = 0;
      for (int l = 1; l <= L; ++l) origin = origin + std::ldexp(double(spec.levels[l].origin[d]), -(l - 1));
      f.origin_m[d] = o[d] + dx0 * (origin + std::ldexp(0 - pad + 0.5, -L) - 0.5);
    }
    f.dx_m = std::ldexp(dx0, -L);
    f.dt_s = std::ldexp(dt0, -L);
    return f;
  }

  /// The bodies, each inside the finest level's active region with its link band at t = 0;
  /// else std::invalid_argument.
  static std::vector<BodySpec> inside(const kernels::refinement::HierarchySpec& spec, const Eigen::Vector3d& o,
                                      double dx0, double dt0, std::vector<BodySpec> bodies) {
    const auto f = finestFrameOf(spec, o, dx0, dt0);
    const int lo = spec.levels.size() > 1 ? kernels::refinement::Nest::ghost : 0;
    for (const auto& b : bodies) {
      const auto band = b.shape.band(b.motion(0.0).pose, f);
      const int hi[3] = {f.box.nx - lo, f.box.ny - lo, f.box.nz - lo};
      for (int d = 0; d < 3; ++d)
        if (band.lo[d] < lo || band.hi[d] > hi[d])
          throw std::invalid_argument("NestedBodyFlow: a body is not inside the finest level (axis " +
                                      std::to_string(d) + "); enlarge the finest box");
    }
    return bodies;
  }

 private:
  Hierarchy h_;
  Eigen::Vector3d origin0_;
  double dx0_, dt0_;
  MovingBodies<T, ExecSpace> coupling_;
};

}  // namespace wingbeat
