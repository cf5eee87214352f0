#pragma once
// What one frame of `pronk render` is drawn from (FrameJob) and what drawing it gives
// (DrawnFrame). A frame is a pure function of its job: the same job gives the same pixels
// on any drawing thread or process.
#include "gait/contact_strip.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/overlay_renderer.h"
#include "render/scene.h"
#include "render/yuv_frame.h"

namespace pronk::app {

// Everything one frame is drawn from, owned by the job (the caller's strip and trails
// move on while the frame waits).
struct FrameJob {
  int index = 0;
  render::Scene scene;
  render::Camera camera;
  render::OverlayInfo info;      // info.strip is set to &strip by the drawer
  gait::ContactStrip strip;
  int snapshot_msaa = -1;        // >= 0: also draw this frame as a snapshot with this multisampling
  bool want_yuv = true;          // the frame for the video (yuv420p)
  bool want_rgb = false;         // the frame as an RGB image (a contact-sheet tile)
};

// A drawn frame; each part is empty unless the job asked for it.
struct DrawnFrame {
  int index = -1;
  render::YuvFrame yuv;
  render::Image image;
  render::Image snapshot;
};

}  // namespace pronk::app
