// The viewport: the live robot as SceneView draws it, orbit (left drag), pan (right or
// middle drag), zoom (wheel), follow mode; a left drag that starts on the robot pushes it
// with a spring to the mouse instead. Overlay: time, real-time factor, frame time, a fall.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "gui/gui_app.h"
#include "gui/scene_view.h"
#include "gui/window_frame.h"

namespace pronk::gui {

namespace {
constexpr double kGrabRadius_m = 0.32;  // around the base: the trunk is 0.6 m long
}

void GuiApp::draw_viewport_window() {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  const bool open = begin_fixed_window("Viewport", layout_.viewport,
                                       ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                                           ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground);
  ImGui::PopStyleVar();
  if (!open) {
    ImGui::End();
    return;
  }
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  ImVec2 size = ImGui::GetContentRegionAvail();
  size.x = std::max(size.x, 16.0f);
  size.y = std::max(size.y, 16.0f);
  viewport_image_pos_ = pos;
  viewport_image_size_ = size;
  // The picture itself is not an ImGui item: render_scene() draws it after this frame's
  // UI and present_scene() copies it under this window, which has no background.
  ImGui::SetCursorScreenPos(pos);
  ImGui::InvisibleButton("##viewport", size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  ImGui::SetItemAllowOverlap();  // the follow checkbox sits on top of it
  const ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector3d base = live_->sim().state().base_pose.translation();
  auto mouse_ray = [&]() { return camera_.ray(io.MousePos.x - pos.x, io.MousePos.y - pos.y, size.x, size.y); };
  if (ImGui::IsItemActivated()) {
    pushing_ = ImGui::IsMouseClicked(ImGuiMouseButton_Left) && ray_sphere(mouse_ray(), base, kGrabRadius_m).has_value();
  }
  if (ImGui::IsItemActive()) {
    if (pushing_) {
      if (auto grab = ray_plane_z(mouse_ray(), base.z())) live_->set_push(push_force(base, *grab));
    } else if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      camera_.orbit(io.MouseDelta.x, io.MouseDelta.y);
    } else {
      camera_.pan(io.MouseDelta.x, io.MouseDelta.y, size.y);
    }
  }
  if (ImGui::IsItemDeactivated()) {
    pushing_ = false;
    live_->set_push(Eigen::Vector3d::Zero());
  }
  if (ImGui::IsItemHovered()) {
    if (io.MouseWheel != 0) camera_.zoom(io.MouseWheel);
    if (!ImGui::IsItemActive() && ray_sphere(mouse_ray(), base, kGrabRadius_m))
      ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  }

  // Overlay text.
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float fs = ImGui::GetFontSize();
  char line[256];
  const double fps = frame_ms_ > 0 ? 1000.0 / frame_ms_ : 0.0;
  std::snprintf(line, sizeof line, "t %.2f s   real-time factor %.2f (x%.2g)   %.0f fps, frame %.1f ms%s",
                live_->time_s(), live_->real_time_factor(), live_->speed(), fps, frame_ms_,
                live_->playing() ? "" : "   PAUSED (Space)");
  const ImVec2 tp(pos.x + 0.6f * fs, pos.y + 0.5f * fs);
  draw->AddRectFilled(ImVec2(tp.x - 0.3f * fs, tp.y - 0.2f * fs),
                      ImVec2(tp.x + ImGui::CalcTextSize(line).x + 0.3f * fs, tp.y + 1.2f * fs), IM_COL32(0, 0, 0, 110), 3);
  draw->AddText(tp, IM_COL32(255, 255, 255, 235), line);
  if (!live_->sim().walking()) {
    draw->AddText(ImVec2(tp.x, tp.y + 1.4f * fs), IM_COL32(230, 230, 230, 220), "settling on a joint PD before the gait starts");
  }
  if (live_->fell()) {
    std::snprintf(line, sizeof line, "FALLEN at %.2f s: %s  -  press R to reset", live_->sim().fall_time_s(),
                  live_->sim().fall().reason.c_str());
    const ImVec2 sz = ImGui::CalcTextSize(line);
    const ImVec2 c(pos.x + 0.5f * (size.x - sz.x), pos.y + 2.6f * fs);
    draw->AddRectFilled(ImVec2(c.x - 0.6f * fs, c.y - 0.3f * fs), ImVec2(c.x + sz.x + 0.6f * fs, c.y + sz.y + 0.3f * fs),
                        IM_COL32(170, 30, 30, 220), 4);
    draw->AddText(c, IM_COL32(255, 255, 255, 255), line);
  }
  if (previewing_) {
    const char* t = "previewing the optimizer's best candidate";
    draw->AddText(ImVec2(tp.x, pos.y + size.y - 1.5f * fs), IM_COL32(130, 210, 255, 255), t);
  }
  const char* help = camera_.follow() ? "drag: orbit | right: pan | wheel: zoom | drag the robot: push | following"
                                      : "drag: orbit | right: pan | wheel: zoom | drag the robot: push";
  const ImVec2 hs = ImGui::CalcTextSize(help);
  draw->AddText(ImVec2(pos.x + size.x - hs.x - 0.6f * fs, pos.y + size.y - 1.5f * fs), IM_COL32(235, 235, 235, 200), help);

  // Follow toggle at the top right.
  ImGui::SetCursorScreenPos(ImVec2(pos.x + size.x - 6.2f * fs, pos.y + 0.3f * fs));
  bool follow = camera_.follow();
  if (ImGui::Checkbox("follow", &follow)) camera_.set_follow(follow);
  ImGui::End();
}

void GuiApp::render_scene() {
  const auto& state = live_->sim().state();
  const render::Camera& camera = camera_.update(state.base_pose.translation(), last_wall_dt_);
  const render::FootTrails* trails = scene_options_.foot_trails ? &trails_ : nullptr;
  render::Scene scene = render::scene_from_state(model_, state, live_->sim().world().terrain(), scene_options_, trails);
  const Eigen::Vector3d push = live_->acting_push();
  if (push.norm() > 1e-6) {
    render::Arrow a;
    a.origin = state.base_pose.translation();
    a.vector = push * 0.0015;  // 400 N: 0.6 m
    a.rgba = Eigen::Vector4f(0.95f, 0.55f, 0.1f, 1.0f);
    scene.arrows.push_back(a);
  }
  const ImVec2 fb_scale = ImGui::GetIO().DisplayFramebufferScale;
  const int w = int(std::lround(viewport_image_size_.x * fb_scale.x)), h = int(std::lround(viewport_image_size_.y * fb_scale.y));
  scene_view_->render(scene, camera, w, h);
}

void GuiApp::present_scene(int framebuffer_height) {
  const float scale_y = ImGui::GetIO().DisplayFramebufferScale.y, scale_x = ImGui::GetIO().DisplayFramebufferScale.x;
  const int x = int(std::lround(viewport_image_pos_.x * scale_x));
  const int top = int(std::lround(viewport_image_pos_.y * scale_y));
  scene_view_->blit_to(x, framebuffer_height - top - scene_view_->height());
}

}  // namespace pronk::gui
