// The live simulation's controls: play/pause, single step, reset, speed, the command
// sliders, perturbations (pushes, an obstacle, the slippery plank, sensor noise) and the
// fall state.
#include <imgui.h>

#include <cmath>

#include "gui/gui_app.h"
#include "gui/window_frame.h"

namespace pronk::gui {

namespace {
constexpr double kPushForce_n = 250.0;
constexpr double kPushSeconds = 0.15;
}  // namespace

void GuiApp::draw_sim_window() {
  if (!begin_fixed_window("Simulation", layout_.sim)) {
    ImGui::End();
    return;
  }
  const float fs = ImGui::GetFontSize();
  if (ImGui::Button(live_->playing() ? "Pause" : "Play", ImVec2(4.2f * fs, 0))) live_->set_playing(!live_->playing());
  note("sim.play");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
  ImGui::SameLine();
  if (ImGui::Button("Step")) live_->single_step();
  note("sim.step");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("one control period (2.5 ms)");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) live_->reset();
  note("sim.reset");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("R: back to the standing start (terrain stays)");
  ImGui::SameLine();
  float speed = float(live_->speed());
  ImGui::SetNextItemWidth(-FLT_MIN);
  if (ImGui::SliderFloat("##speed", &speed, float(LiveSim::kMinSpeed), float(LiveSim::kMaxSpeed), "speed x%.2f",
                         ImGuiSliderFlags_Logarithmic))
    live_->set_speed(speed);

  if (live_->fell())
    ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.35f, 1.0f), "fallen at %.2f s (%s): R resets", live_->sim().fall_time_s(),
                       live_->sim().fall().reason.c_str());
  else
    ImGui::Text("t %.2f s   real time x%.2f   %s", live_->time_s(), live_->real_time_factor(),
                live_->sim().walking() ? "walking" : "settling");

  // Command: the preset's profile, or the sliders.
  ImGui::Separator();
  ImGui::TextDisabled("Command");
  if (const auto& family = live_->sim().setup().family; !family.empty()) {
    // The automatic gait: the forward speed (the profile's or the slider's) picks the gait.
    const std::string text = "automatic gait: " + live_->sim().family_member() + " (of " +
                             std::to_string(family.members.size()) + " presets, by speed)";
    ImGui::TextUnformatted(text.c_str());
    note_text("sim.auto_gait", text);
  }
  bool manual = command_override_.has_value();
  if (ImGui::Checkbox("sliders instead of the preset's profile", &manual)) {
    if (manual) command_sliders_ = live_->sim().command();
    command_override_ = manual ? std::optional<motion::Command>(command_sliders_) : std::nullopt;
    live_->set_command_override(command_override_);
  }
  ImGui::BeginDisabled(!manual);
  motion::Command c = manual ? command_sliders_ : live_->sim().command();
  bool changed = false;
  ImGui::PushItemWidth(-6.0f * fs);
  const double f_lo = -1.0, f_hi = 2.0, l_lo = -0.6, l_hi = 0.6, y_lo = -2.0, y_hi = 2.0;
  changed |= ImGui::SliderScalar("forward m/s", ImGuiDataType_Double, &c.forward_mps, &f_lo, &f_hi, "%.2f");
  changed |= ImGui::SliderScalar("lateral m/s", ImGuiDataType_Double, &c.lateral_mps, &l_lo, &l_hi, "%.2f");
  changed |= ImGui::SliderScalar("yaw rad/s", ImGuiDataType_Double, &c.yaw_rate_radps, &y_lo, &y_hi, "%.2f");
  ImGui::PopItemWidth();
  ImGui::EndDisabled();
  if (manual && changed) {
    command_sliders_ = c;
    command_override_ = c;
    live_->set_command_override(c);
  }

  ImGui::Separator();
  ImGui::TextDisabled("Perturb");
  // Pushes in the robot's heading frame; dragging the robot in the viewport pushes too.
  const Eigen::Vector3d x = live_->sim().state().base_pose.linear().col(0);
  Eigen::Vector2d h(x.x(), x.y());
  if (h.norm() < 1e-6) h = Eigen::Vector2d(1, 0);
  h.normalize();
  const Eigen::Vector3d fwd(h.x(), h.y(), 0), left(-h.y(), h.x(), 0);
  ImGui::TextUnformatted("push");
  ImGui::SameLine();
  if (ImGui::SmallButton("fore")) live_->push_for(kPushForce_n * fwd, kPushSeconds);
  ImGui::SameLine();
  if (ImGui::SmallButton("back")) live_->push_for(-kPushForce_n * fwd, kPushSeconds);
  ImGui::SameLine();
  if (ImGui::SmallButton("left")) live_->push_for(kPushForce_n * left, kPushSeconds);
  ImGui::SameLine();
  if (ImGui::SmallButton("right")) live_->push_for(-kPushForce_n * left, kPushSeconds);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%.0f N for %.2f s; or drag the robot in the viewport", kPushForce_n, kPushSeconds);
  if (ImGui::SmallButton("drop obstacle")) live_->drop_obstacle();
  note("sim.obstacle");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("a 6 cm step across the path, 0.7 m ahead");
  ImGui::SameLine();
  if (ImGui::SmallButton("slippery plank")) live_->lay_plank();
  note("sim.plank");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("friction 0.1, 1.2 m long, 1 m ahead");
  ImGui::SameLine();
  ImGui::BeginDisabled(live_->sim().world().terrain().empty());
  if (ImGui::SmallButton("clear")) live_->clear_terrain();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("removes the terrain (and resets)");
  bool noisy = !(setup_.simulation.sensor.joint_angle_rad == 0.0 && setup_.simulation.sensor.base_position_m == 0.0 &&
                 setup_.simulation.sensor.joint_speed_radps == 0.0);
  if (ImGui::Checkbox("robot-like sensor noise", &noisy)) {
    const double contact = setup_.simulation.sensor.contact_force_n;
    setup_.simulation.sensor = noisy ? rollout::SensorNoise::robot_like() : rollout::SensorNoise{};
    setup_.simulation.sensor.contact_force_n = contact;
    edit(noisy ? "sensor noise on" : "sensor noise off");
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0.01 rad, 0.05 rad/s, 1 cm (issue 4's level); simulation.sensor.* in Parameters");
  // The physics engine: switching restarts the robot in the other one (terrain stays).
  ImGui::TextUnformatted("engine");
  ImGui::SameLine();
  for (const sim::EngineKind e : {sim::EngineKind::Bullet, sim::EngineKind::MuJoCo}) {
    const bool built = e == sim::EngineKind::Bullet || sim::mujoco_available();
    ImGui::BeginDisabled(!built);
    if (ImGui::RadioButton(sim::engine_name(e), setup_.simulation.engine == e) && setup_.simulation.engine != e) {
      setup_.simulation.engine = e;
      edit(std::string("engine ") + sim::engine_name(e));   // the robot restarts in it (sync_live_setup)
    }
    ImGui::EndDisabled();
    note(e == sim::EngineKind::Bullet ? "sim.engine.bullet" : "sim.engine.mujoco");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip(built ? "simulation.engine: restarts the robot in this engine"
                              : "this build has no MuJoCo (install libmujoco-dev and rebuild)");
    ImGui::SameLine();
  }
  ImGui::NewLine();
  ImGui::End();
}

}  // namespace pronk::gui
