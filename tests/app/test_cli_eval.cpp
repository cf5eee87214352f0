// pronk eval end to end: the --json keys a script relies on, the telemetry CSV of
// --trace, and one clear error for a trace that cannot be written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "run_command.h"

using pronk::test::run_pronk;

namespace {

std::string preset(const char* name) { return std::string(PRONK_SOURCE_DIR) + "/presets/" + name + ".json"; }

}  // namespace

TEST(CliEval, JsonHasTheHonestMetrics) {
  const auto r = run_pronk("eval --preset " + preset("pronk") + " --seconds 4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"cost_of_transport", "hop_height_m", "simulation_only", "estimator"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["hop_height_m"].get<double>(), 0.01);   // a pronk hops
  EXPECT_GT(j["cost_of_transport"].get<double>(), 0.0);
}

TEST(CliEval, TraceWritesOneRowPerControlTick) {
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_eval_trace_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "trot.csv").string();
  auto r = run_pronk("eval --preset " + preset("walking_trot") + " --seconds 1.5 --trace " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  for (const char* name : {"time_s", "cmd_forward_mps", "est_base_vel_x_mps", "true_base_vel_x_mps",
                           "LF_HFE_tau_desired_nm", "LF_HFE_tau_applied_nm", "RH_KFE_power_w", "LH_planned_stance",
                           "LH_contact_sensed", "RF_force_measured_z_n", "RF_phase"})
    EXPECT_NE(header.find(name), std::string::npos) << name;
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ',') + 1, columns);
  }
  EXPECT_NEAR(rows, 600, 2);   // 1.5 s at 400 Hz
  r = run_pronk("eval --preset " + preset("walking_trot") + " --seconds 1 --trace " + (dir / "no" / "t.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--trace"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no/t.csv"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// Issue 15's check: another robot's gait, found by the optimizer, runs 20 s on that robot.
TEST(CliEval, TheA1TrotAndBoundRun20SecondsWithoutAFallWithinItsLimits) {
  for (const char* gait : {"trot", "bound"}) {
    const auto r = run_pronk(std::string("eval --json --robot ") + PRONK_SOURCE_DIR + "/assets/a1 --preset " +
                             preset((std::string("a1/") + gait).c_str()));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j.at("fell").get<bool>()) << gait << ": " << j.at("fall_reason");
    EXPECT_GT(j.at("steady_speed_mps").get<double>(), 0.1) << gait;
    EXPECT_TRUE(j.at("limits_exceeded").empty()) << gait << ": " << j.at("limits_exceeded").dump();
  }
}

TEST(CliEval, TheRobotComesFromThePresetAndAWrongRobotIsOneLine) {
  // presets/a1/ says "robot": "a1": without --robot the A1 runs it (its name is in the text).
  auto r = run_pronk("eval --seconds 1 --preset " + preset("a1/trot"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("within Unitree A1's limits"), std::string::npos) << r.out;
  r = run_pronk("eval --seconds 1 --robot no_such_robot --preset " + preset("trot"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("pronk eval: --robot: robot 'no_such_robot': no such folder", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

// Issue 11's check: every shipped preset runs 20 s in MuJoCo too.
class EveryPresetInMujoco : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryPresetInMujoco, Runs20SecondsWithoutAFall) {
  const auto r = run_pronk(std::string("eval --json --engine mujoco --preset ") + preset(GetParam()));
  if (r.status != 0 && r.err.find("this build has no MuJoCo") != std::string::npos) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("fell").get<bool>()) << GetParam() << ": " << j.at("fall_reason");
  EXPECT_NEAR(j.at("seconds").get<double>(), 20.0, 1e-6);   // 20000 steps of 1 ms, summed
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryPresetInMujoco,
                         ::testing::Values("stand", "static_walk", "walking_trot", "trot", "running_trot", "flying_trot",
                                           "pronk", "bound", "pace", "transverse_gallop", "a1/trot", "a1/bound"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '/') c = '_';
                           return name;
                         });

TEST(CliEval, AnUnknownEngineIsOneLine) {
  const auto r = run_pronk("eval --seconds 1 --engine ode --preset " + preset("trot"));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("pronk eval: --engine ode: expected bullet or mujoco", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}
