// Per-update cost of the state estimator: StateEstimator::update (IMU prediction of the
// 27-dimensional error state and the 12-dimensional leg-kinematics update) runs at every
// physics step (1 kHz) or control tick (400 Hz) of every roll-out.
#include <benchmark/benchmark.h>

#include <cmath>

#include "estimate/imu_model.h"
#include "estimate/state_estimator.h"
#include "model/robot_model.h"

namespace {

using namespace pronk;

// Arg: the slip gate's chi-square threshold (EstimatorParams::slip_gate_chi2; 0 is off),
// so the gate's own cost (a 3x3 solve per foot) reads off the pair.
void BM_StateEstimatorUpdate(benchmark::State& state) {
  const model::RobotModel model = model::RobotModel::load_default();
  model::JointVector q;
  for (int leg = 0; leg < model::kNumLegs; ++leg)
    q.segment<3>(3 * leg) = model.inverse_kinematics(leg, model.leg(leg).hip + Eigen::Vector3d(0, 0, -0.4));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0, 0, 0.42);
  estimate::EstimatorParams params;
  params.slip_gate_chi2 = static_cast<double>(state.range(0));
  estimate::ImuModel imu(params, 1);
  estimate::StateEstimator est(model, params);
  est.reset(pose, q);
  const model::JointVector dq = model::JointVector::Zero();
  std::array<bool, 4> contact{true, true, true, true};
  int k = 0;
  for (auto _ : state) {
    // Alternate the diagonal pairs every 300 updates so both process-noise branches run.
    const bool pair = (k++ / 300) % 2 == 0;
    contact = {true, pair, pair, true};
    const estimate::ImuReading r =
        imu.measure(Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.001);
    est.update(r, q, dq, contact, 0.001);
    benchmark::DoNotOptimize(est.estimate().linear_velocity);
  }
}
BENCHMARK(BM_StateEstimatorUpdate)->Arg(16)->Arg(0);

void BM_ImuModelMeasure(benchmark::State& state) {
  estimate::ImuModel imu(estimate::EstimatorParams{}, 1);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  for (auto _ : state) {
    const estimate::ImuReading r = imu.measure(q, Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0.5, 0), 0.001);
    benchmark::DoNotOptimize(r.specific_force);
  }
}
BENCHMARK(BM_ImuModelMeasure);

}  // namespace
