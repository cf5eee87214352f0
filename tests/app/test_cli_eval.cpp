// pronk eval end to end: the --json keys a script relies on, the telemetry CSV of
// --trace, and one clear error for a trace that cannot be written.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "gait/aps.h"
#include "gait/transition.h"
#include "run_command.h"

using pronk::test::lacks_mujoco;
using pronk::test::run_pronk;

namespace {

std::string preset(const char* name) { return std::string(PRONK_SOURCE_DIR) + "/presets/" + name + ".json"; }

}  // namespace

TEST(CliEval, JsonHasTheHonestMetrics) {
  const auto r = run_pronk("eval --preset " + preset("pronk") + " --seconds 4 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"cost_of_transport", "hop_height_m", "required_friction", "hip_height_error_m", "simulation_only",
                          "estimator"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["hop_height_m"].get<double>(), 0.01);   // a pronk hops
  EXPECT_GT(j["cost_of_transport"].get<double>(), 0.0);
  // It lands and pushes off nearly straight down: some friction, far less than the ground's.
  EXPECT_GT(j["required_friction"].get<double>(), 0.01);
  EXPECT_LT(j["required_friction"].get<double>(), 0.4);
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

// The fast gaits (issue 12 item 1) run their item's speed or more once the ramp is over,
// tracking their command within 10 %, in both engines, in their own gait class, within the
// robot's limits (20 Nm, 10 rad/s, 180 W): the report names no limit and does not say
// simulation only. `ramp_class`, if given, is a class the gait may run before its own while
// it speeds up from a standstill (a flying trot's first strides have no flight yet).
static void expect_fast_within_limits(const char* name, double min_speed_mps, const char* gait_class,
                                      const char* ramp_class = nullptr) {
  for (const char* engine : {"bullet", "mujoco"}) {
    const auto r = run_pronk(std::string("eval --json --engine ") + engine + " --preset " + preset(name));
    if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const std::string at = std::string(name) + " in " + engine;
    EXPECT_FALSE(j["fell"].get<bool>()) << at;
    const double v = j["steady_speed_mps"].get<double>(), command = j["steady_command_mps"].get<double>();
    EXPECT_GE(v, min_speed_mps) << at;
    EXPECT_NEAR(v, command, 0.1 * command) << at;
    EXPECT_FALSE(j["simulation_only"].get<bool>()) << at;
    const auto& seen = j["gait_classes_seen"];
    if (ramp_class != nullptr && seen.size() == 2 && seen[0] == ramp_class)
      EXPECT_EQ(seen[1], gait_class) << at;
    else
      EXPECT_EQ(seen, nlohmann::json::array({gait_class})) << at;
    EXPECT_TRUE(j["limits_exceeded"].empty()) << at << " " << j["limits_exceeded"];
    EXPECT_LE(j["peak_joint_speed_radps"].get<double>(), 10.0) << at;
    EXPECT_LE(j["peak_power_w"].get<double>(), 180.0) << at;
  }
}

TEST(CliEval, TheFastTrotRunsAMetrePerSecondWithinTheLimits) { expect_fast_within_limits("fast_trot", 1.0, "trot"); }

TEST(CliEval, TheFastPronkRunsPointEightMetresPerSecondWithinTheLimits) {
  expect_fast_within_limits("fast_pronk", 0.8, "pronk");
}

// In MuJoCo its first 2 s (the ramp to 0.7 m/s) have no flight and read as a trot.
TEST(CliEval, TheFastFlyingTrotRunsOnePointTwoMetresPerSecondWithinTheLimits) {
  expect_fast_within_limits("fast_flying_trot", 1.2, "flying_trot", "trot");
}

// The report counts the feet the state estimator's slip gate re-anchored: none on good
// ground, many on ice (friction 0.15: the fast flying trot's feet slide at its
// touch-downs, 100 in 5 s), and none there with the gate off.
TEST(CliEval, TheReportCountsTheSlipsTheEstimatorGated) {
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_eval_slips_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto slips = [&](double friction, double gate) {
    auto p = nlohmann::json::parse(std::ifstream(preset("fast_flying_trot")));
    p["simulation"]["ground_friction"] = friction;
    p["simulation"]["sensor"]["slip_gate_chi2"] = gate;
    const auto file = dir / ("slips_" + std::to_string(friction) + "_" + std::to_string(gate) + ".json");
    std::ofstream(file) << p.dump();
    const auto r = run_pronk("eval --json --seconds 5 --preset " + file.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out)["estimator"]["slips"].get<int>() : -1;
  };
  EXPECT_EQ(slips(0.8, 16.0), 0);
  EXPECT_GT(slips(0.15, 16.0), 5);
  EXPECT_EQ(slips(0.15, 0.0), 0);
  std::filesystem::remove_all(dir);
}

// With robot-like sensor noise (--noise: 1 cm on the base position) the pronk's feet
// targets jittered with the estimate and whipped its joints to 24.7 / 26.3 rad/s (session
// 20's preset, seed 1); the base position filter (10 ms) keeps them near the other gaits'
// noisy peaks (13.5-16 rad/s).
TEST(CliEval, TheFastPronksJointsStayNearTheirLimitUnderSensorNoise) {
  for (const char* engine : {"bullet", "mujoco"}) {
    const auto r = run_pronk(std::string("eval --json --noise --engine ") + engine + " --preset " + preset("fast_pronk"));
    if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["fell"].get<bool>()) << engine;
    EXPECT_LE(j["peak_joint_speed_radps"].get<double>(), 16.0) << engine;
  }
}

