// MotionGenerator: one plan per control tick from schedule, state and command; its memory
// across ticks, live parameter changes, and a perfect-tracking playback of a trot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "gait/patterns.h"
#include "model/robot_model.h"
#include "motion/foot_placement.h"
#include "motion/motion_generator.h"

using namespace pronk;
using namespace pronk::motion;
using gait::LegState;

namespace {

const LegGeometry& geometry() {
  static const LegGeometry g = LegGeometry::from_model(model::RobotModel::load_default());
  return g;
}

// The robot standing still with its hips `height` over flat ground at z = 0, feet below the hips.
MeasuredState standing(double height = 0.42) {
  MeasuredState s;
  s.base_position = {0.0, 0.0, height - geometry().mean_hip_z_m()};
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    s.foot_position[leg] = geometry().hip[leg] + s.base_position;
    s.foot_position[leg].z() = geometry().foot_radius_m;
    s.foot_contact[leg] = true;
  }
  return s;
}

// Perfect tracking: the robot is where the last plan wanted it, its velocity the finite
// difference, its feet at the planned positions, and on the ground and in contact where
// planned in stance.
MeasuredState follow(const MotionPlan& plan, const MeasuredState& prev, double dt) {
  MeasuredState s;
  s.base_position = plan.body.position;
  s.base_orientation = plan.body.orientation;
  s.base_linear_velocity = (plan.body.position - prev.base_position) / dt;
  s.base_angular_velocity = plan.body.angular_velocity;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    s.foot_position[leg] = plan.legs[leg].foot_position;
    s.foot_contact[leg] = plan.legs[leg].state == LegState::Stance;
    if (s.foot_contact[leg]) s.foot_position[leg].z() = geometry().foot_radius_m;
  }
  return s;
}

gait::ApsParams pattern(const char* name) { return gait::find_pattern(name)->aps; }

}  // namespace

TEST(MotionParams, DefaultsValidAndEveryNameUnique) {
  MotionParams p;
  EXPECT_TRUE(p.validate().empty());
  std::set<std::string> names;
  int n = 0;
  p.visit([&](std::string_view name, const double& v, const param::Range& r) {
    names.insert(std::string(name));
    ++n;
    EXPECT_TRUE(r.contains(v)) << name;
    EXPECT_TRUE(r.contains(r.typical_lower) && r.contains(r.typical_upper)) << name;
  });
  EXPECT_EQ(static_cast<int>(names.size()), n);
  EXPECT_TRUE(names.count("hip_height_fore_knots[2]"));
  EXPECT_TRUE(names.count("foot_offset_y_m[3]"));
  EXPECT_TRUE(names.count("swing_apex_m"));
}

TEST(MotionParams, ReportsEachBadField) {
  MotionParams p;
  p.hip_height_hind_knots.clear();
  p.swing_apex_m = -0.01;
  p.hip_height_fore_knots[2] = 0.5;
  p.swing_lateral_start = 0.8;
  p.swing_lateral_end = 0.5;
  const auto errors = p.validate();
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0].message, "motion.hip_height_hind_knots has 0 knots, expected 1 to 32");
  EXPECT_EQ(errors[1].message, "motion.hip_height_fore_knots[2] is 0.5, expected a value in [-0.2, 0.2]");
  EXPECT_EQ(errors[2].message, "motion.swing_apex_m is -0.01, expected a value in [0, 0.3]");
  EXPECT_EQ(errors[3].path, "motion.swing_lateral_end");
  EXPECT_THROW(MotionGenerator(gait::ApsParams{}, p, geometry()), std::invalid_argument);
}

TEST(LegGeometryFromModel, StarlethNumbers) {
  const LegGeometry& g = geometry();
  EXPECT_NEAR(g.hip_spacing_m(), 0.505, 1e-9);
  EXPECT_NEAR(g.max_reach_m[0], 0.435, 1e-9);
  EXPECT_NEAR(g.reach_centre[0].z(), -0.0685, 1e-9);
  EXPECT_NEAR(g.foot_radius_m, 0.025, 1e-9);
}

