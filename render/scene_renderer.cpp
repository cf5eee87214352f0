#include "render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/gl_program.h"
#include "render/scene_batch.h"
#include "render/scene_shaders.h"

namespace pronk::render {

namespace {

using Eigen::Matrix3f;
using Eigen::Matrix4f;
using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

// Towards the sun: high, from the front left, so shadows fall behind and to the right of
// a robot walking along +x and stay visible from the default three-quarter view.
const Vector3f kSunDirection = Vector3f(0.45f, 0.55f, 1.0f).normalized();

// Fog and the sky meet in this colour at the horizon.
const Vector3f kHorizon(0.82f, 0.87f, 0.93f);
const Vector3f kZenith(0.36f, 0.55f, 0.83f);
// Light, linear RGB: the sun, the sky's light from above, the ground's bounce from below.
const Vector3f kSunLight = Vector3f(1.0f, 0.96f, 0.88f) * 0.95f;
const Vector3f kSkyLight = Vector3f(0.55f, 0.65f, 0.80f) * 0.62f;
const Vector3f kBounceLight = Vector3f(0.45f, 0.42f, 0.38f) * 0.38f;
// Ground albedo, sRGB: the two checker tiles and the metre lines.
const Vector3f kLightTile(0.84f, 0.83f, 0.80f), kDarkTile(0.71f, 0.72f, 0.71f), kLineColor(0.56f, 0.57f, 0.58f);

// The shaders' gamma-2 lighting of a horizontal surface, for the ground's colours.
Vector3f lit_ground(const Vector3f& albedo, bool in_sun) {
  const Vector3f light = in_sun ? Vector3f(kSkyLight + kSunLight * kSunDirection.z()) : kSkyLight;
  return albedo.array().square().cwiseProduct(light.array()).min(1.0f).sqrt().matrix();
}

// A dome of unit radius around the origin with the sky gradient in the normal slot:
// rings from below the horizon (where the ground's fogged edge meets it) to the top.
MeshData make_sky_dome() {
  constexpr int kSlices = 48;
  const float elevations_deg[] = {-10, -0.5f, 0, 1.5f, 4, 8, 14, 22, 32, 45, 60, 75, 90};
  MeshData m;
  for (float el_deg : elevations_deg) {
    const float el = el_deg * float(M_PI) / 180.0f;
    const float up = std::sqrt(std::max(0.0f, std::sin(el)));
    const Vector3f c = kHorizon + (kZenith - kHorizon) * up;
    for (int i = 0; i <= kSlices; ++i) {
      const float az = 2.0f * float(M_PI) * i / kSlices;
      m.vertices.insert(m.vertices.end(),
                        {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el), c.x(), c.y(), c.z()});
    }
  }
  const int rows = int(std::size(elevations_deg)), row = kSlices + 1;
  for (int j = 0; j + 1 < rows; ++j)
    for (int i = 0; i < kSlices; ++i) {
      const std::uint32_t a = j * row + i, b = a + 1, c = a + row, e = c + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, c});
    }
  return m;
}

// Vertex array and buffers of one indexed mesh with a given layout.
struct GpuMesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
  std::size_t vbo_bytes = 0, ebo_bytes = 0;  // storage allocated (the batch's)

  // Six floats per vertex (position, normal or colour) for the static meshes.
  void upload_static(const MeshData& data) {
    create();
    glBufferData(GL_ARRAY_BUFFER, data.vertices.size() * sizeof(float), data.vertices.data(), GL_STATIC_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, data.indices.size() * sizeof(std::uint32_t), data.indices.data(),
                 GL_STATIC_DRAW);
    attribute(0, 3, 6, 0);
    attribute(1, 3, 6, 3);
    glBindVertexArray(0);
    index_count = static_cast<GLsizei>(data.indices.size());
  }
  // The per-frame scene batch: position, normal, colour and gloss. The buffers keep their
  // storage from frame to frame (new storage every frame costs llvmpipe fresh pages).
  void upload_batch(const SceneBatch& b) {
    create();
    const std::size_t vbytes = b.vertices.size() * sizeof(float), ibytes = b.indices.size() * sizeof(std::uint32_t);
    if (vbytes > vbo_bytes) {
      vbo_bytes = vbytes + vbytes / 2;
      glBufferData(GL_ARRAY_BUFFER, vbo_bytes, nullptr, GL_DYNAMIC_DRAW);
    }
    if (ibytes > ebo_bytes) {
      ebo_bytes = ibytes + ibytes / 2;
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, ebo_bytes, nullptr, GL_DYNAMIC_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, vbytes, b.vertices.data());
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, ibytes, b.indices.data());
    constexpr int n = SceneBatch::kFloatsPerVertex;
    attribute(0, 3, n, 0);
    attribute(1, 3, n, 3);
    attribute(2, 4, n, 6);
    glBindVertexArray(0);
    index_count = static_cast<GLsizei>(b.indices.size());
  }
  void draw(GLsizei count) const {
    if (count <= 0) return;
    glBindVertexArray(vao);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }
  void draw() const { draw(index_count); }
  void release() {
    if (vao) {
      glDeleteVertexArrays(1, &vao);
      glDeleteBuffers(1, &vbo);
      glDeleteBuffers(1, &ebo);
    }
    vao = vbo = ebo = 0;
  }

 private:
  void create() {
    if (!vao) {
      glGenVertexArrays(1, &vao);
      glGenBuffers(1, &vbo);
      glGenBuffers(1, &ebo);
    }
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
  }
  static void attribute(GLuint index, int size, int stride_floats, int offset_floats) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride_floats * sizeof(float),
                          reinterpret_cast<void*>(static_cast<std::size_t>(offset_floats) * sizeof(float)));
  }
};

