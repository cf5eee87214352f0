#include "render/offscreen_context.h"

// glad first: it provides the GL types and GLAPI, and keeps osmesa.h from pulling in GL/gl.h.
#include <glad/gl.h>
#include <GL/osmesa.h>

#include <atomic>
#include <cstring>
#include <string>
#include <vector>

#include "render/gl_loader.h"

namespace pronk::render {

namespace {
std::atomic<bool> g_context_made{false};
}  // namespace

bool OffscreenContext::made_in_this_process() { return g_context_made.load(); }

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, the context's default framebuffer
};

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
    throw RenderError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside 1.." + std::to_string(kMaxSize) + " pixels per side");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  g_context_made = true;   // from here on llvmpipe may have threads and locks of its own
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
  impl_->buffer.resize(static_cast<std::size_t>(width) * height * 4);
  make_current();
  load_gl(reinterpret_cast<GetProcAddress>(&OSMesaGetProcAddress));
}

OffscreenContext::~OffscreenContext() {
  if (impl_->context) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("OSMesa could not make its context current");
}

Image OffscreenContext::read_pixels() {
  Image image(width_, height_);
  read_pixels(image);
  return image;
}

const unsigned char* OffscreenContext::finish_rgba() {
  // OSMesa's contract: once glFinish returns, the frame is in the buffer we gave it
  // (RGBA, rows bottom-up). Reading it there saves the copy glReadPixels would make.
  glFinish();
  return impl_->buffer.data();
}

void OffscreenContext::read_pixels(Image& out) {
  if (out.width != width_ || out.height != height_) out = Image(width_, height_);
  finish_rgba();
  for (int y = 0; y < height_; ++y) {
    const unsigned char* src = &impl_->buffer[static_cast<std::size_t>(height_ - 1 - y) * width_ * 4];
    unsigned char* dst = out.pixel(0, y);
    // Four bytes in, four out, advancing the output by three: each copy's fourth byte
    // is overwritten by the next pixel, all but the row's last, copied by itself.
    for (int x = 0; x + 1 < width_; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
    std::memcpy(dst + 3 * (width_ - 1), src + 4 * (width_ - 1), 3);
  }
}

}  // namespace pronk::render