TEST(MotionGenerator, FirstUpdatePlansTimeZeroFromTheState) {
  MotionGenerator mg(pattern("trot"), MotionParams{}, geometry());
  const MeasuredState s = standing();
  const MotionPlan& plan = mg.update(123.0, s, {});
  EXPECT_EQ(plan.time_s, 0.0);
  EXPECT_EQ(plan.legs[gait::LF].state, LegState::Stance);
  EXPECT_EQ(plan.legs[gait::LF].phase, 0.0);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    EXPECT_NEAR((plan.legs[leg].foot_position - s.foot_position[leg]).norm(), 0.0, 1e-12) << leg;
  }
  EXPECT_NEAR(plan.body.ground_z, 0.0, 1e-12);
  EXPECT_NEAR(plan.body.position.z(), 0.42, 1e-12);
  EXPECT_NEAR(plan.body.pitch_rad, 0.0, 1e-12);
  EXPECT_NEAR(plan.body.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

TEST(MotionGenerator, LegsStartingMidSwingLeaveFromWhereTheyAre) {
  // In the flying trot RF is 29 % into its swing at t = 0.
  MotionGenerator mg(pattern("flying_trot"), MotionParams{}, geometry());
  const MeasuredState s = standing();
  const MotionPlan& plan = mg.update(0.0, s, {});
  ASSERT_EQ(plan.legs[gait::RF].state, LegState::Swing);
  EXPECT_GT(plan.legs[gait::RF].phase, 0.2);
  EXPECT_NEAR((plan.legs[gait::RF].foot_position - s.foot_position[gait::RF]).norm(), 0.0, 1e-12);
}

// Velocity tracking as the virtual model controller does it: the body moves at the
// planned velocity, at the planned height and orientation; the feet are where planned.
MeasuredState move_with(const MotionPlan& plan, const MeasuredState& prev, double dt) {
  MeasuredState s = follow(plan, prev, dt);
  s.base_linear_velocity = plan.body.linear_velocity;
  s.base_position = prev.base_position + dt * plan.body.linear_velocity;
  s.base_position.z() = plan.body.position.z();
  return s;
}

TEST(MotionGenerator, TrotPlanKeepsPaceWithTheBody) {
  const double dt = 0.0025, v_cmd = 0.3;
  const MotionParams params;
  MotionGenerator mg(pattern("trot"), params, geometry());
  MeasuredState s = standing();
  MotionPlan prev = mg.update(0.0, s, {v_cmd, 0.0, 0.0});
  double max_step = 0.0, max_com_error = 0.0;
  std::array<double, 4> apex{};
  std::vector<double> swing_apexes;
  int touchdowns = 0;
  for (int k = 1; k <= 4000; ++k) {   // 10 s
    s = move_with(prev, s, dt);
    const MotionPlan plan = mg.update(dt, s, {v_cmd, 0.0, 0.0});
    for (int leg = 0; leg < gait::kNumLegs; ++leg) {
      const auto& lp = plan.legs[leg];
      const auto& pp = prev.legs[leg];
      max_step = std::max(max_step, (lp.foot_position - pp.foot_position).norm());
      if (lp.state == LegState::Stance && pp.state == LegState::Stance) {
        ASSERT_EQ(lp.foot_position, pp.foot_position) << "a stance foot moved, leg " << leg << " tick " << k;
      }
      if (lp.state == LegState::Swing) {
        const double lift = lp.foot_position.z() - lp.liftoff_position.z();
        ASSERT_LE(lift, params.swing_apex_m + 1e-9);
        apex[leg] = std::max(apex[leg], lift);
      } else if (pp.state == LegState::Swing) {
        swing_apexes.push_back(apex[leg]);
        apex[leg] = 0.0;
        // The foot lands where it was aimed: the feed-forward v T_stance / 2 = 6 cm ahead
        // of its hip, and the feedback step is zero at the commanded speed.
        const Vec3 hip = s.base_position + geometry().hip[leg];
        EXPECT_NEAR(lp.foot_position.x() - hip.x(), v_cmd * 0.4 / 2, 2e-3) << "leg " << leg << " tick " << k;
        EXPECT_NEAR(lp.foot_position.y() - hip.y(), 0.0, 1e-9);
        ++touchdowns;
      }
    }
    EXPECT_NEAR(plan.body.position.z(), 0.42, 1e-12);
    if (k > 400) max_com_error = std::max(max_com_error, std::abs(plan.body.position.x() - s.base_position.x()));
    prev = plan;
  }
  EXPECT_NEAR(s.base_position.x(), 10.0 * v_cmd, 1e-9);
  EXPECT_GT(touchdowns, 40);
  // Smooth: no planned foot moves more than 1 cm in a 2.5 ms tick (4 m/s).
  EXPECT_LT(max_step, 0.01);
  for (double a : swing_apexes) EXPECT_NEAR(a, params.swing_apex_m, 1e-3);
  // The CoM target (the feet's weighted mean) moves along with the body.
  EXPECT_LT(max_com_error, 0.05);
  RecordProperty("max_foot_step_m", std::to_string(max_step));
  RecordProperty("max_com_error_m", std::to_string(max_com_error));
}

// The hind feet can swing their own way: a lower apex, at another phase of the swing;
// the fore feet keep theirs.
TEST(MotionGenerator, TheHindFeetSwingToTheirOwnApexAtTheirOwnPhase) {
  const double dt = 0.0025, v_cmd = 0.3;
  MotionParams params;
  params.swing_apex_m = 0.08;
  params.swing_apex_phase = 0.6;
  params.swing_apex_hind_scale = 0.5;
  params.swing_apex_phase_hind_shift = -0.25;
  MotionGenerator mg(pattern("trot"), params, geometry());
  MeasuredState s = standing();
  MotionPlan prev = mg.update(0.0, s, {v_cmd, 0.0, 0.0});
  std::array<double, 4> apex{}, apex_phase{};
  std::array<std::vector<double>, 4> apexes, phases;
  for (int k = 1; k <= 2000; ++k) {   // 5 s
    s = move_with(prev, s, dt);
    const MotionPlan plan = mg.update(dt, s, {v_cmd, 0.0, 0.0});
    for (int leg = 0; leg < gait::kNumLegs; ++leg) {
      const auto& lp = plan.legs[leg];
      if (lp.state == LegState::Swing) {
        const double lift = lp.foot_position.z() - lp.liftoff_position.z();
        if (lift > apex[leg]) {
          apex[leg] = lift;
          apex_phase[leg] = lp.phase;
        }
      } else if (prev.legs[leg].state == LegState::Swing) {
        apexes[leg].push_back(apex[leg]);
        phases[leg].push_back(apex_phase[leg]);
        apex[leg] = 0.0;
      }
    }
    prev = plan;
  }
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    ASSERT_GT(apexes[leg].size(), 5u) << leg;
    const bool fore = gait::is_fore(leg);
    for (std::size_t i = 1; i < apexes[leg].size(); ++i) {   // the first swing may start mid-way
      EXPECT_NEAR(apexes[leg][i], fore ? 0.08 : 0.04, 1e-3) << leg;
      EXPECT_NEAR(phases[leg][i], fore ? 0.6 : 0.35, 0.02) << leg;
    }
  }
}

