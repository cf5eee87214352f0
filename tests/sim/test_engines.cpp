// Bullet against MuJoCo (issue 11): the same robot in both engines carries its weight,
// settles at the same height, gains the momentum of a push, and slides on the same slope;
// state goes in and comes out in the same conventions. Skipped in a build without MuJoCo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "standing.h"

using namespace pronk::sim;
using namespace pronk::model;
namespace ts = pronk::sim::test_support;

namespace {

using ts::starleth;

WorldSettings in(EngineKind e, WorldSettings s = {}) {
  s.engine = e;
  return s;
}

double weight() { return starleth().total_mass() * 9.81; }

Vec3 foot_force(const RobotState& s) {
  Vec3 f = Vec3::Zero();
  for (const auto& foot : s.feet) f += foot.force;
  return f;
}

// The whole robot's CoM in the world.
Vec3 com(const RobotState& s) { return s.base_pose * starleth().com(s.q); }

class Engines : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mujoco_available()) GTEST_SKIP() << "this build has no MuJoCo";
  }
};

// Holds the standing pose on ground of friction `mu` with gravity tilted by `angle` about
// y (a slope seen from the robot), and returns how far the feet slid in 1.5 s.
double slide_on_slope(EngineKind e, double angle, double mu) {
  WorldSettings s;
  s.ground_friction = mu;
  World w(starleth(), in(e, s));
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  ts::drop_and_hold(w, 0.46, 1.0, q);   // settle on level ground first
  const double x0 = w.state().feet[0].position.x();
  WorldSettings tilted = s;
  tilted.gravity = 9.81 * Vec3(std::sin(angle), 0.0, -std::cos(angle));
  World slope(starleth(), in(e, tilted));
  const RobotState settled = w.state();
  slope.reset(settled.base_pose, settled.q, settled.dq, settled.base_linear_velocity, settled.base_angular_velocity);
  for (int i = 0; i < 1500; ++i) {
    slope.set_joint_torques(ts::joint_pd(slope.state(), q));
    slope.step();
  }
  return slope.state().feet[0].position.x() - x0;
}

// The steepest slope on which the robot does not slide (more than 5 mm in 1.5 s), by
// bisection between 2 and 35 degrees.
double sliding_angle(EngineKind e, double mu) {
  double lo = 2 * M_PI / 180, hi = 35 * M_PI / 180;
  for (int i = 0; i < 9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(slide_on_slope(e, mid, mu)) > 0.005 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_F(Engines, StateGoesInAndComesOutInTheSameConventions) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Vec3(0.3, -1, 0.4).normalized()).toRotationMatrix();
  pose.translation() = Vec3(0.2, -0.1, 0.9);
  JointVector q = ts::standing_pose(starleth(), 0.44), dq;
  for (int j = 0; j < kNumJoints; ++j) dq[j] = 0.1 * (j - 5);
  const Vec3 v(0.3, -0.2, 0.1), w(0.5, 0.2, -0.4);
  for (EngineKind e : {EngineKind::Bullet, EngineKind::MuJoCo}) {
    World world(starleth(), in(e));
    world.reset(pose, q, dq, v, w);
    const RobotState& s = world.state();
    EXPECT_LT((s.base_pose.matrix() - pose.matrix()).norm(), 1e-12) << engine_name(e);
    EXPECT_LT((s.base_linear_velocity - v).norm(), 1e-12) << engine_name(e);
    EXPECT_LT((s.base_angular_velocity - w).norm(), 1e-12) << engine_name(e);
    EXPECT_LT((s.q - q).norm(), 1e-12) << engine_name(e);
    EXPECT_LT((s.dq - dq).norm(), 1e-12) << engine_name(e);
  }
}

TEST_F(Engines, TheStandingRobotCarriesItsWeightInBoth) {
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  for (EngineKind e : {EngineKind::Bullet, EngineKind::MuJoCo}) {
    World world(starleth(), in(e));
    ts::drop_and_hold(world, 0.5, 3.0, q);
    const Vec3 f = foot_force(world.state());
    EXPECT_NEAR(f.z(), weight(), 0.02 * weight()) << engine_name(e);
    EXPECT_LT(f.head<2>().norm(), 0.02 * weight()) << engine_name(e);
    for (const auto& foot : world.state().feet) {
      EXPECT_TRUE(foot.contact) << engine_name(e);
      EXPECT_GT(foot.force.z(), 0.1 * weight()) << engine_name(e);
    }
    EXPECT_FALSE(world.state().base_contact) << engine_name(e);
  }
}

TEST_F(Engines, ADroppedRobotSettlesAtTheSameHeight) {
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  double height[2];
  int k = 0;
  for (EngineKind e : {EngineKind::Bullet, EngineKind::MuJoCo}) {
    World world(starleth(), in(e));
    ts::drop_and_hold(world, 0.6, 4.0, q);
    height[k++] = world.state().base_pose.translation().z();
    EXPECT_LT(world.state().base_linear_velocity.norm(), 2e-3) << engine_name(e);
  }
  EXPECT_NEAR(height[0], height[1], 0.005) << "bullet " << height[0] << ", mujoco " << height[1];
}

