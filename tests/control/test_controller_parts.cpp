// Virtual model control, the contact state machine and leg control on their own.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/contact_state.h"
#include "control/controller_params.h"
#include "control/leg_control.h"
#include "control/load_integral.h"
#include "control/position_filter.h"
#include "control/virtual_model.h"
#include "model/robot_model.h"

using namespace pronk::control;
using Eigen::Vector3d;

TEST(VirtualModel, AtTheTargetOnlyGravityIsCompensated) {
  BodyMotion target;
  target.position = Vector3d(0.1, 0.2, 0.42);
  const BodyWrench w = virtual_model(VirtualModelGains{}, target, target, 26.8, Vector3d(0, 0, -9.81));
  EXPECT_TRUE(w.force.isApprox(Vector3d(0, 0, 26.8 * 9.81), 1e-12));
  EXPECT_LT(w.torque.norm(), 1e-12);
}

TEST(VirtualModel, GainsActAlongTheHeadingFrame) {
  VirtualModelGains g;
  g.heading = {100, 0, 0};
  g.lateral = {0, 0, 0};
  g.vertical = {0, 0, 0};
  BodyMotion desired, measured;
  // Robot turned by 90 degrees: its heading is world +y.
  measured.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));
  desired.orientation = measured.orientation;
  desired.position = Vector3d(0, 0.1, 0);   // 10 cm ahead along the heading
  const BodyWrench w = virtual_model(g, desired, measured, 0.0, Vector3d(0, 0, -9.81));
  EXPECT_TRUE(w.force.isApprox(Vector3d(0, 10, 0), 1e-9)) << w.force.transpose();
  // The lateral gain is zero, so a sideways error (world x here) gives no force.
  desired.position = Vector3d(0.1, 0, 0);
  EXPECT_LT(virtual_model(g, desired, measured, 0.0, Vector3d(0, 0, -9.81)).force.norm(), 1e-9);
}

TEST(VirtualModel, PitchErrorGivesARestoringTorque) {
  VirtualModelGains g;
  BodyMotion desired, measured;
  measured.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Vector3d::UnitY()));  // nose down
  const BodyWrench w = virtual_model(g, desired, measured, 0.0, Vector3d(0, 0, -9.81));
  EXPECT_NEAR(w.torque.y(), -g.pitch.kp * 0.1, 1e-9);
  EXPECT_NEAR(w.torque.x(), 0.0, 1e-9);
  // Feed-forward on the desired speed: heading kff 60 at 0.5 m/s.
  desired = measured = BodyMotion{};
  desired.linear_velocity = Vector3d(0.5, 0, 0);
  measured.linear_velocity = Vector3d(0.5, 0, 0);
  EXPECT_NEAR(virtual_model(g, desired, measured, 0.0, Vector3d::Zero()).force.x(), 60 * 0.5, 1e-9);
}

TEST(VirtualModel, LegWeightOffsetNeedsATorque) {
  BodyMotion m;
  // CoM 2 cm ahead of the base CoM: the feet must pitch the body up against it.
  const BodyWrench w = virtual_model(VirtualModelGains{}, m, m, 10.0, Vector3d(0, 0, -10), Vector3d(0.02, 0, 0));
  EXPECT_NEAR(w.torque.y(), -(0.02 * 100.0), 1e-12);   // -(r x F_g).y with F_g = (0,0,-100)
}