TEST(MotionGenerator, CopiesContinueIdentically) {
  const double dt = 0.0025;
  MotionGenerator a(pattern("bound"), MotionParams{}, geometry());
  MeasuredState s = standing();
  MotionPlan plan = a.update(0.0, s, {0.2, 0.0, 0.1});
  for (int k = 0; k < 600; ++k) {
    s = follow(plan, s, dt);
    plan = a.update(dt, s, {0.2, 0.0, 0.1});
  }
  MotionGenerator b = a;
  MeasuredState sb = s;
  MotionPlan pb = plan;
  for (int k = 0; k < 600; ++k) {
    s = follow(plan, s, dt);
    sb = follow(pb, sb, dt);
    plan = a.update(dt, s, {0.2, 0.0, 0.1});
    pb = b.update(dt, sb, {0.2, 0.0, 0.1});
    for (int leg = 0; leg < gait::kNumLegs; ++leg) ASSERT_EQ(plan.legs[leg].foot_position, pb.legs[leg].foot_position);
    ASSERT_EQ(plan.body.position, pb.body.position);
  }
}

TEST(MotionGenerator, LiveGaitChangeKeepsThePhase) {
  const double dt = 0.0025;
  MotionGenerator mg(pattern("trot"), MotionParams{}, geometry());
  MeasuredState s = standing();
  MotionPlan plan = mg.update(0.0, s, {});
  for (int k = 0; k < 123; ++k) plan = mg.update(dt, s = follow(plan, s, dt), {});
  const double before = plan.gait.fore_phase;
  gait::ApsParams faster = mg.gait();
  faster.cycle_fore_s = faster.cycle_hind_s = 0.6;
  mg.set_gait(faster);
  plan = mg.update(dt, s = follow(plan, s, dt), {});
  EXPECT_NEAR(plan.gait.fore_phase, before + dt / 0.6, 1e-12);
  gait::ApsParams bad = faster;
  bad.lag_pair = 2.0;
  EXPECT_THROW(mg.set_gait(bad), std::invalid_argument);
  EXPECT_EQ(mg.gait(), faster);
}

