#pragma once
// Contact sheets: several frames of a video as thumbnails in one PNG, for a quick look
// in CI logs and docs without a video player.
#include <vector>

#include "render/image.h"

namespace pronk::render {

// Shrinks an image to `width` pixels wide (height in proportion, at least 1) by averaging
// the source pixels each target pixel covers. Returns a copy if width is not smaller.
Image downscale(const Image& image, int width);

// Lays the frames out in a grid of `columns`, left to right and top to bottom, each
// scaled to `tile_width` pixels wide, with a `gap` of white between them. All frames must
// have the same size. Throws RenderError for no frames or mixed sizes.
Image contact_sheet(const std::vector<Image>& frames, int columns, int tile_width, int gap = 4);

// Which of `total` frames a sheet of `count` shows: evenly spaced, first and last included.
std::vector<int> contact_sheet_picks(int total, int count);

}  // namespace pronk::render
