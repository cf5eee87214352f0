#pragma once
// Filling a Scene from the simulation's RobotState: the posed robot, the terrain,
// contact-force arrows at the feet, and foot trails kept over the last seconds.
#include <array>
#include <deque>
#include <vector>

#include "render/scene.h"

namespace pronk::render {

struct SceneOptions {
  bool force_arrows = false;
  double arrow_m_per_n = 0.0015;  // arrow length per newton of contact force (26.8 kg: ~0.1 m per foot standing)
  bool foot_trails = false;
  double trail_seconds = 1.5;     // how much history a trail shows
};

// Per-leg colours shared by trails, arrows and the gait overlay (LF, RF, LH, RH).
const std::array<Eigen::Vector4f, model::kNumLegs>& leg_colors();

// Foot positions over the last `seconds`, one trail per leg. Feed it every frame.
class FootTrails {
 public:
  explicit FootTrails(double seconds = 1.5) : seconds_(seconds) {}
  void add(const sim::RobotState& state);
  void clear();
  std::vector<Trail> trails() const;

 private:
  struct Sample {
    double time_s;
    std::array<Eigen::Vector3d, model::kNumLegs> feet;
  };
  double seconds_;
  std::deque<Sample> samples_;
};

// The scene of one state. `trails` may be null (no trails drawn).
Scene scene_from_state(const model::RobotModel& robot, const sim::RobotState& state,
                       const std::vector<sim::TerrainBox>& terrain, const SceneOptions& options,
                       const FootTrails* trails = nullptr);

}  // namespace pronk::render
