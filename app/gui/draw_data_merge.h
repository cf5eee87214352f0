#pragma once
// One ImDrawList for a whole frame. Dear ImGui 1.86's OpenGL3 backend uploads each window's
// draw list into the same buffer with glBufferSubData; Mesa's llvmpipe then has to finish
// rasterizing everything queued before each upload, so a frame with twenty windows is
// rasterized in twenty passes (about 40 ms at 1280x720 on two cores). Handing the backend
// a single merged list makes it one upload and one pass.
#include <imgui.h>

namespace pronk::gui {

class DrawDataMerger {
 public:
  DrawDataMerger();
  // The frame's draw data as one command list (valid until the next merge).
  ImDrawData* merge(const ImDrawData* source);

 private:
  ImDrawList list_;
  ImDrawList* lists_[1];
  ImDrawData data_;
};

// Samples the font atlas without filtering. The glyphs are baked 1:1 and snapped to whole
// pixels (gui_style.cpp), so the text looks the same, and llvmpipe fills the windows'
// pixels (all of which read the atlas) about a fifth faster. Call once the OpenGL3
// backend has made the atlas texture (after its first NewFrame).
void use_nearest_font_filter();

}  // namespace pronk::gui