TEST(MotionGenerator, LateTouchdownTakesTheMeasuredFoothold) {
  const double dt = 0.0025;
  MotionGenerator mg(pattern("trot"), MotionParams{}, geometry());
  MeasuredState s = standing();
  MotionPlan plan = mg.update(0.0, s, {});
  // Run until RF (swing at t = 0) is planned in stance, without its contact.
  int k = 0;
  while (plan.legs[gait::RF].state == LegState::Swing) {
    s = follow(plan, s, dt);
    s.foot_contact[gait::RF] = false;
    plan = mg.update(dt, s, {});
    ASSERT_LT(++k, 1000);
  }
  const Vec3 planned = plan.legs[gait::RF].foot_position;
  // Two ticks later the foot finds the ground 3 cm lower (a step down).
  s = follow(plan, s, dt);
  s.foot_contact[gait::RF] = false;
  plan = mg.update(dt, s, {});
  EXPECT_EQ(plan.legs[gait::RF].foot_position, planned);
  s = follow(plan, s, dt);
  s.foot_position[gait::RF].z() -= 0.03;
  s.foot_contact[gait::RF] = true;
  plan = mg.update(dt, s, {});
  EXPECT_NEAR(plan.legs[gait::RF].foot_position.z(), planned.z() - 0.03, 1e-12);
}

// A robot held still while commanded 0.2 m/s forward: the integral of its speed error
// grows by -0.2 m per second and moves the swing targets back by k_i sqrt(h / g) times
// it, until k_i times it reaches the 0.5 m/s limit; reset() forgets it.
TEST(MotionGenerator, IntegralFeedbackAccumulatesTheSpeedErrorWithinItsLimit) {
  const double dt = 0.0025;
  MotionParams with;
  with.placement_integral_gain = 2.0;
  MotionGenerator plain(pattern("trot"), MotionParams{}, geometry()), integral(pattern("trot"), with, geometry());
  const MeasuredState s = standing();
  const Command c{0.2, 0.0, 0.0};
  plain.update(0.0, s, c);
  integral.update(0.0, s, c);
  const double h = 0.42 - geometry().foot_radius_m, k = 2.0 * std::sqrt(h / kGravity);
  auto back_step = [&](int ticks) {
    MotionPlan a, b;
    for (int i = 0; i < ticks; ++i) {
      a = plain.update(dt, s, c);
      b = integral.update(dt, s, c);
    }
    const int leg = a.legs[gait::LF].state == LegState::Swing ? gait::LF : gait::RF;
    return (a.legs[leg].touchdown_target - b.legs[leg].touchdown_target).x();
  };
  EXPECT_NEAR(back_step(40), k * 0.2 * 40 * dt, 1e-9);      // 0.1 s: integral -0.02 m
  EXPECT_NEAR(back_step(4000), k * 0.5 / 2.0, 1e-9);        // 10 s: held at 0.5 / k_i
  integral.reset();
  plain.reset();
  integral.update(0.0, s, c);
  plain.update(0.0, s, c);
  EXPECT_NEAR(back_step(1), k * 0.2 * dt, 1e-9);
}

