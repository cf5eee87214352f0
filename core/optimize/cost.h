#pragma once
// The objective of eq. (3): a weighted sum of cost terms C_i of a roll-out, each reported
// on its own. Generic terms (Section III-A): squared joint torques, positive mechanical
// work, torque rate, the error of the foot apex height, joint speeds above 80 % of the
// limit, mechanical power above 150 W, torque clamping, joint position limits and falls.
// Gait-specific terms (Section IV): the pronk's body apex height per stride against a
// target, rewards for body and foot height and for long strides (the flying trot), and
// tracking of the commanded forward speed. And one the paper lacks: the friction the
// gait needs above a bound (RolloutMetrics::required_friction), and how far the hips
// sag from their planned heights.
//
// A roll-out that falls or diverges gets the fall term: large and finite, larger the
// earlier it fell, so CMA-ES can still rank failed candidates.
#include <map>
#include <string>
#include <string_view>

#include "param/scalar.h"
#include "rollout/metrics.h"

namespace pronk::optimize {

struct CostWeights : param::Visitable<CostWeights> {
  double torque_squared = 1e-4;       // per second of gait
  double positive_work = 1e-3;        // per second
  double torque_rate = 1e-4;          // per second
  double foot_apex = 100.0;           // mean squared error of the foot clearance vs target
  double joint_speed = 10.0;          // int max(0, |dq| - 8)^2 dt per second
  double peak_power = 1e-3;           // int max(0, |P| - 150)^2 dt per second
  double torque_clamping = 10.0;      // share of joint time clamped
  double joint_limits = 10.0;         // share of joint time within 0.01 rad of a limit
  double fall = 1000.0;               // times (1 + share of the roll-out lost)
  double body_apex = 0.0;             // (h* - apex)^2 per stride (pronk)
  double body_height_reward = 0.0;    // minus the mean apex of the body per stride [m]
  double foot_height_reward = 0.0;    // minus the mean foot clearance apex [m]
  double stride_reward = 0.0;         // minus the measured mean stride duration [s]
  double flight_reward = 0.0;         // minus the flight fraction
  double speed_tracking = 10.0;       // mean squared forward speed error [m^2/s^2]
  // Footfalls measured from contacts against the APS pattern: sum over legs of the squared
  // duty-factor error and the squared touch-down lag error (fractions of a cycle), so an
  // optimized gait stays the gait its diagram says.
  double footfall = 0.0;
  // (required friction - targets.required_friction_max)^2 when the gait needs more
  // friction than that: a gait that lives on its friction slides on a wet patch.
  double required_friction = 0.0;
  // Sum over the pairs of the squared mean hip height error in stance [m^2]
  // (RolloutMetrics::hip_height_error_m): a body that sags below its plan.
  double hip_height_tracking = 0.0;
  bool operator==(const CostWeights&) const = default;

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    const param::Range w{0.0, param::kInf, false, false, 0.0, 1000.0};
    f(std::string_view("torque_squared"), s.torque_squared, w);
    f(std::string_view("positive_work"), s.positive_work, w);
    f(std::string_view("torque_rate"), s.torque_rate, w);
    f(std::string_view("foot_apex"), s.foot_apex, w);
    f(std::string_view("joint_speed"), s.joint_speed, w);
    f(std::string_view("peak_power"), s.peak_power, w);
    f(std::string_view("torque_clamping"), s.torque_clamping, w);
    f(std::string_view("joint_limits"), s.joint_limits, w);
    f(std::string_view("fall"), s.fall, w);
    f(std::string_view("body_apex"), s.body_apex, w);
    f(std::string_view("body_height_reward"), s.body_height_reward, w);
    f(std::string_view("foot_height_reward"), s.foot_height_reward, w);
    f(std::string_view("stride_reward"), s.stride_reward, w);
    f(std::string_view("flight_reward"), s.flight_reward, w);
    f(std::string_view("speed_tracking"), s.speed_tracking, w);
    f(std::string_view("footfall"), s.footfall, w);
    f(std::string_view("required_friction"), s.required_friction, w);
    f(std::string_view("hip_height_tracking"), s.hip_height_tracking, w);
  }
};

struct CostTargets : param::Visitable<CostTargets> {
  double foot_apex_m = 0.09;          // desired swing clearance (starleth.md's apex)
  double body_apex_m = 0.5;           // pronk hop target: base height at the top [m]
  double required_friction_max = 0.2; // friction the gait may need before it costs
  bool operator==(const CostTargets&) const = default;

  // What visit() walks (param::Visitable).
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    f(std::string_view("foot_apex_m"), s.foot_apex_m, param::with_typical(param::closed(0.0, 0.5), 0.02, 0.2));
    f(std::string_view("body_apex_m"), s.body_apex_m, param::with_typical(param::closed(0.0, 2.0), 0.3, 0.8));
    f(std::string_view("required_friction_max"), s.required_friction_max, param::with_typical(param::closed(0.0, 2.0), 0.1, 0.5));
  }
};

struct CostBreakdown {
  double total = 0.0;
  std::map<std::string, double> terms;   // weighted value of each term, by its weight's name
};

// The cost of one roll-out of `planned_seconds` of gait.
CostBreakdown rollout_cost(const rollout::RolloutMetrics& m, double planned_seconds, const CostWeights& w,
                           const CostTargets& targets);

}  // namespace pronk::optimize
