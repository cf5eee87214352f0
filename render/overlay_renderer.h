#pragma once
// OverlayRenderer: the text and gait diagram drawn over video frames with Dear ImGui
// (its own ImGui context and the OpenGL3 backend on the pronk_render GL loader), into
// the framebuffer bound when draw() is called. The GUI draws the same diagram into its
// own windows with draw_gait_diagram().
#include <memory>
#include <string>

#include "render/gait_diagram.h"
#include "render/render_error.h"

namespace pronk::render {

struct OverlayInfo {
  std::string title;            // the gait's or preset's name
  std::string subtitle;         // e.g. "standing (no controller yet)"; may be empty
  double time_s = 0.0;
  double speed_mps = 0.0;       // forward speed of the base
  gait::ApsParams aps;          // the planned gait
  gait::GaitState gait;         // the gait's clocks now
  const gait::ContactStrip* strip = nullptr;  // measured contacts; null: none drawn
  bool diagram = true;
};

class OverlayRenderer {
 public:
  // Needs a current GL 3.3 context with the functions loaded. Text is sized for frames of
  // `frame_height` pixels.
  explicit OverlayRenderer(int frame_height);
  ~OverlayRenderer();
  OverlayRenderer(const OverlayRenderer&) = delete;
  OverlayRenderer& operator=(const OverlayRenderer&) = delete;

  void draw(const OverlayInfo& info, int width, int height);

  // Where draw() puts the gait diagram in a frame of that size.
  static GaitDiagramLayout diagram_layout(int width, int height);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pronk::render
