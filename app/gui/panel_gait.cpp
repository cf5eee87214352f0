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
    // An automatic gait picks its pattern by speed: the diagram shows the one the robot
    // runs or heads for, and does not edit it.
    const bool automatic = !live_->sim().setup().family.empty();
    gait::ApsParams aps = automatic ? live_->sim().setup().gait : setup_.gait;
    if (automatic) ImGui::BeginDisabled();
    // During a gait transition the diagram also shows the blended pattern the robot runs.
    const gait::GaitClock& clock = live_->sim().controller().motion_generator().clock();
    const bool blending = clock.in_transition() || clock.pending();
    const gait::ApsParams running = clock.params();
    if (gait_editor_.draw(aps, live_->gait_state(), &live_->contact_strip(), height, blending ? &running : nullptr,
                          clock.transition_progress() < 1.0 ? clock.transition_progress() : 0.0) &&
        !automatic) {
      setup_.gait = aps;
      if (!(aps == before)) edit("gait diagram");
    }
    if (automatic) ImGui::EndDisabled();
  }
  ImGui::End();
}

}  // namespace pronk::gui
