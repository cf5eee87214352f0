#include "gui/draw_data_merge.h"

#include <glad/gl.h>

#include <cstdint>
#include <cstring>

namespace pronk::gui {

DrawDataMerger::DrawDataMerger() : list_(ImGui::GetDrawListSharedData()) { lists_[0] = &list_; }

ImDrawData* DrawDataMerger::merge(const ImDrawData* src) {
  list_.CmdBuffer.resize(0);
  list_.VtxBuffer.resize(0);
  list_.IdxBuffer.resize(0);
  for (int n = 0; n < src->CmdListsCount; ++n) {
    const ImDrawList* l = src->CmdLists[n];
    // Indices stay relative to their list's vertices: each command's VtxOffset moves them
    // (the backend draws with glDrawElementsBaseVertex), so 16-bit indices suffice.
    const unsigned vtx_base = unsigned(list_.VtxBuffer.Size), idx_base = unsigned(list_.IdxBuffer.Size);
    for (const ImDrawCmd& c : l->CmdBuffer) {
      if (c.UserCallback != nullptr || c.ElemCount == 0) continue;
      ImDrawCmd m = c;
      m.VtxOffset += vtx_base;
      m.IdxOffset += idx_base;
      list_.CmdBuffer.push_back(m);
    }
    const int v0 = list_.VtxBuffer.Size, i0 = list_.IdxBuffer.Size;
    list_.VtxBuffer.resize(v0 + l->VtxBuffer.Size);
    list_.IdxBuffer.resize(i0 + l->IdxBuffer.Size);
    if (l->VtxBuffer.Size) std::memcpy(list_.VtxBuffer.Data + v0, l->VtxBuffer.Data, size_t(l->VtxBuffer.Size) * sizeof(ImDrawVert));
    if (l->IdxBuffer.Size) std::memcpy(list_.IdxBuffer.Data + i0, l->IdxBuffer.Data, size_t(l->IdxBuffer.Size) * sizeof(ImDrawIdx));
  }
  data_ = *src;
  data_.CmdLists = lists_;
  data_.CmdListsCount = 1;
  data_.TotalVtxCount = list_.VtxBuffer.Size;
  data_.TotalIdxCount = list_.IdxBuffer.Size;
  return &data_;
}

void use_nearest_font_filter() {
  const auto tex = static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  if (!tex) return;
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
}

}  // namespace pronk::gui
