#pragma once
// A robot directory: a URDF plus robot.json, the small description that tells pronk which
// URDF joints are the legs' HAA, HFE and KFE and gives the figures a URDF cannot hold
// (model/robot_figures.h). StarlETH's is assets/starleth/, the Unitree A1's assets/a1/.
//
//   {"schema": 1, "name": "a1", "urdf": "a1.urdf",
//    "legs": {"LF": ["FL_hip_joint", "FL_thigh_joint", "FL_calf_joint"], "RF": [...],
//             "LH": [...], "RH": [...]},
//    "figures": {"controller_clamp_nm": 22, "power_limit_w": 180, ...}}
// "legs" may be left out when the URDF names its joints LF_HAA ... RH_KFE; each missing
// figure keeps StarlETH's value. Unknown keys are errors, as in presets.
#include <filesystem>
#include <string>
#include <string_view>

#include "model/robot_model.h"

namespace pronk::model {

struct RobotDescription {
  std::string name;
  std::filesystem::path dir;    // the folder robot.json is in
  std::filesystem::path urdf;   // resolved against dir
  JointNaming naming = JointNaming::pronk_default();
  RobotFigures figures;
};

inline constexpr const char* kRobotDescriptionFile = "robot.json";

// Reads DIR/robot.json. Throws ModelError naming the file and the field.
RobotDescription load_description(const std::filesystem::path& dir);
RobotDescription parse_description(std::string_view json_text, const std::filesystem::path& dir,
                                   const std::string& source);

// Where the shipped robots live: PRONK_DATA_DIR/assets or the source tree's assets/.
std::filesystem::path shipped_robots_dir();
// A robot as a user names it: an existing folder, else a shipped robot's name ("a1").
// Throws ModelError for neither.
std::filesystem::path resolve_robot_dir(const std::string& robot);

}  // namespace pronk::model