// Turning (issue 12 item 1): the shipped trots and the bound turn in place at a commanded
// 0.5 rad/s (on a circle of under 0.1 m: the radius is the path's, stride by stride) and
// follow a circle of about 1 m radius, the trots at 0.5 m/s and 0.5 rad/s, the bound, a
// slower gait, at 0.25 m/s and 0.25 rad/s. The report's steady yaw rate, its command and
// the circle's radius; the bound in both engines.
TEST(CliEval, TheTrotsAndTheBoundTurnInPlaceAndOnACircle) {
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_eval_turn_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  struct Turn {
    const char* gait;
    const char* engine;
    double circle_speed_mps;
  };
  for (const Turn& t : {Turn{"trot", "bullet", 0.5}, Turn{"walking_trot", "bullet", 0.5}, Turn{"bound", "bullet", 0.25},
                        Turn{"bound", "mujoco", 0.25}}) {
    for (bool in_place : {true, false}) {
      const double forward = in_place ? 0.0 : t.circle_speed_mps, yaw_rate = in_place ? 0.5 : t.circle_speed_mps;
      auto p = nlohmann::json::parse(std::ifstream(preset(t.gait)));
      p["command"]["forward_end_mps"] = forward;
      p["command"]["yaw_rate_radps"] = yaw_rate;
      const auto file = dir / (std::string(t.gait) + "_" + std::to_string(forward) + ".json");
      std::ofstream(file) << p.dump();
      const auto r = run_pronk("eval --json --engine " + std::string(t.engine) + " --preset " + file.string());
      if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
      ASSERT_EQ(r.status, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      const std::string at = std::string(t.gait) + " (" + t.engine + ") at " + std::to_string(forward) + " m/s";
      EXPECT_FALSE(j["fell"].get<bool>()) << at;
      EXPECT_DOUBLE_EQ(j["steady_yaw_command_radps"].get<double>(), yaw_rate) << at;
      EXPECT_NEAR(j["steady_yaw_rate_radps"].get<double>(), yaw_rate, 0.1 * yaw_rate) << at;
      ASSERT_FALSE(j["turning_radius_m"].is_null()) << at;
      if (in_place)
        EXPECT_LT(j["turning_radius_m"].get<double>(), 0.1) << at << ": in place";
      else
        EXPECT_NEAR(j["turning_radius_m"].get<double>(), 1.0, 0.1) << at << ": the circle";
    }
  }
  std::filesystem::remove_all(dir);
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
  if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("fell").get<bool>()) << GetParam() << ": " << j.at("fall_reason");
  EXPECT_NEAR(j.at("seconds").get<double>(), 20.0, 1e-6);   // 20000 steps of 1 ms, summed
}

