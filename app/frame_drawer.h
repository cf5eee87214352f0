#pragma once
// FrameDrawer: draws `pronk render`'s frames in one OSMesa context made on the calling
// thread: the scene, the overlay, and what the job asks for (yuv420p for the video, an
// RGB image for a contact-sheet tile, a multisampled snapshot). FrameWorkers runs one per
// drawing thread, or one per drawing process (frame_process.h).
#include <memory>
#include <string>

#include "frame_job.h"
#include "render/offscreen_context.h"
#include "render/overlay_renderer.h"
#include "render/scene_renderer.h"

namespace pronk::app {

class FrameDrawer {
 public:
  // Throws RenderError if the context cannot start. `overlay` false draws no text or diagram.
  FrameDrawer(int width, int height, const render::RenderSettings& settings, bool overlay);

  // Draws `job` into `out` (reusing its memory); job.info.strip is pointed at job.strip.
  void draw(FrameJob& job, DrawnFrame& out);

 private:
  const unsigned char* draw_rgba(const FrameJob& job);

  int width_, height_;
  render::RenderSettings settings_;
  std::unique_ptr<render::OffscreenContext> context_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::OverlayRenderer> text_;
};

}  // namespace pronk::app
