// Implements: the lattice-Boltzmann aerodynamic backend of the coupled simulation
// (coupling::AerodynamicBackend): the wing as a zero-thickness plate in a flow with moving
// bodies (Flow = UniformBodyFlow, one uniform grid, or NestedBodyFlow, the wing on the finest
// level of nested grids; both offer prepare / loads / advance per finest step), posed by
// the wing state of the coupling, R = Rz(phi) Ry(theta) about the rotation point O, angular
// velocity [E1] omega = phi' e_Z + theta' e_y. Sequence per coupling step (MODEL.md §11):
// loads(t_n, state_n) poses the plate at t_n and returns the momentum-exchange loads at t_n
// (force in F0 = lattice frame; moment about O and the plate-normal part in Fb); the driver's
// onStep hook then calls advance(), the flow step t_n -> t_n+1 with that pose.
// Units: SI at the interface. Test: tests/validation/test_MovingBodies.cpp
#pragma once
#include <memory>
#include "coupling/aero/AerodynamicBackend.hpp"
#include "geometry/Planform.hpp"
#include <functional>
#include "src/flow/UniformBodyFlow.hpp"

namespace wingbeat {

template <class T, class Flow = UniformBodyFlow<T>>
class LbmWingBackend final : public coupling::AerodynamicBackend {
 public:
  /// makeFlow builds the flow around the given wing body (its motion reads this backend).
  LbmWingBackend(const geometry::Planform& planform, const Eigen::Vector3d& rotationPoint_m,
                 const std::function<std::unique_ptr<Flow>(BodySpec)>& makeFlow)
      : O_(rotationPoint_m) {
    flow_ = makeFlow(BodySpec{geometry::Shape::plate(planform), [this](double) { return motion(); }});
    flow_->initialiseUniform(Eigen::Vector3d::Zero());
  }
  /// One uniform grid.
  LbmWingBackend(const geometry::Planform& planform, const geometry::LatticeFrame& frame, const kernels::FaceSet& faces,
                 kernels::CollisionKind collision, double tau, double rho0_kgm3, const Eigen::Vector3d& rotationPoint_m,
                 const PlateTreatment& plates = {})
      : LbmWingBackend(planform, rotationPoint_m, [&](BodySpec wing) {
          return std::make_unique<Flow>(frame, faces, collision, tau, rho0_kgm3, std::vector<BodySpec>{std::move(wing)},
                                        plates);
        }) {}

  coupling::AeroLoads loads(double, const coupling::WingState& s) override {
    state_ = s;
    flow_->prepare();
    const auto& L = flow_->loads()[0];
    const Eigen::Matrix3d Rt = pose().rotation.transpose();
    coupling::AeroLoads a;
    a.force_F0_N = L.force_N;
    a.moment_Fb_Nm = Rt * L.moment_Nm;
    a.pressureForce_Fb_N = Eigen::Vector3d(L.normalForce_N, 0, 0);
    a.pressureMoment_Fb_Nm = Rt * L.normalMoment_Nm;
    return a;
  }
  /// The flow step t_n -> t_n+1 (call from the driver's onStep hook).
  void advance() { flow_->advance(); }
  std::string name() const override { return "lbm"; }
  Flow& flow() { return *flow_; }
  /// Saves or loads the flow and the last wing state (src/run/Checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    flow_->checkpoint(ar);
    ar.value("wing.state", state_);
  }

 private:
  geometry::Pose pose() const { return geometry::Pose::fromEulerZYX(state_.phi_rad, state_.theta_rad, 0.0, O_); }
  geometry::RigidMotion motion() const {
    const geometry::Pose p = pose();
    const Eigen::Vector3d eY = Eigen::AngleAxisd(state_.phi_rad, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d omega = state_.phiDot_rad_s * Eigen::Vector3d::UnitZ() + state_.thetaDot_rad_s * eY;
    return geometry::RigidMotion(p, Eigen::Vector3d::Zero(), omega);
  }
  Eigen::Vector3d O_;
  coupling::WingState state_;
  std::unique_ptr<Flow> flow_;
};

}  // namespace wingbeat
