// The controller's slippery-ground memory (force.slippery_memory_s): after one foot slips,
// every support foot plans with the slippery friction cone for that long, then with the
// full cone again; off (0 s), a slip narrows only the slipping foot's own cone.
#include <gtest/gtest.h>

#include <algorithm>

#include "control/controller.h"
#include "model/robot_model.h"

using namespace pronk;
using namespace pronk::control;
using Eigen::Vector3d;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

// Standing still on four feet 0.42 m below the hips, commanded forward at 0.6 m/s (kCommand):
// the virtual model asks for a push that needs more than the slippery cone allows.
Measurement standing_but_drifting() {
  Measurement m;
  m.base_position = Vector3d(0, 0, 0.42);
  for (int leg = 0; leg < 4; ++leg) {
    const Vector3d foot = starleth().leg(leg).hip + Vector3d(0, 0, -0.42);
    m.q.segment<3>(3 * leg) = starleth().inverse_kinematics(leg, foot);
  }
  m.foot_contact.fill(true);
  return m;
}

// The largest tangential-to-normal ratio among the planned support forces.
double max_friction_ratio(const Controller& c) {
  double worst = 0.0;
  for (const Vector3d& f : c.last().foot_force)
    if (f.z() > 1.0) worst = std::max(worst, f.head<2>().norm() / f.z());
  return worst;
}

Controller standing_controller(double memory_s) {
  gait::ApsParams stand;
  stand.duty_fore = stand.duty_hind = 1.0;
  ControllerParams p;
  p.vmc.heading.kd = 400.0;
  p.force.slippery_memory_s = memory_s;
  p.force.slippery_friction_coefficient = 0.3;
  return Controller(starleth(), stand, motion::MotionParams{}, p);
}

const motion::Command kCommand{0.6, 0.0, 0.0};

}  // namespace

TEST(SlipperyGround, OneSlipNarrowsEveryFootsConeForTheMemoryThenNoLonger) {
  for (const double memory_s : {0.0, 0.5}) {
    SCOPED_TRACE(memory_s);
    Controller c = standing_controller(memory_s);
    const double dt = c.period_s();
    Measurement m = standing_but_drifting();
    for (int i = 0; i < 40; ++i) c.update(dt, m, kCommand);
    // Before any slip the push uses more than the slippery cone's mu / sqrt(2) per axis.
    const double slippery_bound = 0.3;   // the pyramid (mu / sqrt 2 per axis) at its corner
    ASSERT_GT(max_friction_ratio(c), 0.3) << "the test needs a push beyond the slippery cone";

    // LF's foot slides forward at 0.5 m/s: the state machine calls it slipping. One tick of
    // it (a landing foot still moving) is not yet slippery ground; two ticks are.
    Measurement slip = m;
    const Eigen::Matrix3d J = starleth().foot_jacobian(0, m.q.segment<3>(0));
    slip.dq.segment<3>(0) = J.inverse() * Vector3d(0.5, 0, 0);
    c.update(dt, slip, kCommand);
    ASSERT_EQ(c.last().contact[0].role, LegRole::Slipping);
    c.update(dt, m, kCommand);
    EXPECT_GT(max_friction_ratio(c), 0.3) << "a one-tick slip already narrowed the cones";
    c.update(dt, slip, kCommand);
    c.update(dt, slip, kCommand);

    // The next ticks: no foot slips any more.
    c.update(dt, m, kCommand);
    if (memory_s > 0.0)
      EXPECT_LE(max_friction_ratio(c), slippery_bound + 1e-6);
    else
      EXPECT_GT(max_friction_ratio(c), 0.3);
    for (double t = 0.0; t < 0.6; t += dt) c.update(dt, m, kCommand);
    EXPECT_GT(max_friction_ratio(c), 0.3) << "after the memory the full cone is back";
  }
}
