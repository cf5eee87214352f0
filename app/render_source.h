#pragma once
// Where `pronk render` gets its states from: one StateSource per run, asked for the
// robot's state at each frame time. make_state_source() is the one place that decides
// what is rendered: the preset's closed-loop roll-out (rollout::Simulation), or the
// robot standing under a joint PD (for pictures of the model itself).
#include <memory>
#include <string>
#include <vector>

#include "gait/aps.h"
#include "gait/schedule.h"
#include "model/robot_model.h"
#include "preset/preset.h"
#include "rollout/simulation.h"
#include "sim/world.h"

namespace pronk::app {

// What one frame shows besides the scene: the planned gait's clocks now.
struct SourceFrame {
  const sim::RobotState* state = nullptr;  // valid until the next advance_to()
  gait::GaitState gait;
  bool fell = false;                       // the roll-out has fallen (it goes on)
  // The pattern the clocks run now (blended during a gait change) and the one the robot
  // runs or heads for: an automatic gait changes both as it goes.
  gait::ApsParams aps;
  gait::ApsParams pattern;
};

class StateSource {
 public:
  virtual ~StateSource() = default;
  // Moves on to `time_s` (never backwards) and returns the state there.
  virtual SourceFrame advance_to(double time_s) = 0;
  virtual const std::vector<sim::TerrainBox>& terrain() const = 0;
  // One line for the overlay and the log: what is being shown.
  virtual std::string description() const = 0;
};

// The preset's roll-out: standing for the preset's settle time, then walking its gait
// under its command profile, exactly as `pronk eval` runs it.
class RolloutSource : public StateSource {
 public:
  RolloutSource(const model::RobotModel& robot, const preset::Preset& preset);
  SourceFrame advance_to(double time_s) override;
  const std::vector<sim::TerrainBox>& terrain() const override { return sim_.world().terrain(); }
  std::string description() const override;

 private:
  rollout::Simulation sim_;
};

// The robot dropped from 0.5 m onto flat ground, its joints held at the standing pose of
// hips 0.42 m over the ground (model IK) by starleth.md's joint PD plus a feed-forward of
// a quarter of the weight per foot. The gait clocks run with `aps` but command nothing.
class StandingSource : public StateSource {
 public:
  StandingSource(const model::RobotModel& robot, const gait::ApsParams& aps);
  SourceFrame advance_to(double time_s) override;
  const std::vector<sim::TerrainBox>& terrain() const override { return world_.terrain(); }
  std::string description() const override { return "standing under a joint PD"; }

  static constexpr double kHipHeightM = 0.42;
  static constexpr double kDropHeightM = 0.5;

 private:
  model::JointVector control_torques() const;
  const model::RobotModel& robot_;
  sim::World world_;
  gait::GaitClock clock_;
  model::JointVector q_stand_;
};

std::unique_ptr<StateSource> make_state_source(const model::RobotModel& robot, const preset::Preset& preset,
                                               bool standing);

}  // namespace pronk::app