// With the lateral share 0 only the speed error along the heading is integrated: a robot
// held still while commanded 0.2 m/s forward and 0.1 m/s to the left steps back as with
// both axes on, and its swing targets stay where the proportional step puts them sideways.
TEST(MotionGenerator, AZeroLateralShareIntegratesAlongTheHeadingOnly) {
  const double dt = 0.0025;
  MotionParams both, heading_only;
  both.placement_integral_gain = heading_only.placement_integral_gain = 2.0;
  heading_only.placement_integral_lateral_share = 0.0;
  MotionGenerator plain(pattern("trot"), MotionParams{}, geometry()), a(pattern("trot"), both, geometry()),
      b(pattern("trot"), heading_only, geometry());
  const MeasuredState s = standing();
  const Command c{0.2, 0.1, 0.0};
  MotionPlan p0 = plain.update(0.0, s, c), pa = a.update(0.0, s, c), pb = b.update(0.0, s, c);
  for (int i = 0; i < 40; ++i) {
    p0 = plain.update(dt, s, c);
    pa = a.update(dt, s, c);
    pb = b.update(dt, s, c);
  }
  const int leg = p0.legs[gait::LF].state == LegState::Swing ? gait::LF : gait::RF;
  const Vec3 da = pa.legs[leg].touchdown_target - p0.legs[leg].touchdown_target;
  const Vec3 db = pb.legs[leg].touchdown_target - p0.legs[leg].touchdown_target;
  const double h = 0.42 - geometry().foot_radius_m, k = 2.0 * std::sqrt(h / kGravity);
  EXPECT_NEAR(da.x(), -k * 0.2 * 40 * dt, 1e-9);
  EXPECT_NEAR(da.y(), -k * 0.1 * 40 * dt, 1e-9);
  EXPECT_NEAR(db.x(), da.x(), 1e-12);
  EXPECT_NEAR(db.y(), 0.0, 1e-12);
}

TEST(MotionGenerator, YawRateTurnsTheHeading) {
  const double dt = 0.0025;
  MotionGenerator mg(pattern("trot"), MotionParams{}, geometry());
  MeasuredState s = standing();
  MotionPlan plan = mg.update(0.0, s, {0.0, 0.0, 0.5});
  for (int k = 0; k < 400; ++k) plan = mg.update(dt, s = follow(plan, s, dt), {0.0, 0.0, 0.5});
  EXPECT_NEAR(plan.body.heading_rad, 0.5, 1e-9);
  EXPECT_NEAR(heading_of(plan.body.orientation), 0.5, 1e-9);
  EXPECT_NEAR(plan.body.angular_velocity.z(), 0.5, 1e-12);
}

TEST(MotionGenerator, HipHeightCurvesPitchTheBody) {
  // A bound whose hind hips dip at the hind touch-down: hind phase 0.
  MotionParams p;
  p.hip_height_hind_knots = {-0.03, 0.0, 0.0, 0.0, 0.0};
  MotionGenerator mg(pattern("bound"), p, geometry());
  MeasuredState s = standing();
  MotionPlan plan = mg.update(0.0, s, {});
  const double dt = 0.0025;
  double min_pitch = 1.0;
  for (int k = 0; k < 400; ++k) {
    plan = mg.update(dt, s = follow(plan, s, dt), {});
    min_pitch = std::min(min_pitch, plan.body.pitch_rad);
    EXPECT_NEAR(plan.body.hip_height_fore_m, 0.42, 1e-12);
  }
  // Hind hips 3 cm low: the nose points up, pitch atan2(-0.03, 0.505).
  EXPECT_NEAR(min_pitch, std::atan2(-0.03, 0.505), 1e-4);
}

