// Preset files: lossless round trip, atomic save, and one clear field-level message for
// each kind of bad file.
#include <gtest/gtest.h>

#include "process_temp_dir.h"

#include <cstdlib>
#include <unistd.h>

#include <filesystem>
#include <set>

#include "gait/classify.h"
#include "preset/preset.h"

using namespace pronk;
using preset::Preset;
using preset::PresetError;

namespace {

// The messages of parsing `text`, which must fail.
std::vector<std::string> errors_of(const std::string& text) {
  try {
    preset::parse(text, "test.json");
  } catch (const PresetError& e) {
    EXPECT_EQ(e.source(), "test.json");
    std::vector<std::string> out;
    for (const auto& f : e.errors()) out.push_back(f.message);
    return out;
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

const char* kGait = R"("gait": {"cycle_fore_s": 0.8, "cycle_hind_s": 0.8, "duty_fore": 0.5, "duty_hind": 0.5,
                                "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5})";

std::string with_gait(const std::string& rest = "") {
  return std::string(R"({"schema": 1, )") + kGait + (rest.empty() ? "" : ", " + rest) + "}";
}

constexpr char kTempStem[] = "test_preset_tmp";
std::filesystem::path temp_dir() { return pronk::test::process_temp_dir<kTempStem>(); }

}  // namespace

TEST(Preset, MinimalFileTakesTheMotionDefaults) {
  const Preset p = preset::parse(with_gait(), "test.json");
  EXPECT_EQ(p.gait, gait::ApsParams{});
  EXPECT_EQ(p.motion, motion::MotionParams{});
}

TEST(Preset, RoundTripIsLossless) {
  Preset p;
  p.name = "odd";
  p.description = "every number changed, some with long decimals";
  p.motion.hip_height_hind_knots = {0.01, -0.02, 0.0, 0.03, 0.004};
  // Move every scalar to a value inside its range that is not a short decimal.
  int i = 0;
  p.visit([&](std::string_view, double& v, const param::Range& r) {
    const double g = ++i * 0.6180339887498949;
    const double f = 0.1 + 0.8 * (g - std::floor(g));
    v = r.typical_lower + f * (r.typical_upper - r.typical_lower);
  });
  p.motion.swing_lateral_start = 0.2 / 3.0;
  p.simulation.seed = 12345;   // a seed is a whole number
  ASSERT_TRUE(p.validate().empty()) << p.validate()[0].message;
  const Preset q = preset::parse(preset::to_json_text(p), "mem");
  EXPECT_EQ(q, p);
  const auto file = temp_dir() / "roundtrip.json";
  preset::save(p, file);
  EXPECT_EQ(preset::load(file), p);
}

TEST(Preset, SaveReplacesAtomicallyAndLeavesNoTemporary) {
  const auto dir = temp_dir() / "atomic";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "p.json";
  Preset a;
  a.name = "first";
  preset::save(a, file);
  Preset b;
  b.name = "second";
  b.gait.duty_fore = 0.3;
  preset::save(b, file);
  EXPECT_EQ(preset::load(file), b);
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "p.json");
  }
  EXPECT_EQ(entries, 1);
  // An invalid preset is not written, and the old file stays.
  Preset bad = b;
  bad.gait.cycle_fore_s = -1.0;
  EXPECT_THROW(preset::save(bad, file), PresetError);
  EXPECT_EQ(preset::load(file), b);
  // Nor into a folder that does not exist.
  EXPECT_THROW(preset::save(b, dir / "missing" / "p.json"), PresetError);
}

TEST(Preset, SyntaxError) {
  const auto e = errors_of(R"({"schema": 1, "gait": {"cycle_fore_s": 0.8,}})");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("not valid JSON: parse error at line 1, column ", 0), 0u) << e[0];
}

TEST(Preset, SchemaMissingOrUnknown) {
  EXPECT_EQ(errors_of(R"({"gait": {}})"), std::vector<std::string>{"schema is missing, expected \"schema\": 1"});
  EXPECT_EQ(errors_of(R"({"schema": 2})"),
            std::vector<std::string>{"schema is 2, expected 1 (the only preset schema this pronk reads)"});
  EXPECT_EQ(errors_of(R"({"schema": "1"})"),
            std::vector<std::string>{"schema is a string (\"1\"), expected 1 (the only preset schema this pronk reads)"});
  EXPECT_EQ(errors_of("[1, 2]"), std::vector<std::string>{"the file is an array, expected a JSON object"});
}

