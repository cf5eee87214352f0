// `pronk optimize --resume`'s reader, GaitOptimizer::restore(text) and restore_file():
// a real checkpoint restores; a damaged one gives one line naming the file and the field
// and leaves the optimizer as it was. tests/fuzz/corpus/checkpoint/ holds the real one
// (tests/fuzz/make_seeds.cpp) and the fuzzer's findings (tests/fuzz/fuzz_checkpoint.cpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/robot_model.h"
#include "optimize/gait_optimizer.h"
#include "preset/preset.h"

using namespace pronk;

namespace {

const std::string kCorpus = std::string(PRONK_SOURCE_DIR) + "/tests/fuzz/corpus/checkpoint/";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CheckpointFile : ::testing::Test {
  model::RobotModel robot = model::RobotModel::load_default();
  preset::Preset start = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/start/pronk_start.json");
  optimize::GaitOptimizer opt{robot, start.setup(), start.optimization, 1};
  nlohmann::json real = nlohmann::json::parse(read(kCorpus + "pronk_start_1gen.json"));

  // The message of restoring `text`, which must fail and leave the optimizer unchanged.
  std::string error_of(const std::string& text) {
    const std::string before = opt.save().dump();
    try {
      opt.restore(text, "c.json");
    } catch (const optimize::CmaesError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("c.json: ", 0), 0u) << m;
      for (const char c : m) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << m;
      EXPECT_LE(m.size(), 310u) << m;
      EXPECT_EQ(opt.save().dump(), before) << "a failed restore changed the optimizer";
      return m;
    }
    ADD_FAILURE() << "no error";
    return {};
  }
  std::string error_of_json(const nlohmann::json& j) { return error_of(j.dump()); }
  // The checkpoint's start point (hex float strings), inside the box.
  std::vector<double> start_values() const {
    std::vector<double> x;
    for (const auto& v : real["cmaes"]["problem"]["x0"]) x.push_back(std::strtod(v.get<std::string>().c_str(), nullptr));
    return x;
  }
};

void expect_has(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nexpected part: " << part;
}

}  // namespace

TEST_F(CheckpointFile, RealCheckpointRestores) {
  opt.restore(read(kCorpus + "pronk_start_1gen.json"), "c.json");
  EXPECT_EQ(opt.stage(), 1);
  EXPECT_EQ(opt.settings().evaluations, 8);
  EXPECT_TRUE(opt.best_setup().validate().empty());
}

TEST_F(CheckpointFile, NotJsonGivesOneLine) {
  expect_has(error_of(""), "c.json: not a valid checkpoint (JSON): ");
  expect_has(error_of("{\"best_x\": [1e999]}"), "not a valid checkpoint (JSON)");
  // The fuzzer's: a control character and bytes that are not UTF-8 where a number was.
  expect_has(error_of(read(kCorpus + "regress_control_char.json")), "not a valid checkpoint (JSON)");
  expect_has(error_of("[\"\x1b[2J\n\xff\"]"), "c.json: ");
}

TEST_F(CheckpointFile, NanAndInfinityInTheStateNameTheField) {
  auto j = real;
  j["cmaes"]["state"]["sigma"] = "nan";
  expect_has(error_of_json(j), "cmaes state: state.sigma must be finite and > 0");
  j = real;
  j["cmaes"]["state"]["D"][0] = "inf";
  expect_has(error_of_json(j), "state.D must be finite and > 0");
  j = real;
  j["best_cost"] = nullptr;   // how nlohmann writes a NaN or infinite double
  j["best_x"] = start_values();
  expect_has(error_of_json(j), "best_cost must be a finite number");
  j = real;
  j["busy_s"] = -1.0;
  expect_has(error_of_json(j), "busy_s must be >= 0");
}

TEST_F(CheckpointFile, FieldsOutsideTheirRangeNameTheField) {
  auto j = real;
  j["stage"] = 1e300;   // nlohmann's get<int>() of it would be undefined behaviour
  expect_has(error_of_json(j), "stage must be a whole number in [0, 2]");
  j["stage"] = 5;
  expect_has(error_of_json(j), "stage must be a whole number");
  j = real;
  j["best_x"] = {0.5};
  expect_has(error_of_json(j), "best_x must be empty or have 20 entries");
  j["best_x"] = std::vector<double>(20, 1e308);
  expect_has(error_of_json(j), "best_x[0] is outside the bounds of gait.cycle_fore_s");
  j = real;
  j["free"] = {"gait.cycle_fore_s"};
  expect_has(error_of_json(j), "free parameters differ");
  j["free"] = 7;
  expect_has(error_of_json(j), "free parameters differ");
  j = real;
  j["cmaes"]["problem"]["upper"][0] = "0x1p+5";
  expect_has(error_of_json(j), "cmaes.problem's bounds differ");
  j = real;
  j["cmaes"]["options"]["max_evaluations"] = 1000000000000LL;
  expect_has(error_of_json(j), "cmaes.options.max_evaluations must be in [1, 10000000]");
  expect_has(error_of_json(nlohmann::json::array()), "the checkpoint must be a JSON object");
  j = real;
  j.erase("cmaes");
  expect_has(error_of_json(j), "the checkpoint has no cmaes");
}

TEST_F(CheckpointFile, RestoreFileNamesTheFile) {
  const auto expect = [&](const std::string& path, const std::string& part) {
    try {
      opt.restore_file(path);
      ADD_FAILURE() << path;
    } catch (const optimize::CmaesError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
      expect_has(e.what(), part);
    }
  };
  expect(PRONK_SOURCE_DIR, "is a directory, expected pronk optimize checkpoint");
  expect("/nonexistent/c.json", "cannot be read: No such file or directory");
  expect("/dev/zero", "is larger than 256 MiB");
  opt.restore_file(kCorpus + "pronk_start_1gen.json");
  EXPECT_EQ(opt.stage(), 1);
}

TEST_F(CheckpointFile, DeepNestingGivesOneLine) {
  // Copying a 200000-deep nlohmann value recurses once per level: refused before parsing.
  expect_has(error_of("{\"cmaes\": " + std::string(200000, '[') + std::string(200000, ']') + "}"),
             "c.json: not a checkpoint: arrays and objects nest deeper than 64 levels");
}
