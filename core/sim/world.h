#pragma once
// World: the simulation of one robot on flat ground with optional terrain, in one of two
// physics engines: Bullet (btMultiBody, double precision; the default) or MuJoCo, which
// cross-checks that a gait does not lean on one engine's contact model. One World per
// roll-out; nothing is shared between Worlds, so roll-outs can run on parallel threads and
// each is deterministic. No engine type reaches this header (sim/engine.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "model/robot_model.h"
#include "sim/engine_kind.h"

namespace pronk::sim {

using model::JointVector;
using model::kNumJoints;
using model::kNumLegs;
using model::Vec3;

struct WorldSettings {
  EngineKind engine = EngineKind::Bullet;
  double time_step_s = 0.001;         // fixed physics step
  double ground_friction = 0.8;
  double ground_restitution = 0.0;
  // The ground plane's height. Robots start with their feet at z = 0, so a lower plane
  // with a terrain platform under the start makes a step down.
  double ground_height_m = 0.0;
  Vec3 gravity{0.0, 0.0, -9.81};
  int solver_iterations = 10;
};

// A static box on the ground (a step, an obstacle) or a plank with its own friction.
struct TerrainBox {
  Vec3 center = Vec3::Zero();        // world [m]
  Vec3 half_extents = Vec3::Zero();  // [m]
  double yaw_rad = 0.0;
  double friction = 0.8;
  bool is_plank = false;        // drawn differently, typically low friction
};

struct FootState {
  Vec3 position;                // foot centre, world [m]
  bool contact = false;         // any contact point with the ground or terrain
  Vec3 force = Vec3::Zero();    // contact force on the foot, summed over contact points, world [N]
};

// Everything a controller, a cost term, a plot or the renderer reads after a step.
struct RobotState {
  double time_s = 0.0;
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // base frame in world
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Vec3 base_linear_velocity = Vec3::Zero();   // world [m/s]
  Vec3 base_angular_velocity = Vec3::Zero();  // world [rad/s]
  JointVector q = JointVector::Zero();        // joint angles [rad]
  JointVector dq = JointVector::Zero();       // joint speeds [rad/s]
  JointVector tau = JointVector::Zero();      // torques applied in the last step (after clamping) [Nm]
  JointVector tau_commanded = JointVector::Zero();  // before clamping [Nm]
  std::array<bool, kNumJoints> clamped{};     // the last step's torque was clamped
  std::array<FootState, kNumLegs> feet;
  Vec3 com = Vec3::Zero();                    // whole-robot centre of mass, world [m]
  bool base_contact = false;                  // trunk touches the ground or terrain
  std::array<bool, kNumLegs> knee_contact{};  // a knee touches the ground or terrain
};

class Engine;   // sim/engine.h

class World {
 public:
  World(const model::RobotModel& model, const WorldSettings& settings = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const model::RobotModel& model() const { return model_; }
  const WorldSettings& settings() const { return settings_; }

  // Places the robot: base pose and velocity, joint angles and speeds.
  void reset(const Eigen::Isometry3d& base_pose, const JointVector& q,
             const JointVector& dq = JointVector::Zero(),
             const Vec3& base_linear_velocity = Vec3::Zero(),
             const Vec3& base_angular_velocity = Vec3::Zero());

  // Joint torques for the following steps [Nm]. They are clamped to the URDF effort
  // limit before being applied; clamping is reported in the state, not hidden.
  void set_joint_torques(const JointVector& tau);
  // An external force on the base (world frame, at the base origin) for the following steps.
  void set_base_push(const Vec3& force_world);

  // Advances one fixed physics step.
  void step();

  const RobotState& state() const { return state_; }
  double time() const { return state_.time_s; }

  void add_terrain_box(const TerrainBox& box);
  const std::vector<TerrainBox>& terrain() const { return terrain_; }

  // Link frame (URDF link frame, world) of leg segment `segment` (0 hip, 1 thigh,
  // 2 shank) as the engine has it, for checks against RobotModel's kinematics.
  Eigen::Isometry3d link_frame(int leg, int segment) const;

 private:
  const model::RobotModel& model_;
  WorldSettings settings_;
  std::unique_ptr<Engine> engine_;
  JointVector tau_ = JointVector::Zero();            // clamped, applied every step
  JointVector tau_commanded_ = JointVector::Zero();
  std::array<bool, kNumJoints> clamped_{};
  Vec3 push_ = Vec3::Zero();
  RobotState state_;
  std::vector<TerrainBox> terrain_;
  void read_state();
};

}  // namespace pronk::sim
