#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "model/robot_model.h"

using namespace pronk::model;

namespace {

const RobotModel& starleth() {
  static const RobotModel m = RobotModel::load_default();
  return m;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("pronk_test_" + name);
  std::ofstream(p) << text;
  return p;
}

// Random joint angles strictly inside the limits.
LegJoints random_leg(const RobotModel& m, int leg, std::mt19937& rng) {
  LegJoints q;
  for (int k = 0; k < 3; ++k) {
    const auto& j = m.leg(leg).joints[k];
    std::uniform_real_distribution<double> u(j.lower_rad + 0.02, j.upper_rad - 0.02);
    q[k] = u(rng);
  }
  return q;
}

}  // namespace

TEST(RobotModel, MassAndJointsMatchStarlETH) {
  const auto& m = starleth();
  EXPECT_NEAR(m.total_mass(), 26.8, 0.05);
  const char* names[] = {"LF_HAA", "LF_HFE", "LF_KFE", "RF_HAA", "RF_HFE", "RF_KFE",
                         "LH_HAA", "LH_HFE", "LH_KFE", "RH_HAA", "RH_HFE", "RH_KFE"};
  for (int i = 0; i < kNumJoints; ++i) {
    EXPECT_EQ(m.joint(i).name, names[i]);
    EXPECT_DOUBLE_EQ(m.joint(i).effort_nm, 30.0);
    EXPECT_DOUBLE_EQ(m.joint(i).velocity_radps, 10.0);
  }
  // starleth.md's limit table; hind HFE/KFE mirror the front ones.
  auto expect_limits = [&](const char* name, double lo, double hi) {
    for (int i = 0; i < kNumJoints; ++i)
      if (m.joint(i).name == name) {
        EXPECT_DOUBLE_EQ(m.joint(i).lower_rad, lo) << name;
        EXPECT_DOUBLE_EQ(m.joint(i).upper_rad, hi) << name;
        return;
      }
    ADD_FAILURE() << name << " missing";
  };
  expect_limits("LF_HAA", -0.4, 0.5);
  expect_limits("LH_HAA", -0.4, 0.5);
  expect_limits("RF_HAA", -0.5, 0.4);
  expect_limits("RH_HAA", -0.5, 0.4);
  expect_limits("LF_HFE", -0.6, 1.29);
  expect_limits("RF_KFE", -2.46, -0.1);
  expect_limits("LH_HFE", -1.29, 0.6);
  expect_limits("RH_KFE", 0.1, 2.46);
  EXPECT_EQ(m.leg(0).knee_sign, -1);
  EXPECT_EQ(m.leg(2).knee_sign, +1);
  EXPECT_NEAR(m.leg(0).segment_lengths_m[0] + m.leg(0).segment_lengths_m[1] + m.leg(0).segment_lengths_m[2],
              0.5035, 1e-12);
  EXPECT_DOUBLE_EQ(m.leg(3).foot_radius_m, 0.025);
  EXPECT_TRUE(m.leg(1).hip.isApprox(Vec3(0.2525, -0.185, 0)));
}

TEST(RobotModel, StraightLegsHangDown) {
  const auto& m = starleth();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Vec3 foot = m.foot_position(leg, LegJoints::Zero());
    EXPECT_TRUE(foot.isApprox(m.leg(leg).hip + Vec3(0, 0, -0.5035), 1e-12)) << foot.transpose();
  }
}

