// The plots tab: for a chosen joint, torque (desired and applied), speed and mechanical
// power over the last seconds with the limits the paper's Fig. 5 shows (8 rad/s, 150 W for StarlETH; the robot's figures);
// the body's height and pitch; the friction each loaded foot uses against the ground's;
// the feet's measured contacts.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gait/legs.h"
#include "gui/gui_app.h"
#include "gui/plot_widget.h"
#include "io/atomic_file.h"
#include "render/scene_from_state.h"

namespace pronk::gui {

namespace {
}  // namespace

bool GuiApp::export_plots(const std::filesystem::path& path) {
  try {
    io::write_file_atomically(path, live_->signals().csv());
    plots_export_message_ = "wrote " + std::to_string(live_->signals().samples().size()) + " samples to " + path.string();
    return true;
  } catch (const io::IoError& e) {
    plots_export_message_ = std::string("export failed: ") + e.what();
    return false;
  }
}

void GuiApp::draw_plots_panel() {
  const float fs = ImGui::GetFontSize();
  const auto& samples = live_->signals().samples();
  ImGui::SetNextItemWidth(8.0f * fs);
  if (ImGui::BeginCombo("joint", model_.joint(plot_joint_).name.c_str())) {
    for (int j = 0; j < model::kNumJoints; ++j)
      if (ImGui::Selectable(model_.joint(j).name.c_str(), j == plot_joint_)) plot_joint_ = j;
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("last %.0f s", live_->signals().window_s());
  ImGui::SameLine();
  if (ImGui::Button("Export CSV")) export_plots(plots_export_path_);
  note("plots.export");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Write the window's signals, every joint, to %s", plots_export_path_.string().c_str());
  if (!plots_export_message_.empty()) {
    ImGui::TextWrapped("%s", plots_export_message_.c_str());
    note_text("plots.export_message", plots_export_message_);
  }

  const std::size_t n = samples.size();
  std::vector<float> t(n), td(n), ta(n), sp(n), pw(n), hz(n), pitch(n);
  std::array<std::vector<float>, gait::kNumLegs> friction;
  for (auto& f : friction) f.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SignalSample& s = samples[i];
    t[i] = s.time_s;
    td[i] = s.tau_desired[plot_joint_];
    ta[i] = s.tau_applied[plot_joint_];
    sp[i] = s.speed[plot_joint_];
    pw[i] = s.power[plot_joint_];
    hz[i] = s.body_height_m;
    pitch[i] = s.pitch_rad;
    for (int leg = 0; leg < gait::kNumLegs; ++leg) friction[leg][i] = s.friction_use[leg];
  }
  PlotOptions o;
  o.x_max = n ? t.back() : 0.0f;
  o.x_min = o.x_max - float(live_->signals().window_s());
  // Six plots and the contact strip share the panel's height.
  const float avail = ImGui::GetContentRegionAvail().y;
  const float contact_h = 4 * 0.9f * fs + 1.6f * fs;
  const float gap = ImGui::GetStyle().ItemSpacing.y;
  const float h = std::max(4.5f * fs, (avail - contact_h - 7 * gap) / 6.0f);

  const float effort = float(model_.joint(plot_joint_).effort_nm);
  const PlotSeries torque[] = {{t, td, IM_COL32(150, 190, 255, 255), "desired"},
                               {t, ta, IM_COL32(255, 200, 90, 255), "applied"}};
  const PlotLine torque_lines[] = {{effort, IM_COL32(220, 80, 60, 170), ""}, {-effort, IM_COL32(220, 80, 60, 170), ""}};
  line_plot("torque [Nm]", ImVec2(0, h), torque, torque_lines, o);
  const PlotSeries speed[] = {{t, sp, IM_COL32(140, 220, 160, 255), "speed"}};
  // Where the cost's penalties start: the robot's figures (StarlETH: 8 rad/s, 150 W).
  const auto& figures = model_.figures();
  const float speed_limit = float(figures.speed_penalty_from_radps), power_limit = float(figures.power_penalty_from_w);
  char speed_label[32], power_label[32];
  std::snprintf(speed_label, sizeof speed_label, "%g rad/s", figures.speed_penalty_from_radps);
  std::snprintf(power_label, sizeof power_label, "%g W", figures.power_penalty_from_w);
  const PlotLine speed_lines[] = {{speed_limit, IM_COL32(220, 80, 60, 200), speed_label},
                                  {-speed_limit, IM_COL32(220, 80, 60, 200), ""}};
  line_plot("joint speed [rad/s]", ImVec2(0, h), speed, speed_lines, o);
  const PlotSeries power[] = {{t, pw, IM_COL32(230, 150, 230, 255), "tau * dq"}};
  const PlotLine power_lines[] = {{power_limit, IM_COL32(220, 80, 60, 200), power_label},
                                  {-power_limit, IM_COL32(220, 80, 60, 200), ""}};
  line_plot("mechanical power [W]", ImVec2(0, h), power, power_lines, o);
  const PlotSeries height[] = {{t, hz, IM_COL32(200, 200, 200, 255), ""}};
  line_plot("body height [m]", ImVec2(0, h), height, {}, o);
  const PlotSeries pitch_s[] = {{t, pitch, IM_COL32(200, 200, 120, 255), ""}};
  line_plot("pitch [rad] (nose down +)", ImVec2(0, h), pitch_s, {}, o);
  // What a foot asks of the ground: above the ground's friction it slides (a wet plank
  // is 0.2; `pronk eval` reports the 95th percentile as the required friction).
  std::array<PlotSeries, gait::kNumLegs> friction_s;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const Eigen::Vector4f& c = render::leg_colors()[leg];
    friction_s[leg] = {t, friction[leg], IM_COL32(int(c.x() * 255), int(c.y() * 255), int(c.z() * 255), 230),
                       gait::kLegNames[leg]};
  }
  const double ground_mu = live_->setup().simulation.ground_friction;
  char mu_label[32];
  std::snprintf(mu_label, sizeof mu_label, "ground %.2g", ground_mu);
  const PlotLine mu_line[] = {{float(ground_mu), IM_COL32(220, 80, 60, 200), mu_label}};
  PlotOptions friction_o = o;   // 0 .. just above the ground's friction: its line stays in view
  friction_o.auto_y = false;
  friction_o.y_min = 0.0f;
  friction_o.y_max = std::max(1.0f, 1.15f * float(ground_mu));
  line_plot("friction used", ImVec2(0, h), friction_s, mu_line, friction_o);

