#pragma once
// DrawingProcess: a child process of `pronk render` that draws frames in its own OSMesa
// context (a FrameDrawer). Why processes and not threads: OSMesa gives a process one
// llvmpipe screen with one rasterizer behind one lock, so drawing threads of one process
// take turns rasterizing; two processes rasterize at the same time (two of them draw 111
// frames/s at 1280x720 here against 57 for one). Jobs go to the child and drawn frames come
// back over a socket pair (frame_wire.h); the child is the parent forked, so it needs no
// files, shares the robot model's memory as it was at the fork, and draws exactly what a
// thread would.
#include <string>
#include <sys/types.h>
#include <vector>

#include "frame_job.h"
#include "io/byte_wire.h"
#include "model/robot_model.h"
#include "render/scene_renderer.h"

namespace pronk::app {

class DrawingProcess {
 public:
  // Forks the child, which makes its context and says it is ready (or why not: thrown
  // here as RenderError). Fork before this process starts threads of its own: a child
  // has only the forking thread. Throws RenderError in a process that has made an
  // OffscreenContext (made_in_this_process()). `robot`: the model the jobs' scenes draw (alive at the
  // fork, so the child holds its copy).
  DrawingProcess(int width, int height, const render::RenderSettings& settings, bool overlay,
                 const model::RobotModel* robot);
  // Closes the socket (the child then ends) and waits for the child.
  ~DrawingProcess();
  DrawingProcess(const DrawingProcess&) = delete;
  DrawingProcess& operator=(const DrawingProcess&) = delete;

  // Hands `job` to the child, which draws it once it has drawn the jobs sent before, so
  // that the child need not wait for its next job while its last frame travels back.
  // Sending ahead of a frame not yet received is safe only for a job that fits the
  // socket's buffer (the child, busy sending that frame, reads nothing meanwhile): a
  // larger one is not sent and false returned; receive() first and send it again. Jobs
  // are a few kB. Throws RenderError if the child ended.
  bool send(const FrameJob& job);
  int in_flight() const { return in_flight_; }
  // The frame of the oldest job sent and not yet received, into `out` (reusing its
  // memory). Throws RenderError with the child's error, or if the child ended.
  void receive(DrawnFrame& out);

  // CPU time the child has used so far [s] (its /proc stat; 0 where that cannot be read).
  double cpu_s() const;

  // GL_RENDERER of the child's context.
  const std::string& renderer_name() const { return renderer_name_; }

 private:
  void close_and_wait();

  static constexpr std::size_t kSendAheadBytes = 64 * 1024;   // Linux's smallest socket buffer is larger

  int socket_ = -1;
  int in_flight_ = 0;   // jobs sent whose frames are not received yet
  pid_t pid_ = -1;
  std::string renderer_name_;
  io::ByteWriter job_bytes_;
  std::string message_bytes_;   // a message other than a frame (readiness, an error)
};

}  // namespace pronk::app
