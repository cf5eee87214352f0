// `pronk info [--json]`: what the loaded robot model is (mass, CoM, joints, legs).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.h"
#include "model/robot_model.h"

namespace pronk::app {
namespace {

struct InfoOptions {
  bool json = false;
  std::string urdf;
};

nlohmann::json vec_json(const model::Vec3& v) { return {v.x(), v.y(), v.z()}; }

int run_info(const InfoOptions& opt) {
  model::RobotModel m;
  try {
    m = opt.urdf.empty() ? model::RobotModel::load_default() : model::RobotModel::load(opt.urdf);
  } catch (const model::ModelError& e) {
    std::fprintf(stderr, "pronk info: %s\n", e.what());
    return 1;
  }
  const model::JointVector q0 = model::JointVector::Zero();
  if (opt.json) {
    nlohmann::json j;
    j["name"] = m.name();
    j["mass_kg"] = m.total_mass();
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
                           {"foot_radius_m", leg.foot_radius_m}});
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const auto com = m.com(q0);
  std::printf("robot      %s (%s)\n", m.name().c_str(), model::RobotModel::default_urdf_path().c_str());
  std::printf("mass       %.3f kg\n", m.total_mass());
  std::printf("CoM        (%.4f, %.4f, %.4f) m in the base frame, legs straight\n", com.x(), com.y(), com.z());
  std::printf("\n%-8s %10s %10s %10s %12s\n", "joint", "lower rad", "upper rad", "effort Nm", "speed rad/s");
  for (int i = 0; i < model::kNumJoints; ++i) {
    const auto& ji = m.joint(i);
    std::printf("%-8s %10.3f %10.3f %10.1f %12.1f\n", ji.name.c_str(), ji.lower_rad, ji.upper_rad,
                ji.effort_nm, ji.velocity_radps);
  }
  std::printf("\n%-4s %26s %28s\n", "leg", "hip in base (m)", "hip / thigh / shank (m)");
  for (const auto& leg : m.legs()) {
    std::printf("%-4s   (%7.4f, %7.4f, %7.4f)      %6.4f / %6.4f / %6.4f\n", leg.name.c_str(), leg.hip.x(),
                leg.hip.y(), leg.hip.z(), leg.segment_lengths_m[0], leg.segment_lengths_m[1],
                leg.segment_lengths_m[2]);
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
  cmd->callback([opt] { set_exit_status(run_info(*opt)); });
}

}  // namespace pronk::app
