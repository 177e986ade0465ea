// Implements: the passive pitching equation [E6] of MODEL.md §5,
//   (J_y + I_a) thetaDDot = M_ae,y + M_h(theta, t) - J_yz phiDDot cos(theta) + (1/2) J_y phiDot^2 sin(2 theta),
// (linear hinge: M_h = -k_h theta; I_a = 0 unless the backend declares added inertia, AeroLoads.hpp),
// written as the first-order system [E15] and advanced one step dt by the scheme chosen in
// PitchScheme.hpp; [E16] is `heun-frozen` exactly. phi, phiDot, phiDDot come from the flapping
// signal. Modes: active (theta, thetaDot, thetaDDot from the pitching signal), passive, vacuum
// (M_ae = 0 whatever is passed). The last few (t, theta, thetaDot, thetaDDot) are kept, with
// thetaDDot_n from the equation of motion at t_n with the load at t_n (for rk4: its first stage).
// Units: SI (s, rad, N m, kg m^2). Test: tests/coupling/test_PitchDynamics.cpp
#pragma once
#include <deque>
#include <functional>
#include "coupling/kinematics/AngleSignal.hpp"
#include "coupling/hinge/Hinge.hpp"
#include "coupling/pitch/MassProperties.hpp"
#include "coupling/pitch/PitchScheme.hpp"

namespace wingbeat::coupling {

/// Aerodynamic pitch moment about O (body y) without its added-inertia part -I_a thetaDDot.
struct PitchLoad {
  double moment_Nm = 0;
  double addedInertia_kgm2 = 0;
};

/// M(t, theta, thetaDot) for rk4 stages.
using PitchMomentCallback = std::function<PitchLoad(double t_s, double theta_rad, double thetaDot_rad_s)>;

struct PitchSample {
  double t_s = 0, theta_rad = 0, thetaDot_rad_s = 0, thetaDDot_rad_s2 = 0;
};

struct PitchDynamicsConfig {
  MassProperties mass;
  HingePtr hinge;
  AngleSignalPtr flapping;
  AngleSignalPtr pitching;  ///< active mode only
  PitchScheme scheme = PitchScheme::HeunFrozen;
  PitchMode mode = PitchMode::Passive;
};

class PitchDynamics {
 public:
  static constexpr std::size_t kHistory = 4;

  /// Passive/vacuum: start at (t0, theta0, thetaDot0). Active: theta0, thetaDot0 are ignored and
  /// taken from the pitching signal.
  PitchDynamics(PitchDynamicsConfig config, double t0_s, double theta0_rad, double thetaDot0_rad_s);

  /// Right-hand side of [E6]: thetaDDot at (t, theta, thetaDot) for the given load (active: the
  /// prescribed thetaDDot; vacuum: load ignored).
  double acceleration(double t_s, double theta_rad, double thetaDot_rad_s, const PitchLoad& load) const;

  /// Advances from t_n to t_n + dt. loadAtTn is the backend's load at t_n (used by heun-frozen and
  /// predictor-corrector); rk4 calls `moment` at its stages (it may be empty in vacuum/active mode).
  void step(double dt_s, const PitchLoad& loadAtTn, const PitchMomentCallback& moment = {});

  double t_s() const { return t_; }
  double theta_rad() const { return theta_; }
  double thetaDot_rad_s() const { return thetaDot_; }
  /// Samples of the last steps, oldest first (each pushed when its step is taken).
  const std::deque<PitchSample>& history() const { return history_; }
  const PitchDynamicsConfig& config() const { return cfg_; }
  /// Saves or loads the ODE state, its history and the held (frozen) load of the last step
  /// (archive of src/run/Checkpoint.hpp).
  template <class Ar>
  void checkpoint(Ar& ar) {
    ar.value("pitch.t", t_);
    ar.value("pitch.theta", theta_);
    ar.value("pitch.thetaDot", thetaDot_);
    ar.sequence("pitch.history", history_);
    ar.value("pitch.havePrevLoad", havePrevLoad_);
    ar.value("pitch.prevLoadT", prevLoadT_s_);
    ar.value("pitch.prevLoad", prevLoad_);
  }

 private:
  double restoring(double t_s, double theta_rad) const;  ///< everything in [E6] except M_ae, as a moment

  PitchDynamicsConfig cfg_;
  double t_, theta_, thetaDot_;
  std::deque<PitchSample> history_;
  bool havePrevLoad_ = false;
  double prevLoadT_s_ = 0;
  PitchLoad prevLoad_;
};

}  // namespace wingbeat::coupling
