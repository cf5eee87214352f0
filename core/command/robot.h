#pragma once
// Which robot a command runs: `--robot` (a folder with a robot.json, or a shipped robot's
// name), else the preset's "robot" field (its folder resolved against the preset's own
// folder), else StarlETH. One rule for the CLI, the GUI and the Python module.
#include <filesystem>
#include <string>

#include "command/error.h"
#include "model/robot_model.h"
#include "preset/preset.h"

namespace pronk::command {

// The robot folder chosen, or empty for the default (StarlETH). Throws CommandError
// naming --robot or the preset's robot field when it names nothing.
std::filesystem::path robot_dir_for(const std::string& robot_option, const preset::Preset& preset,
                                    const std::filesystem::path& preset_file);

// What a preset written to `preset_file` says in its "robot" field for the robot of
// `robot_dir`: a shipped robot's name, else the folder relative to the preset's folder;
// empty for StarlETH.
std::string robot_field_for(const std::filesystem::path& robot_dir, const std::filesystem::path& preset_file);

// The model of that robot (StarlETH for an empty folder). Throws CommandError with the
// description's or the URDF's one-line message.
model::RobotModel load_robot(const std::filesystem::path& robot_dir);

// Both in one: the model of the robot a command on `preset` (read from `preset_file`)
// runs, by the rule above.
model::RobotModel load_robot_for(const std::string& robot_option, const preset::Preset& preset,
                                 const std::filesystem::path& preset_file);

}  // namespace pronk::command
