#include "render/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pronk::render {

Image downscale(const Image& image, int width) {
  if (image.empty() || width >= image.width || width < 1) return image;
  const int height = std::max(1, static_cast<int>(std::lround(double(image.height) * width / image.width)));
  Image out(width, height);
  for (int y = 0; y < height; ++y) {
    const int y0 = y * image.height / height, y1 = std::max(y0 + 1, (y + 1) * image.height / height);
    for (int x = 0; x < width; ++x) {
      const int x0 = x * image.width / width, x1 = std::max(x0 + 1, (x + 1) * image.width / width);
      unsigned sum[3] = {0, 0, 0};
      for (int sy = y0; sy < y1; ++sy)
        for (int sx = x0; sx < x1; ++sx) {
          const std::uint8_t* p = image.pixel(sx, sy);
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      const unsigned n = unsigned((y1 - y0) * (x1 - x0));
      std::uint8_t* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + n / 2) / n);
    }
  }
  return out;
}

Image contact_sheet(const std::vector<Image>& frames, int columns, int tile_width, int gap) {
  if (frames.empty()) throw RenderError("a contact sheet needs at least one frame");
  for (const Image& f : frames)
    if (f.width != frames[0].width || f.height != frames[0].height || f.empty())
      throw RenderError("the frames of a contact sheet must all have the same size");
  columns = std::clamp(columns, 1, static_cast<int>(frames.size()));
  const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
  std::vector<Image> tiles;
  tiles.reserve(frames.size());
  for (const Image& f : frames) tiles.push_back(downscale(f, tile_width));
  const int tw = tiles[0].width, th = tiles[0].height;
  Image sheet(columns * tw + (columns + 1) * gap, rows * th + (rows + 1) * gap);
  std::fill(sheet.rgb.begin(), sheet.rgb.end(), std::uint8_t{255});
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const int cx = gap + static_cast<int>(i % columns) * (tw + gap), cy = gap + static_cast<int>(i / columns) * (th + gap);
    for (int y = 0; y < th; ++y) std::copy_n(tiles[i].pixel(0, y), tw * 3, sheet.pixel(cx, cy + y));
  }
  return sheet;
}

std::vector<int> contact_sheet_picks(int total, int count) {
  std::vector<int> picks;
  if (total <= 0 || count <= 0) return picks;
  count = std::min(count, total);
  for (int i = 0; i < count; ++i)
    picks.push_back(count == 1 ? 0 : static_cast<int>(std::lround(double(i) * (total - 1) / (count - 1))));
  return picks;
}

}  // namespace pronk::render
