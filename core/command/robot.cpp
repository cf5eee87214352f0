#include "command/robot.h"

#include "command/error.h"
#include "io/one_line.h"
#include "model/robot_description.h"

namespace pronk::command {

std::filesystem::path robot_dir_for(const std::string& robot_option, const preset::Preset& preset,
                                    const std::filesystem::path& preset_file) {
  try {
    if (!robot_option.empty()) return model::resolve_robot_dir(robot_option);
  } catch (const model::ModelError& e) {
    throw CommandError(std::string("--robot: ") + e.what());
  }
  if (preset.robot.empty()) return {};
  // A folder next to the preset first (a user's own robot beside their presets), then a
  // shipped robot's name.
  std::error_code ec;
  const std::filesystem::path beside = preset_file.parent_path() / preset.robot;
  if (std::filesystem::is_regular_file(beside / model::kRobotDescriptionFile, ec)) return beside;
  const std::filesystem::path shipped = model::shipped_robots_dir() / preset.robot;
  if (preset.robot.find('/') == std::string::npos &&
      std::filesystem::is_regular_file(shipped / model::kRobotDescriptionFile, ec))
    return shipped;
  throw CommandError(io::one_line(preset_file.string() + ": robot: '" + preset.robot + "' is neither a folder with a " +
                                  model::kRobotDescriptionFile + " beside the preset nor a shipped robot (" +
                                  model::shipped_robots_dir().string() + "/<name>)"));
}

std::string robot_field_for(const std::filesystem::path& robot_dir, const std::filesystem::path& preset_file) {
  if (robot_dir.empty()) return {};
  std::error_code ec;
  const auto dir = std::filesystem::weakly_canonical(robot_dir, ec);
  const auto shipped = std::filesystem::weakly_canonical(model::shipped_robots_dir(), ec);
  if (dir.parent_path() == shipped) {
    const std::string name = dir.filename().string();
    return name == "starleth" ? std::string() : name;
  }
  const auto folder = std::filesystem::weakly_canonical(std::filesystem::absolute(preset_file, ec).parent_path(), ec);
  return std::filesystem::relative(dir, folder, ec).string();
}

model::RobotModel load_robot(const std::filesystem::path& robot_dir) {
  try {
    return robot_dir.empty() ? model::RobotModel::load_default() : model::RobotModel::load_robot(robot_dir);
  } catch (const model::ModelError& e) {
    throw CommandError(e.what());
  }
}

model::RobotModel load_robot_for(const std::string& robot_option, const preset::Preset& preset,
                                 const std::filesystem::path& preset_file) {
  return load_robot(robot_dir_for(robot_option, preset, preset_file));
}

}  // namespace pronk::command
