#include "control/contact_state.h"

#include <algorithm>

namespace pronk::control {

const char* to_string(LegRole role) {
  switch (role) {
    case LegRole::Support: return "support";
    case LegRole::Swing: return "swing";
    case LegRole::SearchingContact: return "searching";
    case LegRole::Slipping: return "slipping";
  }
  return "?";
}

void ContactStateMachine::reset() { state_ = {}; }

const std::array<LegContactState, 4>& ContactStateMachine::update(const std::array<LegContactInput, 4>& legs) {
  for (int i = 0; i < 4; ++i) {
    const LegContactInput& in = legs[i];
    LegContactState& st = state_[i];
    if (in.planned_stance) {
      if (!in.contact) {
        // Late touch-down: reach down a little further every tick until the ground is found.
        st.search_depth_m = st.role == LegRole::SearchingContact
                                ? std::min(st.search_depth_m + params_.search_step_m, params_.search_depth_max_m)
                                : params_.search_step_m;
        st.role = LegRole::SearchingContact;
      } else if (in.foot_speed_horizontal_mps > params_.slip_speed_mps) {
        st.role = LegRole::Slipping;
      } else {
        st.role = LegRole::Support;
      }
    } else {
      // An early touch-down ends the swing; before that a contact is a late lift-off or an
      // obstacle, and the leg keeps swinging.
      const bool early_touchdown = in.contact && in.swing_phase > params_.early_touchdown_phase;
      st.role = early_touchdown ? LegRole::Support : LegRole::Swing;
    }
    if (st.role != LegRole::SearchingContact) st.search_depth_m = 0.0;
  }
  return state_;
}

}  // namespace pronk::control