Matrix4f to_matrix(const Eigen::Isometry3d& pose, const Vector3d& scale) {
  Eigen::Affine3d m = pose * Eigen::Scaling(scale);
  return m.matrix().cast<float>();
}

}  // namespace

struct SceneRenderer::Impl {
  RenderSettings settings;
  GlProgram mesh_program, depth_program, ground_program, shadowed_ground_program, sky_program;
  UnitMeshes unit_meshes;
  SceneBatch batch;
  GpuMesh batch_mesh;  // refilled every frame
  GpuMesh ground;      // the unit square z = 0, scaled under the camera
  GpuMesh sky;         // the unit dome, scaled around the eye
  GLuint shadow_fbo = 0, shadow_texture = 0;
  GLuint msaa_fbo = 0, msaa_color = 0, msaa_depth = 0;
  int msaa_width = 0, msaa_height = 0;

  void make_shadow_map();
  void ensure_msaa(int width, int height);
  Matrix4f light_view_proj();
  float shadow_texel_m = 0.0f;  // size of a shadow-map texel on the ground, this frame
  // The shadow map's square projected along the sun onto the ground, as a ground pose.
  Eigen::Affine3d shadow_patch(const Matrix4f& light_vp) const;
  // The batch's pixel box on screen (x0, y0, x1, y1, GL window coordinates), with a
  // margin; false if it is empty or off screen.
  bool screen_box(const Matrix4f& view_proj, int width, int height, int box[4]) const;
};

SceneRenderer::SceneRenderer(const RenderSettings& settings) : impl_(std::make_unique<Impl>()) {
  if (!glCreateShader) throw RenderError("no OpenGL context is loaded: call load_gl first");
  Impl& d = *impl_;
  d.settings = settings;
  d.settings.shadow_map_size = std::clamp(d.settings.shadow_map_size, 256, 8192);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  d.settings.msaa_samples = std::clamp(d.settings.msaa_samples, 0, static_cast<int>(max_samples));
  d.mesh_program = GlProgram("mesh", shaders::kMeshVertex, shaders::kMeshFragment);
  d.depth_program = GlProgram("shadow depth", shaders::kDepthVertex, shaders::kDepthFragment);
  d.ground_program = GlProgram("ground", shaders::kGroundVertex,
                               (std::string(shaders::kGroundHeader) + shaders::kGroundBody).c_str());
  d.shadowed_ground_program = GlProgram("shadowed ground", shaders::kGroundVertex,
                                        (std::string(shaders::kShadowedGroundHeader) + shaders::kGroundBody).c_str());
  d.sky_program = GlProgram("sky", shaders::kSkyVertex, shaders::kSkyFragment);
  MeshData square;
  square.vertices = {-0.5f, -0.5f, 0, 0, 0, 1, 0.5f, -0.5f, 0, 0, 0, 1, 0.5f, 0.5f, 0, 0, 0, 1, -0.5f, 0.5f, 0, 0, 0, 1};
  square.indices = {0, 1, 2, 0, 2, 3};
  d.ground.upload_static(square);
  d.sky.upload_static(make_sky_dome());
  if (d.settings.shadows) d.make_shadow_map();
}

