// Force distribution QP (eq. 1-2) solve times: the active-set solver the control loop
// runs at 400 Hz, and the Ipopt reference with the same pyramid and with the exact cone,
// on the same trot-like stance problems (the figure issue 4 asks for in docs/results.md).
//
// Each benchmark cycles through 64 fixed problems: StarlETH's feet near their stance
// under the hips (IK of the shipped model), contact Jacobians and +-20 Nm torque limits,
// mu 0.7, F_min 2 N, S and W at their defaults. Mix "trot" (hard:0): desired wrenches
// scattered around carrying the robot's weight, as the virtual model asks in a trot;
// most are met without an active constraint. Mix "hard" (hard:1): lateral forces, body
// torques and vertical forces large enough that friction, F_min and torque limits bind
// (several active constraints per solve). The time per iteration is the mean over the
// mix; `median_solve_us` is the median of the individually timed solves.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "control/force_distribution.h"
#include "control/ipopt_force_solver.h"
#include "model/robot_model.h"

namespace {

using namespace pronk;
using control::ForceDistributionProblem;

std::vector<ForceDistributionProblem> stance_problems(int feet, bool hard) {
  static const model::RobotModel robot = model::RobotModel::load_default();
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  // Four feet: all legs; two feet: the LF-RH diagonal of a trot.
  const std::vector<int> legs = feet == 4 ? std::vector<int>{0, 1, 2, 3} : std::vector<int>{0, 3};
  const double weight = robot.total_mass() * 9.81;
  std::vector<ForceDistributionProblem> problems;
  for (int k = 0; k < 64; ++k) {
    model::JointVector q = model::JointVector::Zero();
    std::vector<model::Vec3> foot_targets;
    for (int leg : legs) {
      const auto& info = robot.leg(leg);
      const model::Vec3 target =
          info.hip + model::Vec3(0.05 * noise(rng), 0.02 * noise(rng), -0.41 + 0.02 * noise(rng));
      q.segment<3>(3 * leg) = robot.inverse_kinematics(leg, target);
    }
    const model::Vec3 com = robot.com(q);
    ForceDistributionProblem p;
    for (int leg : legs) {
      const model::LegJoints ql = q.segment<3>(3 * leg);
      control::StanceFoot foot;
      foot.r = robot.foot_position(leg, ql) - com;
      foot.mu = 0.7;
      control::TorqueLimits limits;
      limits.jacobian = robot.foot_jacobian(leg, ql);
      foot.torque_limits = limits;
      p.add_foot(foot);
    }
    const double lateral = hard ? 120.0 : 20.0, torque = hard ? 40.0 : 5.0, vertical = hard ? 0.8 : 0.15;
    p.force_desired =
        model::Vec3(lateral * noise(rng), lateral * noise(rng), weight * (1.0 + vertical * noise(rng)));
    p.torque_desired = model::Vec3(torque * noise(rng), torque * noise(rng), 0.6 * torque * noise(rng));
    problems.push_back(p);
  }
  return problems;
}

void run(benchmark::State& state, const control::ForceDistributionSolver& solver) {
  const std::vector<ForceDistributionProblem> problems =
      stance_problems(static_cast<int>(state.range(0)), state.range(1) != 0);
  std::vector<double> times_us;
  std::size_t next = 0;
  long failures = 0, iterations = 0;
  times_us.reserve(1 << 20);
  for (auto _ : state) {
    const ForceDistributionProblem& p = problems[next];
    next = (next + 1) % problems.size();
    const auto start = std::chrono::steady_clock::now();
    const control::ForceDistributionResult r = solver.solve(p);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.forces);
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    failures += !r.ok();
    iterations += r.iterations;
  }
  std::nth_element(times_us.begin(), times_us.begin() + times_us.size() / 2, times_us.end());
  state.counters["median_solve_us"] = times_us[times_us.size() / 2];
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(times_us.size());
  state.counters["not_ok"] = static_cast<double>(failures);
}

void BM_QP_ActiveSet(benchmark::State& state) { run(state, control::ActiveSetForceSolver()); }
void BM_QP_IpoptPyramid(benchmark::State& state) {
  run(state, control::IpoptForceSolver({control::FrictionModel::Pyramid}));
}
void BM_QP_IpoptCone(benchmark::State& state) { run(state, control::IpoptForceSolver({control::FrictionModel::Cone})); }

#define PRONK_QP_CASES ArgNames({"feet", "hard"})->ArgsProduct({{4, 2}, {0, 1}})->Unit(benchmark::kMicrosecond)
BENCHMARK(BM_QP_ActiveSet)->PRONK_QP_CASES;
BENCHMARK(BM_QP_IpoptPyramid)->PRONK_QP_CASES;
BENCHMARK(BM_QP_IpoptCone)->PRONK_QP_CASES;

}  // namespace
