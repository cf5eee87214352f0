// Preset files of the automatic gait (issue 12): "command": {"gait": "auto", "schedule"}
// and "family" with members by reference. The shipped presets/auto.json reads with its
// members' parameters; saving it elsewhere keeps the members found; every kind of bad
// family is one line naming the field.
#include <gtest/gtest.h>

#include "process_temp_dir.h"

#include <filesystem>
#include <fstream>

#include "gait/classify.h"
#include "preset/preset.h"

using namespace pronk;
using preset::Preset;
using preset::PresetError;

namespace {

constexpr char kTempStem[] = "test_family_preset_tmp";
std::filesystem::path temp_dir() { return pronk::test::process_temp_dir<kTempStem>(); }

std::filesystem::path shipped(const char* name) {
  return std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / (std::string(name) + ".json");
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = temp_dir() / name;
  std::ofstream(path) << text;
  return path;
}

// The messages of loading a family file made of `body`, which must fail.
std::vector<std::string> errors_of(const std::string& body) {
  const auto path = write("family.json", R"({"schema": 1, )" + body + "}");
  try {
    preset::load(path);
  } catch (const PresetError& e) {
    std::vector<std::string> out;
    for (const auto& f : e.errors()) out.push_back(f.path + " | " + f.message);
    return out;
  }
  ADD_FAILURE() << "no error for: " << body;
  return {};
}

std::string members(const std::string& list) {
  return R"("command": {"gait": "auto"}, "family": {"members": )" + list + "}";
}

std::string member(const std::filesystem::path& p, double speed) {
  return R"({"preset": ")" + p.string() + R"(", "speed_mps": )" + std::to_string(speed) + "}";
}

}  // namespace

TEST(FamilyPreset, TheShippedAutomaticGaitReadsItsMembers) {
  const Preset p = preset::load(shipped("auto"));
  ASSERT_EQ(p.family.members.size(), 3u);
  // A preset with a family is an automatic gait: its file says so.
  EXPECT_NE(preset::to_json_text(p).find("\"gait\": \"auto\""), std::string::npos);
  const Preset walk = preset::load(shipped("static_walk")), trot = preset::load(shipped("flying_trot"));
  EXPECT_EQ(p.family.members[0].name, walk.name);
  EXPECT_TRUE(p.family.members[0].gait == walk.gait);
  EXPECT_TRUE(p.family.members[2].control == trot.control);
  EXPECT_EQ(p.family.members[2].speed_mps, 0.5);
  // The roll-out starts with the member for the first commanded speed (0: the walk).
  EXPECT_TRUE(p.gait == walk.gait);
  EXPECT_TRUE(p.motion == walk.motion);
  EXPECT_EQ(p.setup().family, p.family);
  ASSERT_EQ(p.command.schedule.size(), 3u);
  EXPECT_EQ(p.command.schedule[1].forward_mps, 0.5);
}

TEST(FamilyPreset, SavedElsewhereItStillFindsItsMembers) {
  const Preset p = preset::load(shipped("auto"));
  std::filesystem::create_directories(temp_dir() / "elsewhere");
  const auto file = temp_dir() / "elsewhere" / "auto.json";
  preset::save(p, file);
  const Preset back = preset::load(file);
  ASSERT_EQ(back.family.members.size(), p.family.members.size());
  for (std::size_t i = 0; i < p.family.members.size(); ++i) {
    const auto &a = p.family.members[i], &b = back.family.members[i];
    EXPECT_EQ(b.path, a.path);   // the same file, named from the new folder
    EXPECT_NE(b.source, a.source);
    EXPECT_TRUE(b.gait == a.gait && b.motion == a.motion && b.control == a.control);
    EXPECT_EQ(b.speed_mps, a.speed_mps);
  }
  EXPECT_TRUE(back.gait == p.gait);
  EXPECT_EQ(back.command, p.command);
  // Written by reference: no gait, motion or control of its own.
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("\"gait\": {"), std::string::npos) << text;
  EXPECT_NE(text.find("\"gait\": \"auto\""), std::string::npos) << text;
  EXPECT_NE(text.find("static_walk.json"), std::string::npos) << text;
}