TEST_F(Engines, APushGivesTheRobotTheMomentumOfItsImpulse) {
  // In the air (no contact), 100 N along y for 0.1 s: 10 N s on the whole robot, which is
  // M times the change of its CoM velocity. Gravity acts on z only.
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  const double M = starleth().total_mass(), dt = 0.001;
  for (EngineKind e : {EngineKind::Bullet, EngineKind::MuJoCo}) {
    World world(starleth(), in(e));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vec3(0, 0, 1.5);
    world.reset(pose, q);
    auto com_velocity = [&] {
      const Vec3 before = com(world.state());
      world.set_joint_torques(ts::joint_pd(world.state(), q));
      world.step();
      return Vec3((com(world.state()) - before) / dt);
    };
    const Vec3 v0 = com_velocity();
    world.set_base_push(Vec3(0, 100, 0));
    for (int i = 0; i < 100; ++i) {
      world.set_joint_torques(ts::joint_pd(world.state(), q));
      world.step();
    }
    world.set_base_push(Vec3::Zero());
    const Vec3 v1 = com_velocity();
    for (const auto& f : world.state().feet) ASSERT_FALSE(f.contact) << engine_name(e);
    EXPECT_NEAR(M * (v1.y() - v0.y()), 10.0, 0.01 * 10.0) << engine_name(e);
    EXPECT_NEAR(M * (v1.x() - v0.x()), 0.0, 0.05) << engine_name(e);
  }
}

TEST_F(Engines, TheRobotSlidesOnTheSameSlope) {
  // Coulomb friction 0.3 would hold a rigid block up to atan(0.3) = 16.7 degrees. The
  // robot's feet go earlier (13 degrees in both engines): its legs' PD pushes them apart,
  // so the downhill feet's forces reach the cone first. What must agree is the engines.
  const double mu = 0.3, coulomb = std::atan(mu);
  const double bullet = sliding_angle(EngineKind::Bullet, mu), mujoco = sliding_angle(EngineKind::MuJoCo, mu);
  for (double a : {bullet, mujoco}) {
    EXPECT_LT(a, coulomb + 0.5 * M_PI / 180) << a * 180 / M_PI << " deg";
    EXPECT_GT(a, 0.6 * coulomb) << a * 180 / M_PI << " deg";
  }
  EXPECT_NEAR(bullet, mujoco, 1.0 * M_PI / 180) << bullet * 180 / M_PI << " vs " << mujoco * 180 / M_PI;
  // Without friction both slide at once; with plenty, neither does at 10 degrees.
  EXPECT_GT(std::abs(slide_on_slope(EngineKind::MuJoCo, 3 * M_PI / 180, 0.01)), 0.05);
  EXPECT_LT(std::abs(slide_on_slope(EngineKind::MuJoCo, 10 * M_PI / 180, 1.0)), 0.005);
}

TEST_F(Engines, MujocoRunsAreBitIdenticalAndATerrainBoxKeepsTheState) {
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  World a(starleth(), in(EngineKind::MuJoCo)), b(starleth(), in(EngineKind::MuJoCo));
  ts::drop_and_hold(a, 0.6, 1.0, q);
  ts::drop_and_hold(b, 0.6, 1.0, q);
  EXPECT_EQ(std::memcmp(a.state().q.data(), b.state().q.data(), sizeof(double) * kNumJoints), 0);
  EXPECT_EQ(std::memcmp(a.state().base_pose.data(), b.state().base_pose.data(), sizeof(double) * 16), 0);
  // A box added mid-run (the model is rebuilt) leaves the robot where it was.
  const RobotState before = a.state();
  a.add_terrain_box({Vec3(2.0, 0.0, 0.05), Vec3(0.1, 0.5, 0.05), 0.0, 0.8, false});
  EXPECT_LT((a.state().base_pose.matrix() - before.base_pose.matrix()).norm(), 1e-12);
  EXPECT_LT((a.state().q - before.q).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(a.time(), before.time_s);
}

// A step MuJoCo cannot take (a speed beyond its bound of 1e10) is a diverged roll-out:
// the base reads as NaN from then on, so the fall check ends the roll-out, where MuJoCo
// alone would put the robot back at its start and carry on.
TEST_F(Engines, AnUnstableMujocoStepReadsAsADivergedBaseNotAReset) {
  World w(starleth(), in(EngineKind::MuJoCo));
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 0.5;
  w.reset(pose, q);
  w.step();
  ASSERT_TRUE(w.state().base_pose.translation().allFinite());
  JointVector dq = JointVector::Zero();
  dq[2] = 1e11;
  w.reset(pose, q, dq);
  w.step();
  EXPECT_TRUE(std::isnan(w.state().base_pose.translation().z()));
  w.step();
  EXPECT_TRUE(std::isnan(w.state().base_pose.translation().z()));
  // A reset is a new start.
  w.reset(pose, q);
  w.step();
  EXPECT_TRUE(w.state().base_pose.translation().allFinite());
}