namespace {

// A trot played back with perfect tracking until RF is `phase` into a swing, then one
// tick on which RF meets something (contact sensed, the foot where it was), then
// perfect tracking again with RF held where the plan puts it. Returns RF's planned
// position on each tick after the contact, with its swing phase. The base runs steadily
// at the commanded 0.2 m/s at the plan's height: played back from the plan, the base's
// velocity would follow the CoM target and with it the swing foot (its CoM weight), and
// the foot placement would feed back through that velocity.
struct SwingSample {
  double phase;
  Eigen::Vector3d foot;
};
// With held_back_m > 0 RF meets no sensed contact but lags its plan by that much along x
// (the trot runs along x) on `held_ticks` ticks in a row, as a foot pressed against a
// riser does.
MeasuredState follow_steadily(const MotionPlan& plan, const MeasuredState& prev, double dt, double speed_mps) {
  MeasuredState s = follow(plan, prev, dt);
  s.base_position = {prev.base_position.x() + speed_mps * dt, prev.base_position.y(), plan.body.position.z()};
  s.base_linear_velocity = {speed_mps, 0.0, 0.0};
  return s;
}

// Plays the trot back from standing, commanded 0.2 m/s, until RF is `phase` into a swing
// that started in this playback; returns that tick's plan, `s` the state that follows it.
const MotionPlan* play_to_rf_swing_phase(MotionGenerator& mg, MeasuredState& s, double dt, double phase) {
  s = standing();
  const MotionPlan* plan = &mg.update(0.0, s, {0.2, 0.0, 0.0});
  bool was_stance = plan->legs[gait::RF].state == LegState::Stance;
  for (int i = 0; i < 4000; ++i) {
    s = follow_steadily(*plan, s, dt, 0.2);
    plan = &mg.update(dt, s, {0.2, 0.0, 0.0});
    const auto& rf = plan->legs[gait::RF];
    if (rf.state == LegState::Stance) was_stance = true;
    if (was_stance && rf.state == LegState::Swing && rf.phase >= phase) break;
  }
  s = follow_steadily(*plan, s, dt, 0.2);
  return plan;
}

std::vector<SwingSample> swing_after_contact(const MotionParams& p, double contact_phase, Eigen::Vector3d* met = nullptr,
                                             double held_back_m = 0.0, int held_ticks = 3) {
  MotionGenerator mg(pattern("trot"), p, geometry());
  const double dt = 0.0025;
  MeasuredState s;
  const MotionPlan* plan = play_to_rf_swing_phase(mg, s, dt, contact_phase);
  if (held_back_m > 0.0) {
    for (int k = 1; k < held_ticks; ++k) {
      s.foot_position[gait::RF].x() -= held_back_m;
      plan = &mg.update(dt, s, {0.2, 0.0, 0.0});
      s = follow_steadily(*plan, s, dt, 0.2);
    }
    s.foot_position[gait::RF].x() -= held_back_m;
  } else {
    s.foot_contact[gait::RF] = true;
  }
  if (met) *met = s.foot_position[gait::RF];
  plan = &mg.update(dt, s, {0.2, 0.0, 0.0});
  std::vector<SwingSample> out;
  while (plan->legs[gait::RF].state == LegState::Swing) {
    out.push_back({plan->legs[gait::RF].phase, plan->legs[gait::RF].foot_position});
    s = follow_steadily(*plan, s, dt, 0.2);
    plan = &mg.update(dt, s, {0.2, 0.0, 0.0});
  }
  return out;
}

std::vector<SwingSample> swing_after_contact(double lift_m, double contact_phase, Eigen::Vector3d* met = nullptr,
                                             double lag_m = 0.0, double held_back_m = 0.0, int held_ticks = 3) {
  MotionParams p;
  p.stumble_lift_m = lift_m;
  p.stumble_lag_m = lag_m;
  return swing_after_contact(p, contact_phase, met, held_back_m, held_ticks);
}

// The first sample at which the foot has left the point it was held at (3 cm back from
// where it met something) by more than 1 mm along x.
std::size_t first_swing_on(const std::vector<SwingSample>& swing, const Eigen::Vector3d& met) {
  std::size_t i = 0;
  while (i < swing.size() && std::abs(swing[i].foot.x() - (met.x() - 0.03)) < 1e-3) ++i;
  return i;
}

}  // namespace

TEST(StumbleReflex, AContactMidSwingLiftsTheFootAndSetsItDownAsPlanned) {
  const auto plain = swing_after_contact(0.0, 0.4);
  Eigen::Vector3d met;
  const auto reflex = swing_after_contact(0.06, 0.4, &met);
  ASSERT_EQ(plain.size(), reflex.size());
  ASSERT_GT(plain.size(), 20u);
  double most_above = 0.0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    const double above = reflex[i].foot.z() - plain[i].foot.z();
    EXPECT_GE(above, -1e-9) << "phase " << plain[i].phase;
    most_above = std::max(most_above, above);
  }
  // Lifted by the reflex's height (6 cm) at its top ...
  EXPECT_NEAR(most_above, 0.06, 0.005);
  // ... held 3 cm back from where it met something while it rises (so it does not push
  // on into it) ...
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(reflex[i].foot.x(), met.x() - 0.03, 1e-3) << i;
    EXPECT_NEAR(reflex[i].foot.y(), met.y(), 1e-3) << i;
  }
  // ... and back on the planned path for the touch-down.
  EXPECT_NEAR(reflex.back().foot.z(), plain.back().foot.z(), 0.005);
  EXPECT_NEAR(reflex.back().foot.x(), plain.back().foot.x(), 0.005);
}

