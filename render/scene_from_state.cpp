#include "render/scene_from_state.h"

namespace pronk::render {

const std::array<Eigen::Vector4f, model::kNumLegs>& leg_colors() {
  static const std::array<Eigen::Vector4f, model::kNumLegs> colors = {
      Eigen::Vector4f(0.20f, 0.45f, 0.90f, 1.0f),   // LF blue
      Eigen::Vector4f(0.90f, 0.25f, 0.30f, 1.0f),   // RF red
      Eigen::Vector4f(0.20f, 0.70f, 0.35f, 1.0f),   // LH green
      Eigen::Vector4f(0.85f, 0.65f, 0.10f, 1.0f)};  // RH amber
  return colors;
}

void FootTrails::add(const sim::RobotState& state) {
  // A state from earlier than the last one means a reset: start the trails afresh.
  if (!samples_.empty() && state.time_s < samples_.back().time_s) samples_.clear();
  Sample s{state.time_s, {}};
  for (int leg = 0; leg < model::kNumLegs; ++leg) s.feet[leg] = state.feet[leg].position;
  samples_.push_back(s);
  while (!samples_.empty() && samples_.front().time_s < state.time_s - seconds_) samples_.pop_front();
}

void FootTrails::clear() { samples_.clear(); }

std::vector<Trail> FootTrails::trails() const {
  std::vector<Trail> out(model::kNumLegs);
  for (int leg = 0; leg < model::kNumLegs; ++leg) {
    out[leg].rgba = leg_colors()[leg];
    out[leg].points.reserve(samples_.size());
    for (const Sample& s : samples_) out[leg].points.push_back(s.feet[leg]);
  }
  return out;
}

Scene scene_from_state(const model::RobotModel& robot, const sim::RobotState& state,
                       const std::vector<sim::TerrainBox>& terrain, const SceneOptions& options,
                       const FootTrails* trails) {
  Scene scene;
  scene.robot = &robot;
  scene.base_pose = state.base_pose;
  scene.q = state.q;
  scene.terrain = terrain;
  if (options.force_arrows) {
    for (int leg = 0; leg < model::kNumLegs; ++leg) {
      const sim::FootState& foot = state.feet[leg];
      if (!foot.contact) continue;
      Arrow a;
      // From the contact point under the foot centre, along the force on the foot.
      a.origin = foot.position - Eigen::Vector3d(0, 0, robot.leg(leg).foot_radius_m);
      a.vector = foot.force * options.arrow_m_per_n;
      a.rgba = Eigen::Vector4f(0.15f, 0.78f, 0.35f, 1.0f);
      scene.arrows.push_back(a);
    }
  }
  if (options.foot_trails && trails) scene.trails = trails->trails();
  return scene;
}

}  // namespace pronk::render
