#pragma once
// The physics engine behind World (private to sim/): Bullet's btMultiBody
// (bullet_engine.cpp) or MuJoCo (mujoco_engine.cpp). World does what is the same for both
// (torque clamping, the feet's kinematics, the state's bookkeeping); an engine only moves
// the robot and reports its contacts. No engine type appears here.
#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "sim/world.h"

namespace pronk::sim {

class Engine {
 public:
  virtual ~Engine() = default;

  // Places the robot (base frame pose, joint angles; velocities of the base origin in
  // the world frame) and forgets every contact.
  virtual void reset(const Eigen::Isometry3d& base_pose, const JointVector& q, const JointVector& dq,
                     const Vec3& base_linear_velocity, const Vec3& base_angular_velocity) = 0;
  // One fixed step with these joint torques and this force on the base (world frame).
  virtual void step(const JointVector& tau, const Vec3& push) = 0;

  // After reset() or step(): the base (pose, velocities of its origin, world frame), the
  // joints, and the contacts: foot forces summed per shank (world frame, on the robot),
  // trunk and thigh ("knee") contact flags. `s` has its feet's kinematics filled by World;
  // the engine sets base_*, q, dq and the contact fields.
  virtual void read(RobotState& s) const = 0;

  virtual void add_terrain_box(const TerrainBox& box) = 0;
  // The URDF frame of link 3 leg + segment in the world.
  virtual Eigen::Isometry3d link_frame(int link) const = 0;
};

// What a contact between robot link `link` (-1 the trunk, 3 leg + segment) and the ground
// means for the state, the same in both engines: a shank carries the foot (its force is
// summed), a thigh touching is a knee on the ground, the trunk touching is reported.
inline void record_contact(RobotState& s, int link, const Vec3& force_on_robot) {
  if (link < 0) {
    s.base_contact = true;
  } else if (link % 3 == 2) {
    s.feet[link / 3].contact = true;
    s.feet[link / 3].force += force_on_robot;
  } else if (link % 3 == 1) {
    s.knee_contact[link / 3] = true;
  }
}

// Forgets the contacts of the previous step before an engine records the new ones.
inline void clear_contacts(RobotState& s) {
  for (auto& f : s.feet) {
    f.contact = false;
    f.force.setZero();
  }
  s.base_contact = false;
  s.knee_contact.fill(false);
}

std::unique_ptr<Engine> make_bullet_engine(const model::RobotModel& model, const WorldSettings& settings);
// Throws std::runtime_error when this build has no MuJoCo (PRONK_WITH_MUJOCO off).
std::unique_ptr<Engine> make_mujoco_engine(const model::RobotModel& model, const WorldSettings& settings);
// The MJCF text the MuJoCo engine loads (for pronk_bench's plain-MuJoCo comparison and
// for looking at; PRONK_MUJOCO_XML=F also writes it). Empty without MuJoCo.
std::string mujoco_model_xml(const model::RobotModel& model, const WorldSettings& settings);

}  // namespace pronk::sim
