#include "rollout/scenario.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "rollout/attitude.h"

namespace pronk::rollout {

double obstacle_edge_x(const model::RobotModel& model, const Setup& setup, const PathPlace& place, double seconds) {
  double fore_feet_x = -1e9;
  for (int leg = 0; leg < 2; ++leg)
    fore_feet_x = std::max(fore_feet_x, model.leg(leg).hip.x() + setup.motion.foot_offset_x_m[leg]);
  const double along = std::max(place.ahead_m, place.path_share * setup.command.distance_m(seconds, setup.gait.cycle_fore_s));
  return fore_feet_x + model.legs()[0].foot_radius_m + along;
}

ScenarioResult run_scenario(const model::RobotModel& model, const Setup& setup_in, const Scenario& sc,
                            double seconds, const std::function<void(const Simulation&)>& on_step) {
  const auto wall_start = std::chrono::steady_clock::now();
  Setup setup = setup_in;
  if (sc.ground_friction) setup.simulation.ground_friction = *sc.ground_friction;
  if (sc.sensor_noise) {
    const SensorNoise robot = SensorNoise::robot_like();
    SensorNoise n = setup.simulation.sensor;
    // The scaled robot-like level, or the preset's own if it is noisier.
    n.joint_angle_rad = std::max(n.joint_angle_rad, sc.noise_scale * robot.joint_angle_rad);
    n.joint_speed_radps = std::max(n.joint_speed_radps, sc.noise_scale * robot.joint_speed_radps);
    n.base_position_m = std::max(n.base_position_m, sc.noise_scale * robot.base_position_m);
    n.base_orientation_rad = std::max(n.base_orientation_rad, sc.noise_scale * robot.base_orientation_rad);
    n.base_linear_velocity_mps = std::max(n.base_linear_velocity_mps, sc.noise_scale * robot.base_linear_velocity_mps);
    n.base_angular_velocity_radps =
        std::max(n.base_angular_velocity_radps, sc.noise_scale * robot.base_angular_velocity_radps);
    setup.simulation.sensor = n;
    setup.simulation.seed = sc.noise_seed;
  }
  if (sc.noise_free) {
    const double contact_threshold_n = setup.simulation.sensor.contact_force_n;   // a threshold, not noise
    setup.simulation.sensor = SensorNoise{};
    setup.simulation.sensor.contact_force_n = contact_threshold_n;
  }
  setup.simulation.actuator.delay_s += sc.extra_delay_s;
  if (sc.engine) setup.simulation.engine = *sc.engine;

  const model::RobotModel physical = model.with_payload(sc.payload_kg, sc.payload_offset_m);
  sim::WorldSettings ws = world_settings(setup);

  // Terrain across the path, wide enough that a gait drifting sideways still meets it.
  const double edge = obstacle_edge_x(model, setup, sc.place, seconds);
  const double h = sc.terrain_height_m, width = 6.0;
  std::optional<sim::TerrainBox> box;
  double area_x0 = edge, area_x1 = edge + 50.0;
  if (sc.terrain == TerrainKind::StepUp) {
    box = sim::TerrainBox{{edge + 25.0, 0, 0.5 * h}, {25.0, 0.5 * width, 0.5 * h}, 0.0, ws.ground_friction, false};
  } else if (sc.terrain == TerrainKind::StepDown) {
    // The robot starts on a platform at z = 0 that ends at the edge; the ground is h lower.
    ws.ground_height_m = -h;
    box = sim::TerrainBox{{edge - 25.0, 0, -0.5 * h}, {25.0, 0.5 * width, 0.5 * h}, 0.0, ws.ground_friction, false};
  } else if (sc.terrain == TerrainKind::Plank) {
    box = sim::TerrainBox{{edge + 0.5 * sc.plank_depth_m, 0, 0.5 * h},
                          {0.5 * sc.plank_depth_m, 0.5 * width, 0.5 * h}, 0.0, sc.plank_friction, true};
    area_x1 = edge + sc.plank_depth_m;
  }

  Simulation sim(model, setup, physical, ws);
  if (box) sim.world().add_terrain_box(*box);
  MetricsRecorder recorder(sim);
  ScenarioResult result;

  const double dt = setup.simulation.time_step_s;
  const long steps = std::lround((setup.simulation.settle_s + seconds) / dt);
  std::size_t next_push = 0;
  double push_end_s = -1.0;
  for (long i = 0; i < steps; ++i) {
    const double t = sim.gait_time_s();
    if (next_push < sc.pushes.size() && t >= sc.pushes[next_push].start_gait_s) {
      const Push& p = sc.pushes[next_push++];
      const double heading = heading_of(sim.state().base_pose.linear());
      sim.world().set_base_push(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) * p.force_heading_n);
      push_end_s = p.start_gait_s + p.duration_s;
    } else if (push_end_s >= 0 && t >= push_end_s) {
      sim.world().set_base_push(Eigen::Vector3d::Zero());
      push_end_s = -1.0;
    }
    sim.step();
    recorder.record(sim);
    if (on_step) on_step(sim);
    if (box && !result.obstacle_reached) {
      for (const auto& f : sim.state().feet)
        if (f.contact && f.position.x() >= area_x0 && f.position.x() <= area_x1) result.obstacle_reached = true;
    }
    if (sim.fall().fell) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  result.metrics = recorder.finish(sim, wall);
  return result;
}

}  // namespace pronk::rollout
