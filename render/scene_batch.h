#pragma once
// SceneBatch: every mesh of a Scene (robot shapes, terrain boxes, force arrows, foot
// trails) transformed to world space into one vertex array, so that a frame is one draw
// call per pass. On llvmpipe each draw call costs about as much as shading a big part of
// the robot, so batching on the CPU is the cheaper side. Internal to pronk_render.
#include <cstdint>
#include <vector>

#include "render/meshes.h"
#include "render/scene.h"

namespace pronk::render {

struct SceneBatch {
  static constexpr int kFloatsPerVertex = 10;  // position 3, normal 3, sRGB colour 3, gloss 1
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  // Indices [0, caster_index_count) cast shadows (robot, terrain); the rest (arrows,
  // trails) are annotations that do not.
  std::size_t caster_index_count = 0;
  int caster_vertex_count = 0;  // the casters' vertices come first too

  int vertex_count() const { return static_cast<int>(vertices.size() / kFloatsPerVertex); }
};

// The unit meshes a batch is built from, made once.
struct UnitMeshes {
  MeshData box, sphere, cylinder, cone;
  UnitMeshes();
};

// Refills `batch` (keeping its capacity) with the scene.
void build_scene_batch(const Scene& scene, const UnitMeshes& meshes, SceneBatch& batch);

}  // namespace pronk::render