// A foot held back against a riser senses no vertical load; its lag behind the plan
// starts the same reflex, when the lag trigger is on and the lag exceeds it.
TEST(StumbleReflex, AFootHeldBackBehindItsPlanStumblesWithoutASensedContact) {
  // The same playback with the reflex off: RF held back 6 cm on three ticks, then free.
  const auto plain = swing_after_contact(0.0, 0.4, nullptr, 0.0, 0.06);
  Eigen::Vector3d met;
  const auto reflex = swing_after_contact(0.06, 0.4, &met, 0.04, 0.06);
  ASSERT_EQ(plain.size(), reflex.size());
  ASSERT_GT(plain.size(), 20u);
  double most_above = 0.0;
  for (std::size_t i = 0; i < plain.size(); ++i) most_above = std::max(most_above, reflex[i].foot.z() - plain[i].foot.z());
  EXPECT_NEAR(most_above, 0.06, 0.005);
  EXPECT_NEAR(reflex[0].foot.x(), met.x() - 0.03, 1e-3) << "steps back from where it was held";

  // A lag within the threshold, a lag on two ticks only (the estimate's noise), or the
  // trigger off, is no stumble: the foot swings on as planned.
  auto same_as_plain = [&](const std::vector<SwingSample>& other, const std::vector<SwingSample>& base) {
    if (other.size() != base.size()) return false;
    for (std::size_t i = 0; i < other.size(); ++i)
      if (std::abs(other[i].foot.z() - base[i].foot.z()) > 1e-9) return false;
    return true;
  };
  EXPECT_TRUE(same_as_plain(swing_after_contact(0.06, 0.4, nullptr, 0.07, 0.06), plain));
  EXPECT_TRUE(same_as_plain(swing_after_contact(0.06, 0.4, nullptr, 0.0, 0.06), plain));
  EXPECT_TRUE(same_as_plain(swing_after_contact(0.06, 0.4, nullptr, 0.04, 0.06, 2),
                            swing_after_contact(0.0, 0.4, nullptr, 0.0, 0.06, 2)));
}

TEST(StumbleReflex, AContactWhileTheFootIsStillLeavingTheGroundIsNoStumble) {
  const auto plain = swing_after_contact(0.0, 0.05);
  const auto reflex = swing_after_contact(0.06, 0.05);
  ASSERT_EQ(plain.size(), reflex.size());
  for (std::size_t i = 0; i < plain.size(); ++i)
    EXPECT_NEAR((reflex[i].foot - plain[i].foot).norm(), 0.0, 1e-12) << "phase " << plain[i].phase;
}

// stumble_phase_max: a contact late in the swing (phase 0.7, the foot on its way down)
// is an early touch-down at the default 0.6, the plan unchanged; with the window open to
// 0.8 it starts the reflex, which lifts the foot.
TEST(StumbleReflex, ALateContactStartsTheReflexOnlyWithinItsPhaseWindow) {
  MotionParams p;
  p.stumble_lift_m = 0.06;
  p.swing_apex_phase = 0.45;   // so that the plan still has the foot 2 cm up at 0.7
  MotionParams plain_params = p;
  plain_params.stumble_lift_m = 0.0;
  const auto plain = swing_after_contact(plain_params, 0.7);
  const auto closed = swing_after_contact(p, 0.7);
  p.stumble_phase_max = 0.8;
  const auto open = swing_after_contact(p, 0.7);
  ASSERT_GT(plain.size(), 5u);
  ASSERT_EQ(plain.size(), closed.size());
  ASSERT_EQ(plain.size(), open.size());
  double closed_above = 0.0, open_above = 0.0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    closed_above = std::max(closed_above, std::abs(closed[i].foot.z() - plain[i].foot.z()));
    open_above = std::max(open_above, open[i].foot.z() - plain[i].foot.z());
  }
  EXPECT_LT(closed_above, 1e-12);
  EXPECT_GT(open_above, 0.02);
}

