// The gait diagram editor's window, under the viewport.
#include <imgui.h>

#include "gui/gui_app.h"
#include "gui/window_frame.h"

namespace pronk::gui {

void GuiApp::draw_gait_window() {
  if (begin_fixed_window("Gait diagram (APS)", layout_.gait, ImGuiWindowFlags_NoScrollbar)) {
    const float height = ImGui::GetContentRegionAvail().y;
    // While previewing the optimizer's best, the diagram shows (and edits) the current
    // parameters; the cursor and contacts are those of the robot running the candidate.
    const gait::ApsParams before = setup_.gait;
    gait::ApsParams aps = setup_.gait;
    // During a gait transition the diagram also shows the blended pattern the robot runs.
    const gait::GaitClock& clock = live_->sim().controller().motion_generator().clock();
    const bool blending = clock.in_transition() || clock.pending();
    const gait::ApsParams running = clock.params();
    if (gait_editor_.draw(aps, live_->gait_state(), &live_->contact_strip(), height, blending ? &running : nullptr,
                          clock.transition_progress() < 1.0 ? clock.transition_progress() : 0.0)) {
      setup_.gait = aps;
      if (!(aps == before)) edit("gait diagram");
    }
  }
  ImGui::End();
}

}  // namespace pronk::gui
