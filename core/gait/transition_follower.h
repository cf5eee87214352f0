#pragma once
// A parameter set that follows the gait clock through a transition (gait/transition.h):
// the motion generator's and the controller's parameters move from the old set to the
// new one by the clock's transition progress, and are the new set once it ends. A
// transition asked for at the next stride waits, as the clock does, until the clock
// starts it. One template so that both follow the clock the same way.
#include <optional>

#include "gait/schedule.h"
#include "param/blend.h"

namespace pronk::gait {

template <class P>
class TransitionFollower {
 public:
  // The clock began a transition to `to` now: blend from `current`.
  void begin_now(const P& current, const P& to) {
    pending_.reset();
    blend_ = Blend{current, to};
  }
  // The clock will begin it at the next stride: wait for it.
  void begin_at_next_stride(const P& to) { pending_ = to; }
  // A direct change of the gait pattern drops a waiting transition; one of the parameters
  // ends the blend.
  void drop_pending() { pending_.reset(); }
  void drop_blend() { blend_.reset(); }

  // The parameters to apply at this tick, given the set in effect; nullopt when nothing
  // follows the clock.
  std::optional<P> follow(const P& current, const GaitClock& clock) {
    if (pending_ && !clock.pending()) {   // the clock started the transition
      blend_ = Blend{current, *pending_};
      pending_.reset();
    }
    if (!blend_) return std::nullopt;
    if (clock.in_transition()) return param::blend(blend_->from, blend_->to, clock.transition_progress());
    const P to = blend_->to;
    blend_.reset();
    return to;
  }

 private:
  struct Blend {
    P from, to;
  };
  std::optional<Blend> blend_;
  std::optional<P> pending_;
};

}  // namespace pronk::gait
