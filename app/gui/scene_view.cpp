#include "gui/scene_view.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstdint>

#include "render/render_error.h"
#include "render/scene_renderer.h"

namespace pronk::gui {

struct SceneView::Impl {
  std::unique_ptr<render::SceneRenderer> renderer;
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0;
  bool shadows = true;

  void resize(int w, int h) {
    if (!fbo) {
      glGenFramebuffers(1, &fbo);
      glGenTextures(1, &color);
      glGenRenderbuffers(1, &depth);
    }
    glBindTexture(GL_TEXTURE_2D, color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) throw render::RenderError("the viewport's framebuffer is incomplete");
    width = w;
    height = h;
  }
};

SceneView::SceneView() : impl_(std::make_unique<Impl>()) {}

SceneView::~SceneView() {
  Impl& d = *impl_;
  d.renderer.reset();
  if (d.fbo) glDeleteFramebuffers(1, &d.fbo);
  if (d.color) glDeleteTextures(1, &d.color);
  if (d.depth) glDeleteRenderbuffers(1, &d.depth);
}

void SceneView::render(const render::Scene& scene, const render::Camera& camera, int width, int height) {
  Impl& d = *impl_;
  width = std::max(width, 1);
  height = std::max(height, 1);
  if (!d.renderer) {
    render::RenderSettings settings;
    // Multisampled edges cost llvmpipe most of a frame: the live view goes without them
    // to keep 60 frames a second (screenshots of the window show the same picture).
    settings.msaa_samples = 0;
    settings.shadows = d.shadows;
    d.renderer = std::make_unique<render::SceneRenderer>(settings);
  }
  if (width != d.width || height != d.height) d.resize(width, height);
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, d.fbo);
  d.renderer->render(scene, camera, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void SceneView::blit_to(int x, int y) const {
  const Impl& d = *impl_;
  if (!d.fbo) return;
  GLint draw_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, d.fbo);
  glBlitFramebuffer(0, 0, d.width, d.height, x, y, x + d.width, y + d.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw_fbo));
}

void SceneView::set_shadows(bool on) {
  if (on == impl_->shadows) return;
  impl_->shadows = on;
  impl_->renderer.reset();  // made again with the new settings at the next render
}

bool SceneView::shadows() const { return impl_->shadows; }

void* SceneView::texture_id() const { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(impl_->color)); }
int SceneView::width() const { return impl_->width; }
int SceneView::height() const { return impl_->height; }

}  // namespace pronk::gui
