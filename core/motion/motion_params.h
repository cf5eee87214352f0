#pragma once
// Every tunable number of the motion generator, with starleth.md's defaults (ETH's 2013
// controller, the paper's reference [1]). Names are the preset keys of the "motion"
// section and, prefixed with "motion.", the ParamSpace names.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "param/scalar.h"

namespace pronk::motion {

inline constexpr int kMaxKnots = 32;

struct MotionParams : param::Visitable<MotionParams> {
  // Hip heights (HAA joints over the ground): an offset plus a periodic RBF curve over the
  // pair's clock phase (fore: 0 = LF touch-down; hind: 0 = LH touch-down), N knots at
  // phases k / N. Default: flat at starleth.md's 0.42 m torso height.
  double hip_height_fore_m = 0.42;
  double hip_height_hind_m = 0.42;
  std::vector<double> hip_height_fore_knots = {0.0, 0.0, 0.0, 0.0};
  std::vector<double> hip_height_hind_knots = {0.0, 0.0, 0.0, 0.0};

  // Swing foot: height from the swing RBF curve through 0, apex, 0; horizontal blending
  // from the lift-off position to the target: fore-aft reaches it at 60 % of the swing,
  // lateral moves from 30 % to 80 %.
  double swing_apex_m = 0.09;
  double swing_apex_phase = 0.5;
  // The hind feet's swing: apex swing_apex_hind_scale x swing_apex_m, at
  // swing_apex_phase + swing_apex_phase_hind_shift (kept in [0.1, 0.9]). The fore feet
  // meet an unseen riser first and climb it best with a late, high apex; in the hind
  // legs the same swing drove the knees past 10 rad/s at 1 m/s (docs/results.md,
  // session 18). The defaults give the hind feet the fore feet's swing.
  double swing_apex_hind_scale = 1.0;
  double swing_apex_phase_hind_shift = 0.0;
  double swing_fore_aft_end = 0.6;
  double swing_lateral_start = 0.3;
  double swing_lateral_end = 0.8;
  // Stumble reflex: a swing foot that meets something while its plan has it in the air
  // (the riser of an unseen step, a plank's edge) is lifted this much higher for the rest
  // of its swing and set down at the end as planned, the way animals and legged robots
  // step over what they tripped on. 0 (the default) turns the reflex off: it lets the
  // pace and the gallop, whose 4 cm swings stub a 5 cm step, climb it, but it takes a
  // foot that scuffs the ground mid-swing for a stumble, and the running trot's do.
  double stumble_lift_m = 0.0;
  // The reflex also starts on a swing foot held back: behind its planned position, along
  // the heading, by more than this [m]. A foot pressed against a riser meets it with a
  // horizontal force that the feet's contact sensing (a vertical load over its threshold)
  // does not feel; the lag in its tracking shows it, as a legged robot's drives see a
  // foot stuck. Needs stumble_lift_m > 0; 0 (the default) turns this trigger off. Swing
  // feet track their plan within about 1.2 cm at 1 m/s, plus the estimate's noise.
  double stumble_lag_m = 0.0;
  // How the foot, held back from what it met, swings on. It leaves the held point once it
  // has risen stumble_release x stumble_lift_m above where it met the obstacle (0, the
  // default: once the lift is complete, a fifth of the swing after the stumble), and
  // blends back onto its planned path over stumble_resume of the swing. A late stumble
  // leaves little swing: a foot that waits for the whole lift lands far behind its target
  // (the fast trot's fore feet on an unseen step up, 25 cm short), while a foot a fifth of
  // the way up already clears the riser it is stepping back from.
  double stumble_release = 0.0;
  double stumble_resume = 0.2;
  // The last swing phase at which a contact starts the reflex; later it is an early
  // touch-down. It goes with control.contact.early_touchdown_phase (0.6 both): a swing
  // whose apex comes late meets a riser's edge on its way down, and taken for a
  // touch-down there the foot stands on the edge and slides off it.
  double stumble_phase_max = 0.6;
  // Stumble brake: a stumble (the reflex starting on any leg) also takes this share of the
  // commanded speed off the plan, given back linearly over stumble_brake_s. A fast gait
  // whose fore foot is held at an unseen riser runs over it and pitches onto its nose;
  // slowed, it has the time its swing needs to climb (the fast trot climbs a 5 cm step
  // at 1.0 m/s, not at 1.2). 0 (the default) is no brake.
  double stumble_brake = 0.0;
  double stumble_brake_s = 0.3;

