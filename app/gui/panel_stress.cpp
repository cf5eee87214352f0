// The Stress tab: the robustness suite of `pronk stress` (rollout/stress.h) on the edited
// parameters, run in the background by StressRunner so the robot keeps walking meanwhile:
// Stress and Cancel, the roll-out length, noise seeds and threads, progress while it
// runs, then the scenarios' table (as the CLI prints it) and the score.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <thread>

#include "gui/gui_app.h"

namespace pronk::gui {

namespace {

const ImVec4 kSurvivedColour(0.45f, 0.85f, 0.45f, 1.0f);
const ImVec4 kFellColour(1.0f, 0.45f, 0.4f, 1.0f);

constexpr std::array<const char*, 7> kColumns = {"scenario", "result", "fell at", "speed", "command", "min z", "reason"};

std::array<std::string, 7> row_cells(const rollout::StressEntry& e) {
  char fell[32] = "-", speed[32], command[32], min_z[32];
  if (e.fall_time_s >= 0) std::snprintf(fell, sizeof fell, "%.2f s", e.fall_time_s);
  std::snprintf(speed, sizeof speed, "%.3f m/s", e.mean_speed_mps);
  std::snprintf(command, sizeof command, "%.3f m/s", e.command_speed_mps);
  std::snprintf(min_z, sizeof min_z, "%.3f m", e.min_body_height_m);
  return {e.name, e.verdict(), fell, speed, command, min_z, e.reason()};
}

}  // namespace

void GuiApp::draw_stress_panel() {
  const float fs = ImGui::GetFontSize();
  const StressSnapshot& s = stress_snapshot_;
  const bool active = s.state == RunState::Running;

  ImGui::BeginDisabled(active);
  if (ImGui::Button("Stress")) start_stress();
  note("stress.start");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("the robustness suite (pronk stress) on the edited parameters, in the background");
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!active || s.cancelling);
  if (ImGui::Button("Cancel")) stress_runner_->cancel();
  note("stress.cancel");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("no further roll-out starts; those under way finish");
  ImGui::EndDisabled();

  // For the next run.
  ImGui::BeginDisabled(active);
  ImGui::PushItemWidth(6.0f * fs);
  const double sec_lo = 0.5, sec_hi = 60.0;
  ImGui::DragScalar("s of gait per roll-out", ImGuiDataType_Double, &stress_options_.seconds, 0.05f, &sec_lo, &sec_hi,
                    "%.1f", ImGuiSliderFlags_AlwaysClamp);
  const double sev_lo = rollout::kSeverityMin, sev_hi = rollout::kSeverityMax;
  ImGui::DragScalar("severity", ImGuiDataType_Double, &stress_options_.severity, 0.01f, &sev_lo, &sev_hi, "%.2f",
                    ImGuiSliderFlags_AlwaysClamp);
  note("stress.severity");
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("how hard the suite is: pushes, steps, payload, sensor noise and extra delay times this, the "
                      "low and plank frictions divided by it (1: the suite the gaits are held to)");
  ImGui::InputInt("noise seeds", &stress_options_.noise_seeds);
  stress_options_.noise_seeds = std::clamp(stress_options_.noise_seeds, 0, 20);
  const int max_threads = int(std::max(1u, std::thread::hardware_concurrency()));
  ImGui::SliderInt("threads", &stress_options_.threads, 1, max_threads);
  ImGui::PopItemWidth();
  ImGui::EndDisabled();

  if (!stress_error_.empty()) ImGui::TextColored(kFellColour, "%s", stress_error_.c_str());
  if (s.state == RunState::Failed) ImGui::TextColored(kFellColour, "failed: %s", s.error.c_str());
  if (s.state != RunState::Idle) {
    char overlay[96];
    const char* what = s.cancelling ? "cancelling" : s.state == RunState::Stopped ? "cancelled" : run_state_name(s.state);
    std::snprintf(overlay, sizeof overlay, "%s: %zu / %zu roll-outs", what, s.done, s.total);
    ImGui::ProgressBar(s.total ? float(s.done) / float(s.total) : 0.0f, ImVec2(-FLT_MIN, 0), overlay);
    note("stress.progress");
    note_text("stress.progress", overlay);
  }
  if (!s.report) {
    ImGui::TextDisabled("pushes, steps, a slippery plank, low friction, a payload, sensor noise, extra delay");
    return;
  }

  const rollout::StressReport& r = *s.report;
  const int survived = r.survived();
  char score[64];
  std::snprintf(score, sizeof score, "%d / %zu = %.3f", survived, r.entries.size(), r.score);
  ImGui::TextUnformatted("score");
  ImGui::SameLine();
  ImGui::TextColored(std::size_t(survived) == r.entries.size() ? kSurvivedColour : kFellColour, "%s", score);
  note("stress.score");
  note_text("stress.score", score);
  ImGui::SameLine();
  if (r.severity == 1.0)
    ImGui::TextDisabled("(%.1f s of gait each)", s.options.seconds);
  else
    ImGui::TextDisabled("(%.1f s of gait each, severity %.2f)", s.options.seconds, r.severity);
  // The run is of a copy: edits since then are not in it.
  if (!(s.setup == setup_)) ImGui::TextDisabled("the parameters changed since this run");

  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollX |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  // The rest of the tab's height; the name column stays put when scrolling sideways.
  if (!ImGui::BeginTable("##stress", int(kColumns.size()), flags)) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  for (const char* c : kColumns) ImGui::TableSetupColumn(c);
  ImGui::TableHeadersRow();
  for (const auto& e : r.entries) {
    const auto cells = row_cells(e);
    const std::string id = "stress.row." + e.name;
    ImGui::TableNextRow();
    std::string shown;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      ImGui::TableSetColumnIndex(int(c));
      if (c == 1)
        ImGui::TextColored(e.survived ? kSurvivedColour : kFellColour, "%s", cells[c].c_str());
      else
        ImGui::TextUnformatted(cells[c].c_str());
      if (c == 0) note(id.c_str());
      shown += (c ? " | " : "") + cells[c];
    }
    note_text(id, shown);
  }
  ImGui::EndTable();
}

}  // namespace pronk::gui