TEST(Preset, MissingRequiredFields) {
  EXPECT_EQ(errors_of(R"({"schema": 1})"), std::vector<std::string>{"gait is missing, expected the \"gait\" section"});
  const auto e = errors_of(R"({"schema": 1, "gait": {"cycle_fore_s": 0.8, "cycle_hind_s": 0.8, "duty_fore": 0.5,
                                                     "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5}})");
  EXPECT_EQ(e, std::vector<std::string>{"gait.duty_hind is missing, expected a number in (0, 1]"});
}

TEST(Preset, WrongTypes) {
  auto e = errors_of(R"({"schema": 1, "gait": {"cycle_fore_s": "fast", "cycle_hind_s": 0.8, "duty_fore": 0.5,
                     "duty_hind": true, "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": null}})");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "gait.cycle_fore_s is a string (\"fast\"), expected a number in [0.05, 60]",
                   "gait.duty_hind is true, expected a number in (0, 1]",
                   "gait.lag_hind is null, expected a number in [0, 1]",
               }));
  e = errors_of(with_gait(R"("motion": {"foot_offset_x_m": 0.1, "hip_height_fore_knots": [0, "a", 0]})"));
  // In the order of the file.
  EXPECT_EQ(e, (std::vector<std::string>{
                   "motion.foot_offset_x_m is a number, expected an array of 4 numbers",
                   "motion.hip_height_fore_knots[1] is a string (\"a\"), expected a number in [-0.2, 0.2]",
               }));
  EXPECT_EQ(errors_of(with_gait(R"("motion": [])")), std::vector<std::string>{"motion is an array, expected an object"});
  EXPECT_EQ(errors_of(R"({"schema": 1, "name": 3, )" + std::string(kGait) + "}"),
            std::vector<std::string>{"name is a number, expected a string"});
}

TEST(Preset, OutOfRangeFieldsAreAllReported) {
  const auto e = errors_of(R"({"schema": 1, "gait": {"cycle_fore_s": 0.8, "cycle_hind_s": 0, "duty_fore": 1.2,
                     "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 1.0, "lag_hind": 0.5},
                     "motion": {"swing_apex_m": 0.5, "com_weight_min": 0}})");
  EXPECT_EQ(e, (std::vector<std::string>{
                   "gait.cycle_hind_s is 0, expected a value in [0.05, 60]",
                   "gait.duty_fore is 1.2, expected a value in (0, 1]",
                   "motion.swing_apex_m is 0.5, expected a value in [0, 0.3]",
                   "motion.com_weight_min is 0, expected a value in (0, 1]",
               }));
}

TEST(Preset, UnknownFieldsAndBadArrays) {
  auto e = errors_of(with_gait(R"("motion": {"swing_apex": 0.1, "foot_offset_y_m": [0, 0, 0]}, "controll": {})"));
  EXPECT_EQ(e, (std::vector<std::string>{
                   "motion.swing_apex is not a known field",
                   "motion.foot_offset_y_m has 3 values, expected 4",
                   "controll is not a known field",
               }));
  e = errors_of(with_gait(R"("motion": {"hip_height_hind_knots": []})"));
  EXPECT_EQ(e, std::vector<std::string>{"motion.hip_height_hind_knots has 0 knots, expected 1 to 32"});
}

TEST(Preset, KnotCountComesFromTheFile) {
  const Preset p = preset::parse(with_gait(R"("motion": {"hip_height_fore_knots": [0.01, 0, -0.01, 0, 0.02]})"), "t");
  EXPECT_EQ(p.motion.hip_height_fore_knots, (std::vector<double>{0.01, 0, -0.01, 0, 0.02}));
  EXPECT_EQ(p.motion.hip_height_hind_knots.size(), 4u);
}

TEST(Preset, LoadReportsUnreadableFiles) {
  try {
    preset::load(temp_dir() / "does_not_exist.json");
    FAIL();
  } catch (const PresetError& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.json: cannot be read: No such file or directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(preset::load(temp_dir()), PresetError);
}

TEST(Preset, VisitNamesAreFullPaths) {
  Preset p;
  std::set<std::string> names;
  p.visit([&](std::string_view name, double& v, const param::Range&) {
    names.insert(std::string(name));
    if (name == "motion.hip_height_fore_knots[2]") v = 0.01;
  });
  EXPECT_TRUE(names.count("gait.duty_fore"));
  EXPECT_TRUE(names.count("gait.cycle_fore_s"));
  EXPECT_TRUE(names.count("motion.swing_apex_m"));
  EXPECT_EQ(p.motion.hip_height_fore_knots[2], 0.01);
}

TEST(Preset, ShippedTrotPreset) {
  const Preset p = preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "trot.json");
  EXPECT_EQ(p.name, "trot");
  EXPECT_EQ(gait::classify(p.gait), gait::GaitClass::Trot);
  EXPECT_EQ(p.motion.hip_height_fore_m, 0.41);   // starleth.md: walking trot
  // Writing it back and reading that gives the same preset.
  EXPECT_EQ(preset::parse(preset::to_json_text(p), "rewritten"), p);
}

