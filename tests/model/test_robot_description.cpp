// A robot other than StarlETH: the robot description (robot.json), the joint naming, the
// HFE beside the HAA (A1), and the checks on bad descriptions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <random>
#include <unistd.h>

#include "model/robot_description.h"
#include "model/robot_model.h"

using namespace pronk::model;

namespace {

const std::filesystem::path kAssets = std::filesystem::path(PRONK_SOURCE_DIR) / "assets";

const RobotModel& a1() {
  static const RobotModel m = RobotModel::load_robot(kAssets / "a1");
  return m;
}

std::string error_of(const std::string& json) {
  try {
    parse_description(json, kAssets / "a1", "robot.json");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RobotDescription, A1LoadsWithItsOwnJointNamesInPronksLegOrder) {
  const RobotModel& m = a1();
  EXPECT_EQ(m.name(), "Unitree A1");
  EXPECT_NEAR(m.total_mass(), 12.453, 1e-3);
  // LF is Unitree's FL, LH its RL (rear left): pronk's leg order, Unitree's names.
  EXPECT_EQ(m.joint(0).name, "FL_hip_joint");
  EXPECT_EQ(m.joint(5).name, "FR_calf_joint");
  EXPECT_EQ(m.joint(7).name, "RL_thigh_joint");
  EXPECT_EQ(m.joint(11).name, "RR_calf_joint");
  EXPECT_GT(m.leg(0).hip.y(), 0);   // LF on the left
  EXPECT_LT(m.leg(3).hip.x(), 0);   // RH behind
  EXPECT_DOUBLE_EQ(m.leg(0).lateral_offset_m, 0.08505);
  EXPECT_DOUBLE_EQ(m.leg(1).lateral_offset_m, -0.08505);
  EXPECT_EQ(m.leg(0).segment_lengths_m[0], 0.0);
  EXPECT_FALSE(std::signbit(m.leg(0).segment_lengths_m[0]));
  for (int leg = 0; leg < kNumLegs; ++leg) EXPECT_EQ(m.leg(leg).knee_sign, -1) << leg;
  EXPECT_DOUBLE_EQ(m.figures().controller_clamp_nm, 22.3);
  EXPECT_DOUBLE_EQ(m.figures().fall_height_m, 0.14);
  EXPECT_DOUBLE_EQ(m.effort_limits().maxCoeff(), 33.5);
  EXPECT_EQ(m.source_dir(), kAssets / "a1");
}

TEST(RobotDescription, StarlethsDescriptionKeepsTheFiguresPronkAlwaysUsed) {
  const RobotModel m = RobotModel::load_default();
  EXPECT_EQ(m.name(), "StarlETH");
  EXPECT_EQ(m.figures(), RobotFigures{});
  EXPECT_DOUBLE_EQ(m.leg(2).lateral_offset_m, 0.0);
}

TEST(RobotDescription, InverseKinematicsInvertsTheLegWithTheThighBesideTheHip) {
  const RobotModel& m = a1();
  std::mt19937 rng(5);
  int tested = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int i = 0; i < 300; ++i) {
      LegJoints q;
      for (int k = 0; k < 3; ++k) {
        const auto& j = m.leg(leg).joints[k];
        // Thigh angles of a standing robot (the IK's branch: foot below the hip).
        const double lo = k == 1 ? -1.0 : j.lower_rad + 0.05, hi = k == 1 ? 1.5 : j.upper_rad - 0.05;
        q[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      // The IK's branch has the foot below the hip link's x-y plane.
      const auto& len = m.leg(leg).segment_lengths_m;
      if (len[1] * std::cos(q[1]) + len[2] * std::cos(q[1] + q[2]) < 0.02) continue;
      const Vec3 foot = m.foot_position(leg, q);
      bool reachable = false;
      const LegJoints back = m.inverse_kinematics(leg, foot, &reachable);
      ASSERT_TRUE(reachable) << leg << " " << q.transpose();
      EXPECT_LT((m.foot_position(leg, back) - foot).norm(), 1e-9) << leg << " " << q.transpose();
      EXPECT_LT((back - q).norm(), 1e-7) << leg << " " << q.transpose();
      ++tested;
    }
  }
  EXPECT_GT(tested, 800);   // of 1200 drawn
}

TEST(RobotDescription, AFootStraightBelowTheThighNeedsNoHipAbduction) {
  const RobotModel& m = a1();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const auto& L = m.leg(leg);
    const Vec3 foot = L.hip + Vec3(0.0, L.lateral_offset_m, -0.28);
    const LegJoints q = m.inverse_kinematics(leg, foot);
    EXPECT_NEAR(q[0], 0.0, 1e-12) << leg;
    EXPECT_LT((m.foot_position(leg, q) - foot).norm(), 1e-9) << leg;
  }
}

TEST(RobotDescription, BadDescriptionsAreOneLineNamingTheField) {
  EXPECT_NE(error_of(R"({"schema": 1})").find("urdf: missing"), std::string::npos);
  EXPECT_NE(error_of(R"({"schema": 2, "urdf": "a1.urdf"})").find("schema: expected 1"), std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "colour": 1})").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "figures": {"controller_clamp_nm": -3}})")
                .find("figures.controller_clamp_nm: -3 is outside [0.01, 10000]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "figures": {"push_force_n": "a lot"}})").find("figures.push_force_n"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "figures": {"payload_offset_m": [1, 2]}})")
                .find("figures.payload_offset_m: expected three numbers"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "legs": {"LF": ["a", "b", "c"]}})").find("legs.RF: missing"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"urdf": "a1.urdf", "legs": {"FL": []}})").find("legs.FL: unknown leg"), std::string::npos);
  EXPECT_NE(error_of("{\"urdf\": \"a1.urdf\", \"name\": \"x\ny\"")
                .find("robot.json: not valid JSON"),
            std::string::npos);
  for (const std::string bad : {R"({"schema": 1})", R"({"urdf": "a1.urdf", "legs": {"FL": []}})"})
    EXPECT_EQ(error_of(bad).find('\n'), std::string::npos) << error_of(bad);
}

TEST(RobotDescription, AWrongJointNameIsReportedWithTheName) {
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_robot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kAssets / "a1/a1.urdf", dir / "a1.urdf", std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "robot.json") << R"({"schema": 1, "urdf": "a1.urdf"})";
  try {
    RobotModel::load_robot(dir);
    FAIL() << "StarlETH's joint names on Unitree's URDF must be refused";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("no child joint LF_HAA"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(RobotDescription, RobotsAreFoundByFolderOrShippedName) {
  EXPECT_EQ(resolve_robot_dir("a1"), shipped_robots_dir() / "a1");
  EXPECT_EQ(resolve_robot_dir((kAssets / "starleth").string()), kAssets / "starleth");
  try {
    resolve_robot_dir("no_such_robot");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("robot 'no_such_robot': no such folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_robot_dir("../a1"), ModelError);
}
