#pragma once
// OffscreenContext: a headless OpenGL 3.3+ core context (OSMesa, Mesa's llvmpipe) with a
// width x height RGBA buffer as its default framebuffer. Needs no display or X server.
// Constructing it makes it current on the calling thread and loads the GL functions.
#include <memory>

#include "render/image.h"
#include "render/render_error.h"

namespace pronk::render {

class OffscreenContext {
 public:
  // Throws RenderError if OSMesa cannot create a 3.3 core context of that size.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }

  // Waits for the GL commands issued so far and returns the default framebuffer (what
  // has been drawn into framebuffer 0).
  Image read_pixels();
  // The same into an existing image of the right size (no allocation per frame).
  void read_pixels(Image& out);
  // Waits for the GL commands issued so far and returns the default framebuffer as it
  // is: RGBA, bottom row first, width() * height() * 4 bytes, valid until the next draw.
  const unsigned char* finish_rgba();

  // Whether this process has tried to make a context. Once it has, llvmpipe has threads
  // (a shader cache's, rasterizers') whose locks a fork would copy without the threads
  // that release them: a child forked after that must not use OSMesa (frame_process.h).
  static bool made_in_this_process();

  // Largest width or height accepted by the constructor.
  static constexpr int kMaxSize = 8192;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace pronk::render