SceneRenderer::~SceneRenderer() {
  Impl& d = *impl_;
  d.batch_mesh.release();
  d.ground.release();
  d.sky.release();
  if (d.shadow_fbo) glDeleteFramebuffers(1, &d.shadow_fbo);
  if (d.shadow_texture) glDeleteTextures(1, &d.shadow_texture);
  if (d.msaa_fbo) glDeleteFramebuffers(1, &d.msaa_fbo);
  if (d.msaa_color) glDeleteRenderbuffers(1, &d.msaa_color);
  if (d.msaa_depth) glDeleteRenderbuffers(1, &d.msaa_depth);
}

const RenderSettings& SceneRenderer::settings() const { return impl_->settings; }

void SceneRenderer::set_msaa_samples(int samples) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int n = std::clamp(samples, 0, static_cast<int>(max_samples));
  if (n != impl_->settings.msaa_samples && impl_->msaa_fbo) {
    // The buffers' sample count changes: make them anew at the next multisampled frame.
    glDeleteFramebuffers(1, &impl_->msaa_fbo);
    glDeleteRenderbuffers(1, &impl_->msaa_color);
    glDeleteRenderbuffers(1, &impl_->msaa_depth);
    impl_->msaa_fbo = impl_->msaa_color = impl_->msaa_depth = 0;
    impl_->msaa_width = impl_->msaa_height = 0;
  }
  impl_->settings.msaa_samples = n;
}

void SceneRenderer::Impl::make_shadow_map() {
  const int n = settings.shadow_map_size;
  glGenTextures(1, &shadow_texture);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
  // Linear filtering with depth comparison gives 2x2 percentage-closer filtering per tap.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &shadow_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw RenderError("the shadow map framebuffer is incomplete");
}

void SceneRenderer::Impl::ensure_msaa(int width, int height) {
  if (msaa_fbo && msaa_width >= width && msaa_height >= height) return;
  width = std::max(width, msaa_width);
  height = std::max(height, msaa_height);
  if (!msaa_fbo) {
    glGenFramebuffers(1, &msaa_fbo);
    glGenRenderbuffers(1, &msaa_color);
    glGenRenderbuffers(1, &msaa_depth);
  }
  const int samples = settings.msaa_samples;
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("the multisampled framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
                      " is incomplete");
  msaa_width = width;
  msaa_height = height;
}

// An orthographic sun view fitted around the shadow casters: a square in the plane
// across the sun's rays that holds their footprint, so the map's texels are spent where
// shadows can fall (no other point can be in a caster's shadow). Its side is rounded up
// to 0.25 m and its centre to whole texels, so that shadow edges hold still while the
// legs move.
Matrix4f SceneRenderer::Impl::light_view_proj() {
  const Vector3f sun = kSunDirection;
  const Vector3f s = (-sun).cross(Vector3f::UnitZ()).normalized();
  const Vector3f u = s.cross(-sun);
  Eigen::Array3f lo = Eigen::Array3f::Constant(1e30f), hi = Eigen::Array3f::Constant(-1e30f);
  for (int v = 0; v < batch.caster_vertex_count; ++v) {
    const Eigen::Map<const Vector3f> p(&batch.vertices[std::size_t(v) * SceneBatch::kFloatsPerVertex]);
    const Eigen::Array3f c(s.dot(p), u.dot(p), sun.dot(p));
    lo = lo.min(c);
    hi = hi.max(c);
  }
  if (batch.caster_vertex_count == 0) lo = hi = Eigen::Array3f::Zero();
  const float max_side = float(settings.shadow_extent_m);
  const float side = std::min(max_side, std::ceil((std::max(hi.x() - lo.x(), hi.y() - lo.y()) + 0.1f) / 0.25f) * 0.25f);
  const float texel = side / settings.shadow_map_size;
  shadow_texel_m = texel;
  const float cs = std::round(0.5f * (lo.x() + hi.x()) / texel) * texel;
  const float cu = std::round(0.5f * (lo.y() + hi.y()) / texel) * texel;
  // Depth runs from just sunward of the highest caster down to the ground beneath.
  const float near_d = hi.z() + 0.5f, depth_range = std::max(near_d - std::min(lo.z(), 0.0f) + 1.0f, 1.0f);
  Matrix4f view = Matrix4f::Identity();
  view.block<1, 3>(0, 0) = s.transpose();
  view.block<1, 3>(1, 0) = u.transpose();
  view.block<1, 3>(2, 0) = sun.transpose();
  view(0, 3) = -cs;
  view(1, 3) = -cu;
  view(2, 3) = -near_d;
  Matrix4f proj = Matrix4f::Identity();
  proj(0, 0) = 2 / side;
  proj(1, 1) = 2 / side;
  proj(2, 2) = -2 / depth_range;
  proj(2, 3) = -1;
  return proj * view;
}

