#include "gui/gui_app.h"

#include <imgui.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "gui/keys.h"
#include "gui/scene_view.h"

namespace pronk::gui {

namespace fs = std::filesystem;

GuiApp::GuiApp(const model::RobotModel& model, preset::Preset preset, fs::path path, fs::path presets_dir)
    : model_(model),
      path_(std::move(path)),
      presets_dir_(std::move(presets_dir)),
      scene_view_(std::make_unique<SceneView>()),
      runner_(std::make_unique<OptimizerRunner>(model)),
      stress_runner_(std::make_unique<StressRunner>(model)) {
  // Leave the GUI thread a core: the live simulation steps on it.
  stress_options_.threads = std::max(1, int(std::thread::hardware_concurrency()) - 1);
  load_preset(std::move(preset), path_);
}

GuiApp::~GuiApp() { runner_->join(); }

void GuiApp::load_preset(preset::Preset p, const fs::path& path) {
  preset_ = std::move(p);
  path_ = path;
  setup_ = preset_.setup();
  committed_ = setup_;
  history_.clear();
  preset_values_.clear();
  setup_.visit([&](std::string_view name, const double& v, const param::Range&) { preset_values_[std::string(name)] = v; });
  opt_settings_ = preset_.optimization;
  saved_opt_settings_ = opt_settings_;
  setup_error_.clear();
  previewing_ = false;
  // Walking into another gait of the same engine: the robot blends into the new preset
  // (sync_live_setup starts the transition). Otherwise it starts over with it.
  if (live_ && gait_editor_.blend_strides() > 0 && live_->sim().walking() && !live_->fell() &&
      setup_.simulation.engine == applied_.simulation.engine) {
    trails_.clear();
    return;
  }
  auto terrain = live_ ? live_->sim().world().terrain() : std::vector<sim::TerrainBox>{};
  const bool playing = live_ ? live_->playing() : true;
  const double speed = live_ ? live_->speed() : 1.0;
  live_ = std::make_unique<LiveSim>(model_, setup_);
  applied_ = setup_;
  for (const auto& box : terrain) live_->add_terrain(box);
  live_->set_playing(playing);
  live_->set_speed(speed);
  live_->set_command_override(command_override_);
  trails_.clear();
  camera_.reset_view(live_->sim().state().base_pose.translation());
}

bool GuiApp::dirty() const { return !(setup_ == preset_.setup()) || !(opt_settings_ == saved_opt_settings_); }

std::string GuiApp::title() const {
  return "pronk - " + (path_.empty() ? std::string("untitled") : path_.filename().string()) + (dirty() ? " *" : "");
}

void GuiApp::edit(std::string label) { edit_label_ = std::move(label); }

void GuiApp::set_shadows(bool on) { scene_view_->set_shadows(on); }

void GuiApp::note(const char* id) { item_rects_[id] = {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()}; }

std::optional<ImVec2> GuiApp::item_centre(const std::string& id) const {
  const auto it = item_rects_.find(id);
  if (it == item_rects_.end()) return std::nullopt;
  return ImVec2(0.5f * (it->second.first.x + it->second.second.x), 0.5f * (it->second.first.y + it->second.second.y));
}

std::vector<std::string> GuiApp::item_ids() const {
  std::vector<std::string> ids;
  for (const auto& [id, rect] : item_rects_) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

void GuiApp::note_text(const std::string& id, std::string text) { item_texts_[id] = std::move(text); }

std::optional<std::string> GuiApp::item_text(const std::string& id) const {
  const auto it = item_texts_.find(id);
  if (it == item_texts_.end()) return std::nullopt;
  return it->second;
}

std::optional<ImVec2> GuiApp::viewport_point(const Eigen::Vector3d& p) const {
  const render::Camera& c = camera_.camera();
  const double aspect = viewport_image_size_.x / std::max(viewport_image_size_.y, 1.0f);
  const Eigen::Vector4f clip = c.projection_matrix(aspect) * c.view_matrix() * Eigen::Vector4f(float(p.x()), float(p.y()), float(p.z()), 1.0f);
  if (clip.w() <= 0) return std::nullopt;
  const float nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
  return ImVec2(viewport_image_pos_.x + 0.5f * (nx + 1.0f) * viewport_image_size_.x,
                viewport_image_pos_.y + 0.5f * (1.0f - ny) * viewport_image_size_.y);
}

void GuiApp::frame(double wall_dt_s) {
  ++frames_;
  last_wall_dt_ = wall_dt_s;
  frame_acc_s_ += wall_dt_s;
  ++frame_acc_n_;
  if (frame_acc_s_ >= 0.5) {
    frame_ms_ = 1000.0 * frame_acc_s_ / frame_acc_n_;
    frame_acc_s_ = 0;
    frame_acc_n_ = 0;
  }
  if (runner_->version() != opt_snapshot_.version) opt_snapshot_ = runner_->snapshot();
  if (stress_runner_->version() != stress_snapshot_.version) stress_snapshot_ = stress_runner_->snapshot();

  handle_shortcuts();

  const ImGuiIO& io = ImGui::GetIO();
  item_rects_.clear();  // they are of this frame's items only
  item_texts_.clear();
  draw_menu_bar();
  const float menu = ImGui::GetFrameHeight();
  layout_ = compute_layout(io.DisplaySize, menu, ImGui::GetFontSize());
  draw_params_window();
  draw_viewport_window();
  draw_gait_window();
  draw_sim_window();
  draw_tabs_window();
  draw_dialogs();

  record_finished_edits();
  sync_live_setup();
}

void GuiApp::advance(double wall_dt_s) {
  live_->advance(wall_dt_s);
  trails_.add(live_->sim().state());
}

void GuiApp::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;  // typing in a field: its keys are its own
  if (io.KeyCtrl && ImGui::IsKeyPressed(keys::kZ, false)) {
    if (io.KeyShift) redo();
    else undo();
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(keys::kY, false)) redo();
  if (io.KeyCtrl && ImGui::IsKeyPressed(keys::kS, false)) save();
  if (!io.KeyCtrl && !io.KeyAlt) {
    if (ImGui::IsKeyPressed(keys::kSpace, false)) live_->set_playing(!live_->playing());
    if (ImGui::IsKeyPressed(keys::kR, false)) live_->reset();
  }
}

void GuiApp::record_finished_edits() {
  // An edit counts once it is finished: no slider held, no bar dragged. A drag over many
  // frames is then one step in the history.
  if (ImGui::IsAnyItemActive() || gait_editor_.dragging()) return;
  if (setup_ == committed_) return;
  history_.record(edit_label_.empty() ? std::string("edit") : edit_label_, committed_, setup_);
  committed_ = setup_;
}

void GuiApp::sync_live_setup() {
  const rollout::Setup* target = &setup_;
  if (previewing_ && opt_snapshot_.best) target = &*opt_snapshot_.best;
  if (*target == applied_) {
    setup_error_.clear();
    return;
  }
  try {
    // A new gait pattern while walking blends in over the diagram's "blend" strides from the next stride
    // (the motion, control and command that came with it too); other edits act at once.
    // The physics engine cannot change live: the robot restarts in the new one (an undo
    // of the engine switch, a preset of the other engine, a preview).
    const bool new_engine = target->simulation.engine != applied_.simulation.engine;
    // An automatic gait (a family) is installed, not blended into: it picks its gaits itself.
    const bool blend = gait_editor_.blend_strides() > 0 && !(target->gait == applied_.gait) &&
                       target->simulation == applied_.simulation && target->family.empty() && applied_.family.empty() &&
                       live_->sim().walking() && !live_->fell();
    if (blend) {
      rollout::GaitChange change;
      change.strides = gait_editor_.blend_strides();
      change.rephase = gait_editor_.rephase();
      change.gait = target->gait;
      change.motion = target->motion;
      change.control = target->control;
      change.command = target->command;
      live_->begin_transition(change);
    } else {
      live_->set_setup(*target);
      if (new_engine) live_->reset();
    }
    applied_ = *target;
    setup_error_.clear();
  } catch (const std::invalid_argument& e) {
    // A cross-field condition (e.g. swing_lateral_start < swing_lateral_end): the robot
    // keeps the last valid parameters and the panel says why.
    setup_error_ = e.what();
  }
}

void GuiApp::undo() {
  // A change still under way is finished first, so that it is what gets undone.
  if (!(setup_ == committed_)) {
    history_.record(edit_label_.empty() ? std::string("edit") : edit_label_, committed_, setup_);
    committed_ = setup_;
  }
  if (auto s = history_.undo()) {
    setup_ = *s;
    committed_ = setup_;
    status_ = "undone";
  }
}

void GuiApp::redo() {
  if (auto s = history_.redo()) {
    setup_ = *s;
    committed_ = setup_;
    status_ = "redone";
  }
}

bool GuiApp::save() {
  if (path_.empty()) {
    status_ = "no file yet: use Save as";
    return false;
  }
  return save_as(path_);
}

bool GuiApp::save_as(const fs::path& path) {
  preset::Preset p = preset_;
  p.set_setup(setup_);
  p.optimization = opt_settings_;
  if (p.name.empty() || path != path_) p.name = path.stem().string();
  try {
    preset::save(p, path);  // atomic: a temporary file renamed over the old one
  } catch (const std::exception& e) {
    status_ = std::string("not saved: ") + e.what();
    save_error_ = e.what();
    show_save_error_ = true;
    return false;
  }
  preset_ = p;
  path_ = path;
  saved_opt_settings_ = opt_settings_;
  preset_values_.clear();
  setup_.visit([&](std::string_view name, const double& v, const param::Range&) { preset_values_[std::string(name)] = v; });
  status_ = "saved " + path.string();
  preset_list_age_s_ = 1e9;
  return true;
}

bool GuiApp::open(const fs::path& path) {
  try {
    preset::Preset p = preset::load(path);
    if (p.name.empty()) p.name = path.stem().string();
    runner_->join();
    opt_snapshot_ = runner_->snapshot();
    load_preset(std::move(p), path);
    status_ = "opened " + path.string();
    return true;
  } catch (const std::exception& e) {
    status_ = std::string("not opened: ") + e.what();
    return false;
  }
}

bool GuiApp::request_close() {
  if (!dirty()) {
    close_confirmed_ = true;
    return true;
  }
  ask_close_ = true;
  return false;
}

void GuiApp::start_optimizer() {
  opt_error_.clear();
  previewing_ = false;
  show_optimizer_tab_ = true;
  try {
    runner_->start(setup_, opt_settings_, opt_threads_);
  } catch (const std::exception& e) {
    opt_error_ = e.what();
  }
  opt_snapshot_ = runner_->snapshot();
}

void GuiApp::start_stress() {
  stress_error_.clear();
  try {
    stress_runner_->start(setup_, stress_options_);
  } catch (const std::exception& e) {
    stress_error_ = e.what();
  }
  stress_snapshot_ = stress_runner_->snapshot();
}

void GuiApp::preview_best(bool on) { previewing_ = on && opt_snapshot_.best.has_value(); }

bool GuiApp::apply_best() {
  if (!opt_snapshot_.best) return false;
  previewing_ = false;
  setup_ = *opt_snapshot_.best;
  edit("optimizer's best candidate");
  return true;
}

}  // namespace pronk::gui
