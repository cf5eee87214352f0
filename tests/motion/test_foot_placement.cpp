// Foot placement, swing path, CoM weights and hip heights: the pieces of the generator.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motion/com_target.h"
#include "motion/foot_placement.h"
#include "motion/hip_heights.h"
#include "motion/swing_trajectory.h"

using namespace pronk::motion;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {

// A StarlETH-like fore-left leg standing at 0.42 m, moving forward at 0.5 m/s.
PlacementInput standing_input() {
  PlacementInput in;
  in.hip = {0.2525, 0.185, 0.42};
  in.reach_centre = {0.2525, 0.185, 0.42 - 0.0685};
  in.max_reach_m = 0.435;
  in.velocity = {0.5, 0.0};
  in.desired_velocity = {0.5, 0.0};
  in.desired_hip_velocity = {0.5, 0.0};
  in.heading_rad = 0.0;
  in.ground_z = 0.025;
  in.stance_duration_s = 0.4;
  return in;
}

}  // namespace

TEST(FootPlacement, NoFeedbackAtTheDesiredSpeed) {
  const MotionParams p;
  const Placement out = place_foot(standing_input(), p);
  EXPECT_EQ(out.feedback_step, Vector2d::Zero());
  // Only the feed-forward step v_des T_stance / 2 = 0.1 m ahead of the hip.
  EXPECT_NEAR(out.feedforward_step.x(), 0.1, 1e-12);
  EXPECT_NEAR(out.target.x(), 0.2525 + 0.1, 1e-12);
  EXPECT_NEAR(out.target.y(), 0.185, 1e-12);
  EXPECT_EQ(out.target.z(), 0.025);
  EXPECT_FALSE(out.step_limited);
  EXPECT_FALSE(out.reach_limited);
}

TEST(FootPlacement, FeedbackIsTheInvertedPendulumStep) {
  MotionParams p;
  PlacementInput in = standing_input();
  in.velocity = {0.6, -0.1};
  const Placement out = place_foot(in, p);
  const double k = 1.1 * std::sqrt((0.42 - 0.025) / kGravity);
  EXPECT_NEAR(out.feedback_step.x(), k * 0.1, 1e-12);
  EXPECT_NEAR(out.feedback_step.y(), -k * 0.1, 1e-12);
}

TEST(FootPlacement, IntegralFeedbackStepsOutASteadyOffset) {
  MotionParams p;
  PlacementInput in = standing_input();
  in.speed_error_integral = {0.2, -0.1};
  // Off by default: the integral is ignored.
  EXPECT_EQ(place_foot(in, p).feedback_step, Vector2d::Zero());
  p.placement_integral_gain = 0.5;
  const Placement out = place_foot(in, p);
  const double k = 0.5 * std::sqrt((0.42 - 0.025) / kGravity);
  EXPECT_NEAR(out.feedback_step.x(), k * 0.2, 1e-12);
  EXPECT_NEAR(out.feedback_step.y(), -k * 0.1, 1e-12);
  // The lateral share scales the lateral axis only.
  p.placement_integral_lateral_share = 0.25;
  const Placement quarter = place_foot(in, p);
  EXPECT_NEAR(quarter.feedback_step.x(), k * 0.2, 1e-12);
  EXPECT_NEAR(quarter.feedback_step.y(), -0.25 * k * 0.1, 1e-12);
}

TEST(FootPlacement, LargerSpeedErrorStepsFurther) {
  const MotionParams p;
  double last_x = -1e9, last_y = 1e9;
  for (double error = -0.4; error <= 0.4; error += 0.05) {
    PlacementInput in = standing_input();
    in.velocity = in.desired_velocity + Vector2d(error, -error);
    const Placement out = place_foot(in, p);
    EXPECT_GT(out.target.x(), last_x) << error;
    EXPECT_LT(out.target.y(), last_y) << error;
    last_x = out.target.x();
    last_y = out.target.y();
  }
}