Eigen::Affine3d SceneRenderer::Impl::shadow_patch(const Matrix4f& light_vp) const {
  // Light clip (x, y) = (+-1, +-1) at any depth, followed along the sun down to z = 0.
  const Matrix4f inv = light_vp.inverse();
  auto ground_point = [&](float x, float y) {
    const Vector3f p = (inv * Eigen::Vector4f(x, y, 0, 1)).head<3>();
    return Vector3d((p - kSunDirection * (p.z() / kSunDirection.z())).cast<double>());
  };
  const Vector3d o = ground_point(0, 0), ex = ground_point(1, 0) - o, ey = ground_point(0, 1) - o;
  // Maps the unit square [-0.5, 0.5]^2 onto the parallelogram o +- ex +- ey.
  Eigen::Affine3d m = Eigen::Affine3d::Identity();
  m.linear().col(0) = 2 * ex;
  m.linear().col(1) = 2 * ey;
  m.linear().col(2) = Vector3d::UnitZ();
  m.translation() = o;
  return m;
}

bool SceneRenderer::Impl::screen_box(const Matrix4f& view_proj, int width, int height, int box[4]) const {
  if (batch.vertex_count() == 0) return false;
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int v = 0; v < batch.vertex_count(); ++v) {
    const Eigen::Map<const Vector3f> p(&batch.vertices[std::size_t(v) * SceneBatch::kFloatsPerVertex]);
    const Eigen::Vector4f c = view_proj * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
    if (c.w() < 1e-3f) {  // behind the eye: the box is the whole frame
      x0 = y0 = -1;
      x1 = y1 = 1;
      break;
    }
    x0 = std::min(x0, c.x() / c.w());
    x1 = std::max(x1, c.x() / c.w());
    y0 = std::min(y0, c.y() / c.w());
    y1 = std::max(y1, c.y() / c.w());
  }
  auto px = [](float ndc, int size) { return (ndc * 0.5f + 0.5f) * size; };
  box[0] = std::clamp(int(std::floor(px(x0, width))) - 2, 0, width);
  box[1] = std::clamp(int(std::floor(px(y0, height))) - 2, 0, height);
  box[2] = std::clamp(int(std::ceil(px(x1, width))) + 2, 0, width);
  box[3] = std::clamp(int(std::ceil(px(y1, height))) + 2, 0, height);
  return box[2] > box[0] && box[3] > box[1];
}

