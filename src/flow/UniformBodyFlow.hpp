// Implements: a uniform-grid flow with moving rigid bodies, advanced step by step: the bodies'
// masks, links, bounce-back values and loads at t_n (src/flow/MovingBodies.hpp), then the bulk
// stream-collide with face boundaries (kernels/stream/UniformLattice.hpp) and an optional absorbing
// layer along the non-periodic faces (kernels/boundary/Sponge.hpp, fused into the collision).
// Loads in SI: force [N] and moment about the body's reference point x_O [N m], lattice frame.
// Test: tests/validation/test_MovingBodies.cpp
#pragma once
#include <Eigen/Dense>
#include <Kokkos_Core.hpp>
#include <array>
#include <vector>
#include "src/flow/MovingBodies.hpp"
#include "kernels/stream/UniformLattice.hpp"
#include "kernels/boundary/Sponge.hpp"

namespace wingbeat {

template <class T, class ExecSpace = Kokkos::DefaultExecutionSpace>
class UniformBodyFlow {
 public:
  using Mem = typename ExecSpace::memory_space;
  using Lattice = kernels::UniformLattice<T, ExecSpace>;

  UniformBodyFlow(const geometry::LatticeFrame& frame, const kernels::FaceSet& faces, kernels::CollisionKind collision,
           double tau, double rho0_kgm3, std::vector<BodySpec> bodies, const PlateTreatment& plates = {})
      : frame_(frame), lat_(frame.box, faces, collision),
        coupling_(frame, periodicAxes(faces), rho0_kgm3, std::move(bodies), lat_.space(), plates) {
    params_.omega = T(1.0 / tau);
  }

  Lattice& lattice() { return lat_; }
  const geometry::LatticeFrame& frame() const { return frame_; }
  double time_s() const { return double(step_) * frame_.dt_s; }
  std::int64_t steps() const { return step_; }
  int linkCount() const { return coupling_.linkCount(); }
  const std::vector<BodyLoadsSI>& loads() const { return coupling_.loads(); }
  const Kokkos::View<std::uint8_t*, Mem>& solidMask() const { return coupling_.solidMask(); }
  kernels::CollisionParams<T>& params() { return params_; }
  /// Absorbing layer along the non-periodic faces, applied after every step (cells = 0: none).
  void setSponge(const kernels::SpongeSpec& spec) {
    std::vector<int> cells;
    std::vector<double> sigma;
    kernels::spongeCells(frame_.box, lat_.faces(), spec, cells, sigma);
    spongeCellCount_ = cells.size();
    lat_.setSponge(kernels::makeSpongeProfile<T, Mem>(frame_.box, lat_.faces(), spec));
  }
  std::size_t spongeCellCount() const { return spongeCellCount_; }
  /// A precomputed layer (a decomposed block's cut of the global one, src/parallel/mpi/).
  void setSpongeProfile(const kernels::SpongeProfile<T, Mem>& profile) { lat_.setSponge(profile); }
  /// The moving bodies (a decomposed block limits them to its own planes).
  MovingBodies<T, ExecSpace>& bodies() { return coupling_; }

  /// Uniform initial state at velocity u (m/s, lattice frame) and rho0.
  void initialiseUniform(const Eigen::Vector3d& u_mps) {
    const double s = frame_.dt_s / frame_.dx_m;
    const double u[3] = {u_mps[0] * s, u_mps[1] * s, u_mps[2] * s};
    kernels::initUniform<T>(lat_.space(), lat_.state(), 1.0, u);
  }

  /// One time step t_n -> t_n + dt with the bodies at their pose of t_n.
  void step() {
    prepare();
    advance();
  }

  /// First half of a step: bodies at their pose of t_n, masks, links, bounce-back values and
  /// the loads at t_n (available from loads() afterwards). Call advance() next.
  void prepare() {
    coupling_.prepare(lat_.state(), time_s());
    prepared_ = true;
  }

  /// Second half: the bounce-back values go where the pull step reads them, then the bulk
  /// step t_n -> t_n + dt.
  void advance() {
    if (!prepared_) throw std::logic_error("UniformBodyFlow::advance() without prepare()");
    lat_.step(params_, [&](typename Lattice::field_type& a) { coupling_.scatter(a); });
    prepared_ = false;
    ++step_;
  }

  /// advance() by plane ranges (UniformLattice::stepPlanes; lattice().stepsPlanes() only).
  void advancePlanes(const std::vector<std::pair<int, int>>& parts,
                     const std::function<void(std::size_t, typename Lattice::field_type&)>& afterPart) {
    if (!prepared_) throw std::logic_error("UniformBodyFlow::advance() without prepare()");
    lat_.stepPlanes(params_, [&](typename Lattice::field_type& a) { coupling_.scatter(a); }, parts, afterPart);
    prepared_ = false;
    ++step_;
  }

  Eigen::Vector3d toCells(const Eigen::Vector3d& X_m) const { return coupling_.toCells(X_m); }

  /// Saves or loads the state between steps (src/run/Checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    if (prepared_) throw std::logic_error("UniformBodyFlow::checkpoint between prepare() and advance()");
    lat_.checkpoint(ar);
    coupling_.checkpoint(ar);
    ar.value("flow.step", step_);
  }

 private:
  static std::array<bool, 3> periodicAxes(const kernels::FaceSet& faces) {
    std::array<bool, 3> p{};
    for (int d = 0; d < 3; ++d)
      p[d] = faces.kind[2 * d] == kernels::FaceKind::Periodic && faces.kind[2 * d + 1] == kernels::FaceKind::Periodic;
    return p;
  }

  geometry::LatticeFrame frame_;
  Lattice lat_;
  MovingBodies<T, ExecSpace> coupling_;
  kernels::CollisionParams<T> params_;
  std::size_t spongeCellCount_ = 0;
  std::int64_t step_ = 0;
  bool prepared_ = false;
};

}  // namespace wingbeat