  // Contacts: one strip per foot, filled where the foot touched.
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x;
  ImGui::Dummy(ImVec2(w, contact_h));
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, ImVec2(p0.x + w, p0.y + contact_h), IM_COL32(24, 27, 33, 255));
  draw->AddText(ImVec2(p0.x + 0.4f * fs, p0.y + 0.1f * fs), IM_COL32(225, 228, 235, 255), "measured contacts");
  const float left = p0.x + 3.6f * fs, right = p0.x + w - 0.4f * fs, top = p0.y + 1.3f * fs, row = 0.9f * fs;
  auto X = [&](float x) { return left + (x - o.x_min) / std::max(o.x_max - o.x_min, 1e-6f) * (right - left); };
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const float y0 = top + leg * row, y1 = y0 + 0.7f * row;
    const Eigen::Vector4f& c = render::leg_colors()[leg];
    const ImU32 col = IM_COL32(int(c.x() * 255), int(c.y() * 255), int(c.z() * 255), 220);
    draw->AddText(ImVec2(p0.x + 0.6f * fs, y0 - 0.15f * fs), col, gait::kLegNames[leg]);
    // One rectangle per stretch of contact.
    for (std::size_t i = 0; i + 1 < n;) {
      if (!samples[i].contact[leg]) {
        ++i;
        continue;
      }
      std::size_t j = i + 1;
      while (j + 1 < n && samples[j].contact[leg]) ++j;
      draw->AddRectFilled(ImVec2(X(std::max(t[i], o.x_min)), y0), ImVec2(X(t[j]) + 0.5f, y1), col);
      i = j;
    }
  }
}

}  // namespace pronk::gui
