#pragma once
// YuvFrame: a video frame in H.264's yuv420p (BT.601, limited range: what libswscale
// makes of RGB by default), converted straight from OSMesa's RGBA buffer. `pronk render`
// converts on its drawing threads, so the encoder thread only encodes, and the RGBA to
// RGB copy and swscale's pass over every frame are saved.
#include <cstdint>
#include <vector>

#include "render/image.h"

namespace pronk::render {

struct YuvFrame {
  int width = 0, height = 0;     // both even
  std::vector<std::uint8_t> y;   // width x height
  std::vector<std::uint8_t> u, v;  // (width / 2) x (height / 2), each the mean of a 2x2 block

  bool empty() const { return width <= 0 || height <= 0; }
};

// Converts a width x height RGBA picture stored bottom row first (OpenGL's order) into
// `out`, top row first, reusing its memory. Throws RenderError for odd or non-positive sizes.
void rgba_bottom_up_to_yuv420(const std::uint8_t* rgba, int width, int height, YuvFrame& out);
// The same from an RGB Image (top row first).
void rgb_to_yuv420(const Image& image, YuvFrame& out);

}  // namespace pronk::render
