#pragma once
// Unit meshes the scene is built from, as plain vertex arrays (position, normal),
// scaled and placed by a model matrix when drawn. Internal to pronk_render.
#include <cstdint>
#include <vector>

namespace pronk::render {

struct MeshData {
  std::vector<float> vertices;         // x y z nx ny nz per vertex
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  int vertex_count() const { return static_cast<int>(vertices.size() / 6); }
};

MeshData make_box();                         // [-0.5, 0.5]^3, flat faces
MeshData make_sphere(int slices, int stacks);  // radius 1, smooth
MeshData make_cylinder(int slices);          // radius 1, z in [-0.5, 0.5], capped
MeshData make_cone(int slices);              // base radius 1 at z = 0, tip at z = 1, capped

}  // namespace pronk::render
