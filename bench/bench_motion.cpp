// Per-tick cost of the motion generation stage: MotionGenerator::update (schedule, foot
// placement, swing paths, CoM target, hip heights) runs in every 400 Hz control tick of
// every roll-out, so its time adds straight to the optimizer's wall clock.
#include <benchmark/benchmark.h>

#include "gait/patterns.h"
#include "gait/schedule.h"
#include "model/robot_model.h"
#include "motion/motion_generator.h"

namespace {

using namespace pronk;

motion::MeasuredState standing(const motion::LegGeometry& g) {
  motion::MeasuredState s;
  s.base_position = {0.0, 0.0, 0.42};
  s.base_linear_velocity = {0.3, 0.0, 0.0};
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    s.foot_position[leg] = g.hip[leg] + s.base_position;
    s.foot_position[leg].z() = g.foot_radius_m;
    s.foot_contact[leg] = true;
  }
  return s;
}

void BM_MotionGeneratorUpdate(benchmark::State& state) {
  const auto geometry = motion::LegGeometry::from_model(model::RobotModel::load_default());
  motion::MotionParams params;
  params.hip_height_fore_knots = {0.0, 0.01, 0.0, -0.01, 0.0};   // the bound's 5 knots
  motion::MotionGenerator mg(gait::find_pattern("flying_trot")->aps, params, geometry);
  motion::MeasuredState s = standing(geometry);
  const motion::Command cmd{0.3, 0.0, 0.1};
  mg.update(0.0, s, cmd);
  for (auto _ : state) {
    const motion::MotionPlan& plan = mg.update(0.0025, s, cmd);
    // Follow the plan so that legs really cycle through swing and stance.
    for (int leg = 0; leg < gait::kNumLegs; ++leg) {
      s.foot_position[leg] = plan.legs[leg].foot_position;
      s.foot_contact[leg] = plan.legs[leg].state == gait::LegState::Stance;
    }
    s.base_position += 0.0025 * plan.body.linear_velocity;
    benchmark::DoNotOptimize(plan.body.position);
  }
}
BENCHMARK(BM_MotionGeneratorUpdate);

void BM_GaitClockAdvanceAndState(benchmark::State& state) {
  gait::GaitClock clock(gait::find_pattern("transverse_gallop")->aps);
  for (auto _ : state) {
    clock.advance(0.0025);
    benchmark::DoNotOptimize(clock.state());
  }
}
BENCHMARK(BM_GaitClockAdvanceAndState);

}  // namespace
