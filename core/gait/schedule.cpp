#include "gait/schedule.h"

#include "gait/transition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pronk::gait {

int GaitState::legs_in_stance() const {
  int n = 0;
  for (const auto& l : legs) n += l.state == LegState::Stance;
  return n;
}

LegSchedule leg_schedule(double clock_phase, double lag, double duty, double cycle_s, double time_s) {
  LegSchedule s;
  const double u = wrap01(clock_phase - lag);
  s.cycle_phase = u;
  s.stance_duration_s = duty * cycle_s;
  s.swing_duration_s = (1.0 - duty) * cycle_s;
  s.next_touchdown_s = time_s + (1.0 - u) * cycle_s;
  if (u < duty) {
    s.state = LegState::Stance;
    s.phase = u / duty;
    s.next_liftoff_s = time_s + (duty - u) * cycle_s;
  } else {
    s.state = LegState::Swing;
    s.phase = (u - duty) / (1.0 - duty);
    // Rounding can put u - duty a hair above 1 - duty.
    if (s.phase >= 1.0) s.phase = std::nextafter(1.0, 0.0);
    s.next_liftoff_s = s.next_touchdown_s + duty * cycle_s;
  }
  return s;
}

namespace {

GaitState evaluate(const ApsParams& a, double fore_phase, double hind_phase, double t) {
  GaitState g;
  g.time_s = t;
  g.fore_phase = wrap01(fore_phase);
  g.hind_phase = wrap01(hind_phase);
  g.legs[LF] = leg_schedule(fore_phase, 0.0, a.duty_fore, a.cycle_fore_s, t);
  g.legs[RF] = leg_schedule(fore_phase, a.lag_fore, a.duty_fore, a.cycle_fore_s, t);
  g.legs[LH] = leg_schedule(hind_phase, 0.0, a.duty_hind, a.cycle_hind_s, t);
  g.legs[RH] = leg_schedule(hind_phase, a.lag_hind, a.duty_hind, a.cycle_hind_s, t);
  return g;
}

void throw_if_invalid(const ApsParams& aps) {
  const auto errors = aps.validate();
  if (!errors.empty()) throw std::invalid_argument(param::join_messages(errors));
}

// LH's first touch-down is PL * D_f after LF's; in hind cycles that is PL * D_f / D_h.
double pair_offset_in_hind_cycles(const ApsParams& a) { return a.lag_pair * a.cycle_fore_s / a.cycle_hind_s; }

}  // namespace

GaitState schedule_at(const ApsParams& a, double t) {
  return evaluate(a, t / a.cycle_fore_s, t / a.cycle_hind_s - pair_offset_in_hind_cycles(a), t);
}

unsigned stance_mask_at(const ApsParams& a, double t) {
  // leg_schedule's test (stance while the cycle phase is below the duty factor) on the
  // phases schedule_at() passes it, without the rest of the schedule.
  const double fore = t / a.cycle_fore_s;
  const double hind = t / a.cycle_hind_s - pair_offset_in_hind_cycles(a);
  unsigned mask = 0;
  if (wrap01(fore) < a.duty_fore) mask |= 1u << LF;
  if (wrap01(fore - a.lag_fore) < a.duty_fore) mask |= 1u << RF;
  if (wrap01(hind) < a.duty_hind) mask |= 1u << LH;
  if (wrap01(hind - a.lag_hind) < a.duty_hind) mask |= 1u << RH;
  return mask;
}

GaitClock::GaitClock(const ApsParams& aps) : aps_(aps) {
  throw_if_invalid(aps);
  reset();
}

void GaitClock::reset() {
  if (transition_) aps_ = transition_->to;
  if (pending_) aps_ = pending_->target;
  transition_.reset();
  pending_.reset();
  time_s_ = 0.0;
  fore_phase_ = 0.0;
  fore_cycles_ = 0;
  const double h = -pair_offset_in_hind_cycles(aps_);
  hind_cycles_ = static_cast<std::int64_t>(std::floor(h));
  hind_phase_ = wrap01(h);
}

namespace {
// Adds `delta` cycles to a phase kept in [0, 1), counting completed cycles.
void accumulate(double& phase, std::int64_t& cycles, double delta) {
  double p = phase + delta;
  const double whole = std::floor(p);
  p -= whole;
  if (p >= 1.0) {  // p a hair below the next integer
    p = 0.0;
    cycles += 1;
  }
  cycles += static_cast<std::int64_t>(whole);
  phase = p;
}
}  // namespace