TEST(FamilyPreset, ASpeedDefaultsToTheMembersCommand) {
  const auto file = write("default_speed.json", R"({"schema": 1, )" +
                                                    members(R"([{"preset": ")" + shipped("static_walk").string() +
                                                            R"("}, {"preset": ")" + shipped("running_trot").string() +
                                                            R"("}])") + "}");
  const Preset p = preset::load(file);
  EXPECT_EQ(p.family.members[0].speed_mps, preset::load(shipped("static_walk")).command.forward_end_mps);
  EXPECT_EQ(p.family.members[1].speed_mps, preset::load(shipped("running_trot")).command.forward_end_mps);
}

TEST(FamilyPreset, BadFamiliesAreOneLineEach) {
  const auto walk = shipped("static_walk"), trot = shipped("trot");
  const auto family_file = shipped("auto");
  const auto a1 = std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / "a1" / "trot.json";
  struct Case {
    std::string body, expected;
  } cases[] = {
      {members("[" + member(walk, 0.1) + ", " + member(temp_dir() / "missing.json", 0.3) + "]"),
       "family.members[1].preset | family.members[1].preset: " + (temp_dir() / "missing.json").string() +
           " does not exist, expected a preset file"},
      {members("[" + member(walk, 0.1) + ", " + member("/dev/null", 0.3) + "]"), "is not a file, expected a preset file"},
      {members("[" + member(walk, 0.1) + ", " + member(family_file, 0.3) + "]"),
       "the file is a family itself, expected a preset of one gait"},
      {members("[" + member(walk, 0.1) + ", " + member(a1, 0.3) + "]"), "is for robot 'a1', the family for 'starleth'"},
      {members("[" + member(walk, 0.3) + ", " + member(trot, 0.3) + "]"),
       "family.members[1].speed_mps | family.members[1].speed_mps is 0.3, expected more than the member before (0.3)"},
      {members("[]"), "family.members | family.members is an array"},
      {members(R"([{"preset": 3}])"), "family.members[0] | family.members[0] is an object"},
      {members("[" + member(walk, 0.1) + R"(, {"preset": ")" + trot.string() + R"(", "speed": 1}])"),
       "family.members[1].speed | family.members[1].speed is not a known field (preset, speed_mps)"},
      {R"("family": {"members": [)" + member(walk, 0.1) + "]}",
       "family | family: the members are picked by speed only with \"command\": {\"gait\": \"auto\"}"},
      {R"("command": {"gait": "auto"}, "gait": {"cycle_fore_s": 0.8, "cycle_hind_s": 0.8, "duty_fore": 0.5,
          "duty_hind": 0.5, "lag_fore": 0.5, "lag_pair": 0.5, "lag_hind": 0.5})",
       "command.gait | command.gait is \"auto\" but the preset has no \"family\" to pick gaits from"},
      {R"("command": {"gait": "sometimes"}, "family": {"members": [)" + member(walk, 0.1) + "]}",
       "command.gait | command.gait is \"sometimes\", expected \"auto\""},
      {members("[" + member(walk, 0.1) + "]") + R"(, "motion": {"swing_apex_m": 0.1})",
       "gait | gait: a preset with a family takes its gait, motion and control from the members"},
      {R"("command": {"gait": "auto", "schedule": [[0, 0], [5]]}, "family": {"members": [)" + member(walk, 0.1) + "]}",
       "command.schedule[1] | command.schedule[1] is an array"},
      {R"("command": {"gait": "auto", "schedule": [[0, 0], [5, 9]]}, "family": {"members": [)" + member(walk, 0.1) + "]}",
       "command.schedule[1] | command.schedule[1] asks for 9 m/s, expected a forward speed in [-3, 3]"},
  };
  for (const auto& c : cases) {
    const auto e = errors_of(c.body);
    ASSERT_EQ(e.size(), 1u) << c.body << "\n" << (e.empty() ? "" : e[0] + (e.size() > 1 ? "\n" + e[1] : ""));
    EXPECT_NE(e[0].find(c.expected), std::string::npos) << e[0] << "\nexpected: " << c.expected;
  }
}
