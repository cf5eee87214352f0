// pronk stress end to end: the documented JSON, the score, bad input; and the suite on
// the shipped presets that pass it in full (docs/results.md lists the others' scores).
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "run_command.h"

using pronk::test::CommandResult;
using pronk::test::lacks_mujoco;
using pronk::test::run_pronk;

namespace {

std::string preset(const char* name) { return std::string(PRONK_SOURCE_DIR) + "/presets/" + name + ".json"; }

}  // namespace

TEST(CliStress, JsonHasTheDocumentedKeysAndScore) {
  const auto r = run_pronk("stress --preset " + preset("walking_trot") + " --json --seconds 3 --seeds 2");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("scenarios").size(), 17u);   // 15 fixed + 2 noise seeds
  int survived = 0;
  for (const auto& s : j["scenarios"]) {
    for (const char* key : {"name", "survived", "fall_time_s", "fall_reason", "mean_speed_mps", "command_speed_mps",
                            "min_body_height_m"})
      EXPECT_TRUE(s.contains(key)) << key;
    survived += s["survived"].get<bool>();
  }
  EXPECT_DOUBLE_EQ(j.at("score").get<double>(), survived / 17.0);
  EXPECT_NE(j.at("preset").get<std::string>().find("walking_trot"), std::string::npos);
}

