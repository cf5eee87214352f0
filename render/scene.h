#pragma once
// Scene: a plain description of one frame to draw — the robot posed by its base pose and
// joint angles, the terrain, and optional contact-force arrows and foot trails. The
// renderer reads nothing else, so the GUI, replays and `pronk render` can all fill it
// from whatever they hold (see scene_from_state.h for a simulation state).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/robot_model.h"
#include "sim/world.h"

namespace pronk::render {

// An arrow from `origin` along `vector` (both world, metres), e.g. a contact force scaled
// to a length.
struct Arrow {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  Eigen::Vector4f rgba{0.15f, 0.75f, 0.30f, 1.0f};
};

// A polyline through world points, oldest first, drawn as a thin tube whose colour fades
// from the background at the oldest point to `rgba` at the newest.
struct Trail {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector4f rgba{0.2f, 0.4f, 0.9f, 1.0f};
};

struct Scene {
  const model::RobotModel* robot = nullptr;  // nullptr draws no robot
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();
  model::JointVector q = model::JointVector::Zero();
  std::vector<sim::TerrainBox> terrain;
  std::vector<Arrow> arrows;
  std::vector<Trail> trails;
};

}  // namespace pronk::render
