#pragma once
// Scenario: one named disturbance of a roll-out, the unit shared by `pronk stress`, the
// robust cost of the optimizer and the GUI. A scenario changes the world (terrain, ground
// friction, a payload the controller does not know of), the robot's sensing and actuation
// (noise seed, extra delay) or pushes the trunk, and leaves the preset's parameters as
// they are.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.h"
#include "rollout/metrics.h"
#include "rollout/setup.h"
#include "sim/world.h"

namespace pronk::rollout {

// A force on the trunk for a while, given in the robot's heading frame at the moment it
// starts (x forward, y left): "from the front" pushes towards -x.
struct Push {
  double start_gait_s = 0.0;      // gait time the push begins
  double duration_s = 0.2;
  Eigen::Vector3d force_heading_n = Eigen::Vector3d::Zero();
};

// Where on the commanded path an obstacle stands: `ahead_m` in front of the fore feet at
// the start, or, for a gait that travels further, at `path_share` of the distance the
// command covers in the roll-out (so a fast gait meets it after settling into its gait).
struct PathPlace {
  double ahead_m = 0.3;
  double path_share = 0.35;
};

enum class TerrainKind { None, StepUp, StepDown, Plank };

struct Scenario {
  std::string name;
  std::vector<Push> pushes;
  TerrainKind terrain = TerrainKind::None;
  double terrain_height_m = 0.05;   // step height, or plank thickness
  double plank_friction = 0.2;
  double plank_depth_m = 0.4;       // along the path
  PathPlace place;
  std::optional<double> ground_friction;           // everywhere
  double payload_kg = 0.0;
  Eigen::Vector3d payload_offset_m = Eigen::Vector3d::Zero();   // base frame
  bool sensor_noise = false;        // robot-like noise (SensorNoise::robot_like)
  double noise_scale = 1.0;         // of the robot-like level
  double noise_seed = 1;
  // No sensor noise at all, whatever the setup carries: the robust cost's noise-free
  // nominal roll-out, whose setup carries the curriculum stage's noise (optimize/robust.h).
  bool noise_free = false;
  double extra_delay_s = 0.0;       // added to the actuators' delay
  // The physics engine of this roll-out instead of the setup's (the robust cost's
  // cross-engine roll-outs, optimize/robust.h); none: the setup's.
  std::optional<sim::EngineKind> engine;
};

// The roll-out of one scenario: its metrics, and whether the robot got to the obstacle.
struct ScenarioResult {
  RolloutMetrics metrics;
  bool obstacle_reached = false;    // terrain scenarios: a foot touched the obstacle's area
};

// The x coordinate of the obstacle's near edge for a setup, from PathPlace.
double obstacle_edge_x(const model::RobotModel& model, const Setup& setup, const PathPlace& place, double seconds);

// `seconds` of gait after settling under the scenario.
// `on_step`, if given, is called after every physics step (the trace CSV).
ScenarioResult run_scenario(const model::RobotModel& model, const Setup& setup, const Scenario& scenario,
                            double seconds, const std::function<void(const Simulation&)>& on_step = {});

}  // namespace pronk::rollout