TEST(CliStress, TableEndsWithTheScore) {
  const auto r = run_pronk("stress --preset " + preset("stand") + " --seconds 2 --seeds 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("push_left_late"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("score    16 / 16 = 1.000"), std::string::npos) << r.out;
}

// A harder suite finds a gait's margin: the walking trot climbs the unseen 5 cm step but
// not one three times as high (15 cm: its knee hits the riser), and --only still takes
// the step by its severity-1 name; the report says how hard the suite was.
TEST(CliStress, TheSeverityFindsTheMarginOfAGait) {
  auto step = [](double severity) {
    char arg[64];
    std::snprintf(arg, sizeof arg, " --severity %g", severity);
    const auto r = run_pronk("stress --json --seconds 8 --only step_up_5cm --preset " + preset("walking_trot") + arg);
    EXPECT_EQ(r.status, 0) << r.err;
    if (r.status != 0) return true;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_DOUBLE_EQ(j.at("severity").get<double>(), severity);
    return j.at("scenarios").at(0).at("survived").get<bool>();
  };
  EXPECT_TRUE(step(1.0));
  EXPECT_FALSE(step(3.0));
  const auto r = run_pronk("stress --seconds 2 --seeds 1 --severity 2 --preset " + preset("stand"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("severity 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step_up_10cm"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("low_friction_0.2"), std::string::npos) << r.out;
}

TEST(CliStress, BadInputIsOneClearError) {
  auto r = run_pronk("stress --preset /nonexistent.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("/nonexistent.json"), std::string::npos) << r.err;
  r = run_pronk("stress --preset " + preset("trot") + " --seconds 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--seconds"), std::string::npos) << r.err;
  r = run_pronk("stress --preset " + preset("trot") + " --severity 0");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--severity is 0, expected a factor in [0.1, 5]"), std::string::npos) << r.err;
  // A negative thread count is a usage error at once, not a run on the default.
  r = run_pronk("stress --preset " + preset("trot") + " --threads -5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--threads: Value -5 not in range 0 to 1024"), std::string::npos) << r.err;
}

// "a1/trot" in MuJoCo -> "a1_trot_mujoco": a test name for a (preset, engine) parameter.
std::string preset_engine_name(const ::testing::TestParamInfo<std::tuple<const char*, const char*>>& info) {
  std::string name = std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
  for (char& c : name)
    if (c == '/') c = '_';
  return name;
}

// The presets that pass the whole suite today, in each engine (issue 11: a gait must not
// lean on Bullet); issue 10 tracks the rest (docs/results.md). a1/*: the Unitree A1's
// gaits (their "robot" field picks the robot, and its disturbances). auto: the automatic
// gait's first 10 s, the static walk speeding up and its change to the trot.
class FullyRobustPreset : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(FullyRobustPreset, ScoresOneInTheStressSuite) {
  const auto [name, engine] = GetParam();
  const auto r = run_pronk(std::string("stress --json --engine ") + engine + " --preset " + preset(name));
  if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::string fell;
  for (const auto& s : j["scenarios"])
    if (!s["survived"].get<bool>()) fell += " " + s["name"].get<std::string>() + " (" + s["fall_reason"].get<std::string>() + ")";
  EXPECT_DOUBLE_EQ(j.at("score").get<double>(), 1.0) << name << " in " << engine << ":" << fell;
}

INSTANTIATE_TEST_SUITE_P(Shipped, FullyRobustPreset,
                         ::testing::Combine(::testing::Values("stand", "trot", "walking_trot", "static_walk", "pronk",
                                                              "fast_trot", "fast_pronk", "fast_flying_trot", "pace", "running_trot", "flying_trot", "bound",
                                                              "transverse_gallop", "auto",
                                                              "a1/trot", "a1/bound"),
                                            ::testing::Values("bullet", "mujoco")),
                         preset_engine_name);

namespace {

// One scenario of the suite at severity 1.5, picked by its severity-1 name: the report
// must name it by its sized name and have it survived.
void expect_survives_one_and_a_half(const CommandResult& r, const std::string& sized, const char* name,
                                    const char* engine) {
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["scenarios"].size(), 1u);
  const auto& sc = j["scenarios"][0];
  EXPECT_EQ(sc["name"], sized);
  EXPECT_TRUE(sc["survived"].get<bool>()) << name << " in " << engine << ": " << sc["fall_reason"];
}

CommandResult stress_one_and_a_half(const char* name, const char* engine, const std::string& only) {
  return run_pronk("stress --json --severity 1.5 --only " + only + " --engine " + engine + " --preset " + preset(name));
}

bool is_a1(const char* name) { return std::string(name).starts_with("a1/"); }

}  // namespace

// The load integral's margin (docs/results.md, session 24): every preset shipped with it
// carries one and a half times its robot's payload (StarlETH 4.5 kg, the A1 2.25 kg, off
// the trunk's centre) through the 10 s in both engines. Without the integral seven of
// these fell in Bullet and three in MuJoCo.
class PayloadMargin : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(PayloadMargin, CarriesOneAndAHalfTimesTheSuitesPayload) {
  const auto [name, engine] = GetParam();
  const auto r = stress_one_and_a_half(name, engine, is_a1(name) ? "payload_1.5kg" : "payload_3kg");
  if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
  expect_survives_one_and_a_half(r, is_a1(name) ? "payload_2.25kg" : "payload_4.5kg", name, engine);
}

INSTANTIATE_TEST_SUITE_P(Shipped, PayloadMargin,
                         ::testing::Combine(::testing::Values("stand", "trot", "walking_trot", "static_walk", "pronk",
                                                              "fast_trot", "fast_pronk", "pace", "running_trot",
                                                              "flying_trot", "bound", "transverse_gallop", "auto",
                                                              "a1/trot", "a1/bound"),
                                            ::testing::Values("bullet", "mujoco")),
                         preset_engine_name);

// The stumble reflex's lift (docs/results.md, session 24): the presets whose lift was
// raised to 8 cm (the A1's 5.7 cm) climb one and a half times the suite's unseen step
// (7.5 cm, the A1's 6 cm) in both engines; the pronk had no reflex and climbed it at
// none of ten placements.
class StepMargin : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(StepMargin, ClimbsOneAndAHalfTimesTheSuitesStep) {
  const auto [name, engine] = GetParam();
  const auto r = stress_one_and_a_half(name, engine, is_a1(name) ? "step_up_4cm" : "step_up_5cm");
  if (lacks_mujoco(r)) GTEST_SKIP() << r.err;
  expect_survives_one_and_a_half(r, is_a1(name) ? "step_up_6cm" : "step_up_7.5cm", name, engine);
}

INSTANTIATE_TEST_SUITE_P(Shipped, StepMargin,
                         ::testing::Combine(::testing::Values("pronk", "running_trot", "flying_trot", "a1/bound"),
                                            ::testing::Values("bullet", "mujoco")),
                         preset_engine_name);

// One obstacle scenario at ten placements (the obstacle moves with --seconds,
// docs/results.md): how many survived, and where and why the others fell. `engine` empty:
// the preset's own. A run that fails leaves its stderr in `error`.
struct Placements {
  int survived = 0;
  std::string fell, error;
};

Placements at_ten_placements(const std::string& scenario, const std::string& name, const std::string& engine = "") {
  Placements p;
  for (double seconds = 8.0; seconds < 12.9; seconds += 0.5) {
    const auto r = run_pronk("stress --json --threads 1 --only " + scenario + (engine.empty() ? "" : " --engine " + engine) +
                             " --seconds " + std::to_string(seconds) + " --preset " + preset(name.c_str()));
    if (r.status != 0) {
      p.error = r.err;
      return p;
    }
    const auto s = nlohmann::json::parse(r.out)["scenarios"][0];
    if (s["survived"].get<bool>())
      ++p.survived;
    else
      p.fell += " " + std::to_string(seconds) + " s (" + s["fall_reason"].get<std::string>() + ")";
  }
  return p;
}

// The suite's plank sits at one place; a gait that survives it only there is lucky, not
// robust. The gaits that pass the suite must cross it at nine or more of ten placements.
// The fast trot, the bound and the gallop do since the estimator's slip gate (session 22:
// 8, 8 and 7 of 10 without it), and so does the fast flying trot (2 of 10 without it, for
// its search's start); the running trot (3 of 10) does not yet.
class PlankAtManyPlacements : public ::testing::TestWithParam<const char*> {};

TEST_P(PlankAtManyPlacements, CrossesItAlmostEverywhere) {
  const Placements p = at_ten_placements("slippery_plank", GetParam());
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_GE(p.survived, 9) << GetParam() << " fell at" << p.fell;
}

INSTANTIATE_TEST_SUITE_P(Shipped, PlankAtManyPlacements,
                         ::testing::Values("walking_trot", "trot", "static_walk", "pronk", "flying_trot", "fast_trot",
                                           "fast_pronk", "fast_flying_trot", "pace", "bound", "transverse_gallop"));

// The same for the unseen 5 cm step up (issue 12 item 1): the fast gaits climb it wherever
// their feet meet the riser, in both engines (docs/results.md, sessions 19 and 20): the
// trot at 1 m/s, the pronk at 0.83 m/s.
class StepUpAtManyPlacements : public ::testing::TestWithParam<std::tuple<const char*, const char*>> {};

TEST_P(StepUpAtManyPlacements, ClimbsItAlmostEverywhere) {
  const auto [name, engine] = GetParam();
  const Placements p = at_ten_placements("step_up_5cm", name, engine);
  if (p.error.find("this build has no MuJoCo") != std::string::npos) GTEST_SKIP() << p.error;
  ASSERT_TRUE(p.error.empty()) << p.error;
  EXPECT_GE(p.survived, 9) << name << " in " << engine << " fell at" << p.fell;
}

INSTANTIATE_TEST_SUITE_P(Shipped, StepUpAtManyPlacements,
                         ::testing::Combine(::testing::Values("fast_trot", "fast_pronk"), ::testing::Values("bullet", "mujoco")),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                         });

