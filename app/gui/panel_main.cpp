// The main menu bar and the questions the GUI asks (unsaved changes, Save as).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "gui/gui_app.h"
#include "gui/scene_view.h"

namespace pronk::gui {

namespace fs = std::filesystem;

void GuiApp::draw_menu_bar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::BeginMenu("Open preset")) {
      refresh_preset_list();
      for (const auto& f : preset_files_)
        if (ImGui::MenuItem(f.filename().string().c_str(), nullptr, f == path_)) pending_open_ = f;
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Save", "Ctrl+S", false, !path_.empty())) save();
    if (ImGui::MenuItem("Save as...")) ask_save_as_ = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) request_close();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    const std::string u = "Undo " + history_.undo_label(), r = "Redo " + history_.redo_label();
    if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, history_.can_undo() || !(setup_ == committed_))) undo();
    if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, history_.can_redo())) redo();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Simulation")) {
    if (ImGui::MenuItem(live_->playing() ? "Pause" : "Play", "Space")) live_->set_playing(!live_->playing());
    if (ImGui::MenuItem("Single step")) live_->single_step();
    if (ImGui::MenuItem("Reset", "R")) live_->reset();
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    bool follow = camera_.follow();
    if (ImGui::MenuItem("Follow the robot", nullptr, &follow)) camera_.set_follow(follow);
    if (ImGui::MenuItem("Reset the view")) camera_.reset_view(live_->sim().state().base_pose.translation());
    ImGui::MenuItem("Contact forces", nullptr, &scene_options_.force_arrows);
    ImGui::MenuItem("Foot trails", nullptr, &scene_options_.foot_trails);
    bool shadows = scene_view_->shadows();
    if (ImGui::MenuItem("Shadows", nullptr, &shadows)) set_shadows(shadows);
    ImGui::EndMenu();
  }
  // Right: the preset, its unsaved-changes mark, the frame rate.
  // A long status (an error with a path) is cut to fit; hovering shows all of it.
  const std::string status = status_.size() <= 60 ? status_ : status_.substr(0, 57) + "...";
  char right[256];
  std::snprintf(right, sizeof right, "%s%s   %s   %.0f fps (%.1f ms)",
                path_.empty() ? "untitled" : path_.filename().string().c_str(), dirty() ? " *" : "", status.c_str(),
                frame_ms_ > 0 ? 1000.0 / frame_ms_ : 0.0, frame_ms_);
  const float w = ImGui::CalcTextSize(right).x;
  ImGui::SameLine(ImGui::GetWindowWidth() - w - 2 * ImGui::GetStyle().ItemSpacing.x);
  if (dirty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "%s", right);
  else ImGui::TextUnformatted(right);
  if (ImGui::IsItemHovered()) {
    if (dirty()) ImGui::SetTooltip("unsaved changes: Ctrl+S saves\n%s", status_.c_str());
    else if (status != status_) ImGui::SetTooltip("%s", status_.c_str());
  }
  ImGui::EndMainMenuBar();
}

