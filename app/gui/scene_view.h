#pragma once
// SceneView: the viewport's 3-D picture, drawn by render::SceneRenderer into a texture of
// the viewport's size that an ImGui window shows as an image. Needs the GL context current
// that it was first used with; no GL type appears here.
#include <cstdint>
#include <memory>

#include "render/camera.h"
#include "render/scene.h"

namespace pronk::gui {

class SceneView {
 public:
  SceneView();
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  // Sun shadows on or off (on by default); they cost llvmpipe a shadow pass per frame.
  void set_shadows(bool on);
  bool shadows() const;

  // Draws the scene into the texture, resized to width x height (at least 1 x 1).
  void render(const render::Scene& scene, const render::Camera& camera, int width, int height);
  // Copies the picture into the framebuffer bound now with its lower left corner at
  // (x, y) pixels from that framebuffer's lower left: a plain copy, far cheaper on
  // llvmpipe than drawing the texture as a quad.
  void blit_to(int x, int y) const;
  // The GL texture name (0 before the first render), as an ImTextureID.
  void* texture_id() const;
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pronk::gui
