#pragma once
// Robust optimization: a candidate's cost over a set of randomized scenarios instead of
// one nominal roll-out (the preset's "optimization.scenarios"). Every candidate of a
// generation meets the same scenarios (common random numbers, so the ranking compares
// gaits, not luck); each generation draws a new set from the run's seed and the
// generation's number alone, so a resumed run and any thread count draw the same.
//
// The cost is mean + worst_weight * (max - mean) over the scenarios: the mean keeps the
// gait good on average, the worst-case term stops it trading one fall for many easy
// roll-outs.
//
// A feasibility term keeps the gait a gait: without it, CMA-ES found that crouching and
// shuffling in place (or walking backwards) survives more disturbances than walking, and
// traded the gait for robustness (docs/results.md, session 3). The first roll-out of a
// candidate (the nominal one by default) must reach a share of the commanded speed and a
// mean body apex per stride; each metre per second or metre short costs
// feasibility_weight, on the scale of a fall, so no amount of robustness pays for it.
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "param/scalar.h"
#include "rollout/metrics.h"
#include "rollout/scenario.h"

namespace pronk::optimize {

struct ScenarioSampling : param::Visitable<ScenarioSampling> {
  double rollouts = 0;              // per candidate (a whole number); 0: one nominal roll-out
  double include_nominal = 1;       // 1: the first roll-out is undisturbed (with the stage's noise)
  // 1: and free of the stage's white sensor noise, as `pronk eval` runs it (the IMU's and
  // encoders' own noise stay, drawn from the roll-out's seed). The robot's limits are
  // checked there (below): the stress model's 1 cm white noise on the base position alone
  // puts every gait's swing joints at 13-15 rad/s, so a limit checked under noise no gait
  // can meet.
  double nominal_noise_free = 0;
  // Each randomized roll-out draws one kind of disturbance (push, step, plank, friction,
  // payload), with equal chances unless step_share says otherwise; the probabilities below
  // then say how often that kind really happens (else the roll-out is noise only).
  double push_probability = 0.9;    // of a push when the kind is a push
  double push_force_n = 70.0;       // magnitude drawn in [0.5, 1] of this, direction uniform
  double push_duration_s = 0.2;
  double friction_min = 0.4;        // ground friction drawn in [min, max]
  double friction_max = 0.9;
  double payload_max_kg = 3.0;      // drawn in [0, max], placed anywhere on the trunk
  double step_probability = 0.9;    // of an unperceived step (up or down) across the path
  double step_height_m = 0.05;      // drawn in [step_height_min_share, 1] of this
  // Where the steps are the hard part: the share of disturbed roll-outs that draw a step
  // (the other four kinds share the rest equally; 0.2 is one kind in five, as the others),
  // how many of those steps go up, and the least height drawn, as a share of step_height_m.
  // At the defaults a candidate meets about one step up in ten roll-outs, mostly lower
  // than the stress suite's 5 cm (docs/results.md, session 18).
  double step_share = 0.2;
  double step_up_share = 0.5;
  double step_height_min_share = 0.5;
  double plank_probability = 0.9;   // of a slippery plank (friction 0.2, 1 cm) across the path
  double worst_weight = 0.5;
  double nominal_speed_fraction = 0;  // of the command speed the first roll-out must reach (0: no check)
  double nominal_apex_min_m = 0;      // mean body apex per stride it must reach [m] (0: no check)
  // Share of time in flight (no foot over the 10 N contact threshold) it must keep, so that
  // a flying trot stays one instead of buying robustness by walking (0: no check).
  double nominal_flight_min = 0;
  // The robot's limits on that roll-out: its peak joint speed [rad/s] and peak joint power
  // [W] must stay within these (0: no check). An excess counts a tenth of a unit per rad/s
  // and a hundredth per W, so 1 rad/s over weighs as 10 W over, or 0.1 m/s short.
  double nominal_joint_speed_max_radps = 0;
  double nominal_power_max_w = 0;
  double feasibility_weight = 1000;   // cost per m/s, per m and per unit of flight share short of those
  // 1: every second roll-out (k odd) runs in the other engine (Bullet <-> MuJoCo), so that a
  // gait cannot lean on one engine's contact model (issue 11); 0: all in the setup's.
  double cross_engine = 0;
  // 1 (with cross_engine and include_nominal): the second roll-out is nominal too, run in
  // the other engine, and the checks above apply to the worse of the two. A limit checked
  // in one engine only lets the gait lean on the other's contact model: a fast trot kept
  // within 10 rad/s in Bullet peaked at 13.3 in MuJoCo (docs/results.md, session 16).
  double nominal_in_both_engines = 0;
  // Where a step or a plank stands: at a share of the commanded path drawn in [min, max]
  // for each roll-out. With one fixed place (both 0: the stress suite's 0.35) a gait can
  // learn where its feet land at the edge, and then meets a step one stride later
  // unprepared. Setting it adds a draw per roll-out, so runs without it draw as before.
  double obstacle_share_min = 0;
  double obstacle_share_max = 0;
  bool operator==(const ScenarioSampling&) const = default;

  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    using param::closed;
    f(std::string_view("rollouts"), s.rollouts, param::with_typical(closed(0.0, 64.0), 0.0, 8.0));
    f(std::string_view("include_nominal"), s.include_nominal, closed(0.0, 1.0));
    f(std::string_view("nominal_noise_free"), s.nominal_noise_free, closed(0.0, 1.0));
    f(std::string_view("push_probability"), s.push_probability, closed(0.0, 1.0));
    f(std::string_view("push_force_n"), s.push_force_n, param::with_typical(closed(0.0, 1000.0), 0.0, 150.0));
    f(std::string_view("push_duration_s"), s.push_duration_s, param::with_typical(closed(0.0, 5.0), 0.05, 0.5));
    f(std::string_view("friction_min"), s.friction_min, closed(0.05, 2.0));
    f(std::string_view("friction_max"), s.friction_max, closed(0.05, 2.0));
    f(std::string_view("payload_max_kg"), s.payload_max_kg, param::with_typical(closed(0.0, 30.0), 0.0, 5.0));
    f(std::string_view("step_probability"), s.step_probability, closed(0.0, 1.0));
    f(std::string_view("step_height_m"), s.step_height_m, param::with_typical(closed(0.0, 0.2), 0.0, 0.08));
    f(std::string_view("step_share"), s.step_share, closed(0.2, 1.0));
    f(std::string_view("step_up_share"), s.step_up_share, closed(0.0, 1.0));
    f(std::string_view("step_height_min_share"), s.step_height_min_share, closed(0.0, 1.0));
    f(std::string_view("plank_probability"), s.plank_probability, closed(0.0, 1.0));
    f(std::string_view("worst_weight"), s.worst_weight, closed(0.0, 1.0));
    f(std::string_view("nominal_speed_fraction"), s.nominal_speed_fraction, closed(0.0, 1.0));
    f(std::string_view("nominal_apex_min_m"), s.nominal_apex_min_m, param::with_typical(closed(0.0, 2.0), 0.0, 0.5));
    f(std::string_view("nominal_flight_min"), s.nominal_flight_min, param::with_typical(closed(0.0, 1.0), 0.0, 0.3));
    f(std::string_view("nominal_joint_speed_max_radps"), s.nominal_joint_speed_max_radps,
      param::with_typical(closed(0.0, 100.0), 0.0, 12.0));
    f(std::string_view("nominal_power_max_w"), s.nominal_power_max_w, param::with_typical(closed(0.0, 5000.0), 0.0, 300.0));
    f(std::string_view("feasibility_weight"), s.feasibility_weight, param::with_typical(closed(0.0, 1e6), 0.0, 2000.0));
    f(std::string_view("cross_engine"), s.cross_engine, closed(0.0, 1.0));
    f(std::string_view("nominal_in_both_engines"), s.nominal_in_both_engines, closed(0.0, 1.0));
    f(std::string_view("obstacle_share_min"), s.obstacle_share_min, closed(0.0, 1.0));
    f(std::string_view("obstacle_share_max"), s.obstacle_share_max, closed(0.0, 1.0));
  }
};