TEST(RobotModel, LoadErrorsAreReportedNotCrashes) {
  EXPECT_THROW(RobotModel::load("/nonexistent/robot.urdf"), ModelError);
  const std::string full = read_file(RobotModel::default_urdf_path());
  EXPECT_THROW(RobotModel::load(write_temp("truncated.urdf", full.substr(0, full.size() / 2))), ModelError);
  EXPECT_THROW(RobotModel::load(write_temp("garbage.urdf", "this is not xml at all {}")), ModelError);
  EXPECT_THROW(RobotModel::load(write_temp("empty.urdf", "")), ModelError);
  // Valid URDF, wrong robot: a single link.
  EXPECT_THROW(RobotModel::load(write_temp("onelink.urdf",
                                           "<robot name='r'><link name='base'><inertial><mass value='1'/>"
                                           "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/>"
                                           "</inertial></link></robot>")),
               ModelError);
  try {
    RobotModel::load(write_temp("garbage2.urdf", "<robot>"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage2.urdf"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, WrongJointAxisIsRejected) {
  std::string text = read_file(RobotModel::default_urdf_path());
  // Turn RH_KFE about z: no longer a sagittal knee.
  const std::string key = "<joint name=\"RH_KFE\"";
  auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  auto axis = text.find("<axis xyz=\"0 1 0\"/>", at);
  text.replace(axis, std::string("<axis xyz=\"0 1 0\"/>").size(), "<axis xyz=\"0 0 1\"/>");
  try {
    RobotModel::load(write_temp("badaxis.urdf", text));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("RH_KFE"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  const auto& m = starleth();
  std::mt19937 rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    const int leg = trial % 4;
    const LegJoints q = random_leg(m, leg, rng);
    const Mat3 J = m.foot_jacobian(leg, q);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      LegJoints qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Vec3 fd = (m.foot_position(leg, qp) - m.foot_position(leg, qm)) / (2 * h);
      EXPECT_LT((fd - J.col(k)).norm(), 1e-6) << "leg " << leg << " joint " << k;
    }
  }
}

TEST(RobotModel, InverseKinematicsInvertsForwardKinematics) {
  const auto& m = starleth();
  std::mt19937 rng(2);
  for (int trial = 0; trial < 1000; ++trial) {
    const int leg = trial % 4;
    const LegJoints q = random_leg(m, leg, rng);
    bool reachable = false;
    const LegJoints back = m.inverse_kinematics(leg, m.foot_position(leg, q), &reachable);
    EXPECT_TRUE(reachable);
    EXPECT_LT((back - q).norm(), 1e-9) << "leg " << leg << " q " << q.transpose() << " ik " << back.transpose();
  }
}

TEST(RobotModel, UnreachableTargetsAreProjected) {
  const auto& m = starleth();
  bool reachable = true;
  const Vec3 far = m.leg(0).hip + Vec3(0, 0, -2.0);
  const LegJoints q = m.inverse_kinematics(0, far, &reachable);
  EXPECT_FALSE(reachable);
  EXPECT_TRUE(q.allFinite());
  // Projected onto the stretched leg straight below the hip.
  EXPECT_LT((m.foot_position(0, q) - (m.leg(0).hip + Vec3(0, 0, -0.5035))).norm(), 1e-6);
}

TEST(RobotModel, GravityTorquesAreTheGradientOfPotentialEnergy) {
  const auto& m = starleth();
  std::mt19937 rng(3);
  const Vec3 g(0.3, -0.5, -9.7);
  auto potential = [&](int leg, const LegJoints& q) {
    auto f = m.leg_frames(leg, q);
    double V = 0;
    for (int k = 0; k < 3; ++k) V -= m.leg(leg).links[k].mass_kg * g.dot(f[k] * m.leg(leg).links[k].com);
    return V;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const int leg = trial % 4;
    const LegJoints q = random_leg(m, leg, rng);
    const LegJoints tau = m.gravity_torques(leg, q, g);
    for (int k = 0; k < 3; ++k) {
      LegJoints qp = q, qm = q;
      qp[k] += 1e-6;
      qm[k] -= 1e-6;
      // Holding torque = dV/dq.
      EXPECT_NEAR(tau[k], (potential(leg, qp) - potential(leg, qm)) / 2e-6, 1e-6);
    }
  }
}

TEST(RobotModel, ComWithStraightLegsIsBelowTheBaseOrigin) {
  const auto& m = starleth();
  const Vec3 c = m.com(JointVector::Zero());
  EXPECT_NEAR(c.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.0, 1e-12);
  // 4 x (1.8*0.055 + 0.31*(0.0685+0.148) + 0.32*(0.2685+0.084)) / 26.82 below the base.
  const double expected = -4 * (1.8 * 0.055 + 0.31 * 0.2165 + 0.32 * 0.3525) / 26.82;
  EXPECT_NEAR(c.z(), expected, 1e-12);
}

TEST(RobotModel, NarrowedLimitsForTheCurriculum) {
  const auto& m = starleth();
  const RobotModel n = m.with_limits(0.05, 20.0);
  EXPECT_DOUBLE_EQ(n.joint(2).upper_rad, -0.1 - 0.05);
  EXPECT_DOUBLE_EQ(n.joint(2).lower_rad, -2.46 + 0.05);
  EXPECT_DOUBLE_EQ(n.joint(7).effort_nm, 20.0);
  EXPECT_DOUBLE_EQ(m.joint(7).effort_nm, 30.0);   // the original is unchanged
  EXPECT_DOUBLE_EQ(n.with_limits(0, 40).joint(0).effort_nm, 20.0);   // never raised
  EXPECT_NEAR(n.total_mass(), m.total_mass(), 1e-12);
}
