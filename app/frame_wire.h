#pragma once
// The bytes of a FrameJob and of a DrawnFrame, as `pronk render` sends them to its drawing
// processes and back (frame_process.h). Both ends are the same program forked, so numbers
// travel in the machine's own layout (io/byte_wire.h); what a decoder reads past the end
// of its message is an error, not a guess.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "frame_job.h"
#include "io/byte_wire.h"
#include "model/robot_model.h"

namespace pronk::app {

// Appends the job to `w`.
void encode_job(const FrameJob& job, io::ByteWriter& w);
// `robot` is the model a scene with a robot draws (the processes' copy of the parent's:
// a scene's robot pointer does not cross). Throws RenderError for a short or malformed
// message. job.info.strip is left for the drawer to set.
void decode_job(std::string_view bytes, const model::RobotModel* robot, FrameJob& job);

// A drawn frame travels as this header followed by its pixel buffers, sent from and
// received into the frame's own vectors (a 1280x720 frame is 1.4 MB: no copies on the way).
struct FrameHeader {
  int index = -1;
  int yuv_width = 0, yuv_height = 0;
  int image_width = 0, image_height = 0;
  int snapshot_width = 0, snapshot_height = 0;
};
FrameHeader header_of(const DrawnFrame& frame);
// Sizes `frame`'s buffers for `header` (reusing their memory). Throws RenderError for
// sizes that are negative, odd for yuv420p or beyond OffscreenContext::kMaxSize.
void shape_frame(const FrameHeader& header, DrawnFrame& frame);
// The frame's pixel buffers in the order they travel: y, u, v, image, snapshot.
struct Span {
  std::uint8_t* data;
  std::size_t size;
};
std::vector<Span> frame_buffers(DrawnFrame& frame);

}  // namespace pronk::app
