// `pronk info [--json]`: what the loaded robot model is (mass, CoM, joints, legs).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "command/robot.h"
#include "model/robot_model.h"

namespace pronk::app {
namespace {

struct InfoOptions {
  bool json = false;
  std::string urdf;
  std::string robot;
};

nlohmann::json vec_json(const model::Vec3& v) { return {v.x(), v.y(), v.z()}; }

int run_info(const InfoOptions& opt) {
  model::RobotModel m;
  try {
    if (!opt.urdf.empty())
      m = model::RobotModel::load(opt.urdf);
    else
      m = command::load_robot_for(opt.robot, {}, {});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk info: %s\n", e.what());
    return 1;
  }
  const std::string from = !opt.urdf.empty() ? opt.urdf
                           : m.source_dir().empty() ? model::RobotModel::default_urdf_path().string()
                                                    : m.source_dir().string();
  const model::JointVector q0 = model::JointVector::Zero();
  if (opt.json) {
    nlohmann::json j;
    j["name"] = m.name();
    j["mass_kg"] = m.total_mass();
    const auto& f = m.figures();
    j["figures"] = {{"controller_clamp_nm", f.controller_clamp_nm}, {"power_limit_w", f.power_limit_w},
                    {"fall_height_m", f.fall_height_m}, {"push_force_n", f.push_force_n},
                    {"step_height_m", f.step_height_m}, {"payload_kg", f.payload_kg}};
    j["com_m"] = vec_json(m.com(q0));
    j["joints"] = nlohmann::json::array();
    for (int i = 0; i < model::kNumJoints; ++i) {
      const auto& ji = m.joint(i);
      j["joints"].push_back({{"name", ji.name}, {"lower_rad", ji.lower_rad}, {"upper_rad", ji.upper_rad},
                             {"effort_nm", ji.effort_nm}, {"velocity_radps", ji.velocity_radps}});
    }
    j["legs"] = nlohmann::json::array();
    for (const auto& leg : m.legs()) {
      j["legs"].push_back({{"name", leg.name}, {"hip_m", vec_json(leg.hip)},
                           {"segment_lengths_m", leg.segment_lengths_m},
                           {"lateral_offset_m", leg.lateral_offset_m},
                           {"foot_radius_m", leg.foot_radius_m}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const auto com = m.com(q0);
  std::printf("robot      %s (%s)\n", m.name().c_str(), from.c_str());
  std::printf("mass       %.3f kg\n", m.total_mass());
  const auto& f = m.figures();
  std::printf("limits     controller clamp %g Nm, power %g W; falls below %g m\n", f.controller_clamp_nm,
              f.power_limit_w, f.fall_height_m);
  std::printf("stress     pushes %g N, steps %g m, payload %g kg\n", f.push_force_n, f.step_height_m, f.payload_kg);
  std::printf("CoM        (%.4f, %.4f, %.4f) m in the base frame, legs straight\n", com.x(), com.y(), com.z());
  std::printf("\n%-8s %10s %10s %10s %12s\n", "joint", "lower rad", "upper rad", "effort Nm", "speed rad/s");
  for (int i = 0; i < model::kNumJoints; ++i) {
    const auto& ji = m.joint(i);
    std::printf("%-8s %10.3f %10.3f %10.1f %12.1f\n", ji.name.c_str(), ji.lower_rad, ji.upper_rad,
                ji.effort_nm, ji.velocity_radps);
  }
  std::printf("\n%-4s %26s %28s %10s\n", "leg", "hip in base (m)", "hip / thigh / shank (m)", "beside (m)");
  for (const auto& leg : m.legs()) {
    std::printf("%-4s   (%7.4f, %7.4f, %7.4f)      %6.4f / %6.4f / %6.4f %10.4f\n", leg.name.c_str(), leg.hip.x(),
                leg.hip.y(), leg.hip.z(), leg.segment_lengths_m[0], leg.segment_lengths_m[1],
                leg.segment_lengths_m[2], leg.lateral_offset_m);
  }
  return 0;
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto opt = std::make_shared<InfoOptions>();
  auto* cmd = app.add_subcommand("info", "Show the robot model: mass, CoM, joints and limits, leg lengths");
  cmd->add_flag("--json", opt->json, "Machine-readable output (keys in design.md)");
  cmd->add_option("--urdf", opt->urdf, "Robot model to load instead of the shipped StarlETH")
      ->check(CLI::ExistingFile);
  add_robot_option(cmd, opt->robot);
  cmd->callback([opt] { set_exit_status(run_info(*opt)); });
}

}  // namespace pronk::app