TEST(CliStress, EachRobotIsDisturbedAtItsOwnSize) {
  // The A1 (12.5 kg, 0.36 m legs): 30 N pushes, 4 cm steps, a 1.5 kg payload.
  auto r = run_pronk(std::string("stress --json --seconds 2 --robot ") + PRONK_SOURCE_DIR + "/assets/a1 --preset " +
                     preset("a1/trot_start") + " --only step_up_4cm,payload_1.5kg");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("scenarios").size(), 2u);
  // StarlETH's suite has its 5 cm step and 3 kg payload, not the A1's.
  r = run_pronk("stress --json --seconds 2 --robot starleth --preset " + preset("a1/trot_start") + " --only step_up_4cm");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("step_up_5cm"), std::string::npos) << r.err;
}

TEST(CliStress, OnlyRunsTheNamedScenariosAndTracesOne) {
  const auto dir = std::filesystem::temp_directory_path() / ("pronk_stress_trace_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "plank.csv").string();
  auto r = run_pronk("stress --preset " + preset("walking_trot") +
                     " --json --seconds 2 --only slippery_plank,nominal --trace " + csv);
  EXPECT_EQ(r.status, 1);   // --trace takes one scenario
  EXPECT_NE(r.err.find("exactly one scenario"), std::string::npos) << r.err;
  r = run_pronk("stress --preset " + preset("walking_trot") + " --json --seconds 2 --only slippery_plank,nominal");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("scenarios").size(), 2u);
  EXPECT_EQ(j["scenarios"][0]["name"], "slippery_plank");   // in the order asked
  EXPECT_EQ(j["scenarios"][1]["name"], "nominal");
  r = run_pronk("stress --preset " + preset("walking_trot") + " --seconds 2 --only nominal --trace " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(csv);
  std::string header, row;
  ASSERT_TRUE(std::getline(in, header));
  EXPECT_EQ(header.rfind("time_s,gait_time_s,", 0), 0u) << header;
  int rows = 0;
  while (std::getline(in, row)) ++rows;
  EXPECT_NEAR(rows, 800, 2);   // 2 s at 400 Hz
  r = run_pronk("stress --preset " + preset("walking_trot") + " --only no_such_scenario");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_scenario"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("slippery_plank"), std::string::npos) << r.err;   // lists what there is
  std::filesystem::remove_all(dir);
}
