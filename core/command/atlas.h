#pragma once
// `pronk atlas` (issue 12 item 4): for each gait class and each speed on a grid, the gait
// optimized for that speed, and what it costs. A cell is one `pronk optimize` run: the
// class's start preset (its free parameters, robust scenarios and curriculum), commanded
// to the cell's speed, warm-started from the best of the slower neighbouring cell of the
// same class when that one runs, with the positive-work weight raised so that at a fixed
// speed the search minimizes the cost of transport. The best is then rolled out for 20 s
// (does it run, does it track the speed within 10 %, its cost of transport and peak
// power) and, if asked, through `pronk stress`. Cells are written one file each, so an
// interrupted atlas resumes where it stopped.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "command/error.h"
#include "model/robot_model.h"
#include "preset/preset.h"

namespace pronk::command {

// A gait class of the atlas, the shipped preset its search starts from and the preset
// whose optimization section (free parameters, robust scenarios, curriculum) it uses,
// both under presets/; `search` empty: the preset's own.
struct AtlasGait {
  std::string name;     // "trot", as `pronk gait` names classes (the gallop: "gallop")
  std::string preset;
  std::string search;
};
const std::vector<AtlasGait>& atlas_gaits();
// The start of `gait`'s first cell: its preset with its search's optimization section.
// Throws preset::PresetError.
preset::Preset atlas_start(const AtlasGait& gait, const std::filesystem::path& presets_dir);

struct AtlasRequest {
  std::vector<std::string> gaits;   // names of atlas_gaits(); empty: all
  std::vector<double> speeds;       // m/s, rising
  int evals = 120;                  // roll-outs per cell
  int threads = 0;
  double work_weight = 0.01;        // per J and second of gait: 10x a preset's usual
  bool stress = true;
  std::string pronk_version;        // for the cells' presets' provenance
};

struct AtlasCell {
  std::string gait;
  double speed_mps = 0.0;
  bool runs = false;                // 20 s without a fall
  bool feasible = false;            // runs and tracks the speed within 10 % after the ramp
  bool within_limits = false;       // and within the robot's limits (pronk eval's report)
  double steady_speed_mps = 0.0;
  double cost_of_transport = 0.0;
  double peak_power_w = 0.0;
  std::optional<double> stress_score;   // none when not run
  std::string preset;               // the cell's best, relative to the atlas folder
  int rollouts = 0;
  double wall_s = 0.0;
  bool skipped = false;             // not searched: the gait's sweep had ended (below)
};

// A gait's sweep over rising speeds ends once this many of its cells in a row fell: each
// faster cell would cost a whole search for a gait that no longer runs, and its warm start
// (the last cell that ran) has already failed at a lower speed.
constexpr int kAtlasFallsToEnd = 2;
// `slower`: the gait's cells so far, in rising speed. Skipped cells count as fallen.
bool atlas_sweep_ended(const std::vector<AtlasCell>& slower);
// The record of a cell not searched because its gait's sweep had ended.
AtlasCell skipped_cell(const std::string& gait, double speed_mps);

// "0.1:2.0:0.1" (from, to, step; to included within rounding) or "0.2,0.5,1"; throws
// CommandError naming the option.
std::vector<double> parse_speeds(const std::string& text);
// Throws CommandError for an unknown gait name or a bad number.
void check_atlas_request(const AtlasRequest& request);

// The file names of one cell under the atlas folder: cells/<gait>_<speed>.json and
// presets/<gait>_<speed>.json ("trot_0.30").
std::string cell_stem(const std::string& gait, double speed_mps);

// Optimizes, evaluates and (if asked) stresses one cell from `start`; writes its best
// preset to `preset_path` (atomic). `on_generation` reports the search's progress.
AtlasCell run_atlas_cell(const model::RobotModel& robot, const preset::Preset& start, const std::string& gait,
                         double speed_mps, const AtlasRequest& request, const std::filesystem::path& preset_path,
                         const std::function<void(int evaluations, int budget)>& on_generation = {});

// The automatic gait the atlas found (issue 12 item 5): a family preset whose members are,
// at each speed, the cheapest feasible cell within the robot's limits that scored at least
// `min_stress` in `pronk stress` (a cell not stressed counts only when min_stress is 0;
// an automatic gait is to run on the robot), named by their preset
// files relative to `family_path`'s folder; its command ramps 0 -> the top member's speed
// -> 0 over 40 s with "gait": "auto". `atlas_dir` is the folder the cells' presets are
// under. Throws CommandError when fewer than two speeds have such a cell.
nlohmann::ordered_json atlas_family(const std::vector<AtlasCell>& cells, double min_stress,
                                    const std::filesystem::path& atlas_dir, const std::filesystem::path& family_path);

nlohmann::ordered_json cell_json(const AtlasCell& cell);
// Throws CommandError naming `source` and the field.
AtlasCell cell_from_json(const nlohmann::json& j, const std::string& source);
// {"cells": [...]} with the cheapest feasible gait per speed marked ("cheapest": true).
nlohmann::ordered_json atlas_json(const std::vector<AtlasCell>& cells);

}  // namespace pronk::command
