#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "standing.h"

using namespace pronk::sim;
using namespace pronk::model;
namespace ts = pronk::sim::test_support;

namespace {
using ts::starleth;

// Every test here runs in each engine this build has (Bullet, and MuJoCo when built).
class WorldInEachEngine : public ::testing::TestWithParam<EngineKind> {
 protected:
  WorldSettings settings() const {
    WorldSettings s;
    s.engine = GetParam();
    return s;
  }
};

std::vector<EngineKind> engines() {
  std::vector<EngineKind> e{EngineKind::Bullet};
  if (mujoco_available()) e.push_back(EngineKind::MuJoCo);
  return e;
}
}  // namespace

INSTANTIATE_TEST_SUITE_P(Engines, WorldInEachEngine, ::testing::ValuesIn(engines()),
                         [](const auto& info) { return std::string(engine_name(info.param)); });

TEST_P(WorldInEachEngine, LinkFramesEqualRobotModelKinematics) {
  World world(starleth(), settings());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q;
    for (int j = 0; j < kNumJoints; ++j) {
      std::uniform_real_distribution<double> u(starleth().joint(j).lower_rad, starleth().joint(j).upper_rad);
      q[j] = u(rng);
    }
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(0.3 * trial, Vec3(0.2, 1, 0.5).normalized()).toRotationMatrix();
    pose.translation() = Vec3(0.1 * trial, -0.2, 0.7);
    world.reset(pose, q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto frames = starleth().leg_frames(leg, q.segment<3>(3 * leg));
      for (int seg = 0; seg < 3; ++seg) {
        const Eigen::Isometry3d expected = pose * frames[seg];
        const Eigen::Isometry3d engine = world.link_frame(leg, seg);
        EXPECT_LT((expected.translation() - engine.translation()).norm(), 1e-9) << leg << " " << seg;
        EXPECT_LT((expected.linear() - engine.linear()).norm(), 1e-9) << leg << " " << seg;
      }
      EXPECT_LT((world.state().feet[leg].position - pose * frames[3].translation()).norm(), 1e-12);
    }
  }
}

TEST_P(WorldInEachEngine, DroppedRobotLandsAndStands) {
  World world(starleth(), settings());
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  ts::drop_and_hold(world, 0.6, 0.0, q);
  const Vec3 start = world.state().base_pose.translation();
  ts::drop_and_hold(world, 0.6, 10.0, q);
  const RobotState& s = world.state();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double hip_z = (s.base_pose * starleth().leg(leg).hip).z();
    EXPECT_GT(hip_z, 0.38) << kLegNames[leg];
    EXPECT_LT(hip_z, 0.50) << kLegNames[leg];
    EXPECT_TRUE(s.feet[leg].contact) << kLegNames[leg];
  }
  const Vec3 drift = s.base_pose.translation() - start;
  EXPECT_LT(std::hypot(drift.x(), drift.y()), 0.01);
  EXPECT_FALSE(s.base_contact);
  // Standing still, the ground carries the whole weight.
  double fz = 0;
  for (const auto& f : s.feet) fz += f.force.z();
  EXPECT_NEAR(fz, starleth().total_mass() * 9.81, 0.02 * starleth().total_mass() * 9.81);
  EXPECT_LT(s.base_linear_velocity.norm(), 1e-3);
}

TEST_P(WorldInEachEngine, SameInputsGiveBitIdenticalRuns) {
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  World a(starleth(), settings()), b(starleth(), settings());
  ts::drop_and_hold(a, 0.6, 2.0, q);
  ts::drop_and_hold(b, 0.6, 2.0, q);
  const auto& sa = a.state();
  const auto& sb = b.state();
  EXPECT_EQ(std::memcmp(sa.q.data(), sb.q.data(), sizeof(double) * kNumJoints), 0);
  EXPECT_EQ(std::memcmp(sa.dq.data(), sb.dq.data(), sizeof(double) * kNumJoints), 0);
  EXPECT_EQ(std::memcmp(sa.base_pose.data(), sb.base_pose.data(), sizeof(double) * 16), 0);
  // The same World reset and run again gives the same result too.
  ts::drop_and_hold(a, 0.6, 2.0, q);
  EXPECT_EQ(std::memcmp(a.state().q.data(), sb.q.data(), sizeof(double) * kNumJoints), 0);
}

TEST_P(WorldInEachEngine, TorquesAreClampedToTheEffortLimit) {
  World world(starleth(), settings());
  JointVector tau = JointVector::Zero();
  tau[1] = 100.0;
  tau[5] = -45.0;
  tau[7] = 12.0;
  world.set_joint_torques(tau);
  world.step();
  const RobotState& s = world.state();
  EXPECT_DOUBLE_EQ(s.tau[1], 30.0);
  EXPECT_TRUE(s.clamped[1]);
  EXPECT_DOUBLE_EQ(s.tau_commanded[1], 100.0);
  EXPECT_DOUBLE_EQ(s.tau[5], -30.0);
  EXPECT_TRUE(s.clamped[5]);
  EXPECT_DOUBLE_EQ(s.tau[7], 12.0);
  EXPECT_FALSE(s.clamped[7]);
}