// stumble_release: the held foot swings on once it has risen that share of the lift above
// where it met something, before the lift is complete; stumble_resume: how much of the
// swing it takes to get back onto its path. Either way it lands as planned.
TEST(StumbleReflex, AReleasedFootSwingsOnBeforeItsLiftIsComplete) {
  MotionParams p;
  p.stumble_lift_m = 0.06;
  Eigen::Vector3d met;
  const auto waits = swing_after_contact(p, 0.4, &met);
  p.stumble_release = 0.25;
  Eigen::Vector3d met_released;
  const auto released = swing_after_contact(p, 0.4, &met_released);
  ASSERT_EQ(waits.size(), released.size());
  ASSERT_GT(waits.size(), 20u);
  EXPECT_NEAR((met - met_released).norm(), 0.0, 1e-12);

  // Without a release the foot waits for the whole lift (a fifth of the swing); released,
  // it goes while it is still low: from a quarter of the lift (1.5 cm) up, played back
  // with perfect tracking, and 1 mm on its way below half the lift.
  const std::size_t go_waits = first_swing_on(waits, met), go_released = first_swing_on(released, met);
  ASSERT_LT(go_waits, waits.size());
  EXPECT_NEAR(waits[go_waits].phase, 0.62, 0.015);
  EXPECT_GT(waits[go_waits].foot.z() - met.z(), 0.05);
  EXPECT_LT(released[go_released].phase, 0.5);
  EXPECT_LT(released[go_released].foot.z() - met.z(), 0.03);
  // Both lift the foot just as high, and both touch down on the planned path.
  double top_waits = 0.0, top_released = 0.0;
  for (std::size_t i = 0; i < waits.size(); ++i) {
    top_waits = std::max(top_waits, waits[i].foot.z());
    top_released = std::max(top_released, released[i].foot.z());
  }
  EXPECT_NEAR(top_waits, top_released, 1e-9);
  EXPECT_NEAR((released.back().foot - waits.back().foot).norm(), 0.0, 0.005);

  // A shorter resume is back on the path sooner: a tenth of the swing after the release
  // the foot is where the default fifth has it only half-way back.
  p.stumble_resume = 0.1;
  const auto quick = swing_after_contact(p, 0.4, &met);
  const auto plain = swing_after_contact(0.0, 0.4);
  ASSERT_EQ(quick.size(), plain.size());
  const double release_phase = released[go_released].phase;
  for (std::size_t i = 0; i < quick.size(); ++i) {
    if (quick[i].phase < release_phase + 0.11 || quick[i].phase > release_phase + 0.15) continue;
    EXPECT_NEAR(quick[i].foot.x(), plain[i].foot.x(), 1e-3) << "phase " << quick[i].phase;
    EXPECT_GT(std::abs(released[i].foot.x() - plain[i].foot.x()), 0.005) << "phase " << quick[i].phase;
  }
}

namespace {

// The plan's forward speed over the 0.5 s after RF meets something at swing phase 0.4
// (commanded 0.2 m/s), one sample per tick; the first is the stumble's own tick.
std::vector<double> planned_speed_after_contact(const MotionParams& p) {
  MotionGenerator mg(pattern("trot"), p, geometry());
  const double dt = 0.0025;
  MeasuredState s;
  play_to_rf_swing_phase(mg, s, dt, 0.4);
  s.foot_contact[gait::RF] = true;
  std::vector<double> out;
  for (int i = 0; i < 200; ++i) {
    const MotionPlan* plan = &mg.update(dt, s, {0.2, 0.0, 0.0});
    out.push_back(plan->body.linear_velocity.x());
    s = follow_steadily(*plan, s, dt, 0.2);
  }
  return out;
}

}  // namespace

// stumble_brake: a stumble takes that share of the commanded speed off the plan and gives
// it back linearly over stumble_brake_s; without the brake the plan keeps the command.
TEST(StumbleReflex, TheBrakeSlowsThePlanAfterAStumbleAndGivesTheSpeedBack) {
  MotionParams p;
  p.stumble_lift_m = 0.06;
  const auto unbraked = planned_speed_after_contact(p);
  for (double v : unbraked) EXPECT_NEAR(v, 0.2, 1e-12);

  p.stumble_brake = 0.5;
  p.stumble_brake_s = 0.3;
  const auto braked = planned_speed_after_contact(p);
  ASSERT_EQ(braked.size(), 200u);
  EXPECT_NEAR(braked[0], 0.1, 1e-9) << "half the command at the stumble";
  // 0.15 s (60 ticks) later, half-way back: 0.15 m/s; from 0.3 s on, the command.
  EXPECT_NEAR(braked[60], 0.15, 1e-9);
  for (std::size_t i = 1; i < 119; ++i) EXPECT_GT(braked[i], braked[i - 1]) << i;
  for (std::size_t i = 121; i < braked.size(); ++i) EXPECT_NEAR(braked[i], 0.2, 1e-12) << i;

  // No stumble, no brake: the reflex off, the brake set.
  p.stumble_lift_m = 0.0;
  for (double v : planned_speed_after_contact(p)) EXPECT_NEAR(v, 0.2, 1e-12);
}
