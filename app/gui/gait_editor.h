#pragma once
// GaitEditor: the interactive gait diagram (the paper's Fig. 2) drawn with Dear ImGui.
// One track per leg (LF, RF, LH, RH) over one cycle with its planned stance bar, the
// measured contacts of the last cycle under it and a cursor at the gait's phase; bars are
// dragged by their bodies (touch-down), their ends (duty factor) and the cycle handles at
// the right (D_f, D_h), with the arithmetic of gait_drag.h. Snapping to 1 % is on unless
// Shift is held. Beside the diagram: numeric fields, the live gait class and flight
// fraction, and the built-in patterns.
#include <imgui.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gait/aps.h"
#include "gait/schedule.h"
#include "gait/transition.h"
#include "gui/gait_drag.h"
#include "render/gait_diagram.h"

namespace pronk::gui {

class GaitEditor {
 public:
  // Draws the editor into the current ImGui window, `height` pixels tall and the window's
  // remaining width. Edits `aps` in place; returns true if it changed this frame.
  // While the robot blends into `aps` (a gait transition), `running` is the pattern it
  // runs now and `progress` how far the blend is: the diagram shows the running pattern's
  // stance as a light band over each bar, and the progress in its title.
  bool draw(gait::ApsParams& aps, const gait::GaitState& now, const gait::ContactStrip* strip, float height,
            const gait::ApsParams* running = nullptr, double progress = 1.0);

  bool dragging() const { return drag_.has_value(); }
  // Strides over which a new pattern (a button, a drag, a field, a preset opened while
  // walking) blends in; 0: at once. The "blend" field beside the pattern buttons.
  double& blend_strides() { return blend_strides_; }
  double blend_strides() const { return blend_strides_; }
  // How the legs re-phase in a blend (gait/transition.h): the "spread" box (ticked by
  // default) is LeastMovement, unticked LF keeps its rhythm.
  gait::Rephase rephase() const { return spread_ ? gait::Rephase::LeastMovement : gait::Rephase::KeepLf; }
  std::optional<DragTarget> drag_target() const;

  // The geometry of the last draw, in screen pixels, for the tests' mouse.
  // Row position u (fraction of the row's cycle, LF's touch-down at 0) to x on the screen.
  float screen_x(const gait::ApsParams& aps, int leg, double u) const;
  float bar_y(int leg) const { return 0.5f * (layout_.planned_y0[leg] + layout_.planned_y1[leg]); }
  float axis_width() const { return layout_.axis_x1 - layout_.axis_x0; }
  // The x of the cycle handles and the y of the fore (LF/RF) and hind (LH/RH) handle.
  float cycle_handle_x() const { return handle_x0_ + 0.5f * (handle_x1_ - handle_x0_); }
  float cycle_handle_y(bool fore) const;
  const render::GaitDiagramLayout& layout() const { return layout_; }
  // The centre of a built-in pattern's button ("pronk"), if it was drawn.
  std::optional<ImVec2> pattern_button(std::string_view name) const;

  // The view's shift (fore cycles): dragging LF moves the axis' origin with it so that only
  // LF's bar moves on the screen; "LF at 0" puts it back.
  double origin() const { return origin_; }

 private:
  struct Drag {
    DragTarget target;
    gait::ApsParams start;
    float mouse_x0 = 0;
    double origin0 = 0;
  };
  double row_origin(const gait::ApsParams& aps, int leg) const;
  double row_position(const gait::ApsParams& aps, int leg, float x) const;  // inverse of screen_x
  bool draw_diagram(gait::ApsParams& aps, const gait::GaitState& now, const gait::ContactStrip* strip, float width,
                    float height, const gait::ApsParams* running, double progress);
  bool draw_fields(gait::ApsParams& aps);
  std::optional<DragTarget> hit(const gait::ApsParams& aps, float x, float y) const;

  render::GaitDiagramLayout layout_;
  std::vector<std::pair<std::string, ImVec2>> pattern_buttons_;
  float handle_x0_ = 0, handle_x1_ = 0;
  std::optional<Drag> drag_;
  double origin_ = 0.0;
  bool lock_cycles_ = true;
  double blend_strides_ = 1.0;
  bool spread_ = true;
};

}  // namespace pronk::gui
