#pragma once
// Image: an 8-bit RGB picture, top row first, as read back from a frame and written to
// PNG or video.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "render/render_error.h"

namespace pronk::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, rows top to bottom

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  bool empty() const { return width <= 0 || height <= 0; }
  std::uint8_t* pixel(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* pixel(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  bool operator==(const Image&) const = default;
};

// Writes a PNG. The file appears complete or not at all: it is written under a temporary
// name in the same folder and renamed. Throws RenderError naming the path on failure.
void write_png(const Image& image, const std::filesystem::path& path);
// Reads an 8-bit PNG (any channel count) as RGB. Throws RenderError on failure.
Image read_png(const std::filesystem::path& path);

}  // namespace pronk::render