TEST(Preset, OptimizationSectionRoundTripsAndIsChecked) {
  Preset p = preset::parse(with_gait(R"("optimization": {
      "free": {"gait.cycle_fore_s": [0.3, 0.8], "control.vmc.kp_pitch": [10, 900]},
      "ties": {"gait.cycle_hind_s": "gait.cycle_fore_s"},
      "weights": {"flight_reward": 10}, "evaluations": 200, "seed": 3,
      "curriculum": [{"noise_scale": 0.5, "joint_range_margin_rad": 0.02, "torque_limit_nm": 25}]},
    "provenance": {"start_preset": "a.json", "evaluations": 200, "best_cost": -1.5, "start_cost": 2,
                   "date": "2026-12-13T00:00:00Z", "pronk_version": "0.1.0"})"),
                             "opt.json");
  ASSERT_EQ(p.optimization.free.size(), 2u);
  EXPECT_EQ(p.optimization.free[1].name, "control.vmc.kp_pitch");
  EXPECT_DOUBLE_EQ(p.optimization.free[1].upper, 900);
  EXPECT_DOUBLE_EQ(p.optimization.weights.flight_reward, 10);
  EXPECT_EQ(p.optimization.curriculum.size(), 1u);
  ASSERT_TRUE(p.provenance.has_value());
  EXPECT_EQ(p.provenance->start_preset, "a.json");
  EXPECT_EQ(preset::parse(preset::to_json_text(p), "again"), p);

  EXPECT_EQ(errors_of(with_gait(R"("optimization": {"free": {"gait.no_such": [0, 1]}})")),
            std::vector<std::string>{"optimization.free.gait.no_such is not a parameter of the preset (names look like gait.duty_fore)"});
  const auto bounds = errors_of(with_gait(R"("optimization": {"free": {"gait.duty_fore": [0.2, 1.5]}})"));
  ASSERT_EQ(bounds.size(), 1u);
  EXPECT_NE(bounds[0].find("expected bounds within (0, 1]"), std::string::npos) << bounds[0];
  const auto typo = errors_of(with_gait(R"("optimization": {"evaluatoins": 5})"));
  ASSERT_EQ(typo.size(), 1u);
  EXPECT_NE(typo[0].find("optimization.evaluatoins is not a known field"), std::string::npos);
  // A drawn range upside down is one error naming both ends.
  EXPECT_EQ(errors_of(with_gait(R"("optimization": {"scenarios": {"friction_min": 0.9, "friction_max": 0.4}})")),
            std::vector<std::string>{"optimization.scenarios.friction_min: 0.9, expected at most friction_max (0.4)"});
  EXPECT_EQ(errors_of(with_gait(
                R"("optimization": {"scenarios": {"obstacle_share_min": 0.6, "obstacle_share_max": 0.2}})")),
            std::vector<std::string>{"optimization.scenarios.obstacle_share_min: 0.6, expected at most obstacle_share_max (0.2)"});
  EXPECT_EQ(errors_of(with_gait(R"("optimization": {"scenarios": {"obstacle_share_min": 0.3}})")),
            std::vector<std::string>{"optimization.scenarios.obstacle_share_min: 0.3, expected at most obstacle_share_max (0)"});
  // Every drawn share and probability within its range.
  EXPECT_EQ(errors_of(with_gait(R"("optimization": {"scenarios": {"step_share": 0.1}})")),
            std::vector<std::string>{"optimization.scenarios.step_share is 0.1, expected a value in [0.2, 1]"});
  EXPECT_EQ(errors_of(with_gait(R"("optimization": {"scenarios": {"push_probability": 1.5}})")),
            std::vector<std::string>{"optimization.scenarios.push_probability is 1.5, expected a value in [0, 1]"});
  EXPECT_EQ(preset::parse(with_gait(R"("optimization": {"scenarios": {"obstacle_share_min": 0.2, "obstacle_share_max": 0.6}})"),
                          "x")
                .optimization.scenarios.obstacle_share_max,
            0.6);
}

TEST(Preset, SaveToAMissingFolderIsOneClearError) {
  const Preset p = preset::parse(with_gait(), "x");
  try {
    preset::save(p, "/nonexistent-folder/p.json");
    FAIL();
  } catch (const preset::PresetError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/p.json: cannot be written"), std::string::npos) << e.what();
  }
}
