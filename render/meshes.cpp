#include "render/meshes.h"

#include <cmath>
#include <numbers>

namespace pronk::render {

namespace {

struct Builder {
  MeshData mesh;
  std::uint32_t vertex(float x, float y, float z, float nx, float ny, float nz) {
    mesh.vertices.insert(mesh.vertices.end(), {x, y, z, nx, ny, nz});
    return static_cast<std::uint32_t>(mesh.vertices.size() / 6 - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { mesh.indices.insert(mesh.indices.end(), {a, b, c}); }
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // A flat disc of radius 1 at height z facing +z (up = true) or -z.
  void disc(int slices, float z, bool up) {
    const float n = up ? 1.0f : -1.0f;
    const std::uint32_t centre = vertex(0, 0, z, 0, 0, n);
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.vertices.size() / 6);
    for (int i = 0; i <= slices; ++i) {
      const double a = 2 * std::numbers::pi * i / slices;
      vertex(float(std::cos(a)), float(std::sin(a)), z, 0, 0, n);
    }
    for (int i = 0; i < slices; ++i) {
      if (up)
        triangle(centre, first + i, first + i + 1);
      else
        triangle(centre, first + i + 1, first + i);
    }
  }
};

}  // namespace

MeshData make_box() {
  Builder b;
  // One face per axis and sign; corners ordered counter-clockwise seen from outside.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      float n[3] = {0, 0, 0};
      n[axis] = float(sign);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint32_t ids[4];
      const float us[4] = {-0.5f, 0.5f, 0.5f, -0.5f}, vs[4] = {-0.5f, -0.5f, 0.5f, 0.5f};
      for (int k = 0; k < 4; ++k) {
        float p[3];
        p[axis] = 0.5f * sign;
        p[u] = us[k];
        p[v] = vs[k];
        ids[k] = b.vertex(p[0], p[1], p[2], n[0], n[1], n[2]);
      }
      if (sign > 0)
        b.quad(ids[0], ids[1], ids[2], ids[3]);
      else
        b.quad(ids[0], ids[3], ids[2], ids[1]);
    }
  }
  return b.mesh;
}

MeshData make_sphere(int slices, int stacks) {
  Builder b;
  for (int j = 0; j <= stacks; ++j) {
    const double polar = std::numbers::pi * j / stacks;  // 0 at +z
    for (int i = 0; i <= slices; ++i) {
      const double az = 2 * std::numbers::pi * i / slices;
      const float x = float(std::sin(polar) * std::cos(az)), y = float(std::sin(polar) * std::sin(az)),
                  z = float(std::cos(polar));
      b.vertex(x, y, z, x, y, z);
    }
  }
  const int row = slices + 1;
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const std::uint32_t a = j * row + i, c = (j + 1) * row + i;
      b.quad(a, c, c + 1, a + 1);
    }
  return b.mesh;
}

MeshData make_cylinder(int slices) {
  Builder b;
  const std::uint32_t first = 0;
  for (int i = 0; i <= slices; ++i) {
    const double a = 2 * std::numbers::pi * i / slices;
    const float c = float(std::cos(a)), s = float(std::sin(a));
    b.vertex(c, s, -0.5f, c, s, 0);
    b.vertex(c, s, 0.5f, c, s, 0);
  }
  for (int i = 0; i < slices; ++i) {
    const std::uint32_t lo = first + 2 * i, hi = lo + 1;
    b.quad(lo, lo + 2, hi + 2, hi);
  }
  b.disc(slices, 0.5f, true);
  b.disc(slices, -0.5f, false);
  return b.mesh;
}

MeshData make_cone(int slices) {
  Builder b;
  // The side normal leans up by 45 degrees for a cone as tall as its radius.
  const float k = float(1 / std::sqrt(2.0));
  for (int i = 0; i <= slices; ++i) {
    const double a = 2 * std::numbers::pi * (i + 0.5) / slices;
    const double a0 = 2 * std::numbers::pi * i / slices;
    const float c = float(std::cos(a0)), s = float(std::sin(a0));
    b.vertex(c, s, 0, c * k, s * k, k);
    b.vertex(0, 0, 1, float(std::cos(a)) * k, float(std::sin(a)) * k, k);
  }
  for (int i = 0; i < slices; ++i) b.triangle(2 * i, 2 * i + 2, 2 * i + 1);
  b.disc(slices, 0, false);
  return b.mesh;
}

}  // namespace pronk::render