  // Inverted-pendulum foot placement: feedback k_fb (v_ref - v_des) sqrt(h / g),
  // feed-forward gain * v_des T_stance / 2, both clamped to +-step_limit fore-aft and
  // lateral; plus each leg's default offset from its hip (heading frame, order LF RF LH
  // RH). The target is kept reach_margin inside the leg's reach from its HFE joint.
  double placement_feedback_gain = 1.1;
  // Integral feedback k_i sqrt(h / g) * integral of (v - v_des) dt (heading frame, the
  // base's velocity): a gait whose pitching or asymmetry leaves it a steady speed offset
  // that the proportional step does not remove (the bound ran 0.12 m/s backwards at a
  // standstill command) steps it out. 0 (the default) turns it off. The integral is held
  // within +-kPlacementIntegralLimit / k_i, a bias of at most 0.5 m/s.
  double placement_integral_gain = 0.0;
  // The lateral axis's share of k_i (1: both axes alike). With the lateral integral on,
  // the bound turning on the spot drifts sideways ever faster (0.2 m/s after 20 s, where
  // it drifts not at all without it); its offset is along the heading only, so it runs
  // with 0.
  double placement_integral_lateral_share = 1.0;
  double placement_feedforward_gain = 1.0;
  double placement_step_limit_m = 0.25;
  double placement_reach_margin_m = 0.02;
  std::array<double, 4> foot_offset_x_m{};
  std::array<double, 4> foot_offset_y_m{};

  // CoM target = weighted mean of the feet: in stance a leg's weight falls linearly from
  // 1 to w_min after stance phase phi_st0; in swing it rises from w_min to 1 after swing
  // phase phi_sw0 (trot values 0.15 / 0.7 / 0.7).
  double com_weight_min = 0.15;
  double com_stance_phase0 = 0.7;
  double com_swing_phase0 = 0.7;

  bool operator==(const MotionParams&) const = default;

  // Range errors, knot counts outside 1..kMaxKnots and cross-field conditions
  // (swing_lateral_start < swing_lateral_end), with paths under `prefix`.
  std::vector<param::FieldError> validate(std::string_view prefix = "motion.") const;