void GaitClock::advance(double dt) {
  if (!(dt >= 0.0) || !std::isfinite(dt)) throw std::invalid_argument("GaitClock::advance: dt must be >= 0 and finite");
  time_s_ += dt;
  const std::int64_t cycles = fore_cycles_;
  if (transition_)
    advance_transition(dt);
  else {
    accumulate(fore_phase_, fore_cycles_, dt / aps_.cycle_fore_s);
    accumulate(hind_phase_, hind_cycles_, dt / aps_.cycle_hind_s);
  }
  if (pending_ && fore_cycles_ != cycles) {
    // LF touched down during this tick: the transition starts from here (from the blend,
    // if one was under way).
    const Pending p = *pending_;
    begin_transition(p.target, p.strides, p.how);
  }
}

void GaitClock::advance_transition(double dt) {
  Transition& tr = *transition_;
  // This tick's share of the transition, in blended fore cycles; the last tick drifts
  // only up to the transition's end, so that every leg lands on its new phase.
  double done = dt / tr.blend_fore_s / tr.strides;
  const bool last = tr.progress + done >= 1.0;
  if (last) done = 1.0 - tr.progress;
  accumulate(fore_phase_, fore_cycles_, dt / tr.blend_fore_s + tr.plan.fore_shift * done);
  accumulate(hind_phase_, hind_cycles_, dt / tr.blend_hind_s + tr.plan.hind_shift * done);
  if (last) {
    aps_ = tr.to;
    transition_.reset();
    return;
  }
  tr.progress += done;
  steer(tr);
}

void GaitClock::steer(Transition& tr) {
  aps_ = blend_aps(tr.from, tr.to, tr.progress, tr.plan);
  aps_.lag_pair = wrap01(fore_phase_ - hind_phase_);
  // Each clock's own period: the blended D, plus the drift that re-phases the legs over
  // the transition's strides. What the schedule (stance and swing durations, next
  // touch-downs) runs on meanwhile.
  tr.blend_fore_s = aps_.cycle_fore_s;
  tr.blend_hind_s = aps_.cycle_hind_s;
  const double per_s = 1.0 / (tr.strides * tr.blend_fore_s);   // transition progress per second
  aps_.cycle_fore_s = std::clamp(1.0 / (1.0 / tr.blend_fore_s + tr.plan.fore_shift * per_s), 0.05, 60.0);
  aps_.cycle_hind_s = std::clamp(1.0 / (1.0 / tr.blend_hind_s + tr.plan.hind_shift * per_s), 0.05, 60.0);
}

void GaitClock::set_params(const ApsParams& aps) {
  throw_if_invalid(aps);
  // A later LH touch-down (larger PL) means the hind clock reads less now.
  const double shift = (aps.lag_pair - aps_.lag_pair) * aps.cycle_fore_s / aps.cycle_hind_s;
  aps_ = aps;
  transition_.reset();
  pending_.reset();
  if (shift != 0.0) accumulate(hind_phase_, hind_cycles_, -shift);
}

void GaitClock::begin_transition_at_next_stride(const ApsParams& target, double strides, Rephase how) {
  throw_if_invalid(target);
  if (std::isnan(strides)) throw std::invalid_argument("GaitClock::begin_transition: strides is NaN");
  pending_ = Pending{target, strides, how};
}

void GaitClock::begin_transition(const ApsParams& target, double strides, Rephase how) {
  throw_if_invalid(target);
  if (std::isnan(strides)) throw std::invalid_argument("GaitClock::begin_transition: strides is NaN");
  pending_.reset();
  if (strides <= 0.0) {
    set_params(target);
    return;
  }
  // One stride at least: the hind clock then runs at no less than half its rate.
  strides = std::max(strides, 1.0);
  Transition tr;
  tr.from = aps_;
  if (transition_) {   // the blend, not its drifts
    tr.from.cycle_fore_s = transition_->blend_fore_s;
    tr.from.cycle_hind_s = transition_->blend_hind_s;
  }
  tr.to = target;
  tr.strides = strides;
  tr.plan = plan_rephase(tr.from, wrap01(fore_phase_ - hind_phase_), target, how);
  transition_ = tr;
  steer(*transition_);
}

GaitState GaitClock::state() const { return evaluate(aps_, fore_phase_, hind_phase_, time_s_); }

}  // namespace pronk::gait
