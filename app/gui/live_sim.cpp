#include "gui/live_sim.h"

#include <algorithm>
#include <cmath>

#include "rollout/metrics.h"

namespace pronk::gui {

LiveSim::LiveSim(const model::RobotModel& model, const rollout::Setup& setup)
    : model_(model),
      sim_(std::make_unique<rollout::Simulation>(model, setup)),
      // Loaded feet as `pronk eval`'s required friction counts them.
      signals_(4.0, 0.004, rollout::loaded_foot_force_n(model)) {}

void LiveSim::physics_step() {
  sim_->world().set_base_push(acting_push());
  sim_->step();
  signals_.offer(sim_->state());
  if (sim_->ticked() && sim_->walking()) {
    std::array<bool, gait::kNumLegs> contact{};
    for (int leg = 0; leg < gait::kNumLegs; ++leg) contact[leg] = sim_->state().feet[leg].contact;
    strip_.add(sim_->setup().gait, sim_->controller().last().plan.gait, contact);
  }
}

int LiveSim::advance(double wall_dt_s) {
  const double dt = sim_->world().settings().time_step_s;
  double simulated = 0.0;
  int steps = 0;
  if (playing_ && wall_dt_s > 0) {
    pending_s_ += wall_dt_s * speed_;
    steps = static_cast<int>(std::floor(pending_s_ / dt + 1e-9));
    if (steps > max_steps_) {
      // Behind the wall clock: drop the backlog rather than owe it to the next frames.
      steps = max_steps_;
      pending_s_ = 0.0;
    } else {
      pending_s_ -= steps * dt;
    }
    for (int i = 0; i < steps; ++i) physics_step();
    simulated = steps * dt;
  }
  if (wall_dt_s > 0) {
    rtf_window_.emplace_back(wall_dt_s, simulated);
    double wall = 0, sim = 0;
    for (const auto& [w, s] : rtf_window_) {
      wall += w;
      sim += s;
    }
    while (rtf_window_.size() > 1 && wall - rtf_window_.front().first > 0.5) {
      wall -= rtf_window_.front().first;
      sim -= rtf_window_.front().second;
      rtf_window_.pop_front();
    }
    rtf_ = wall > 0 ? sim / wall : 0.0;
  }
  return steps;
}

void LiveSim::single_step() {
  const double dt = sim_->world().settings().time_step_s;
  const int steps = std::max(1, static_cast<int>(std::lround(sim_->controller().period_s() / dt)));
  for (int i = 0; i < steps; ++i) physics_step();
}

void LiveSim::rebuild(std::vector<sim::TerrainBox> terrain) {
  const rollout::Setup setup = sim_->setup();
  sim_ = std::make_unique<rollout::Simulation>(model_, setup);
  for (const auto& box : terrain) sim_->world().add_terrain_box(box);
  sim_->set_command_override(override_);
  timed_push_until_s_ = -1.0;
  strip_.clear();
  signals_.clear();
  pending_s_ = 0.0;
}

void LiveSim::reset() {
  rebuild(sim_->world().terrain());
  ++resets_;
}

void LiveSim::set_setup(const rollout::Setup& setup) { sim_->set_setup(setup); }

void LiveSim::set_speed(double factor) { speed_ = std::clamp(factor, kMinSpeed, kMaxSpeed); }

void LiveSim::set_command_override(std::optional<motion::Command> c) {
  override_ = c;
  sim_->set_command_override(c);
}

void LiveSim::set_push(const Eigen::Vector3d& force) { push_ = force; }

void LiveSim::push_for(const Eigen::Vector3d& force, double seconds) {
  timed_push_ = force;
  timed_push_until_s_ = sim_->time_s() + seconds;
}

Eigen::Vector3d LiveSim::acting_push() const {
  return sim_->time_s() < timed_push_until_s_ ? Eigen::Vector3d(push_ + timed_push_) : push_;
}

Eigen::Vector3d LiveSim::ahead(double distance_m) const {
  const Eigen::Vector3d x = sim_->state().base_pose.linear().col(0);
  Eigen::Vector2d heading(x.x(), x.y());
  if (heading.norm() < 1e-6) heading = Eigen::Vector2d(1, 0);
  heading.normalize();
  const Eigen::Vector3d base = sim_->state().base_pose.translation();
  return Eigen::Vector3d(base.x() + distance_m * heading.x(), base.y() + distance_m * heading.y(), 0.0);
}

namespace {
double yaw_of(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}
}  // namespace

void LiveSim::drop_obstacle() {
  sim::TerrainBox box;
  const double height = 0.06;
  box.center = ahead(0.7);
  box.center.z() = height / 2;
  box.half_extents = Eigen::Vector3d(0.08, 0.5, height / 2);
  box.yaw_rad = yaw_of(sim_->state().base_pose);
  box.friction = sim_->setup().simulation.ground_friction;
  sim_->world().add_terrain_box(box);
}

void LiveSim::lay_plank() {
  sim::TerrainBox box;
  const double thickness = 0.01;
  box.center = ahead(1.0);
  // Sunk to 2 mm above the ground: the feet step on it without a ledge to trip over.
  box.center.z() = 0.002 - thickness / 2;
  box.half_extents = Eigen::Vector3d(0.6, 0.45, thickness / 2);
  box.yaw_rad = yaw_of(sim_->state().base_pose);
  box.friction = 0.1;
  box.is_plank = true;
  sim_->world().add_terrain_box(box);
}

void LiveSim::clear_terrain() {
  rebuild({});
  ++resets_;
}

gait::GaitState LiveSim::gait_state() const {
  if (!sim_->walking()) return gait::GaitState{};
  return sim_->controller().last().plan.gait;
}

}  // namespace pronk::gui
