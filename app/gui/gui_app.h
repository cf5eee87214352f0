#pragma once
// GuiApp: the whole interactive GUI as one Dear ImGui frame function, independent of the
// window system. The GLFW window (gui_window.cpp) and the headless tests (an OSMesa
// context with injected mouse and keys) both call, per frame:
//   feed_imgui(input.drain(), io) (input_queue.h: input that changes faster than frames);
//   ImGui::NewFrame(); app.frame(dt); app.render_scene(); ImGui::Render(); <draw ImGui>
// then, once the frame's GL commands are flushed and before the buffer swap waits for
// them, app.advance(dt): the physics steps run while llvmpipe's threads rasterize.
// It owns the edited parameters (the preset's Setup), their undo history, the live
// simulation, the optimizer and stress-suite threads and the panels' state.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gui/camera_control.h"
#include "gui/edit_history.h"
#include "gui/gait_editor.h"
#include "gui/layout.h"
#include "gui/live_sim.h"
#include "gui/optimizer_runner.h"
#include "gui/stress_runner.h"
#include "model/robot_model.h"
#include "preset/preset.h"
#include "render/scene_from_state.h"

namespace pronk::gui {

class SceneView;

class GuiApp {
 public:
  // `path` is where the preset came from (Save writes there); `presets_dir` is listed in
  // the presets panel.
  GuiApp(const model::RobotModel& model, preset::Preset preset, std::filesystem::path path,
         std::filesystem::path presets_dir);
  ~GuiApp();
  GuiApp(const GuiApp&) = delete;
  GuiApp& operator=(const GuiApp&) = delete;

  // One frame between ImGui::NewFrame() and ImGui::Render(): the shortcuts and every
  // window, showing the state the last advance() left.
  void frame(double wall_dt_s);
  // The live simulation moved on by wall_dt_s times the speed factor (at most a capped
  // number of physics steps).
  void advance(double wall_dt_s);
  // The viewport's 3-D picture of this frame, into its texture (the GL context current).
  // Call after frame() and before drawing ImGui's draw data.
  void render_scene();
  // Copies that picture into the window's framebuffer (bound now, `framebuffer_height`
  // pixels tall) under the viewport window, which has no background of its own. Call
  // after clearing the framebuffer and before drawing ImGui's draw data.
  void present_scene(int framebuffer_height);

  // The window's close button: true if it may close now; with unsaved changes it asks
  // first and should_close() turns true once the user has answered Save or Discard.
  bool request_close();
  bool should_close() const { return close_confirmed_; }
  // "pronk - walking_trot.json *": for the window title.
  std::string title() const;

  // The edited parameters and the state behind the panels (tests, benchmark).
  const rollout::Setup& setup() const { return setup_; }
  const preset::Preset& preset() const { return preset_; }
  const std::filesystem::path& preset_path() const { return path_; }
  bool dirty() const;
  const EditHistory<rollout::Setup>& history() const { return history_; }
  LiveSim& live() { return *live_; }
  const LiveSim& live() const { return *live_; }
  const GaitEditor& gait_editor() const { return gait_editor_; }
  const Layout& layout() const { return layout_; }
  OptimizerRunner& optimizer() { return *runner_; }
  const OptimizerSnapshot& optimizer_snapshot() const { return opt_snapshot_; }
  optimize::OptimizationSettings& optimization_settings() { return opt_settings_; }
  int optimizer_threads() const { return opt_threads_; }
  void set_optimizer_threads(int n) { opt_threads_ = n < 1 ? 1 : n; }
  bool previewing_best() const { return previewing_; }
  const StressSnapshot& stress_snapshot() const { return stress_snapshot_; }
  // Seconds, seeds and threads of the next Stress run (the Stress tab's fields).
  rollout::StressOptions& stress_options() { return stress_options_; }
  long frames() const { return frames_; }
  // Mean frame time over the last second of frames [ms].
  double frame_time_ms() const { return frame_ms_; }
  // Where the Start button would fail, or empty.
  const std::string& optimizer_error() const { return opt_error_; }
  const std::string& status() const { return status_; }

  // Sun shadows in the viewport (View menu).
  void set_shadows(bool on);

  // Where a named control was drawn in the last frame ("optimizer.start", "tab.optimizer",
  // "param.gait.lag_fore" for a parameter's slider, ...: see the note() calls), for the
  // headless tests' mouse; nullopt if not drawn.
  std::optional<ImVec2> item_centre(const std::string& id) const;
  // The text a named item showed in the last frame ("stress.score", "stress.row.nominal"
  // for a table row's cells joined by " | "), or nullopt: what a user reads there.
  std::optional<std::string> item_text(const std::string& id) const;
  // Every id item_centre() knows (drawn in this frame or an earlier one), sorted.
  std::vector<std::string> item_ids() const;
  // Where a world point appears on the screen in the viewport (last frame's camera).
  std::optional<ImVec2> viewport_point(const Eigen::Vector3d& world) const;

