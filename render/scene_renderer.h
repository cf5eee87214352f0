#pragma once
// SceneRenderer: draws a Scene with OpenGL 3.3 core into the framebuffer bound when
// render() is called — a GLFW window's or an OSMesa buffer's. Sky gradient, a checker
// ground to the horizon, soft sun and sky light, a shadow map fitted to the shadow
// casters, and optionally multisampled edges. Needs a current context with the GL functions loaded
// (load_gl); all GL objects belong to that context.
#include <memory>

#include "render/camera.h"
#include "render/render_error.h"
#include "render/scene.h"

namespace pronk::render {

struct RenderSettings {
  bool shadows = true;
  int shadow_map_size = 512;    // texels per side of the shadow map
  double shadow_extent_m = 4.0; // the largest side of the square of ground it covers
  // Multisampled edges (0 or 1: none). llvmpipe pays about 60 % more per frame for 4x, so
  // it is drawn only over the meshes' box on screen; videos default to none.
  int msaa_samples = 4;
};

class SceneRenderer {
 public:
  explicit SceneRenderer(const RenderSettings& settings = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Draws the scene over the whole width x height viewport of the framebuffer bound now
  // (GL_DRAW_FRAMEBUFFER), leaving it bound. Throws RenderError for a bad size.
  void render(const Scene& scene, const Camera& camera, int width, int height);

  const RenderSettings& settings() const;
  // Multisampling for the following frames (0 or 1: none), e.g. for one snapshot.
  void set_msaa_samples(int samples);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pronk::render
