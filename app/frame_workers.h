#pragma once
// FrameWorkers: `pronk render`'s frames drawn K at a time. llvmpipe rasterizes a frame on
// the thread that draws it, so one context keeps about one core busy; K drawers, each with
// its own OSMesa context, scene renderer and overlay, draw frames i = k, k + K, ... while
// the caller simulates ahead and takes the finished frames back in order. The drawers are
// threads of this process, or child processes (frame_process.h: OSMesa lets one process
// rasterize one frame at a time, so only processes draw in parallel), each fed by a thread.
// A frame is a pure function of its job, so the images (and the video) depend neither on
// K nor on where the frames are drawn.
#include <memory>
#include <string>

#include "frame_job.h"
#include "model/robot_model.h"
#include "render/scene_renderer.h"

namespace pronk::app {

class FrameWorkers {
 public:
  enum class DrawIn { Threads, Processes };
  // Starts `count` (>= 1) drawers with frames of width x height; `overlay` false draws no
  // text or diagram. Processes: `robot` is the model every scene with a robot draws (the
  // children's copy of it, from their fork); start them before this process has threads of
  // its own. A process that has made an OffscreenContext draws in threads instead (where()
  // says which). Throws RenderError if a context cannot start.
  FrameWorkers(int count, int width, int height, const render::RenderSettings& settings, bool overlay,
               DrawIn where = DrawIn::Threads, const model::RobotModel* robot = nullptr);
  ~FrameWorkers();
  FrameWorkers(const FrameWorkers&) = delete;
  FrameWorkers& operator=(const FrameWorkers&) = delete;

  // Queues frame job.index, which must be the next index after the previous job's (from 0).
  // Throws RenderError when in_flight() == capacity(): take() one first, or when drawing in
  // processes a scene names another robot than the workers'.
  void submit(FrameJob job);
  // Waits for the oldest frame not yet taken and swaps it into `out` (whose memory goes
  // to a later frame). Rethrows a drawing thread's error.
  void take(DrawnFrame& out);
  // Frames submitted and not yet taken, and how many may be (submit blocks beyond).
  int in_flight() const;
  int capacity() const;

  // CPU time used so far by the drawing processes [s] (0 for threads: theirs is this process's).
  double drawing_process_cpu_s() const;

  int count() const;
  DrawIn where() const;
  // GL_RENDERER of the drawing contexts ("llvmpipe (LLVM 15.0.6, 256 bits)").
  const std::string& renderer_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pronk::app
