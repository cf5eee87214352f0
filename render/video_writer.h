#pragma once
// VideoWriter: an MP4 file of H.264 (libx264, yuv420p) through libavformat and
// libavcodec; RGB frames are converted by render/yuv_frame.h. The file is written under a temporary name next to the final path and
// renamed by finish(); a writer destroyed before finish() leaves no file behind.
#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"
#include "render/render_error.h"
#include "render/yuv_frame.h"

namespace pronk::render {

struct VideoSettings {
  int width = 1280, height = 720;  // both even (yuv420p halves the chroma planes)
  int fps = 30;
  int crf = 20;                    // x264 constant quality: lower is better, 0..51
  std::string preset = "veryfast"; // x264 speed preset
  std::string x264_params;         // extra x264 options "key=value:key=value", may be empty
};

class VideoWriter {
 public:
  // Throws RenderError for odd or non-positive sizes, a bad frame rate, a path that cannot
  // be written, or an encoder that cannot be opened.
  VideoWriter(const std::filesystem::path& path, const VideoSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one frame of the writer's size (on the writer's own thread: the frame is
  // copied, and an encoding error surfaces at a later add_frame or at finish).
  void add_frame(const Image& frame);
  // The same for a frame already in yuv420p (converted on the drawing threads).
  void add_frame(const YuvFrame& frame);
  // The same without a copy: the writer keeps `frame`'s memory and gives it an encoded
  // frame's in exchange (its contents then unspecified).
  void swap_in_frame(YuvFrame& frame);
  // Flushes the encoder, writes the MP4 index and moves the file into place.
  void finish();
  int frames_written() const;  // frames added so far

 private:
  void check_size(int width, int height) const;
  YuvFrame& next_slot();
  void queue_slot();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct VideoInfo {
  int width = 0, height = 0;
  double fps = 0;
  std::string codec;        // "h264"
  std::string pixel_format; // "yuv420p"
};

// Decodes every frame of a video file as RGB images (for tests and tools). Throws
// RenderError if the file cannot be opened or decoded.
std::vector<Image> decode_video(const std::filesystem::path& path, VideoInfo* info = nullptr);

}  // namespace pronk::render