TEST(ContactStateMachine, FollowsTheTableOfStarlETHsController) {
  ContactStateMachine sm;
  std::array<LegContactInput, 4> in{};
  // Stance + contact: support. Stance, no contact: searching, deeper every tick.
  in[0] = {true, 0.0, true, 0.0};
  in[1] = {true, 0.0, false, 0.0};
  // Stance, slipping. Swing without contact.
  in[2] = {true, 0.0, true, 1.0};
  in[3] = {false, 0.5, false, 0.0};
  auto s = sm.update(in);
  EXPECT_EQ(s[0].role, LegRole::Support);
  EXPECT_EQ(s[1].role, LegRole::SearchingContact);
  EXPECT_DOUBLE_EQ(s[1].search_depth_m, 0.01);
  EXPECT_EQ(s[2].role, LegRole::Slipping);
  EXPECT_EQ(s[3].role, LegRole::Swing);
  s = sm.update(in);
  EXPECT_DOUBLE_EQ(s[1].search_depth_m, 0.02);
  for (int i = 0; i < 20; ++i) s = sm.update(in);
  EXPECT_DOUBLE_EQ(s[1].search_depth_m, 0.10);   // capped
  // Swing with contact: late lift-off (<= 0.3), obstacle (0.3..0.6), early touch-down (> 0.6).
  in[3] = {false, 0.2, true, 0.0};
  EXPECT_EQ(sm.update(in)[3].role, LegRole::Swing);
  in[3] = {false, 0.45, true, 0.0};
  EXPECT_EQ(sm.update(in)[3].role, LegRole::Swing);
  in[3] = {false, 0.7, true, 0.0};
  EXPECT_EQ(sm.update(in)[3].role, LegRole::Support);
  // Found the ground: the search ends.
  in[1] = {true, 0.1, true, 0.0};
  s = sm.update(in);
  EXPECT_EQ(s[1].role, LegRole::Support);
  EXPECT_DOUBLE_EQ(s[1].search_depth_m, 0.0);
}

TEST(LegControl, SupportLegTorquesHoldTheForceStatically) {
  const auto model = pronk::model::RobotModel::load_default();
  const pronk::model::LegJoints q(0.05, 0.6, -1.2);
  const Vector3d F(10, -5, 70);
  JointCommand c;
  // Virtual work: the torques balance F at the foot, tau = -J^T F.
  const Eigen::Matrix3d J = model.foot_jacobian(0, q);
  command_support_leg(0, q, J, Eigen::Matrix3d::Identity(), F, Vector3d::Zero(), c);
  EXPECT_TRUE(c.tau_ff.segment<3>(0).isApprox(-J.transpose() * F, 1e-12));
  EXPECT_TRUE(c.kp.isZero());
  // Body weight bends the front knee (negative KFE) further: supporting it takes a
  // positive knee torque, which is the direction the unilateral limit keeps.
  EXPECT_GT(c.tau_ff[2], 0.0);
  const TorqueLimits lim = support_torque_limits(model, 0, LegControlParams{}, J, Vector3d::Zero());
  EXPECT_DOUBLE_EQ(lim.tau_min[2], 0.0);
  EXPECT_DOUBLE_EQ(lim.tau_max[2], 20.0);
  const TorqueLimits hind = support_torque_limits(model, 2, LegControlParams{}, J, Vector3d::Zero());
  EXPECT_DOUBLE_EQ(hind.tau_max[2], 0.0);
  EXPECT_DOUBLE_EQ(hind.tau_min[2], -20.0);
}

TEST(LegControl, PositionLegTargetsTheFootThroughInverseKinematics) {
  const auto model = pronk::model::RobotModel::load_default();
  const pronk::model::LegJoints q(0.0, 0.5, -1.0);
  const Vector3d target = model.foot_position(1, pronk::model::LegJoints(0.1, 0.7, -1.3));
  JointCommand c;
  LegControlParams p;
  EXPECT_TRUE(command_position_leg(model, 1, q, target, Vector3d::Zero(), Vector3d::Zero(), p, c));
  EXPECT_LT((c.q_des.segment<3>(3) - pronk::model::LegJoints(0.1, 0.7, -1.3)).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(c.kp[3], p.kp_haa);
  EXPECT_DOUBLE_EQ(c.kd[5], p.kd_kfe);
  // The actuator's PD drives towards the target.
  const auto tau = actuator_torque(c, JointVector::Zero(), JointVector::Zero());
  EXPECT_GT(tau[4], 0.0);
}

TEST(ControllerParams, ValidationNamesTheField) {
  ControllerParams p;
  EXPECT_TRUE(p.validate().empty());
  p.vmc.pitch.kp = -1;
  p.force.friction_coefficient = std::nan("");
  const auto errors = p.validate();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].path, "control.vmc.kp_pitch");
  EXPECT_EQ(errors[1].path, "control.force.friction_coefficient");
}

