// World's side common to the engines: torque clamping, the per-step bookkeeping and the
// feet's kinematics from the robot model; the engine (sim/engine.h) moves the robot.
#include "sim/world.h"

#include <algorithm>
#include <cmath>

#include "sim/engine.h"

namespace pronk::sim {

World::World(const model::RobotModel& model, const WorldSettings& settings)
    : model_(model),
      settings_(settings),
      engine_(settings.engine == EngineKind::MuJoCo ? make_mujoco_engine(model, settings)
                                                : make_bullet_engine(model, settings)) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 0.6;
  reset(pose, JointVector::Zero());
}

World::~World() = default;

void World::reset(const Eigen::Isometry3d& base_pose, const JointVector& q, const JointVector& dq,
                  const Vec3& v, const Vec3& w) {
  engine_->reset(base_pose, q, dq, v, w);
  tau_.setZero();
  tau_commanded_.setZero();
  clamped_.fill(false);
  push_.setZero();
  state_.time_s = 0.0;
  read_state();
}

void World::set_joint_torques(const JointVector& tau) {
  tau_commanded_ = tau;
  for (int j = 0; j < kNumJoints; ++j) {
    const double limit = model_.joint(j).effort_nm;
    double t = tau[j];
    if (!std::isfinite(t)) t = 0.0;  // a NaN torque must not poison the simulation
    tau_[j] = std::clamp(t, -limit, limit);
    clamped_[j] = tau_[j] != tau[j];
  }
}

void World::set_base_push(const Vec3& force_world) { push_ = force_world; }

void World::step() {
  engine_->step(tau_, push_);
  state_.time_s += settings_.time_step_s;
  read_state();
}

void World::read_state() {
  RobotState& s = state_;
  engine_->read(s);
  s.tau = tau_;
  s.tau_commanded = tau_commanded_;
  s.clamped = clamped_;
  // The feet and the centre of mass from pronk's own kinematics, the same in either engine.
  std::array<model::LegFrames, kNumLegs> legs;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    legs[leg] = model_.leg_frames(leg, s.q.segment<3>(3 * leg));
    s.feet[leg].position = s.base_pose * legs[leg][3].translation();
  }
  s.com = s.base_pose * model_.com(legs);
}

void World::add_terrain_box(const TerrainBox& box) {
  engine_->add_terrain_box(box);
  terrain_.push_back(box);
}

Eigen::Isometry3d World::link_frame(int leg, int segment) const { return engine_->link_frame(3 * leg + segment); }

const char* engine_name(EngineKind e) { return e == EngineKind::MuJoCo ? "mujoco" : "bullet"; }

const char* available_engines() { return mujoco_available() ? "bullet, mujoco" : "bullet"; }

std::optional<EngineKind> parse_engine(std::string_view name) {
  if (name == "bullet") return EngineKind::Bullet;
  if (name == "mujoco") return EngineKind::MuJoCo;
  return std::nullopt;
}

}  // namespace pronk::sim
