#pragma once
// A preset: every tunable number of one gait in one value type, and its JSON file
// (schema 1). Sections so far: "gait" (the APS parameters, required) and "motion"
// (optional; each missing key keeps starleth.md's default), "control" (the controller's
// gains and weights), "command" (the commanded motion over time) and "simulation"
// (physics step, settle time, sensor noise), all optional with defaults. Later issues
// add the optimization section (see preset/sections.cpp: one entry per section).
//
// The file:
//   {"schema": 1, "name": "trot", "description": "...",
//    "gait": {"cycle_fore_s": 0.8, ..., "lag_hind": 0.5},
//    "motion": {"hip_height_fore_m": 0.42, "hip_height_fore_knots": [0, 0, 0, 0], ...}}
// Keys are the parameter names of the sections' visit(); a name "a.b" is a nested object,
// "a[2]" an array element. Unknown keys are errors (a typo must not silently fall back to
// a default).
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller_params.h"
#include "gait/aps.h"
#include "motion/motion_params.h"
#include "optimize/settings.h"
#include "param/scalar.h"
#include "rollout/setup.h"

namespace pronk::preset {

inline constexpr int kSchemaVersion = 1;

struct Preset {
  std::string name;          // optional: a short identifier ("trot")
  std::string description;   // optional: one line for people
  // optional: the robot the gait is for, a shipped robot's name ("a1") or a folder with
  // a robot.json, relative to the preset's own folder (command/robot.h); empty: StarlETH.
  std::string robot;
  gait::ApsParams gait;
  motion::MotionParams motion;
  control::ControllerParams control;        // "control": optional, missing keys keep defaults
  rollout::CommandProfile command;          // "command": optional
  rollout::SimulationSettings simulation;   // "simulation": optional
  optimize::OptimizationSettings optimization;        // "optimization": optional
  std::optional<optimize::Provenance> provenance;     // "provenance": set by pronk optimize
  // "family" (preset/family_section.h): the automatic gait's members; with it the file
  // has "command": {"gait": "auto"} and no gait, motion or control of its own (they are
  // the family's pick at the first commanded speed).
  rollout::GaitFamily family;

  bool operator==(const Preset&) const = default;

  // What a roll-out of this preset needs, and back.
  rollout::Setup setup() const { return {gait, motion, control, command, simulation, {}, family}; }
  void set_setup(const rollout::Setup& s) {
    gait = s.gait;
    motion = s.motion;
    control = s.control;
    command = s.command;
    simulation = s.simulation;
  }

  // Every tunable scalar under its full name ("gait.duty_fore", "motion.swing_apex_m",
  // "motion.hip_height_fore_knots[2]"), with its valid range: the list the GUI sliders and
  // the optimizer's ParamSpace share. f(std::string_view name, double& value, const param::Range&).
  template <class F>
  void visit(F&& f) {
    visit_impl(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_impl(*this, f);
  }

  // Every range and consistency error of every section, with full paths.
  std::vector<param::FieldError> validate() const;

 private:
  template <class Self, class F>
  static void visit_impl(Self& s, F& f) {
    rollout::visit_setup_fields(s.gait, s.motion, s.control, s.command, s.simulation, f);
  }
};

// Why a preset could not be read or written: the file (or other source) and every bad
// field, each with its JSON path and what was expected. what() is one line per field,
// "<source>: <message>".
class PresetError : public std::runtime_error {
 public:
  PresetError(std::string source, std::vector<param::FieldError> errors);
  const std::string& source() const { return source_; }
  const std::vector<param::FieldError>& errors() const { return errors_; }

 private:
  std::string source_;
  std::vector<param::FieldError> errors_;
};

// Reads and validates a preset file (at most kMaxPresetBytes). Throws PresetError listing
// every problem found.
inline constexpr std::size_t kMaxPresetBytes = std::size_t{64} << 20;
Preset load(const std::filesystem::path& path);
// The same from JSON text; `source` names it in messages. A family's member files are
// found from `base_dir` (empty: the working directory).
Preset parse(std::string_view json_text, const std::string& source, const std::filesystem::path& base_dir = {});
// The file's text for `p`: every field written, in the order of the sections' visit().
std::string to_json_text(const Preset& p);
// Writes the file atomically: a temporary file in the same folder, then a rename, so a
// reader never sees half a preset. Throws PresetError if `p` is invalid or on I/O failure.
void save(const Preset& p, const std::filesystem::path& path);

}  // namespace pronk::preset