TEST(FootPlacement, StepsAreClampedInTheHeadingFrame) {
  MotionParams p;
  PlacementInput in = standing_input();
  in.heading_rad = 0.7;
  in.desired_velocity = in.desired_hip_velocity = Vector2d::Zero();
  // 10 m/s along the robot's forward axis: a huge feedback step, clamped to 0.25 m.
  in.velocity = 10.0 * Vector2d(std::cos(0.7), std::sin(0.7));
  in.max_reach_m = 10.0;   // no reach limit here
  const Placement out = place_foot(in, p);
  EXPECT_TRUE(out.step_limited);
  EXPECT_FALSE(out.reach_limited);
  const Vector2d step = out.target.head<2>() - in.hip.head<2>();
  EXPECT_NEAR(step.norm(), 0.25, 1e-12);
  EXPECT_NEAR(std::atan2(step.y(), step.x()), 0.7, 1e-12);
}

TEST(FootPlacement, TargetsNeverLeaveTheReach) {
  MotionParams p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int limited = 0;
  for (int i = 0; i < 5000; ++i) {
    PlacementInput in = standing_input();
    in.hip.z() = 0.3 + 0.25 * (u(rng) + 1.0);   // 0.3 .. 0.8 m: sometimes out of reach
    in.reach_centre = in.hip - Vector3d(0.0, 0.0, 0.0685);
    in.velocity = {2.0 * u(rng), 2.0 * u(rng)};
    in.desired_velocity = {u(rng), u(rng)};
    in.desired_hip_velocity = in.desired_velocity;
    in.heading_rad = 3.0 * u(rng);
    in.offset = {0.3 * u(rng), 0.3 * u(rng)};
    p.placement_step_limit_m = 0.5;
    const Placement out = place_foot(in, p);
    const double reach = in.max_reach_m - p.placement_reach_margin_m;
    const double dz = in.reach_centre.z() - in.ground_z;
    limited += out.reach_limited;
    if (dz <= reach) {
      EXPECT_LE((out.target - in.reach_centre).norm(), reach + 1e-12);
    } else {
      // Out of reach even straight down: the target is straight below the joint.
      EXPECT_NEAR((out.target.head<2>() - in.reach_centre.head<2>()).norm(), 0.0, 1e-12);
    }
  }
  EXPECT_GT(limited, 500);   // the limit was exercised
}

