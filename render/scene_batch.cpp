#include "render/scene_batch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace pronk::render {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

const Vector4f kStepColor(0.60f, 0.65f, 0.72f, 1.0f);
const Vector4f kPlankColor(0.70f, 0.50f, 0.30f, 1.0f);

void append(SceneBatch& b, const MeshData& mesh, const Eigen::Affine3d& transform, const Vector4f& rgba, float gloss) {
  const Eigen::Matrix3f linear = transform.linear().cast<float>();
  const Eigen::Vector3f offset = transform.translation().cast<float>();
  // Normals take the inverse transpose, so non-uniform scaling keeps them perpendicular.
  const Eigen::Matrix3f normal_matrix = linear.inverse().transpose();
  const auto first = static_cast<std::uint32_t>(b.vertex_count());
  for (std::size_t v = 0; v < mesh.vertices.size(); v += 6) {
    const Vector3f p = linear * Vector3f(mesh.vertices[v], mesh.vertices[v + 1], mesh.vertices[v + 2]) + offset;
    const Vector3f n =
        (normal_matrix * Vector3f(mesh.vertices[v + 3], mesh.vertices[v + 4], mesh.vertices[v + 5])).normalized();
    b.vertices.insert(b.vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), rgba.x(), rgba.y(), rgba.z(), gloss});
  }
  for (std::uint32_t i : mesh.indices) b.indices.push_back(first + i);
}

Eigen::Affine3d scaled(const Eigen::Isometry3d& pose, const Vector3d& scale) { return pose * Eigen::Scaling(scale); }

void append_robot(const Scene& scene, const UnitMeshes& meshes, SceneBatch& b) {
  const model::RobotModel& robot = *scene.robot;
  std::array<std::array<Eigen::Isometry3d, 4>, model::kNumLegs> frames;
  for (int leg = 0; leg < model::kNumLegs; ++leg) frames[leg] = robot.leg_frames(leg, scene.q.segment<3>(3 * leg));
  for (const model::LinkGeometry& link : robot.geometry()) {
    // A link's frame is the frame of the joint that moves it (leg_frames' index = segment).
    const Eigen::Isometry3d link_pose =
        link.leg < 0 ? scene.base_pose : scene.base_pose * frames[link.leg][std::clamp(link.segment, 0, 2)];
    for (const model::Shape& s : link.visuals) {
      const Eigen::Isometry3d pose = link_pose * s.origin;
      switch (s.kind) {
        case model::Shape::Kind::Box:
          append(b, meshes.box, scaled(pose, s.size), s.rgba, 0.35f);
          break;
        case model::Shape::Kind::Sphere:
          append(b, meshes.sphere, scaled(pose, Vector3d::Constant(s.size.x())), s.rgba, 0.5f);
          break;
        case model::Shape::Kind::Cylinder:
          append(b, meshes.cylinder, scaled(pose, Vector3d(s.size.x(), s.size.x(), s.size.z())), s.rgba, 0.5f);
          break;
      }
    }
  }
}

void append_arrow(const Arrow& arrow, const UnitMeshes& meshes, SceneBatch& b) {
  const double length = arrow.vector.norm();
  if (!(length > 0.01) || !std::isfinite(length)) return;
  const Vector3d dir = arrow.vector / length;
  const double head = std::min(0.05, 0.4 * length), shaft = length - head;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), dir).toRotationMatrix();
  pose.translation() = arrow.origin + dir * (shaft / 2);
  append(b, meshes.cylinder, scaled(pose, Vector3d(0.007, 0.007, shaft)), arrow.rgba, 0.3f);
  pose.translation() = arrow.origin + dir * shaft;
  append(b, meshes.cone, scaled(pose, Vector3d(0.018, 0.018, head)), arrow.rgba, 0.3f);
}

// A thin tube: a ring of vertices around every point, coloured from the horizon's tone
// (oldest point) to the trail's colour (newest).
void append_trail(const Trail& trail, SceneBatch& b) {
  constexpr int kSides = 6;
  constexpr double kRadius = 0.0045;
  const Vector3f faded(0.80f, 0.82f, 0.86f);
  const auto& pts = trail.points;
  const int n = static_cast<int>(pts.size());
  if (n < 2) return;
  const auto first = static_cast<std::uint32_t>(b.vertex_count());
  for (int i = 0; i < n; ++i) {
    Vector3d tangent = pts[std::min(i + 1, n - 1)] - pts[std::max(i - 1, 0)];
    if (!(tangent.norm() > 1e-9)) tangent = Vector3d::UnitX();
    tangent.normalize();
    Vector3d side = tangent.cross(Vector3d::UnitZ());
    if (side.norm() < 1e-6) side = tangent.cross(Vector3d::UnitX());
    side.normalize();
    const Vector3d up = side.cross(tangent);
    const float age = float(i) / float(n - 1);  // 0 oldest .. 1 newest
    const Vector3f rgb = faded + (trail.rgba.head<3>() - faded) * age;
    for (int k = 0; k < kSides; ++k) {
      const double a = 2 * std::numbers::pi * k / kSides;
      const Vector3d normal = std::cos(a) * side + std::sin(a) * up;
      const Vector3d p = pts[i] + kRadius * normal;
      b.vertices.insert(b.vertices.end(), {float(p.x()), float(p.y()), float(p.z()), float(normal.x()),
                                           float(normal.y()), float(normal.z()), rgb.x(), rgb.y(), rgb.z(), 0.2f});
    }
  }
  for (int i = 0; i + 1 < n; ++i)
    for (int k = 0; k < kSides; ++k) {
      const std::uint32_t a = first + i * kSides + k, c = first + i * kSides + (k + 1) % kSides;
      b.indices.insert(b.indices.end(), {a, a + kSides, c + kSides, a, c + kSides, c});
    }
}

}  // namespace

UnitMeshes::UnitMeshes()
    : box(make_box()), sphere(make_sphere(28, 16)), cylinder(make_cylinder(28)), cone(make_cone(20)) {}

void build_scene_batch(const Scene& scene, const UnitMeshes& meshes, SceneBatch& b) {
  b.vertices.clear();
  b.indices.clear();
  if (scene.robot) append_robot(scene, meshes, b);
  for (const sim::TerrainBox& box : scene.terrain) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(box.center);
    pose.rotate(Eigen::AngleAxisd(box.yaw_rad, Vector3d::UnitZ()));
    append(b, meshes.box, scaled(pose, 2 * box.half_extents), box.is_plank ? kPlankColor : kStepColor, 0.1f);
  }
  b.caster_index_count = b.indices.size();
  b.caster_vertex_count = b.vertex_count();
  for (const Arrow& arrow : scene.arrows) append_arrow(arrow, meshes, b);
  for (const Trail& trail : scene.trails) append_trail(trail, b);
}

}  // namespace pronk::render
