// Physics step time of the standing robot: one 1 ms step with the joints held by a PD,
// four feet in contact (the figure issues 2 and 11 ask for, in docs/results.md), in each
// engine, and a plain MuJoCo program stepping the same model (the 1.2x target of issue 11).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>

#ifdef PRONK_BENCH_MUJOCO
#include <mujoco/mujoco.h>
#endif

#include "rollout/simulation.h"
#include "sim/engine.h"
#include "sim/world.h"

namespace {

using namespace pronk;

const model::RobotModel& robot() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

model::JointVector standing() {
  motion::MotionParams stance;
  stance.hip_height_fore_m = stance.hip_height_hind_m = 0.44;
  return rollout::Simulation::standing_pose(robot(), stance);
}

void step_standing(benchmark::State& st, sim::EngineKind engine) {
  sim::WorldSettings settings;
  settings.engine = engine;
  sim::World world(robot(), settings);
  const model::JointVector q = standing();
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

void BM_PhysicsStepStanding(benchmark::State& st) { step_standing(st, sim::EngineKind::Bullet); }
BENCHMARK(BM_PhysicsStepStanding)->Unit(benchmark::kMicrosecond);

#ifdef PRONK_BENCH_MUJOCO
void BM_PhysicsStepStandingMujoco(benchmark::State& st) { step_standing(st, sim::EngineKind::MuJoCo); }
BENCHMARK(BM_PhysicsStepStandingMujoco)->Unit(benchmark::kMicrosecond);

// The same model in a plain MuJoCo program: mj_loadXML of pronk's MJCF, the joint PD
// written straight into qfrc_applied, mj_step. What pronk's World adds on top of it is
// its bookkeeping and the state readout.
void BM_PlainMujocoStepStanding(benchmark::State& st) {
  const std::string path = "/tmp/pronk_bench_mujoco.xml";
  std::ofstream(path) << sim::mujoco_model_xml(robot(), {});
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) {
    st.SkipWithError(error);
    return;
  }
  mjData* d = mj_makeData(m);
  const model::JointVector q = standing();
  d->qpos[2] = 0.45;
  d->qpos[3] = 1;
  for (int j = 0; j < model::kNumJoints; ++j) d->qpos[7 + j] = q[j];
  const double kp[3] = {70, 70, 26}, kd[3] = {3.1, 3.2, 0.2};
  auto hold = [&] {
    for (int j = 0; j < model::kNumJoints; ++j)
      d->qfrc_applied[6 + j] = kp[j % 3] * (q[j] - d->qpos[7 + j]) - kd[j % 3] * d->qvel[6 + j];
    mj_step(m, d);
  };
  for (int i = 0; i < 2000; ++i) hold();
  for (auto _ : st) hold();
  st.counters["contacts"] = d->ncon;
  mj_deleteData(d);
  mj_deleteModel(m);
  std::remove(path.c_str());
}
BENCHMARK(BM_PlainMujocoStepStanding)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
