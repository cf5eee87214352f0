// `pronk new --robot DIR --gait G --out F`: a start preset for another robot, StarlETH's
// preset of that gait scaled by dynamic similarity (preset/scale.h). The optimizer then
// tunes it on the robot itself: the generic start of a gait search for a new robot.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "command/robot.h"
#include "commands.h"
#include "io/atomic_file.h"
#include "model/robot_description.h"
#include "preset/preset.h"
#include "preset/scale.h"

namespace pronk::app {
namespace {

struct NewOptions {
  std::string robot;
  std::string gait = "walking_trot";
  std::string from;   // a StarlETH preset file instead of presets/<gait>.json
  std::string out;
};

int run_new(const NewOptions& o) {
  const std::filesystem::path from =
      !o.from.empty() ? std::filesystem::path(o.from)
                      : model::shipped_robots_dir().parent_path() / "presets" / (o.gait + ".json");
  preset::Preset start;
  model::RobotModel starleth, robot;
  std::filesystem::path dir;
  try {
    start = preset::load(from);
    if (!start.robot.empty())
      throw command::CommandError(from.string() + ": is a preset for " + start.robot +
                                  "; pronk new scales StarlETH's presets");
    starleth = model::RobotModel::load_default();
    dir = command::robot_dir_for(o.robot, {}, {});
    robot = command::load_robot(dir);
    io::check_writable(o.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk new: %s\n", e.what());
    return 1;
  }
  const preset::RobotScales s = preset::robot_scales(starleth, robot);
  preset::Preset p = preset::scale_to_robot(start, starleth, robot);
  p.robot = command::robot_field_for(dir, o.out);
  p.provenance.reset();
  p.name = (start.name.empty() ? from.stem().string() : start.name) + "_start";
  char why[256];
  std::snprintf(why, sizeof why,
                "StarlETH's %s scaled to %s by dynamic similarity (lengths x%.3f, mass x%.3f, times x%.3f): a start "
                "for pronk optimize",
                from.stem().string().c_str(), robot.name().c_str(), s.length, s.mass, s.time());
  p.description = why;
  try {
    preset::save(p, o.out);
  } catch (const preset::PresetError& e) {
    std::fprintf(stderr, "pronk new: %s\n", e.what());
    return 1;
  }
  std::printf("wrote %s: %s\n", o.out.c_str(), why);
  std::printf("hips %.3f / %.3f m, cycle %.3f s, swing apex %.3f m, command %.3f m/s\n", p.motion.hip_height_fore_m,
              p.motion.hip_height_hind_m, p.gait.cycle_fore_s, p.motion.swing_apex_m, p.command.forward_end_mps);
  return 0;
}

}  // namespace

void add_new_command(CLI::App& app) {
  auto opt = std::make_shared<NewOptions>();
  auto* cmd = app.add_subcommand("new", "Write a start preset for another robot: a StarlETH gait scaled to its size");
  cmd->add_option("--robot", opt->robot, "Robot folder with a robot.json (assets/a1) or a shipped robot's name")
      ->required();
  cmd->add_option("--gait", opt->gait, "StarlETH preset to scale, by name in presets/ (default walking_trot)");
  cmd->add_option("--from", opt->from, "StarlETH preset file to scale instead of --gait");
  cmd->add_option("--out", opt->out, "Preset file to write")->required();
  cmd->callback([opt] { set_exit_status(run_new(*opt)); });
}

}  // namespace pronk::app