INSTANTIATE_TEST_SUITE_P(Shipped, EveryPresetInMujoco,
                         ::testing::Values("stand", "static_walk", "walking_trot", "trot", "running_trot", "flying_trot",
                                           "pronk", "bound", "pace", "transverse_gallop", "auto", "fast_trot", "fast_pronk", "fast_flying_trot", "a1/trot",
                                           "a1/bound"),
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

// Issue 12's gait transitions: walk -> trot -> pronk while running, at several moments of
// the gait, in both engines. No fall; the trot's and the pronk's lags reach their diagram
// (within 0.05 cycle, kLagTolerance) in the first strides after a one-stride blend.
TEST(CliEvalTransitions, WalkTrotPronkWithoutAFall) {
  const std::pair<double, double> moments[] = {{5.0, 13.0}, {6.6, 15.1}, {4.4, 10.9}};
  for (const char* engine : {"bullet", "mujoco"}) {
    for (const auto& [to_trot, to_pronk] : moments) {
      char args[512];
      std::snprintf(args, sizeof args, "eval --preset %s --then %s@%g --then %s@%g --blend 1 --seconds %g --engine %s --json",
                    preset("static_walk").c_str(), preset("walking_trot").c_str(), to_trot, preset("pronk").c_str(),
                    to_pronk, to_pronk + 7.0, engine);
      const auto r = run_pronk(args);
      if (r.status != 0 && r.err.find("MuJoCo") != std::string::npos) GTEST_SKIP() << r.err;
      ASSERT_EQ(r.status, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      const std::string at = std::string(engine) + " at " + std::to_string(to_trot) + " / " + std::to_string(to_pronk);
      EXPECT_FALSE(j["fell"].get<bool>()) << at << ": " << j["fall_reason"];
      ASSERT_EQ(j["transitions"].size(), 2u);
      const auto& trot = j["transitions"][0];
      const auto& pronk = j["transitions"][1];
      EXPECT_EQ(trot["to"], "walking_trot");
      EXPECT_EQ(pronk["to"], "pronk");
      // In strides counted from the change: the blend's own stride, then the new gait, the
      // trot on its diagram from the third stride on. MuJoCo's walking trot runs its LH
      // 0.051-0.053 cycle late even without a change (docs/results.md), so there it is held
      // to that offset. The pronk settles by the third stride in most roll-outs, but one
      // of its four feet now and then lands 0.2 cycle off in the third (6.6 / 15.1 s in
      // Bullet: docs/results.md counts how often), so it is held to the fourth.
      const bool mujoco = std::string(engine) == "mujoco";
      const auto& strides = trot["strides"];
      ASSERT_GE(strides.size(), 4u) << at;
      for (int k = 2; k < 4; ++k)
        EXPECT_LT(strides[k]["worst_error"].get<double>(), mujoco ? 0.06 : 0.05) << at << " stride " << k + 1;
      ASSERT_FALSE(pronk["settled_stride"].is_null()) << at;
      EXPECT_LE(pronk["settled_stride"].get<int>(), 4) << at;
      // The classes the measured footfalls ran, in order (issue 12 item 6).
      EXPECT_EQ(j["gait_classes_seen"], nlohmann::json::parse(R"(["static_walk_lateral", "trot", "pronk"])")) << at;
    }
  }
}

// The automatic gait (issue 12 item 5), presets/auto.json: the commanded speed ramps 0 ->
// 0.5 m/s -> 0 over 40 s and picks the static walk, the walking trot and the flying trot
// from its family. In Bullet the measured footfalls run all three classes in the first
// 20 s and back down again; in MuJoCo the flying trot loses its flight (its soft contact,
// docs/results.md), so it reads as a trot there. No fall in either.
TEST(CliEvalTransitions, TheAutomaticGaitRunsThreeClassesWithoutAFall) {
  struct Run {
    const char* engine;
    double seconds;
    const char* classes;
  } runs[] = {{"bullet", 20, R"(["static_walk_lateral", "trot", "flying_trot"])"},
              {"bullet", 50, R"(["static_walk_lateral", "trot", "flying_trot", "trot", "static_walk_lateral"])"},
              {"mujoco", 50, nullptr}};
  for (const auto& run : runs) {
    const auto r = run_pronk("eval --json --preset " + preset("auto") + " --engine " + run.engine +
                             " --seconds " + std::to_string(run.seconds));
    if (r.status != 0 && r.err.find("MuJoCo") != std::string::npos) GTEST_SKIP() << r.err;
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const std::string at = std::string(run.engine) + " " + std::to_string(run.seconds) + " s";
    EXPECT_FALSE(j["fell"].get<bool>()) << at << ": " << j["fall_reason"];
    const auto& seen = j["gait_classes_seen"];
    if (run.classes) {
      EXPECT_EQ(seen, nlohmann::json::parse(run.classes)) << at;
    } else {
      ASSERT_GE(seen.size(), 3u) << at << ": " << seen;
      EXPECT_EQ(seen.front(), "static_walk_lateral") << at;
      EXPECT_EQ(seen.back(), "static_walk_lateral") << at;
      EXPECT_NE(std::find(seen.begin(), seen.end(), "trot"), seen.end()) << at;
    }
  }
}

// An automatic gait is not a --then target, nor a preset to optimize: one line each.
TEST(CliEvalTransitions, AnAutomaticGaitIsNoThenTarget) {
  auto r = run_pronk("eval --preset " + preset("trot") + " --then " + preset("auto") + "@2 --seconds 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("that preset is an automatic gait (a family), expected a preset of one gait"), std::string::npos)
      << r.err;
  r = run_pronk("optimize --preset " + preset("auto") + " --evals 4");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is an automatic gait (a family of presets): optimize its members"), std::string::npos) << r.err;
}

namespace {

// The touch-down lags [FL, PL, HL] a preset runs on its own in an engine (20 s).
std::array<double, 3> own_lags(const char* name, const char* engine) {
  const auto r = run_pronk("eval --preset " + preset(name) + " --engine " + engine + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const auto legs = nlohmann::json::parse(r.out)["legs"];
  const double rf = legs["RF"]["touchdown_lag"], lh = legs["LH"]["touchdown_lag"], rh = legs["RH"]["touchdown_lag"];
  return {rf, lh, pronk::gait::wrap01(rh - lh)};
}

}  // namespace

// Walking trot -> bound and bound -> walking trot at four moments each, in both engines
// and both ways of re-phasing into the bound, without a fall, reaching the new pattern:
// its diagram, or the lags it runs on its own in that engine (the walking trot's hind pair
// lands 0.05 of a cycle late in MuJoCo, on its own too). Out of the bound the legs must
// spread (the default): keeping LF's rhythm falls every time, and so does trot -> bound
// -> trot in Bullet in 4 of 12 roll-outs (docs/results.md).
TEST(CliEvalTransitions, IntoAndOutOfTheBoundWithoutAFall) {
  struct Change {
    const char *from, *to, *how;
  } changes[] = {{"walking_trot", "bound", ""}, {"walking_trot", "bound", ":keep"}, {"bound", "walking_trot", ""}};
  for (const char* engine : {"bullet", "mujoco"}) {
    for (const auto& c : changes) {
      const std::array<double, 3> own = own_lags(c.to, engine);
      for (int k : {0, 3, 6, 9}) {
        const double at = 4.0 + 0.37 * k;
        char args[512];
        std::snprintf(args, sizeof args, "eval --preset %s --then %s@%g%s --seconds %g --engine %s --json",
                      preset(c.from).c_str(), preset(c.to).c_str(), at, c.how, at + 6.0, engine);
        const auto r = run_pronk(args);
        if (r.status != 0 && r.err.find("MuJoCo") != std::string::npos) GTEST_SKIP() << r.err;
        ASSERT_EQ(r.status, 0) << r.err;
        const auto j = nlohmann::json::parse(r.out);
        const std::string where = std::string(engine) + " " + c.from + " -> " + c.to + c.how + " k " + std::to_string(k);
        EXPECT_FALSE(j["fell"].get<bool>()) << where << ": " << j["fall_reason"];
        ASSERT_EQ(j["transitions"].size(), 1u);
        EXPECT_EQ(j["transitions"][0]["rephase"], *c.how ? "keep_lf" : "spread");
        // The new pattern is reached: some stride after the blend is on its diagram.
        bool arrived = false;
        for (const auto& s : j["transitions"][0]["strides"]) {
          if (s["worst_error"].is_null()) continue;
          bool as_on_its_own = true;
          for (int i = 0; i < 3; ++i)
            as_on_its_own &= !s["lags"][i].is_null() && std::abs(pronk::gait::lag_difference(s["lags"][i].get<double>(), own[i])) < 0.02;
          arrived |= s["worst_error"].get<double>() < 0.05 || as_on_its_own;
        }
        EXPECT_TRUE(arrived) << where;
      }
    }
  }
}

// The --json report of walking trot -> pronk -> walking trot: every stride after a change,
// in order, with its three lags against the new diagram, and the trot back on its own.
TEST(CliEvalTransitions, ReportsEveryStrideAgainstTheNewDiagram) {
  const auto r = run_pronk("eval --preset " + preset("walking_trot") + " --then " + preset("pronk") +
                           "@4 --then " + preset("walking_trot") + "@9 --seconds 14 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_FALSE(j["fell"].get<bool>()) << j["fall_reason"];
  const auto& back = j["transitions"][1];
  EXPECT_EQ(back["at_s"].get<double>(), 9.0);
  EXPECT_EQ(back["blend_strides"].get<double>(), 1.0);
  EXPECT_EQ(back["planned_lags"], nlohmann::json::parse("[0.5, 0.5, 0.5]"));
  double last_start = 9.0;
  for (const auto& s : back["strides"]) {
    EXPECT_GE(s["start_s"].get<double>(), last_start);   // in order, after the change
    last_start = s["start_s"].get<double>();
    ASSERT_EQ(s["lags"].size(), 3u);
  }
  ASSERT_GE(back["strides"].size(), 5u);
  EXPECT_LT(back["strides"][4]["worst_error"].get<double>(), 0.05);   // the trot again
}

TEST(CliEvalTransitions, BadThenArgumentsAreOneLine) {
  const std::string base = "eval --preset " + preset("walking_trot") + " --seconds 5 ";
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"--then " + preset("pronk"), "expected PRESET@SECONDS"},
      {"--then " + preset("pronk") + "@soon", "'soon' is not a number"},
      {"--then " + preset("pronk") + "@7", "expected a gait time in [0, 5)"},
      {"--then " + preset("pronk") + "@3 --then " + preset("bound") + "@2", "after the previous change"},
      {"--then /no/such.json@2", "/no/such.json"},
      {"--then " + std::string(PRONK_SOURCE_DIR) + "/presets/a1/trot.json@2", "robot 'a1'"},
      {"--then " + preset("pronk") + "@2 --blend 500", "--blend is 500"},
      {"--then " + preset("pronk") + "@2:sideways", "'sideways' is not a way to re-phase"},
  };
  for (const auto& c : cases) {
    const auto r = run_pronk(base + c.args);
    EXPECT_EQ(r.status, 1) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}
