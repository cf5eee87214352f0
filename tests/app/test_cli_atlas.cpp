// pronk atlas end to end (issue 12 item 4) on a small grid: a cell per gait and speed with
// its best preset, the --json document, the figure, a second run that resumes from the
// cells on disk instead of running them again, and one-line errors. The arithmetic of
// speeds and cells is tested below without running anything.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "command/atlas.h"
#include "preset/preset.h"
#include "run_command.h"

using pronk::test::run_pronk;
namespace fs = std::filesystem;

TEST(Atlas, SpeedsFromARangeOrAList) {
  using pronk::command::parse_speeds;
  EXPECT_EQ(parse_speeds("0.1:0.5:0.1"), (std::vector<double>{0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(parse_speeds("0.1:2.0:0.1").size(), 20u);
  EXPECT_EQ(parse_speeds("0.2,0.5,1"), (std::vector<double>{0.2, 0.5, 1.0}));
  for (const char* bad : {"0.5:0.1:0.1", "0.1:1:0", "fast", "0.2,0.1", "0,0.5", "0.1:1", "0.5,4"})
    EXPECT_THROW(parse_speeds(bad), pronk::command::CommandError) << bad;
  pronk::command::AtlasRequest r;
  r.speeds = {0.2};
  r.gaits = {"canter"};
  try {
    pronk::command::check_atlas_request(r);
    ADD_FAILURE() << "no error for an unknown gait";
  } catch (const pronk::command::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("'canter' is not a gait of the atlas (static_walk, trot,"), std::string::npos)
        << e.what();
  }
}

TEST(Atlas, CellsRoundTripAndTheCheapestIsMarkedPerSpeed) {
  using pronk::command::AtlasCell;
  AtlasCell a{"trot", 0.3, true, true, true, 0.29, 0.21, 40, 0.95, "presets/trot_0.30.json", 120, 61.5};
  AtlasCell b{"pace", 0.3, true, true, false, 0.31, 0.18, 90, std::nullopt, "presets/pace_0.30.json", 120, 70};
  AtlasCell c{"pronk", 0.3, true, false, false, 0.1, 0.05, 90, 0.5, "presets/pronk_0.30.json", 120, 70};   // off speed
  AtlasCell d{"trot", 0.5, false, false, false, 0.0, 0.0, 0, std::nullopt, "presets/trot_0.50.json", 120, 20};
  const auto back = pronk::command::cell_from_json(pronk::command::cell_json(b), "b");
  EXPECT_EQ(back.gait, "pace");
  EXPECT_FALSE(back.stress_score.has_value());
  EXPECT_EQ(back.cost_of_transport, 0.18);
  const auto doc = pronk::command::atlas_json({a, b, c, d});
  ASSERT_EQ(doc["cells"].size(), 4u);
  // The pace is cheaper than the trot at 0.3 m/s; the pronk is cheaper still but does not
  // run its speed; at 0.5 nothing runs.
  EXPECT_FALSE(doc["cells"][0]["cheapest"].get<bool>());
  EXPECT_TRUE(doc["cells"][1]["cheapest"].get<bool>());
  EXPECT_FALSE(doc["cells"][2]["cheapest"].get<bool>());
  EXPECT_FALSE(doc["cells"][3]["cheapest"].get<bool>());
  EXPECT_THROW(pronk::command::cell_from_json(nlohmann::json::parse(R"({"gait": "trot"})"), "x.json"),
               pronk::command::CommandError);
}

TEST(Atlas, AGaitsSweepEndsAfterTwoFallsInARow) {
  using pronk::command::AtlasCell;
  using pronk::command::atlas_sweep_ended;
  AtlasCell runs{"bound", 0.1, true, true, true, 0.1, 0.3, 50, 1.0, "presets/bound_0.10.json", 120, 60};
  AtlasCell falls = runs;
  falls.runs = falls.feasible = falls.within_limits = false;
  EXPECT_FALSE(atlas_sweep_ended({}));
  EXPECT_FALSE(atlas_sweep_ended({falls}));
  EXPECT_FALSE(atlas_sweep_ended({runs, falls}));
  EXPECT_FALSE(atlas_sweep_ended({falls, runs}));        // fell once, then ran again: go on
  EXPECT_FALSE(atlas_sweep_ended({falls, runs, falls}));
  EXPECT_TRUE(atlas_sweep_ended({runs, falls, falls}));
  const AtlasCell skipped = pronk::command::skipped_cell("bound", 0.4);
  EXPECT_TRUE(atlas_sweep_ended({runs, falls, falls, skipped}));
  EXPECT_FALSE(skipped.runs);
  EXPECT_FALSE(skipped.feasible);
  EXPECT_EQ(skipped.rollouts, 0);
  // The flag survives its file; a cell written before it existed reads as searched.
  EXPECT_TRUE(pronk::command::cell_from_json(pronk::command::cell_json(skipped), "s").skipped);
  auto old = pronk::command::cell_json(runs);
  old.erase("skipped");
  EXPECT_FALSE(pronk::command::cell_from_json(old, "old").skipped);
}

TEST(Atlas, TheFamilyIsTheCheapestRobustCellWithinTheLimitsAtEachSpeed) {
  using pronk::command::AtlasCell;
  const fs::path dir = fs::temp_directory_path() / ("pronk_atlas_family_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "run" / "presets");
  // The cells' presets: shipped ones under the cells' names.
  for (const char* name : {"trot_0.10", "trot_0.30", "flying_trot_0.30", "pace_0.30", "trot_0.50", "bound_0.50"})
    fs::copy_file(fs::path(PRONK_SOURCE_DIR) / "presets" / (std::string(name).rfind("trot", 0) == 0 ? "trot.json" : "walking_trot.json"),
                  dir / "run" / "presets" / (std::string(name) + ".json"));
  auto cell = [](const char* gait, double v, double cot, double stress, bool within = true) {
    char stem[64];
    std::snprintf(stem, sizeof stem, "presets/%s_%.2f.json", gait, v);
    return AtlasCell{gait, v, true, true, within, v, cot, 50, stress, stem, 120, 60};
  };
  const std::vector<AtlasCell> cells = {
      cell("trot", 0.1, 0.20, 1.0),
      cell("trot", 0.3, 0.30, 1.0),
      cell("flying_trot", 0.3, 0.25, 0.85),        // cheaper, but not robust enough
      cell("pace", 0.3, 0.10, 1.0, false),         // cheapest, but beyond the limits
      cell("trot", 0.5, 0.22, 0.95),
      cell("bound", 0.5, 0.21, 0.90),              // the cheapest robust one at 0.5
  };
  const fs::path out = dir / "auto.json";
  const auto family = pronk::command::atlas_family(cells, 0.9, dir / "run", out);
  const auto& members = family["family"]["members"];
  ASSERT_EQ(members.size(), 3u);
  EXPECT_EQ(members[0]["preset"], "run/presets/trot_0.10.json");
  EXPECT_EQ(members[1]["preset"], "run/presets/trot_0.30.json");
  EXPECT_EQ(members[2]["preset"], "run/presets/bound_0.50.json");
  EXPECT_EQ(members[2]["speed_mps"].get<double>(), 0.5);
  EXPECT_EQ(family["command"]["gait"], "auto");
  EXPECT_EQ(family["command"]["schedule"][1][1].get<double>(), 0.5);   // ramps to the top member
  // It is a preset pronk loads: its members resolve from its own folder.
  std::ofstream(out) << family.dump(2);
  const auto preset = pronk::preset::load(out);
  ASSERT_EQ(preset.family.members.size(), 3u);
  EXPECT_EQ(preset.name, "auto");
  // With no robust cell at a second speed there is no family.
  try {
    pronk::command::atlas_family({cells[0], cells[4], cells[5]}, 0.99, dir / "run", out);
    ADD_FAILURE() << "a family of one member";
  } catch (const pronk::command::CommandError& e) {
    EXPECT_NE(std::string(e.what()).find("a family needs two"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(CliAtlas, ASmallAtlasRunsResumesAndDrawsItsFigure) {
  const fs::path dir = fs::temp_directory_path() / ("pronk_atlas_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string args = "atlas --out " + dir.string() + " --gaits trot --speeds 0.2,0.4 --evals 24 --threads 2 " +
                           "--no-stress --json --figure " + (dir / "atlas.png").string();
  auto r = run_pronk(args);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cells"].size(), 2u);
  for (const auto& c : j["cells"]) {
    for (const char* key : {"gait", "speed_mps", "feasible", "cost_of_transport", "peak_power_w", "stress_score", "preset",
                            "cheapest"})
      EXPECT_TRUE(c.contains(key)) << key;
    EXPECT_EQ(c["gait"], "trot");
    EXPECT_TRUE(c["stress_score"].is_null());   // --no-stress
    EXPECT_EQ(c["rollouts"].get<int>(), 24);
    // The cell's best preset is there and commands the cell's speed.
    const auto best = pronk::preset::load(dir / c["preset"].get<std::string>());
    EXPECT_EQ(best.command.forward_end_mps, c["speed_mps"].get<double>());
    if (c["feasible"].get<bool>()) {
      EXPECT_GT(c["cost_of_transport"].get<double>(), 0.0);
      EXPECT_NEAR(c["steady_speed_mps"].get<double>(), c["speed_mps"].get<double>(), 0.1 * c["speed_mps"].get<double>());
    }
  }
  EXPECT_GT(fs::file_size(dir / "atlas.png"), 10000u);
  EXPECT_TRUE(fs::exists(dir / "atlas.json"));
  EXPECT_NE(r.err.find("[2/2] trot 0.40 m/s"), std::string::npos) << r.err;   // the progress lines

  // Again: every cell comes from its file, none runs, and the document is the same.
  r = run_pronk(args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out), j);
  std::size_t resumed = 0;
  for (auto at = r.err.find("(from an earlier run)"); at != std::string::npos; at = r.err.find("(from an earlier run)", at + 1))
    ++resumed;
  EXPECT_EQ(resumed, 2u) << r.err;
  fs::remove_all(dir);
}

TEST(CliAtlas, BadOptionsAreOneLine) {
  const fs::path dir = fs::temp_directory_path() / ("pronk_atlas_bad_" + std::to_string(::getpid()));
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--speeds 1:0.5:0.1", "--speeds 1:0.5:0.1: expected FROM <= TO"},
           {"--gaits trot,canter", "'canter' is not a gait of the atlas"},
           {"--evals 5", "--evals is 5, expected 24 to 100000"}}) {
    const auto r = run_pronk("atlas --out " + dir.string() + " " + args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  fs::remove_all(dir);
}