TEST(SwingPath, StartsAtLiftoffEndsAtTargetAndBlendsAsPublished) {
  const MotionParams p;   // fore-aft done at 0.6, lateral from 0.3 to 0.8
  const SwingHeightCurve h(p.swing_apex_m, p.swing_apex_phase);
  SwingInput in;
  in.liftoff = {0.0, 0.0, 0.025};
  in.target = {0.2, 0.1, 0.025};
  in.phase_rate = 1.0 / 0.4;
  auto at = [&](double s) {
    in.phase = s;
    return swing_foot(in, p, h);
  };
  EXPECT_NEAR((at(0.0).position - in.liftoff).norm(), 0.0, 1e-12);
  EXPECT_NEAR((at(1.0).position - in.target).norm(), 0.0, 1e-12);
  EXPECT_NEAR(at(0.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(at(1.0).velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(at(0.6).position.x(), 0.2, 1e-12);     // fore-aft reached at 60 %
  EXPECT_NEAR(at(0.3).position.y(), 0.0, 1e-12);     // lateral not started before 30 %
  EXPECT_NEAR(at(0.8).position.y(), 0.1, 1e-12);     // and done at 80 %
  EXPECT_NEAR(at(0.5).position.z(), 0.025 + 0.09, 1e-12);   // apex at mid swing
  // Velocity is the time derivative of position.
  for (double s = 0.05; s < 1.0; s += 0.1) {
    const double ds = 1e-6;
    const Vector3d num = (at(s + ds).position - at(s - ds).position) / (2.0 * ds) * in.phase_rate;
    EXPECT_NEAR((at(s).velocity - num).norm(), 0.0, 1e-6) << s;
  }
}

TEST(SwingPath, BlendingIsInTheHeadingFrame) {
  const MotionParams p;
  const SwingHeightCurve h(p.swing_apex_m, p.swing_apex_phase);
  SwingInput in;
  in.liftoff = Vector3d::Zero();
  in.heading_rad = M_PI / 2;   // facing +y: fore-aft is world y
  in.target = {0.1, 0.2, 0.0}; // 0.2 forward, 0.1 to the right
  in.phase = 0.3;
  const FootPoint f = swing_foot(in, p, h);
  EXPECT_NEAR(f.position.x(), 0.0, 1e-12);   // lateral (world x) not started yet
  EXPECT_GT(f.position.y(), 0.05);           // fore-aft well under way
}

TEST(ComTarget, WeightsFollowThePhases) {
  const MotionParams p;   // 0.15 / 0.7 / 0.7
  using pronk::gait::LegState;
  EXPECT_EQ(com_weight(LegState::Stance, 0.0, p), 1.0);
  EXPECT_EQ(com_weight(LegState::Stance, 0.7, p), 1.0);
  EXPECT_NEAR(com_weight(LegState::Stance, 0.85, p), 0.575, 1e-12);
  EXPECT_NEAR(com_weight(LegState::Stance, 1.0, p), 0.15, 1e-12);   // == swing start
  EXPECT_EQ(com_weight(LegState::Swing, 0.0, p), 0.15);
  EXPECT_EQ(com_weight(LegState::Swing, 0.7, p), 0.15);
  EXPECT_NEAR(com_weight(LegState::Swing, 1.0, p), 1.0, 1e-12);     // == stance start
  const std::array<Vector3d, 4> feet = {Vector3d(1, 1, 0), Vector3d(1, -1, 0), Vector3d(-1, 1, 0), Vector3d(-1, -1, 0)};
  EXPECT_NEAR((com_target(feet, {1, 1, 1, 1}) - Vector2d::Zero()).norm(), 0.0, 1e-15);
  // Heavier left feet pull the target left.
  EXPECT_NEAR(com_target(feet, {1, 0.15, 1, 0.15}).y(), 0.85 / 1.15, 1e-12);
}

TEST(HipHeights, HeightIsTheMeanAndPitchFromTheDifference) {
  MotionParams p;
  p.hip_height_fore_m = 0.40;
  p.hip_height_hind_m = 0.44;
  const HipHeights hh(p);
  const BodyHeightPitch b = hh.at(0.3, 0.8, 2.0, 2.0, 0.505);
  EXPECT_NEAR(b.height_m, 0.42, 1e-12);
  EXPECT_NEAR(b.pitch_rad, std::atan2(0.04, 0.505), 1e-12);   // hind higher: nose down, positive
  EXPECT_EQ(b.height_rate_mps, 0.0);
  EXPECT_EQ(b.pitch_rate_radps, 0.0);
}

TEST(HipHeights, RatesAreTimeDerivatives) {
  MotionParams p;
  p.hip_height_fore_knots = {0.0, 0.03, 0.0, -0.03};
  p.hip_height_hind_knots = {0.02, 0.0, -0.02, 0.01, 0.0};
  const HipHeights hh(p);
  const double rate_f = 1.0 / 0.5, rate_h = 1.0 / 0.6, dt = 1e-6;
  for (double t = 0.0; t < 1.0; t += 0.07) {
    const auto a = hh.at(t * rate_f, t * rate_h, rate_f, rate_h, 0.505);
    const auto b = hh.at((t + dt) * rate_f, (t + dt) * rate_h, rate_f, rate_h, 0.505);
    const auto c = hh.at((t - dt) * rate_f, (t - dt) * rate_h, rate_f, rate_h, 0.505);
    EXPECT_NEAR(a.height_rate_mps, (b.height_m - c.height_m) / (2 * dt), 1e-6);
    EXPECT_NEAR(a.pitch_rate_radps, (b.pitch_rad - c.pitch_rad) / (2 * dt), 1e-6);
  }
}
