// A StarlETH preset scaled onto another robot by dynamic similarity (preset/scale.h), and
// the preset's "robot" field (command/robot.h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "command/engine.h"
#include "command/error.h"
#include "command/robot.h"
#include "model/robot_description.h"
#include "preset/preset.h"
#include "preset/scale.h"

using namespace pronk;

namespace {

const std::filesystem::path kSource(PRONK_SOURCE_DIR);

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}
const model::RobotModel& a1() {
  static const model::RobotModel m = model::RobotModel::load_robot(kSource / "assets/a1");
  return m;
}

}  // namespace

TEST(ScaleToRobot, OntoItsOwnRobotNothingChanges) {
  for (const char* name : {"walking_trot", "bound", "static_walk", "pronk"}) {
    const preset::Preset p = preset::load(kSource / "presets" / (std::string(name) + ".json"));
    EXPECT_EQ(preset::scale_to_robot(p, starleth(), starleth()), p) << name;
  }
}

TEST(ScaleToRobot, TheA1GetsLengthsTimesAndForcesOfItsSize) {
  const preset::RobotScales s = preset::robot_scales(starleth(), a1());
  // Usable legs: A1 0.359 m (its knee stops at -0.92 rad), StarlETH 0.503 m.
  EXPECT_NEAR(s.length, 0.713, 0.002);
  EXPECT_NEAR(s.mass, 12.453 / 26.82, 1e-3);
  EXPECT_NEAR(s.time(), std::sqrt(s.length), 1e-12);
  // A smaller robot turns more easily about every axis.
  // Inertia goes as mass times length squared, give or take the robots' proportions (the
  // A1 carries 62 % of its mass in its legs, StarlETH 36 %).
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(s.body_inertia[k], 0.5 * s.mass * s.length * s.length) << k;
    EXPECT_LT(s.body_inertia[k], 2.0 * s.mass * s.length * s.length) << k;
  }

  const preset::Preset p = preset::load(kSource / "presets/walking_trot.json");
  const preset::Preset q = preset::scale_to_robot(p, starleth(), a1());
  EXPECT_NEAR(q.motion.hip_height_fore_m, p.motion.hip_height_fore_m * s.length, 1e-12);
  EXPECT_NEAR(q.gait.cycle_fore_s, p.gait.cycle_fore_s * s.time(), 1e-12);
  EXPECT_EQ(q.gait.duty_fore, p.gait.duty_fore);
  EXPECT_EQ(q.gait.lag_pair, p.gait.lag_pair);
  EXPECT_NEAR(q.command.forward_end_mps, p.command.forward_end_mps * std::sqrt(s.length), 1e-12);
  EXPECT_NEAR(q.control.vmc.vertical.kp, p.control.vmc.vertical.kp * s.mass / s.length, 1e-9);
  EXPECT_NEAR(q.control.vmc.pitch.kd, p.control.vmc.pitch.kd * s.body_inertia[1] / s.time(), 1e-9);
  // The load integral: its gains as kp over an integral time, its band a length.
  ASSERT_GT(p.control.vmc.ki_vertical, 0.0);
  EXPECT_NEAR(q.control.vmc.ki_vertical, p.control.vmc.ki_vertical * s.mass / (s.length * s.time()), 1e-9);
  EXPECT_NEAR(q.control.vmc.ki_roll, p.control.vmc.ki_roll * s.body_inertia[0] / std::pow(s.time(), 3), 1e-9);
  EXPECT_NEAR(q.control.vmc.integral_band_m, p.control.vmc.integral_band_m * s.length, 1e-12);
  EXPECT_EQ(q.control.vmc.integral_band_rad, p.control.vmc.integral_band_rad);
  EXPECT_NEAR(q.simulation.sensor.contact_force_n, p.simulation.sensor.contact_force_n * s.mass, 1e-12);
  // The sensors are the robot's own: their noise does not scale.
  EXPECT_EQ(q.simulation.sensor.base_position_m, p.simulation.sensor.base_position_m);
  // A limit is the robot's, not similar: the A1's clamp is higher, and the range caps it.
  EXPECT_LE(q.control.legs.stance_torque_limit_nm, 20.0);
  EXPECT_GE(q.control.legs.stance_torque_limit_nm, p.control.legs.stance_torque_limit_nm);
  EXPECT_TRUE(q.validate().empty());
}

