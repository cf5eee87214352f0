#pragma once
// FrameWorkers: `pronk render`'s frames drawn on several threads at once. llvmpipe
// rasterizes a frame on the thread that draws it, and one frame's binning and
// rasterizing take turns, so one context keeps about one core busy; K threads, each with
// its own OSMesa context, scene renderer and overlay, draw frames i = k, k + K, ... while
// the caller simulates ahead and takes the finished frames back in order. A frame is a
// pure function of its job, so the images (and the video) do not depend on K.
#include <memory>
#include <string>

#include "gait/contact_strip.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/overlay_renderer.h"
#include "render/scene.h"
#include "render/scene_renderer.h"
#include "render/yuv_frame.h"

namespace pronk::app {

// Everything one frame is drawn from, owned by the job (the caller's strip and trails
// move on while the frame waits).
struct FrameJob {
  int index = 0;
  render::Scene scene;
  render::Camera camera;
  render::OverlayInfo info;      // info.strip is set to &strip by the worker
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

class FrameWorkers {
 public:
  // Starts `threads` (>= 1) drawing threads with frames of width x height; `overlay`
  // false draws no text or diagram. Throws RenderError if a context cannot start.
  FrameWorkers(int threads, int width, int height, const render::RenderSettings& settings, bool overlay);
  ~FrameWorkers();
  FrameWorkers(const FrameWorkers&) = delete;
  FrameWorkers& operator=(const FrameWorkers&) = delete;

  // Queues frame job.index, which must be the next index after the previous job's (from 0).
  // Throws RenderError when in_flight() == capacity(): take() one first.
  void submit(FrameJob job);
  // Waits for the oldest frame not yet taken and swaps it into `out` (whose memory goes
  // to a later frame). Rethrows a drawing thread's error.
  void take(DrawnFrame& out);
  // Frames submitted and not yet taken, and how many may be (submit blocks beyond).
  int in_flight() const;
  int capacity() const;

  int threads() const;
  // GL_RENDERER of the drawing contexts ("llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pronk::app