void SceneRenderer::render(const Scene& scene, const Camera& camera, int width, int height) {
  if (width < 1 || height < 1)
    throw RenderError("cannot render a frame of " + std::to_string(width) + "x" + std::to_string(height) + " pixels");
  Impl& d = *impl_;
  GLint target_fbo = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target_fbo);

  build_scene_batch(scene, d.unit_meshes, d.batch);
  d.batch_mesh.upload_batch(d.batch);
  const auto casters = static_cast<GLsizei>(d.batch.caster_index_count);
  const bool shadows = d.settings.shadows && d.shadow_fbo && casters > 0;
  const Matrix4f light_vp = d.light_view_proj();

  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  if (shadows) {
    glBindFramebuffer(GL_FRAMEBUFFER, d.shadow_fbo);
    glViewport(0, 0, d.settings.shadow_map_size, d.settings.shadow_map_size);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    // Back faces in the map keep lit front faces from shadowing themselves (acne).
    glCullFace(GL_FRONT);
    d.depth_program.use();
    d.depth_program.set("uLightViewProj", light_vp);
    d.batch_mesh.draw(casters);
  }
  glCullFace(GL_BACK);

  const Matrix4f view = camera.view_matrix();
  const Matrix4f view_proj = camera.projection_matrix(double(width) / height) * view;
  const Vector3f eye = camera.eye().cast<float>();
  auto set_lighting = [&](const GlProgram& p) {
    p.set("uViewProj", view_proj);
    p.set("uSunDir", kSunDirection);
    p.set("uShadows", shadows ? 1 : 0);
    p.set("uShadowTexel", 1.0f / d.settings.shadow_map_size);
    p.set("uShadowMap", 0);
    p.set("uLightViewProj", light_vp);
    p.set("uEye", eye);
    p.set("kSun", kSunLight);
    p.set("kSky", kSkyLight);
    p.set("kBounce", kBounceLight);
  };
  const Eigen::Vector4f depth_plane = -view.row(2).transpose();
  auto set_ground = [&](const GlProgram& p) {
    set_lighting(p);
    p.set("uDepthPlane", depth_plane);
    p.set("uTile", 0.5f);
    p.set("uHorizon", kHorizon);
    p.set("uLightTile", lit_ground(kLightTile, true));
    p.set("uDarkTile", lit_ground(kDarkTile, true));
    p.set("uLine", lit_ground(kLineColor, true));
    p.set("uShade", Vector3f(lit_ground(Vector3f::Ones(), false).cwiseQuotient(lit_ground(Vector3f::Ones(), true))));
  };
  const Eigen::Affine3d patch = shadows ? d.shadow_patch(light_vp) : Eigen::Affine3d::Identity();
  Eigen::Isometry3d ground_pose = Eigen::Isometry3d::Identity();
  ground_pose.translation() = Vector3d(std::round(camera.target.x()), std::round(camera.target.y()), 0.0);
  Eigen::Isometry3d sky_pose = Eigen::Isometry3d::Identity();
  sky_pose.translation() = camera.eye();

  // The colour passes into the bound framebuffer, near to far so that early depth tests
  // spare the ground and sky behind the robot. The sky covers every pixel the rest
  // leaves, so only depth needs clearing.
  auto draw_passes = [&]() {
    // Stencil with depth: clearing depth alone in a depth-stencil buffer makes llvmpipe
    // mask every word instead of filling the buffer.
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadows ? d.shadow_texture : 0);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glEnable(GL_CULL_FACE);
    d.mesh_program.use();
    set_lighting(d.mesh_program);
    d.mesh_program.set("uNormalOffset", 2.0f * d.shadow_texel_m);
    d.batch_mesh.draw();

    // The ground: first the patch the shadow map covers, with shadow lookups; then the
    // rest, a 300 m square past the fog, pushed back a little in depth so that it loses
    // against the patch where they overlap.
    glDisable(GL_CULL_FACE);
    if (shadows) {
      d.shadowed_ground_program.use();
      set_ground(d.shadowed_ground_program);
      d.shadowed_ground_program.set("uModel", Matrix4f(patch.matrix().cast<float>()));
      d.ground.draw();
    }
    d.ground_program.use();
    set_ground(d.ground_program);
    d.ground_program.set("uModel", to_matrix(ground_pose, Vector3d(300, 300, 1)));
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 4.0f);
    d.ground.draw();
    glDisable(GL_POLYGON_OFFSET_FILL);

    // The sky last, just inside the far plane, only where nothing else is.
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    d.sky_program.use();
    d.sky_program.set("uModel", to_matrix(sky_pose, Vector3d::Constant(350.0)));
    d.sky_program.set("uViewProj", view_proj);
    d.sky.draw();
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
  };

  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
  glViewport(0, 0, width, height);
  draw_passes();

  // Multisampling costs llvmpipe about as much again as the whole frame, so it is spent
  // only where edges are: the box around the scene's meshes on screen is drawn again
  // multisampled and resolved over the frame. The ground and sky need none (the checker
  // is filtered in its shader, the sky is smooth), and they match across the box's edge.
  int box[4];
  if (d.settings.msaa_samples > 1 && d.screen_box(view_proj, width, height, box)) {
    // A buffer the size of the box (grown in 64-pixel steps), the frame's viewport moved
    // so the box lands in it: llvmpipe's cost of multisampling follows the buffer's size.
    const int bw = box[2] - box[0], bh = box[3] - box[1];
    d.ensure_msaa((bw + 63) / 64 * 64, (bh + 63) / 64 * 64);
    glBindFramebuffer(GL_FRAMEBUFFER, d.msaa_fbo);
    glViewport(-box[0], -box[1], width, height);
    draw_passes();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.msaa_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
    glBlitFramebuffer(0, 0, bw, bh, box[0], box[1], box[2], box[3], GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glViewport(0, 0, width, height);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target_fbo));
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace pronk::render