// The filter passes a ramp through without lag (it predicts with the velocity), takes
// most of a white jitter out, and with tau 0 is no filter at all.
// The ki gains multiply the integral they are given: more lift for a body that has sat
// below its target, a restoring roll and pitch torque for a lasting tilt.
TEST(VirtualModel, TheIntegralAddsLiftAndTorqueAlongTheHeadingFrame) {
  VirtualModelGains g;
  g.ki_vertical = 500;
  g.ki_roll = 300;
  g.ki_pitch = 200;
  BodyMotion m;
  m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitZ()));   // heading +y
  const BodyWrench plain = virtual_model(g, m, m, 20.0, Vector3d(0, 0, -9.81));
  const BodyWrench lifted = virtual_model(g, m, m, 20.0, Vector3d(0, 0, -9.81), Vector3d::Zero(), {0.02, 0.01, -0.03});
  EXPECT_NEAR(lifted.force.z() - plain.force.z(), 500 * 0.02, 1e-9);
  // Roll about the heading (world +y here) and pitch about its left (world -x).
  EXPECT_TRUE((lifted.torque - plain.torque).isApprox(Vector3d(200 * 0.03, 300 * 0.01, 0), 1e-9))
      << (lifted.torque - plain.torque).transpose();
}

TEST(VirtualModel, PostureErrorIsHeightRollAndPitchInTheHeadingFrame) {
  BodyMotion desired, measured;
  desired.position.z() = 0.42;
  measured.position = Vector3d(1, 2, 0.40);
  const double yaw = 0.7;
  desired.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()));
  // Measured: the same heading, pitched 0.05 rad nose down (about its own y).
  measured.orientation = desired.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(0.05, Vector3d::UnitY()));
  const PostureError e = posture_error(desired, measured);
  EXPECT_NEAR(e.height, 0.02, 1e-12);
  EXPECT_NEAR(e.pitch, -0.05, 1e-9);
  EXPECT_NEAR(e.roll, 0.0, 1e-9);
}

// With a cycle of 0 the average is the tick's error, so the sums below are exact.
TEST(LoadIntegral, IntegratesOnlyWhileTwoFeetSupportAndStopsAtItsBound) {
  VirtualModelGains g;
  g.ki_vertical = 100;
  g.ki_roll = 50;
  g.ki_pitch = 0;   // off: its integral stays 0
  const LoadIntegralLimits limits{20.0, 2.0, 3.0};
  LoadIntegral li;
  const PostureError e{0.05, -0.1, 0.2};
  for (int k = 0; k < 10; ++k) li.update(e, 0.01, 0.0, 2, g, limits);
  EXPECT_NEAR(li.integral().height, 0.005, 1e-12);
  EXPECT_NEAR(li.integral().roll, -0.01, 1e-12);
  EXPECT_EQ(li.integral().pitch, 0.0);
  // In flight and on one foot it holds.
  for (int feet : {0, 1}) li.update(e, 0.01, 0.0, feet, g, limits);
  EXPECT_NEAR(li.integral().height, 0.005, 1e-12);
  // A lasting error saturates at the bound: ki * integral = 20 N and -2 Nm.
  for (int k = 0; k < 10000; ++k) li.update(e, 0.01, 0.0, 4, g, limits);
  EXPECT_NEAR(g.ki_vertical * li.integral().height, 20.0, 1e-9);
  EXPECT_NEAR(g.ki_roll * li.integral().roll, -2.0, 1e-9);
  // And unwinds at once when the error turns.
  li.update({-0.05, 0.1, 0.0}, 0.01, 0.0, 4, g, limits);
  EXPECT_LT(g.ki_vertical * li.integral().height, 20.0);
  li.reset();
  EXPECT_EQ(li.integral().height, 0.0);
  EXPECT_EQ(li.integral().roll, 0.0);
  // A gain turned off drops what its axis had gathered.
  for (int k = 0; k < 10; ++k) li.update(e, 0.01, 0.0, 4, g, limits);
  g.ki_vertical = 0;
  li.update(e, 0.01, 0.0, 4, g, limits);
  EXPECT_EQ(li.integral().height, 0.0);
}

