// Implements: backend-agnostic time marching of the coupled flow/pitch problem (MODEL.md §11).
// Step n -> n+1 (t_n = t_0 + n dt):
//   1. kinematics phi, phiDot, phiDDot at t_n (and theta in active mode);
//   2. loads at t_n from the backend for the pose and motion at t_n (not called in vacuum mode).
//      If the backend declares added pitch inertia I_a, thetaDDot_n is solved with it on the
//      left of [E6] and the backend is asked once more with that thetaDDot_n (exact: its loads
//      are affine in thetaDDot), so the recorded loads and thetaDDot agree;
//   3. thetaDDot_n from [E6] with the loads at t_n; derived quantities; a row of the time series
//      every `recordEvery` steps (and at the last step);
//   4. the pitch is advanced to t_{n+1} by the chosen scheme (rk4 queries the backend at its
//      stages, so it needs a stateless backend in passive mode);
//   5. the onStep hooks run with the step's data: this is where a flow solver advances its
//      flow from t_n to t_{n+1} with the wing pose of t_n (MODEL.md §11).
// run() marches from t_0 to t_end (the number of steps is round((t_end - t_0)/dt)); advance()
// does one step for callers that drive the loop themselves.
// Units: SI. Test: tests/coupling/test_FsiDriver.cpp
#pragma once
#include <functional>
#include <memory>
#include <vector>
#include "coupling/aero/AerodynamicBackend.hpp"
#include "coupling/DerivedQuantities.hpp"
#include "coupling/pitch/PitchDynamics.hpp"
#include "coupling/TimeSeries.hpp"

namespace wingbeat::coupling {

struct FsiSetup {
  MassProperties mass;
  HingePtr hinge;           ///< passive and vacuum modes
  AngleSignalPtr flapping;  ///< phi(t)
  AngleSignalPtr pitching;  ///< theta(t), active mode only
  PitchScheme scheme = PitchScheme::HeunFrozen;
  PitchMode mode = PitchMode::Passive;
  double theta0_rad = 0, thetaDot0_rad_s = 0;  ///< passive/vacuum initial state
  double t0_s = 0;
  double tEnd_s = 0;
  double dt_s = 0;
  int recordEvery = 1;
  CopReference cop;         ///< R and c_max for yHat_cp, zHat_cp
  double gravity_m_s2 = kGravity_m_s2;
};

/// What a hook sees after step n: the state, loads and derived quantities at t_n and the
/// pitch state reached at t_{n+1}.
struct StepInfo {
  long step = 0;
  double t_s = 0, dt_s = 0;
  WingState state;
  AeroLoads loads;
  DerivedQuantities derived;
  double thetaNext_rad = 0, thetaDotNext_rad_s = 0;
};

using StepHook = std::function<void(const StepInfo&)>;

class FsiDriver {
 public:
  /// backend may be null in vacuum mode only. Active mode needs no hinge (P_hg, V are then 0).
  FsiDriver(FsiSetup setup, std::shared_ptr<AerodynamicBackend> backend);

  void onStep(StepHook hook) { hooks_.push_back(std::move(hook)); }

  /// Marches to t_end and returns the recorded series.
  const TimeSeries& run();
  /// One step n -> n+1 (records the row of t_n if due). Returns false once t_end is reached
  /// (the row of t_end is then recorded and nothing is advanced).
  bool advance();

  long stepsTaken() const { return n_; }
  long totalSteps() const { return nSteps_; }
  const TimeSeries& series() const { return series_; }
  const PitchDynamics& pitch() const { return pitch_; }
  const FsiSetup& setup() const { return setup_; }
  /// Saves or loads the marching state (src/run/Checkpoint.hpp: ar.value, ar.sequence): the
  /// pitch state and history, the rows recorded so far and the step counter. The number of
  /// steps to run stays the setup's, so a continued run may be longer.
  template <class Ar>
  void checkpoint(Ar& ar) {
    pitch_.checkpoint(ar);
    series_.checkpoint(ar);
    ar.value("driver.step", n_);
    ar.value("driver.done", done_);
  }

 private:
  WingState stateAt(double t_s, double theta_rad, double thetaDot_rad_s, double thetaDDot_rad_s2) const;

  FsiSetup setup_;
  std::shared_ptr<AerodynamicBackend> backend_;
  PitchDynamics pitch_;
  HingePtr derivedHinge_;  ///< the setup's hinge, or a zero-stiffness one (active runs without hinge)
  std::vector<StepHook> hooks_;
  TimeSeries series_;
  long n_ = 0, nSteps_ = 0;
  bool done_ = false;
};

}  // namespace wingbeat::coupling