TEST(ScaleToRobot, TheSearchBoxScalesWithItsParameters) {
  const preset::Preset p = preset::load(kSource / "presets/bound.json");
  ASSERT_FALSE(p.optimization.free.empty());
  const preset::Preset q = preset::scale_to_robot(p, starleth(), a1());
  const preset::RobotScales s = preset::robot_scales(starleth(), a1());
  ASSERT_EQ(q.optimization.free.size(), p.optimization.free.size());
  for (std::size_t i = 0; i < p.optimization.free.size(); ++i) {
    const auto& a = p.optimization.free[i];
    const auto& b = q.optimization.free[i];
    const double k = preset::scale_factor(a.name, s);
    EXPECT_NEAR(b.lower, a.lower * k, 1e-9) << a.name;
    EXPECT_NEAR(b.upper, a.upper * k, 1e-9) << a.name;
  }
  EXPECT_NEAR(q.optimization.scenarios.push_force_n, p.optimization.scenarios.push_force_n * s.mass, 1e-9);
  EXPECT_NEAR(q.optimization.targets.foot_apex_m, p.optimization.targets.foot_apex_m * s.length, 1e-12);
  EXPECT_TRUE(q.validate().empty());
}

TEST(PresetRobot, TheFieldNamesAShippedRobotOrAFolderBesideThePreset) {
  preset::Preset p;
  EXPECT_TRUE(command::robot_dir_for("", p, "presets/trot.json").empty());
  p.robot = "a1";
  EXPECT_EQ(command::robot_dir_for("", p, kSource / "presets/a1/x.json"), model::shipped_robots_dir() / "a1");
  // --robot wins over the field.
  EXPECT_EQ(command::robot_dir_for("starleth", p, "x.json"), model::shipped_robots_dir() / "starleth");
  p.robot = "../../assets/a1";
  EXPECT_EQ(command::robot_dir_for("", p, kSource / "presets/a1/x.json"), kSource / "presets/a1/../../assets/a1");
  p.robot = "nothing_here";
  try {
    command::robot_dir_for("", p, "presets/x.json");
    FAIL();
  } catch (const command::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("presets/x.json: robot: 'nothing_here' is neither"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(command::robot_dir_for("nothing_here", {}, {}), command::CommandError);
}

TEST(PresetRobot, TheFieldRoundTripsAndPointsBackAtTheRobot) {
  preset::Preset p = preset::load(kSource / "presets/trot.json");
  EXPECT_TRUE(p.robot.empty());
  EXPECT_EQ(preset::to_json_text(p).find("\"robot\""), std::string::npos);
  p.robot = "a1";
  EXPECT_EQ(preset::parse(preset::to_json_text(p), "t").robot, "a1");
  EXPECT_EQ(command::robot_field_for(model::shipped_robots_dir() / "a1", "/tmp/x.json"), "a1");
  EXPECT_EQ(command::robot_field_for(model::shipped_robots_dir() / "starleth", "/tmp/x.json"), "");
  EXPECT_EQ(command::robot_field_for("/tmp/robots/mine", "/tmp/presets/x.json"), "../robots/mine");
}

TEST(PresetEngine, SimulationEngineIsANameWrittenOnlyWhenNotBullet) {
  preset::Preset p = preset::load(kSource / "presets/trot.json");
  EXPECT_EQ(p.simulation.engine, sim::EngineKind::Bullet);
  EXPECT_EQ(preset::to_json_text(p).find("\"engine\""), std::string::npos);
  p.simulation.engine = sim::EngineKind::MuJoCo;
  const std::string text = preset::to_json_text(p);
  EXPECT_NE(text.find("\"engine\": \"mujoco\""), std::string::npos);
  EXPECT_EQ(preset::parse(text, "t.json"), p);
  for (const std::string bad : {R"("ode")", "3", "null"}) {
    std::string t = text;
    t.replace(t.find("\"mujoco\""), 8, bad);
    try {
      preset::parse(t, "t.json");
      FAIL() << bad;
    } catch (const preset::PresetError& e) {
      EXPECT_NE(std::string(e.what()).find("t.json: simulation.engine is"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("expected \"bullet\" or \"mujoco\""), std::string::npos) << e.what();
    }
  }
}

TEST(PresetEngine, TheEngineOptionOverridesThePresetAndNamesWhatIsBuiltIn) {
  preset::Preset p;
  command::apply_engine("", p);
  EXPECT_EQ(p.simulation.engine, sim::EngineKind::Bullet);
  if (sim::mujoco_available()) {
    command::apply_engine("mujoco", p);
    EXPECT_EQ(p.simulation.engine, sim::EngineKind::MuJoCo);
  }
  try {
    command::apply_engine("ode", p);
    FAIL();
  } catch (const command::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("--engine ode: expected bullet or mujoco"), std::string::npos) << e.what();
  }
}