// A gait whose body runs a steady 4 cm low, with a stride's up and down on top, gathers
// nothing inside a 5 cm band; 3 cm more of sag (a load) is integrated, at the rate of
// what lies beyond the band once the cycle's average has settled.
TEST(LoadIntegral, TheCycleAverageInsideTheBandIsLeftAlone) {
  VirtualModelGains g;
  g.ki_vertical = 600;
  g.integral_band_m = 0.05;
  const LoadIntegralLimits limits{1e3, 1e3, 1e3};
  const double dt = 0.0025, cycle = 0.4;
  auto run = [&](double sag, double seconds) {
    LoadIntegral li;
    for (int k = 0; k * dt < seconds; ++k) {
      const double e = 0.04 + sag + 0.03 * std::sin(2 * M_PI * k * dt / cycle);   // desired minus measured
      li.update({e, 0.0, 0.0}, dt, cycle, 2, g, limits);
    }
    return li.integral().height;
  };
  EXPECT_EQ(run(0.0, 10.0), 0.0);
  const double loaded = run(0.03, 10.0);
  // 2 cm beyond the band for most of the 10 s (the filter's 0.4 s and the stride's wave
  // take a little).
  EXPECT_NEAR(loaded, 0.02 * 10.0, 0.02);
  EXPECT_GT(run(0.03, 10.0), run(0.03, 5.0));
}

TEST(PositionFilter, TracksARampAndTakesTheJitterOut) {
  const double dt = 0.0025;
  const Vector3d v(1.0, -0.2, 0.05);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.01);
  PositionFilter filter, off;
  double raw_sq = 0, filtered_sq = 0, clean_error = 0;
  PositionFilter clean;
  int n = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vector3d truth = Vector3d(0.3, 0.1, 0.42) + k * dt * v;
    const Vector3d measured = truth + Vector3d(noise(rng), noise(rng), noise(rng));
    const Vector3d f = filter.update(measured, v, dt, 0.02);
    EXPECT_EQ(off.update(measured, v, dt, 0.0), measured);
    clean_error = std::max(clean_error, (clean.update(truth, v, dt, 0.02) - truth).norm());
    if (k < 100) continue;   // past its start
    raw_sq += (measured - truth).squaredNorm();
    filtered_sq += (f - truth).squaredNorm();
    ++n;
  }
  EXPECT_LT(clean_error, 1e-9);
  // tau / dt = 8 ticks: the jitter's variance falls by about 2 tau / dt + 1 = 17 times.
  EXPECT_LT(std::sqrt(filtered_sq / n), 0.35 * std::sqrt(raw_sq / n));
}

TEST(PositionFilter, FollowsAJumpWithinAFewTimeConstantsAndStartsFromItsFirstReading) {
  const double dt = 0.0025, tau = 0.02;
  PositionFilter f;
  EXPECT_EQ(f.update(Vector3d(1, 2, 3), Vector3d::Zero(), dt, tau), Vector3d(1, 2, 3));
  Vector3d p;
  for (int k = 0; k < static_cast<int>(3 * tau / dt); ++k) p = f.update(Vector3d(1, 2, 3.1), Vector3d::Zero(), dt, tau);
  EXPECT_NEAR(p.z(), 3.1, 0.1 * std::exp(-2.5));   // three time constants: within e^-2.5 of the step
  EXPECT_LT(p.z(), 3.1);
  f.reset();
  EXPECT_EQ(f.update(Vector3d(5, 5, 5), Vector3d::Zero(), dt, tau), Vector3d(5, 5, 5));
}