// The scenarios of one generation. `noise_scale` is the curriculum stage's sensor noise
// (0: none) and `disturbance_scale` its share of the push, payload, step and friction
// ranges (0: undisturbed roll-outs).
std::vector<rollout::Scenario> sample_scenarios(const ScenarioSampling& s, const rollout::Setup& setup,
                                                double run_seed, int generation, double noise_scale,
                                                double disturbance_scale);

// mean + worst_weight * (max - mean).
double robust_cost(const std::vector<double>& costs, double worst_weight);

// How many of the first roll-outs are nominal: 0, 1, or 2 with nominal_in_both_engines.
int nominal_rollouts(const ScenarioSampling& s);

// feasibility_weight * (speed shortfall [m/s] + apex shortfall [m] + flight shortfall +
// the limits' excess, scaled as above) of the first roll-out; 0 when the checks are off
// or met. A command below 0.05 m/s (turning or trotting in place) has no speed check.
double feasibility_penalty(const ScenarioSampling& s, const rollout::RolloutMetrics& first);

// The largest feasibility_penalty of a candidate's nominal roll-outs (the first
// nominal_rollouts() of its `rollouts`, at least the first).
double feasibility_penalty(const ScenarioSampling& s, std::span<const rollout::RolloutMetrics> rollouts);

}  // namespace pronk::optimize
