#pragma once
// The gait schedule: for a moment in time, each leg's planned state (stance or swing), its
// phase within that state, and when it next touches down and lifts off.
//
// Two clocks drive it. The fore clock's phase is LF's cycle phase (0 = LF touch-down); RF
// runs FL behind it. The hind clock's phase is LH's cycle phase; RH runs HL behind it. In
// steady state (D_h == D_f) the hind clock trails the fore clock by PL; with D_h != D_f the
// hind pair runs on its own period, as gait transitions need (Section II-A).
//
// schedule_at() evaluates the schedule of fixed parameters in closed form from the time
// since LF's first touch-down. GaitClock is what a controller runs: it keeps one phase
// accumulator per clock, advanced by dt / D each tick, so that parameters edited while
// running (the GUI does) change the rate of the clocks but never make their phase jump.
// With constant parameters the two agree to rounding.
#include <array>
#include <cstdint>
#include <optional>

#include "gait/aps.h"
#include "gait/legs.h"
#include "gait/transition.h"

namespace pronk::gait {

struct LegSchedule {
  LegState state = LegState::Stance;
  double phase = 0.0;          // stance phase in stance, swing phase in swing; [0, 1)
  double cycle_phase = 0.0;    // where the leg is in its own cycle, 0 = touch-down; [0, 1)
  double next_touchdown_s = 0.0;  // on the schedule's time base; always after now
  double next_liftoff_s = 0.0;    // idem
  double stance_duration_s = 0.0;  // DF * D of this leg's pair
  double swing_duration_s = 0.0;   // (1 - DF) * D
  bool operator==(const LegSchedule&) const = default;
};

struct GaitState {
  double time_s = 0.0;
  double fore_phase = 0.0;   // fore clock = LF's cycle phase, [0, 1)
  double hind_phase = 0.0;   // hind clock = LH's cycle phase, [0, 1)
  std::array<LegSchedule, kNumLegs> legs{};
  bool operator==(const GaitState&) const = default;

  bool in_stance(int leg) const { return legs[leg].state == LegState::Stance; }
  int legs_in_stance() const;
};

// One leg whose clock is at `clock_phase`, lagging it by `lag` (fractions of its cycle).
LegSchedule leg_schedule(double clock_phase, double lag, double duty, double cycle_s, double time_s);

// The schedule of fixed parameters at time t after LF's first touch-down.
// Parameters must be valid (ApsParams::validate() empty).
GaitState schedule_at(const ApsParams& aps, double t);
// Which legs schedule_at(aps, t) has in stance (bit i: leg i), from the same phases, for
// the diagram's figures, which ask at every touch-down and lift-off of 100 cycles.
unsigned stance_mask_at(const ApsParams& aps, double t);

// The phase accumulators of a running gait. Copyable: its whole state is a few numbers.
class GaitClock {
 public:
  // Throws std::invalid_argument listing every bad field if aps is invalid.
  explicit GaitClock(const ApsParams& aps = {});

  // Back to t = 0: LF touches down now.
  void reset();
  // Moves both clocks on by dt >= 0 seconds at the current durations.
  void advance(double dt);
  // New parameters from the next advance() on, without a jump of either clock's phase:
  // new durations only change the rates. A changed pair lag moves LH's touch-down by the
  // change (in fore cycles), i.e. shifts the hind clock; changed fore, hind lags and duty
  // factors act through the legs' offsets at once, as the new pattern defines them.
  // Throws std::invalid_argument (and keeps the old parameters) if aps is invalid.
  // Any transition under way ends here: the new parameters hold from now.
  void set_params(const ApsParams& aps);

  // A gait transition (gait/transition.h): from the current parameters to `target` over
  // `strides` fore cycles (counted at the blended D_f). Durations, duty factors and the
  // fore and hind lags are interpolated by the fraction of strides done; the hind clock
  // runs at its own rate meanwhile, so that the pair offset (fore phase - hind phase)
  // moves the shorter way round to the target's pair lag and arrives with the last
  // stride. params() is the blend: its lag_pair is the pair offset the clocks have now and
  // its cycle_hind_s the hind clock's period, re-phasing included. A new transition during
  // one starts from the blend. strides <= 0 is set_params(target); below 1 it is 1.
  // Throws std::invalid_argument (and changes nothing) if target is invalid or strides NaN.
  // `how`: which legs move to reach the new phases (gait/transition.h, Rephase).
  void begin_transition(const ApsParams& target, double strides, Rephase how = Rephase::KeepLf);
  // The same, starting at the next LF touch-down (fore phase 0), so that a transition
  // always sets out from the same point of the gait wherever it was asked for. Until
  // then the clock runs on unchanged and pending() is true; set_params, reset and a
  // begin_transition drop the pending one.
  void begin_transition_at_next_stride(const ApsParams& target, double strides, Rephase how = Rephase::KeepLf);
  bool pending() const { return pending_.has_value(); }
  bool in_transition() const { return transition_.has_value(); }
  // Fraction of the transition done, [0, 1); 1 when none is under way.
  double transition_progress() const { return transition_ ? transition_->progress : 1.0; }
  // Where the current transition goes; params() when none is under way.
  const ApsParams& target() const { return transition_ ? transition_->to : aps_; }

  const ApsParams& params() const { return aps_; }
  double time_s() const { return time_s_; }
  double fore_phase() const { return fore_phase_; }
  double hind_phase() const { return hind_phase_; }
  // Completed cycles of each clock since reset (the hind clock counts from LH's first
  // touch-down, so it reads -1 before it).
  std::int64_t fore_cycles() const { return fore_cycles_; }
  std::int64_t hind_cycles() const { return hind_cycles_; }

  GaitState state() const;

  bool operator==(const GaitClock&) const = default;

 private:
  struct Transition {
    ApsParams from, to;
    double strides = 1.0;
    double progress = 0.0;     // [0, 1)
    RephasePlan plan;          // the clocks' extra advance and the lags' changes over the whole transition
    double blend_fore_s = 0.0; // the blended D_f and D_h before the drifts that re-phase the legs
    double blend_hind_s = 0.0;
    bool operator==(const Transition&) const = default;
  };
  // The blended parameters at tr.progress, with the clock periods that re-phase the legs.
  void steer(Transition& tr);
  void advance_transition(double dt);

  struct Pending {
    ApsParams target;
    double strides = 0.0;
    Rephase how = Rephase::KeepLf;
    bool operator==(const Pending&) const = default;
  };
  ApsParams aps_;
  std::optional<Transition> transition_;
  std::optional<Pending> pending_;
  double time_s_ = 0.0;
  double fore_phase_ = 0.0;
  double hind_phase_ = 0.0;
  std::int64_t fore_cycles_ = 0;
  std::int64_t hind_cycles_ = 0;
};

}  // namespace pronk::gait
