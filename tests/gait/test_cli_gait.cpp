// `pronk gait`: the JSON contract of design.md, the built-in patterns, and field-level
// errors with exit status 1 for bad presets (2 for usage).
#include <gtest/gtest.h>

#include "process_temp_dir.h"

#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

// One folder per test process: CTest runs these tests in parallel (-j), and a shared
// stdout.txt would mix their outputs.
constexpr char kTempStem[] = "test_cli_gait_tmp";
std::filesystem::path temp_dir() { return pronk::test::process_temp_dir<kTempStem>(); }

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Result run_cli(const std::string& args) {
  const auto out = temp_dir() / "stdout.txt", err = temp_dir() / "stderr.txt";
  const std::string cmd = std::string("'") + PRONK_EXE + "' " + args + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> k;
  for (auto it = j.begin(); it != j.end(); ++it) k.insert(it.key());
  return k;
}

}  // namespace

TEST(CliGait, JsonHasExactlyTheDesignKeys) {
  const Result r = run_cli("gait --pattern trot --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(keys(j), (std::set<std::string>{"class", "symmetrical", "flight_fraction", "aps", "legs"}));
  EXPECT_EQ(keys(j["aps"]), (std::set<std::string>{"cycle_fore_s", "cycle_hind_s", "duty_fore", "duty_hind", "lag_fore",
                                                    "lag_pair", "lag_hind"}));
  EXPECT_EQ(keys(j["legs"]), (std::set<std::string>{"LF", "RF", "LH", "RH"}));
  for (const char* leg : {"LF", "RF", "LH", "RH"}) EXPECT_EQ(keys(j["legs"][leg]), std::set<std::string>{"stance"});
  EXPECT_EQ(j["class"], "trot");
  EXPECT_EQ(j["symmetrical"], true);
  EXPECT_EQ(j["flight_fraction"], 0.0);
  EXPECT_EQ(j["aps"]["cycle_fore_s"], 0.8);
  EXPECT_EQ(j["legs"]["LF"]["stance"], nlohmann::json::parse("[[0.0, 0.5]]"));
  EXPECT_EQ(j["legs"]["LH"]["stance"], nlohmann::json::parse("[[0.5, 1.0]]"));
}

TEST(CliGait, BuiltinPatternsAndWrappedBars) {
  Result r = run_cli("gait --pattern flying_trot --json");
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "flying_trot");
  EXPECT_NEAR(j["flight_fraction"].get<double>(), 0.4, 1e-12);
  r = run_cli("gait --pattern static_walk_lateral --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["class"], "static_walk_lateral");
  EXPECT_EQ(j["legs"]["RH"]["stance"].size(), 2u);   // wraps past the cycle end
  r = run_cli("gait --pattern rotary_gallop");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("gait       rotary gallop, asymmetrical"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  LF  ###"), std::string::npos) << r.out;
}

TEST(CliGait, ShippedPreset) {
  const Result r = run_cli("gait --preset '" + std::string(PRONK_SOURCE_DIR) + "/presets/trot.json' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["class"], "trot");
}

TEST(CliGait, InvalidApsValuesNameEachFieldAndExit1) {
  const std::string file = write_file("bad_aps.json", R"({"schema": 1, "gait": {"cycle_fore_s": 0.8,
      "cycle_hind_s": -1, "duty_fore": 1.2, "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 1.5, "lag_hind": 0.5}})");
  const Result r = run_cli("gait --preset '" + file + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err, "pronk gait: " + file + ": gait.cycle_hind_s is -1, expected a value in [0.05, 60]\n" +
                       "pronk gait: " + file + ": gait.duty_fore is 1.2, expected a value in (0, 1]\n" +
                       "pronk gait: " + file + ": gait.lag_pair is 1.5, expected a value in [0, 1]\n");
}

TEST(CliGait, MalformedPresetFilesExit1) {
  std::string file = write_file("syntax.json", "{\"schema\": 1, \"gait\": {\"duty_fore\": }");
  Result r = run_cli("gait --preset '" + file + "' --json");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("pronk gait: " + file + ": not valid JSON: parse error at line 1, column ", 0), 0u) << r.err;
  file = write_file("wrong_type.json", R"({"schema": 1, "gait": {"cycle_fore_s": "0.8", "cycle_hind_s": 0.8,
      "duty_fore": 0.5, "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5}})");
  r = run_cli("gait --preset '" + file + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "pronk gait: " + file + ": gait.cycle_fore_s is a string (\"0.8\"), expected a number in [0.05, 60]\n");
  r = run_cli("gait --preset '" + (temp_dir() / "no_such_preset.json").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no_such_preset.json: cannot be read: No such file or directory"), std::string::npos) << r.err;
}

// Found by hand before fuzzing (issue 14): a number beyond the double range aborted with
// an uncaught library exception, and a cycle of 1e9 s next to one of 0.8 s hung.
TEST(CliGait, HugeNumbersAreOneClearErrorWithinASecond) {
  std::string file = write_file("overflow.json", R"({"schema": 1, "gait": {"cycle_fore_s": 1e999, "cycle_hind_s": 0.8,
      "duty_fore": 0.5, "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5}})");
  Result r = run_cli("gait --preset '" + file + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "pronk gait: " + file + ": the number 1e999 is beyond the range of a double at line 1, the value of "
                   "\"cycle_fore_s\" (expected a finite number)\n");
  file = write_file("huge_cycle.json", R"({"schema": 1, "gait": {"cycle_fore_s": 1e9, "cycle_hind_s": 0.8,
      "duty_fore": 0.5, "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5}})");
  const auto t0 = std::chrono::steady_clock::now();
  r = run_cli("gait --preset '" + file + "'");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("gait.cycle_fore_s is 1000000000, expected a value in [0.05, 60]"), std::string::npos) << r.err;
}

TEST(CliGait, UsageErrorsExit2) {
  EXPECT_EQ(run_cli("gait").status, 2);
  EXPECT_EQ(run_cli("gait --pattern canter").status, 2);
  EXPECT_EQ(run_cli("gait --pattern trot --preset x.json").status, 2);
}
