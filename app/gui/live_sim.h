#pragma once
// LiveSim: the GUI's running robot. A rollout::Simulation stepped by wall-clock time times
// a speed factor, with a cap on the physics steps of one frame so that a slow frame drops
// simulated time instead of spiralling into ever longer frames. Parameter edits go in
// live (Simulation::set_setup: no reset, no jump in the gait phase); reset() brings the
// robot back to its standing start with the terrain kept. It also feeds the measured
// contact strip of the gait diagram and the plots' history.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <utility>

#include "model/robot_model.h"
#include "gait/contact_strip.h"
#include "rollout/setup.h"
#include "rollout/simulation.h"
#include "gui/signal_history.h"

namespace pronk::gui {

class LiveSim {
 public:
  LiveSim(const model::RobotModel& model, const rollout::Setup& setup);

  static constexpr double kMinSpeed = 0.1, kMaxSpeed = 4.0;

  // Moves the simulation on by wall_dt_s * speed when playing. Returns the physics steps
  // taken (at most max_steps_per_frame()).
  int advance(double wall_dt_s);
  // One control period of simulated time (works while paused).
  void single_step();
  // The standing start with the current setup (its simulation settings included); terrain
  // and the command override stay.
  void reset();

  // Live parameter change; throws std::invalid_argument (the old setup stays) if invalid.
  void set_setup(const rollout::Setup& setup);
  // A gait transition to `change` from the next LF touch-down (Simulation::begin_transition).
  void begin_transition(const rollout::GaitChange& change) { sim_->begin_transition(change); }
  const rollout::Setup& setup() const { return sim_->setup(); }

  void set_playing(bool playing) { playing_ = playing; }
  bool playing() const { return playing_; }
  void set_speed(double factor);
  double speed() const { return speed_; }
  void set_command_override(std::optional<motion::Command> c);
  const std::optional<motion::Command>& command_override() const { return override_; }
  // A horizontal push on the base while the mouse holds the robot (zero: none).
  void set_push(const Eigen::Vector3d& force_world);
  const Eigen::Vector3d& push() const { return push_; }
  // A push of `force_world` for `seconds` of simulated time (the push buttons).
  void push_for(const Eigen::Vector3d& force_world, double seconds);
  // The push acting now (mouse or timed).
  Eigen::Vector3d acting_push() const;

  // Terrain in front of the robot, along its heading.
  void drop_obstacle();     // a 6 cm high box across the path
  void lay_plank();         // a slippery plank (friction 0.1) flush with the ground
  void clear_terrain();     // (takes effect by rebuilding the world: a reset)
  void add_terrain(const sim::TerrainBox& box) { sim_->world().add_terrain_box(box); }

  const rollout::Simulation& sim() const { return *sim_; }
  double time_s() const { return sim_->time_s(); }
  bool fell() const { return sim_->fall().fell; }
  // Simulated seconds per wall second over the last half second of frames.
  double real_time_factor() const { return rtf_; }
  // Resets since construction (tests check that an edit does not reset).
  int resets() const { return resets_; }
  int max_steps_per_frame() const { return max_steps_; }
  void set_max_steps_per_frame(int n) { max_steps_ = n < 1 ? 1 : n; }

  const gait::ContactStrip& contact_strip() const { return strip_; }
  const SignalHistory& signals() const { return signals_; }
  gait::GaitState gait_state() const;

 private:
  void physics_step();
  // By value: reset() passes the old world's own terrain, which the rebuild destroys.
  void rebuild(std::vector<sim::TerrainBox> terrain);
  Eigen::Vector3d ahead(double distance_m) const;

  const model::RobotModel& model_;
  std::unique_ptr<rollout::Simulation> sim_;
  bool playing_ = true;
  double speed_ = 1.0;
  double pending_s_ = 0.0;   // simulated time owed to the wall clock
  int max_steps_ = 200;      // 0.2 s of simulated time per frame at the default 1 ms step
  std::optional<motion::Command> override_;
  Eigen::Vector3d push_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d timed_push_ = Eigen::Vector3d::Zero();
  double timed_push_until_s_ = -1.0;
  gait::ContactStrip strip_;
  SignalHistory signals_;
  int resets_ = 0;
  // Real-time factor over a sliding window of frames: (wall dt, simulated dt).
  std::deque<std::pair<double, double>> rtf_window_;
  double rtf_ = 0.0;
};

}  // namespace pronk::gui
