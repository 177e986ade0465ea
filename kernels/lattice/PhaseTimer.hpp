// Implements: wall time per phase of a coupled LBM run (bulk stream-collide, box faces,
// sponge, interface restriction and explosion, link finding, interpolated bounce-back,
// refill, load reduction with its host round trip, pitch ODE, output, halo exchange of runs on
// several MPI ranks). Time is charged exclusively to the innermost open phase (a phase opened
// inside another pauses it), so the phases add up to at most the timed wall time; the rest is
// reported as "other".
// Off by default: a PhaseScope then costs one branch. When on, every scope boundary reads
// std::chrono::steady_clock and calls the fence given to start() (asynchronous device
// back-ends need it to charge kernels to the phase that launched them; the host OpenMP
// back-end runs kernels synchronously and its fence returns at once).
// Host-side, single-threaded (the thread that launches the kernels). Units: seconds.
// Test: tests/kernels/test_PhaseTimer.cpp
#pragma once
#include <array>
#include <chrono>
#include <cstddef>

namespace wingbeat::kernels {

enum class Phase : int {
  Bulk,
  Faces,
  Sponge,
  Restrict,
  Explode,
  Links,
  BounceBack,
  Refill,
  Loads,
  PitchOde,
  Output,
  Halo,
  Count
};
inline constexpr int kPhaseCount = int(Phase::Count);

/// Key of a phase in summary.json's "timing" and in the breakdown line.
inline constexpr const char* phaseKey(Phase p) {
  constexpr const char* k[kPhaseCount] = {"bulk",   "faces",       "sponge", "restrict", "explode", "links",
                                          "bounce_back", "refill", "loads",  "pitch_ode", "output", "halo"};
  return k[int(p)];
}

class PhaseTimer {
 public:
  using Clock = std::chrono::steady_clock;

  /// Zeroes every phase and starts timing; `fence` (may be null) waits for queued device work.
  void start(void (*fence)() = nullptr) {
    fence_ = fence;
    seconds_.fill(0.0);
    depth_ = 0;
    total_ = 0;
    on_ = true;
    begin_ = last_ = Clock::now();
  }
  /// Stops timing and freezes the total (time since start()).
  void stop() {
    if (!on_) return;
    sync();
    const auto now = Clock::now();
    charge(now);
    total_ = seconds(now - begin_);
    on_ = false;
  }
  bool on() const { return on_; }

  void enter(Phase p) {
    sync();
    const auto now = Clock::now();
    charge(now);
    if (depth_ < kMaxDepth) stack_[depth_] = p;
    ++depth_;
  }
  void leave() {
    sync();
    charge(Clock::now());
    if (depth_ > 0) --depth_;
  }

  double seconds(Phase p) const { return seconds_[int(p)]; }
  /// Timed wall time (start() to stop(); while on: to now).
  double total_s() const { return on_ ? seconds(Clock::now() - begin_) : total_; }
  double phases_s() const {
    double s = 0;
    for (double v : seconds_) s += v;
    return s;
  }
  double other_s() const { return total_s() - phases_s(); }

 private:
  static constexpr int kMaxDepth = 16;
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  void sync() const {
    if (fence_) fence_();
  }
  /// Time since the last boundary goes to the innermost open phase (none: "other").
  void charge(Clock::time_point now) {
    if (depth_ > 0) seconds_[int(stack_[(depth_ <= kMaxDepth ? depth_ : kMaxDepth) - 1])] += seconds(now - last_);
    last_ = now;
  }

  bool on_ = false;
  void (*fence_)() = nullptr;
  std::array<double, kPhaseCount> seconds_{};
  std::array<Phase, kMaxDepth> stack_{};
  int depth_ = 0;
  Clock::time_point begin_{}, last_{};
  double total_ = 0;
};

/// The process-wide timer the kernels' call sites report to.
inline PhaseTimer& phaseTimer() {
  static PhaseTimer t;
  return t;
}

/// Charges its lifetime to phase p (exclusive of phases opened inside it) while timing is on.
class PhaseScope {
 public:
  explicit PhaseScope(Phase p) : active_(phaseTimer().on()) {
    if (active_) phaseTimer().enter(p);
  }
  ~PhaseScope() {
    if (active_ && phaseTimer().on()) phaseTimer().leave();
  }
  PhaseScope(const PhaseScope&) = delete;
  PhaseScope& operator=(const PhaseScope&) = delete;

 private:
  bool active_;
};

}  // namespace wingbeat::kernels