TEST_P(WorldInEachEngine, NaNTorqueDoesNotPoisonTheSimulation) {
  World world(starleth(), settings());
  JointVector tau = JointVector::Zero();
  tau[0] = std::numeric_limits<double>::quiet_NaN();
  world.set_joint_torques(tau);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_TRUE(world.state().q.allFinite());
  EXPECT_TRUE(world.state().base_pose.matrix().allFinite());
}

TEST_P(WorldInEachEngine, JointLimitsHold) {
  World world(starleth(), settings());
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  ts::drop_and_hold(world, 0.6, 0.5, q);
  // Drive one knee hard past its limit: the constraint stops it near the limit.
  for (int i = 0; i < 1000; ++i) {
    JointVector tau = ts::joint_pd(world.state(), q);
    tau[2] = 30.0;  // LF_KFE towards its upper limit -0.1
    world.set_joint_torques(tau);
    world.step();
  }
  EXPECT_LT(world.state().q[2], -0.1 + 0.02);
}

TEST_P(WorldInEachEngine, TerrainBoxCarriesAFoot) {
  World world(starleth(), settings());
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  // A 5 cm step under the left fore foot.
  const Vec3 lf = starleth().leg(0).hip;
  world.add_terrain_box({Vec3(lf.x(), lf.y(), 0.025), Vec3(0.1, 0.1, 0.025), 0.0, 0.8, false});
  ASSERT_EQ(world.terrain().size(), 1u);
  // Landing from 6 cm above the box (a drop from 0.65 m bounces the foot off it, and the
  // robot that then stands on three feet tips over in MuJoCo and not in Bullet: chaotic).
  ts::drop_and_hold(world, 0.5, 3.0, q);
  const RobotState& s = world.state();
  EXPECT_TRUE(s.feet[0].contact);
  EXPECT_GT(s.feet[0].position.z(), 0.05 + 0.025 - 0.005);
  EXPECT_GT(s.feet[0].force.z(), 20.0);
}

// The trunk and the knees collide with the ground too, not only the feet (MuJoCo checks
// only the robot-world pairs its model lists): a robot dropped on its back lands on its
// trunk, and one dropped on its knees on a box rests on the box.
TEST_P(WorldInEachEngine, TrunkAndKneesCollideWithGroundAndTerrain) {
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  {
    World world(starleth(), settings());
    Eigen::Isometry3d upside_down = Eigen::Isometry3d::Identity();
    upside_down.linear() = Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();
    upside_down.translation() = Vec3(0, 0, 0.4);
    world.reset(upside_down, q);
    for (int i = 0; i < 2000; ++i) {
      world.set_joint_torques(ts::joint_pd(world.state(), q));
      world.step();
    }
    EXPECT_TRUE(world.state().base_contact);
    EXPECT_GT(world.state().base_pose.translation().z(), 0.02);
    EXPECT_LT(world.state().base_pose.translation().z(), 0.2);
  }
  {
    // Knees folded so far that they, not the feet, are the lowest points; over a 10 cm box.
    World world(starleth(), settings());
    world.add_terrain_box({Vec3(0, 0, 0.05), Vec3(1.0, 1.0, 0.05), 0.0, 0.8, false});
    JointVector kneel = q;
    for (int leg = 0; leg < kNumLegs; ++leg) kneel[3 * leg + 2] = q[3 * leg + 2] > 0 ? 2.4 : -2.4;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Vec3(0, 0, 0.45);
    world.reset(pose, kneel);
    double lowest_link = 1.0;
    for (int i = 0; i < 2000; ++i) {
      world.set_joint_torques(ts::joint_pd(world.state(), kneel));
      world.step();
    }
    for (int leg = 0; leg < kNumLegs; ++leg)
      lowest_link = std::min(lowest_link, world.link_frame(leg, 2).translation().z());
    // The shank's origin (the knee) rests on the box's top at 0.1 m, give or take its radius.
    EXPECT_GT(lowest_link, 0.1 - 0.01);
    EXPECT_GT(world.state().base_pose.translation().z(), 0.1);
  }
}

TEST_P(WorldInEachEngine, PushMovesTheBase) {
  World world(starleth(), settings());
  const JointVector q = ts::standing_pose(starleth(), 0.44);
  ts::drop_and_hold(world, 0.8, 0.0, q);
  // In the air, 100 N for 0.1 s gives the whole robot 10 N s of momentum along y.
  world.set_base_push(Vec3(0, 100, 0));
  for (int i = 0; i < 100; ++i) {
    world.set_joint_torques(ts::joint_pd(world.state(), q));
    world.step();
  }
  world.set_base_push(Vec3::Zero());
  ASSERT_FALSE(world.state().feet[0].contact);
  const double vy = world.state().base_linear_velocity.y();
  EXPECT_GT(vy, 0.3);
}