  // Every scalar with its preset key ("swing_apex_m", "hip_height_fore_knots[2]") and
  // valid range; see param/scalar.h. The knot vectors are visited at their current size.
  // (visited through param::Visitable)
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    using param::Range;
    const Range hip = param::with_typical(param::closed(0.05, 1.0), 0.3, 0.47);
    const Range knot = param::with_typical(param::closed(-0.2, 0.2), -0.05, 0.05);
    const Range unit_open_end = param::with_typical(param::closed_open(0.0, 1.0), 0.0, 0.95);
    const Range offset = param::with_typical(param::closed(-0.3, 0.3), -0.1, 0.1);
    f(std::string_view("hip_height_fore_m"), s.hip_height_fore_m, hip);
    f(std::string_view("hip_height_hind_m"), s.hip_height_hind_m, hip);
    indexed(f, "hip_height_fore_knots", s.hip_height_fore_knots, knot);
    indexed(f, "hip_height_hind_knots", s.hip_height_hind_knots, knot);
    f(std::string_view("swing_apex_m"), s.swing_apex_m, param::with_typical(param::closed(0.0, 0.3), 0.02, 0.15));
    f(std::string_view("swing_apex_phase"), s.swing_apex_phase, param::with_typical(param::closed(0.1, 0.9), 0.3, 0.7));
    f(std::string_view("swing_apex_hind_scale"), s.swing_apex_hind_scale, param::with_typical(param::closed(0.0, 3.0), 0.5, 1.5));
    f(std::string_view("swing_apex_phase_hind_shift"), s.swing_apex_phase_hind_shift,
      param::with_typical(param::closed(-0.8, 0.8), -0.2, 0.2));
    f(std::string_view("swing_fore_aft_end"), s.swing_fore_aft_end, param::with_typical(param::open_closed(0.0, 1.0), 0.3, 1.0));
    f(std::string_view("swing_lateral_start"), s.swing_lateral_start, param::with_typical(param::closed_open(0.0, 1.0), 0.0, 0.6));
    f(std::string_view("stumble_lift_m"), s.stumble_lift_m, param::with_typical(param::closed(0.0, 0.2), 0.0, 0.1));
    f(std::string_view("stumble_lag_m"), s.stumble_lag_m, param::with_typical(param::closed(0.0, 0.3), 0.0, 0.1));
    f(std::string_view("stumble_release"), s.stumble_release, param::with_typical(param::closed(0.0, 1.0), 0.0, 0.6));
    f(std::string_view("stumble_resume"), s.stumble_resume, param::with_typical(param::closed(0.02, 0.5), 0.05, 0.3));
    f(std::string_view("stumble_phase_max"), s.stumble_phase_max, param::with_typical(param::closed(0.25, 1.0), 0.5, 0.9));
    f(std::string_view("stumble_brake"), s.stumble_brake, param::with_typical(param::closed(0.0, 1.0), 0.0, 0.8));
    f(std::string_view("stumble_brake_s"), s.stumble_brake_s, param::with_typical(param::closed(0.02, 2.0), 0.1, 0.6));
    f(std::string_view("swing_lateral_end"), s.swing_lateral_end, param::with_typical(param::open_closed(0.0, 1.0), 0.4, 1.0));
    f(std::string_view("placement_feedback_gain"), s.placement_feedback_gain, param::with_typical(param::closed(0.0, 5.0), 0.0, 2.0));
    f(std::string_view("placement_integral_gain"), s.placement_integral_gain, param::with_typical(param::closed(0.0, 10.0), 0.0, 3.0));
    f(std::string_view("placement_integral_lateral_share"), s.placement_integral_lateral_share, param::closed(0.0, 1.0));
    f(std::string_view("placement_feedforward_gain"), s.placement_feedforward_gain, param::with_typical(param::closed(0.0, 3.0), 0.0, 2.0));
    f(std::string_view("placement_step_limit_m"), s.placement_step_limit_m, param::with_typical(param::open_closed(0.0, 0.5), 0.1, 0.3));
    f(std::string_view("placement_reach_margin_m"), s.placement_reach_margin_m, param::with_typical(param::closed(0.0, 0.2), 0.0, 0.05));
    indexed(f, "foot_offset_x_m", s.foot_offset_x_m, offset);
    indexed(f, "foot_offset_y_m", s.foot_offset_y_m, offset);
    f(std::string_view("com_weight_min"), s.com_weight_min, param::with_typical(param::open_closed(0.0, 1.0), 0.05, 0.5));
    f(std::string_view("com_stance_phase0"), s.com_stance_phase0, unit_open_end);
    f(std::string_view("com_swing_phase0"), s.com_swing_phase0, unit_open_end);
  }

  template <class F, class V>
  static void indexed(F& f, const char* key, V& values, const param::Range& r) {
    std::string name;
    for (std::size_t i = 0; i < values.size(); ++i) {
      name = std::string(key) + "[" + std::to_string(i) + "]";
      f(std::string_view(name), values[i], r);
    }
  }
};

}  // namespace pronk::motion
