// The left column: every tunable scalar of the Setup (Setup::visit, the names ParamSpace
// and the preset files use) as a slider over its typical interval, grouped as the
// controller is; and the presets list.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gui/gui_app.h"
#include "gui/window_frame.h"

namespace pronk::gui {

namespace {

struct Group {
  const char* title;
  std::vector<std::string_view> prefixes;
  bool open;
};

const std::vector<Group>& groups() {
  static const std::vector<Group> g = {
      {"Gait (APS)", {"gait."}, true},
      {"Motion: body heights", {"motion.hip_height"}, false},
      {"Motion: swing", {"motion.swing_", "motion.stumble_"}, false},
      {"Motion: foot placement", {"motion.placement_", "motion.foot_offset"}, false},
      {"Motion: CoM", {"motion.com_"}, false},
      {"VMC gains", {"control.vmc."}, true},
      {"Force distribution (S, W)", {"control.force."}, false},
      {"Leg control", {"control.legs."}, false},
      {"Contact, control rate", {"control.contact.", "control.control_rate", "control.base_position_filter"}, false},
      {"Command profile", {"command."}, false},
      {"Simulation, sensors", {"simulation."}, false},
  };
  return g;
}

int group_of(std::string_view name) {
  const auto& g = groups();
  for (std::size_t i = 0; i < g.size(); ++i)
    for (auto p : g[i].prefixes)
      if (name.substr(0, p.size()) == p) return int(i);
  return int(g.size()) - 1;
}

// "control.vmc.kp_pitch" -> "kp_pitch", "motion.hip_height_fore_knots[2]" -> "hip_height_fore_knots[2]".
std::string short_name(std::string_view name) {
  const auto dot = name.rfind('.', name.find('['));
  return std::string(dot == std::string_view::npos ? name : name.substr(dot + 1));
}

bool contains_text(std::string_view name, const char* filter) {
  if (!*filter) return true;
  std::string a(name), b(filter);
  std::transform(a.begin(), a.end(), a.begin(), ::tolower);
  std::transform(b.begin(), b.end(), b.begin(), ::tolower);
  return a.find(b) != std::string::npos;
}

}  // namespace

void GuiApp::draw_params_window() {
  if (begin_fixed_window("Parameters", layout_.params)) {
    if (ImGui::BeginTabBar("##left_tabs")) {
      const bool params = ImGui::BeginTabItem("Parameters");
      note("tab.parameters");
      if (params) {
        draw_params_panel();
        ImGui::EndTabItem();
      }
      const bool presets = ImGui::BeginTabItem("Presets");
      note("tab.presets");
      if (presets) {
        draw_presets_panel();
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
    }
  }
  ImGui::End();
}

void GuiApp::draw_params_panel() {
  const float fs = ImGui::GetFontSize();
  ImGui::BeginDisabled(!history_.can_undo() && setup_ == committed_);
  if (ImGui::SmallButton("Undo")) undo();
  note("params.undo");
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Z  %s", history_.undo_label().c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(!history_.can_redo());
  if (ImGui::SmallButton("Redo")) redo();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("Ctrl+Shift+Z  %s", history_.redo_label().c_str());
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::InputTextWithHint("##param_filter", "filter (e.g. kp_, duty)", param_filter_, sizeof param_filter_);
  if (previewing_) ImGui::TextColored(ImVec4(0.5f, 0.85f, 1.0f, 1.0f), "previewing the optimizer's best: edits wait");
  if (!setup_error_.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "not applied: %s", setup_error_.c_str());

  // One visit per frame: every scalar with its group (the visitor builds the names).
  struct Row {
    std::string name;
    double* value;
    param::Range range;
    int group;
  };
  std::vector<Row> rows;
  rows.reserve(160);
  setup_.visit([&](std::string_view name, double& v, const param::Range& r) {
    if (contains_text(name, param_filter_)) rows.push_back({std::string(name), &v, r, group_of(name)});
  });

  ImGui::BeginChild("##params_scroll", ImVec2(0, 0), false);
  const auto& g = groups();
  for (std::size_t gi = 0; gi < g.size(); ++gi) {
    // Only groups with a parameter passing the filter; open while filtering.
    if (std::none_of(rows.begin(), rows.end(), [&](const Row& r) { return r.group == int(gi); })) continue;
    if (*param_filter_) ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    else ImGui::SetNextItemOpen(g[gi].open, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader(g[gi].title)) continue;
    if (!ImGui::BeginTable(g[gi].title, 3, ImGuiTableFlags_SizingStretchProp)) continue;
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 8.6f * fs);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("reset", ImGuiTableColumnFlags_WidthFixed, 1.3f * fs);
    for (const Row& row : rows) {
      if (row.group != int(gi)) continue;
      double& v = *row.value;
      const param::Range& r = row.range;
      const std::string& full = row.name;
      const auto pv = preset_values_.find(full);
      const double preset_value = pv == preset_values_.end() ? v : pv->second;
      ImGui::PushID(full.c_str());
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::AlignTextToFramePadding();
      ImGui::TextUnformatted(short_name(full).c_str());
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\nvalid: %s\npreset: %.6g", full.c_str(), r.to_string().c_str(), preset_value);
      ImGui::TableSetColumnIndex(1);
      // The slider spans the typical interval, widened to the preset's value.
      double lo = std::min(r.typical_lower, preset_value), hi = std::max(r.typical_upper, preset_value);
      if (!(hi > lo)) hi = lo + 1.0;
      ImGuiSliderFlags flags = 0;
      if (lo > 0 && hi / lo > 200) flags |= ImGuiSliderFlags_Logarithmic;
      ImGui::SetNextItemWidth(-FLT_MIN);
      double value = v;
      if (ImGui::SliderScalar("##v", ImGuiDataType_Double, &value, &lo, &hi, "%.4g", flags)) {
        // Ctrl+click typing may leave the slider's interval, never the valid set.
        if (r.contains(value)) {
          v = value;
          edit(full);
        }
      }
      note(("param." + full).c_str());
      ImGui::TableSetColumnIndex(2);
      if (v != preset_value) {
        if (ImGui::SmallButton("<")) {
          v = preset_value;
          edit(full + " (reset)");
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to the preset's %.6g", preset_value);
      }
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  ImGui::EndChild();
}

void GuiApp::draw_presets_panel() {
  refresh_preset_list();
  ImGui::TextWrapped("%s%s", path_.empty() ? "untitled" : path_.string().c_str(), dirty() ? "  (unsaved changes)" : "");
  if (!preset_.description.empty()) ImGui::TextWrapped("%s", preset_.description.c_str());
  if (preset_.provenance)
    ImGui::TextDisabled("optimized from %s: %d roll-outs, cost %.4g -> %.4g", preset_.provenance->start_preset.c_str(),
                        preset_.provenance->evaluations, preset_.provenance->start_cost, preset_.provenance->best_cost);
  if (ImGui::Button("Save (Ctrl+S)")) save();
  ImGui::SameLine();
  if (ImGui::Button("Save as...")) ask_save_as_ = true;
  ImGui::Separator();
  ImGui::TextDisabled("%s (double-click opens)", presets_dir_.string().c_str());
  ImGui::BeginChild("##preset_list", ImVec2(0, 0), true);
  for (const auto& f : preset_files_) {
    const bool current = f == path_;
    if (ImGui::Selectable(f.filename().string().c_str(), current, ImGuiSelectableFlags_AllowDoubleClick) &&
        ImGui::IsMouseDoubleClicked(0) && !current)
      pending_open_ = f;
    note(("preset." + f.filename().string()).c_str());
  }
  ImGui::EndChild();
}

}  // namespace pronk::gui