  // What the buttons do (tests press them through the UI too).
  void undo();
  void redo();
  bool save();
  bool save_as(const std::filesystem::path& path);
  bool open(const std::filesystem::path& path);
  void start_optimizer();
  void start_stress();  // the Stress button: the suite on the edited parameters
  // The plots tab's Export CSV button: the signal window to `path` (atomically); false
  // and a message in the tab if it could not be written.
  bool export_plots(const std::filesystem::path& path);
  std::filesystem::path& plots_export_path() { return plots_export_path_; }
  // The gait diagram's "blend" field (gait transitions; 0: at once).
  double& blend_strides() { return gait_editor_.blend_strides(); }
  void preview_best(bool on);
  bool apply_best();

 private:
  void handle_shortcuts();
  void sync_live_setup();
  void record_finished_edits();
  void edit(std::string label);  // the panels call this when they change setup_
  void note(const char* id);     // remembers the last item's rectangle under `id`
  void note_text(const std::string& id, std::string text);  // and what it showed

  void draw_menu_bar();
  void draw_params_window();
  void draw_params_panel();
  void draw_presets_panel();
  void draw_viewport_window();
  void draw_gait_window();
  void draw_sim_window();
  void draw_tabs_window();
  void draw_optimizer_panel();
  void draw_plots_panel();
  void draw_stress_panel();
  void draw_dialogs();
  void refresh_preset_list();
  // Where the Save as dialog's text saves: `name`.json in the presets folder, or a path
  // (with '/'; relative ones from the presets folder). Empty if it names no file.
  std::filesystem::path save_as_target(const std::string& name) const;
  void load_preset(preset::Preset p, const std::filesystem::path& path);

  const model::RobotModel& model_;
  preset::Preset preset_;            // as opened or last saved
  std::filesystem::path path_, presets_dir_;
  rollout::Setup setup_;             // what the panels show and edit
  rollout::Setup committed_;         // the last value recorded in the history
  std::string edit_label_;
  EditHistory<rollout::Setup> history_;
  std::unordered_map<std::string, double> preset_values_;  // for "reset to preset"
  std::string setup_error_;          // a cross-field problem of the edited setup

  std::unique_ptr<LiveSim> live_;
  rollout::Setup applied_;           // what the live robot was last given (sync_live_setup)
  std::optional<motion::Command> command_override_;
  motion::Command command_sliders_;

  GaitEditor gait_editor_;
  CameraControl camera_;
  std::unique_ptr<SceneView> scene_view_;
  render::FootTrails trails_;
  render::SceneOptions scene_options_;
  bool pushing_ = false;
  ImVec2 viewport_image_pos_{0, 0};
  ImVec2 viewport_image_size_{1, 1};
  double last_wall_dt_ = 0.0;

  std::unique_ptr<OptimizerRunner> runner_;
  OptimizerSnapshot opt_snapshot_;
  optimize::OptimizationSettings opt_settings_;
  optimize::OptimizationSettings saved_opt_settings_;
  int opt_threads_ = 1;
  std::string opt_error_;
  bool previewing_ = false;
  bool show_optimizer_tab_ = false;  // once, when a run starts
  char free_filter_[64] = "";
  char param_filter_[64] = "";

  std::unique_ptr<StressRunner> stress_runner_;
  StressSnapshot stress_snapshot_;
  rollout::StressOptions stress_options_;
  std::string stress_error_;  // why the Stress button could not start a run

  std::vector<std::filesystem::path> preset_files_;
  double preset_list_age_s_ = 1e9;
  char save_as_name_[512] = "";  // a name in the presets folder, or a path
  // A save that failed: the "Not saved" dialog shows why; the edits stay as they are.
  std::string save_error_;
  bool show_save_error_ = false;
  std::optional<std::filesystem::path> pending_open_;
  bool ask_close_ = false;
  bool close_confirmed_ = false;
  bool ask_save_as_ = false;  // the menu asks, draw_dialogs opens the popup at its ID level
  std::string status_;

  Layout layout_;
  std::unordered_map<std::string, std::pair<ImVec2, ImVec2>> item_rects_;
  std::unordered_map<std::string, std::string> item_texts_;
  int plot_joint_ = 1;  // LF_HFE
  std::filesystem::path plots_export_path_ = "pronk_plots.csv";   // in the working folder
  std::string plots_export_message_;
  long frames_ = 0;
  double frame_ms_ = 0.0, frame_acc_s_ = 0.0;
  int frame_acc_n_ = 0;
};

}  // namespace pronk::gui