void GuiApp::draw_dialogs() {
  const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f);
  const ImGuiWindowFlags modal = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;

  if (ask_close_) {
    ImGui::OpenPopup("Unsaved changes##close");
    ask_close_ = false;
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved changes##close", nullptr, modal)) {
    ImGui::Text("%s has unsaved changes.", path_.empty() ? "The preset" : path_.filename().string().c_str());
    ImGui::Text("Save them before closing?");
    if (ImGui::Button("Save and close")) {
      if (save()) close_confirmed_ = true;
      ImGui::CloseCurrentPopup();
    }
    note("close.save");
    ImGui::SameLine();
    if (ImGui::Button("Discard and close")) {
      close_confirmed_ = true;
      ImGui::CloseCurrentPopup();
    }
    note("close.discard");
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    note("close.cancel");
    ImGui::EndPopup();
  }

  if (pending_open_) {
    if (!dirty()) {
      open(*pending_open_);
      pending_open_.reset();
    } else if (!ImGui::IsPopupOpen("Unsaved changes##open")) {
      ImGui::OpenPopup("Unsaved changes##open");
    }
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved changes##open", nullptr, modal)) {
    ImGui::Text("Open %s and discard the unsaved changes?", pending_open_ ? pending_open_->filename().string().c_str() : "");
    if (ImGui::Button("Discard and open")) {
      if (pending_open_) open(*pending_open_);
      pending_open_.reset();
      ImGui::CloseCurrentPopup();
    }
    note("open.discard");
    ImGui::SameLine();
    const bool cancel = ImGui::Button("Cancel");
    note("open.cancel");
    if (cancel) {
      pending_open_.reset();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  // Before the Save as dialog: its "Save as..." button opens that one in the same frame.
  if (show_save_error_) {
    show_save_error_ = false;
    ImGui::OpenPopup("Not saved");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Not saved", nullptr, modal)) {
    ImGui::TextColored(ImVec4(1.0f, 0.55f, 0.35f, 1.0f), "The preset was not saved:");
    ImGui::PushTextWrapPos(32 * ImGui::GetFontSize());
    ImGui::TextUnformatted(save_error_.c_str());
    note_text("save_error.message", save_error_);
    ImGui::PopTextWrapPos();
    ImGui::TextUnformatted("Your changes are kept. Save them somewhere else?");
    if (ImGui::Button("Save as...")) {
      ask_save_as_ = true;
      ImGui::CloseCurrentPopup();
    }
    note("save_error.save_as");
    ImGui::SameLine();
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    note("save_error.ok");
    ImGui::EndPopup();
  }

  if (ask_save_as_) {
    ask_save_as_ = false;
    std::snprintf(save_as_name_, sizeof save_as_name_, "%s", path_.empty() ? "my_gait" : path_.stem().string().c_str());
    ImGui::OpenPopup("Save as");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Save as", nullptr, modal)) {
    ImGui::Text("Save the preset in %s as (or give a path)", presets_dir_.string().c_str());
    ImGui::SetNextItemWidth(24 * ImGui::GetFontSize());
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::InputText("##save_as_name", save_as_name_, sizeof save_as_name_);
    note("save_as.name");
    note_text("save_as.name", save_as_name_);
    const fs::path target = save_as_target(save_as_name_);
    const bool valid = !target.empty();
    std::error_code ec;
    const bool exists = valid && fs::exists(target, ec);
    if (valid) ImGui::TextDisabled("%s", target.string().c_str());
    if (exists) ImGui::TextColored(ImVec4(1, 0.7f, 0.3f, 1), "%s exists and will be replaced.", target.filename().string().c_str());
    if (!valid) ImGui::TextDisabled("a file name, or a path into a folder that exists");
    ImGui::BeginDisabled(!valid);
    if (ImGui::Button(exists ? "Replace" : "Save")) {
      save_as(target);
      ImGui::CloseCurrentPopup();
    }
    note("save_as.save");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

fs::path GuiApp::save_as_target(const std::string& name) const {
  if (name.empty() || name == "." || name == "..") return {};
  fs::path target = name.find('/') == std::string::npos ? presets_dir_ / name : fs::path(name);
  if (target.is_relative() && name.find('/') != std::string::npos) target = presets_dir_ / target;
  if (target.extension() != ".json") target += ".json";
  const std::string file = target.filename().string();
  std::error_code ec;
  if (file == ".json" || !fs::is_directory(target.parent_path(), ec)) return {};
  return target;
}

void GuiApp::refresh_preset_list() {
  preset_list_age_s_ += last_wall_dt_;
  if (preset_list_age_s_ < 2.0) return;
  preset_list_age_s_ = 0;
  preset_files_.clear();
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(presets_dir_, ec))
    if (e.is_regular_file(ec) && e.path().extension() == ".json") preset_files_.push_back(e.path());
  std::sort(preset_files_.begin(), preset_files_.end());
}

}  // namespace pronk::gui
