// Physics step time of the standing robot: one 1 ms Bullet step with the joints held
// by a PD, four feet in contact (the figure issue 2 asks for, in docs/results.md).
#include <benchmark/benchmark.h>

#include "rollout/simulation.h"
#include "sim/world.h"

namespace {

using namespace pronk;

void BM_PhysicsStepStanding(benchmark::State& st) {
  static const model::RobotModel robot = model::RobotModel::load_default();
  sim::World world(robot);
  motion::MotionParams stance;
  stance.hip_height_fore_m = stance.hip_height_hind_m = 0.44;
  const model::JointVector q = rollout::Simulation::standing_pose(robot, stance);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().z() = 0.45;
  world.reset(pose, q);
  const double kp[3] = {70, 70, 26}, kd[3] = {3.1, 3.2, 0.2};
  auto hold = [&] {
    const auto& s = world.state();
    model::JointVector tau;
    for (int j = 0; j < model::kNumJoints; ++j) tau[j] = kp[j % 3] * (q[j] - s.q[j]) - kd[j % 3] * s.dq[j];
    world.set_joint_torques(tau);
    world.step();
  };
  for (int i = 0; i < 2000; ++i) hold();  // settle into a four-foot stance first
  for (auto _ : st) hold();
  int contacts = 0;
  for (const auto& f : world.state().feet) contacts += f.contact;
  st.counters["feet_in_contact"] = contacts;
}
BENCHMARK(BM_PhysicsStepStanding)->Unit(benchmark::kMicrosecond);

}  // namespace
