// A short real optimization: a trot with 4 free virtual-model gains (slow: ~60 roll-outs).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "optimize/gait_optimizer.h"
#include "sim/world.h"

using namespace pronk;
using namespace pronk::optimize;

namespace {

const model::RobotModel& starleth() {
  static const model::RobotModel m = model::RobotModel::load_default();
  return m;
}

rollout::Setup trot() {
  rollout::Setup s;
  s.command.forward_end_mps = 0.25;
  s.command.ramp_strides = 2;
  // A deliberately poor start: hardly any pitch and height control, so the body sags and
  // rocks; the search has an obvious improvement to find.
  s.control.vmc.pitch = {10, 0.5, 0};
  s.control.vmc.vertical = {60, 5, 0};
  return s;
}

OptimizationSettings four_gains() {
  OptimizationSettings o;
  o.free = {{"control.vmc.kp_pitch", 0, 1000},
            {"control.vmc.kd_pitch", 0, 40},
            {"control.vmc.kp_vertical", 0, 2000},
            {"control.vmc.kd_vertical", 0, 300}};
  o.evaluations = 64;
  o.rollout_seconds = 2.0;
  o.seed = 5;
  return o;
}

std::vector<double> costs(const GaitOptimizer& g) {
  std::vector<double> out;
  for (const auto& r : g.history()) out.push_back(r.cost.total);
  return out;
}

}  // namespace

TEST(GaitOptimizer, LowersTheCostDeterministicallyOnOneAndTwoThreads) {
  GaitOptimizer one(starleth(), trot(), four_gains(), 1);
  GaitOptimizer two(starleth(), trot(), four_gains(), 2);
  const double start = one.start_cost().total;
  EXPECT_DOUBLE_EQ(two.start_cost().total, start);
  while (!one.finished()) one.step();
  while (!two.finished()) two.step();
  EXPECT_LT(one.best_cost(), start);
  EXPECT_EQ(costs(one), costs(two));   // bit-identical, whatever the thread count
  EXPECT_EQ(one.best_cost(), two.best_cost());
  EXPECT_LE(static_cast<int>(one.history().size()), 64);
  EXPECT_GE(static_cast<int>(one.history().size()), 56);
  // The best preset really has the best parameters: re-running it gives its cost.
  const auto again = rollout::run_rollout(starleth(), one.best_setup(), {2.0, true}).metrics;
  EXPECT_DOUBLE_EQ(rollout_cost(again, 2.0, {}, {}).total, one.best_cost());
}

TEST(GaitOptimizer, CheckpointRestoreContinuesExactly) {
  OptimizationSettings o = four_gains();
  o.evaluations = 32;
  GaitOptimizer straight(starleth(), trot(), o, 2);
  while (!straight.finished()) straight.step();

  GaitOptimizer first(starleth(), trot(), o, 2);
  first.step();
  first.step();
  const std::string saved = first.save().dump();
  GaitOptimizer resumed(starleth(), trot(), o, 1);
  resumed.restore(nlohmann::json::parse(saved));
  while (!resumed.finished()) resumed.step();
  EXPECT_EQ(resumed.best_cost(), straight.best_cost());
  const auto tail = costs(resumed);
  const auto all = costs(straight);
  ASSERT_EQ(tail.size() + first.history().size(), all.size());
  EXPECT_TRUE(std::equal(tail.begin(), tail.end(), all.end() - static_cast<long>(tail.size())));
}

TEST(GaitOptimizer, NoCandidateLeavesItsBoxAndFixedParametersStay) {
  OptimizationSettings o = four_gains();
  o.evaluations = 16;
  o.rollout_seconds = 0.5;
  GaitOptimizer g(starleth(), trot(), o, 2);
  while (!g.finished()) g.step();
  const auto names = g.space().free_names();
  ASSERT_EQ(names.size(), 4u);
  for (const auto& r : g.history()) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto& f = *std::find_if(o.free.begin(), o.free.end(), [&](const FreeParam& p) { return p.name == names[i]; });
      EXPECT_GE(r.x[static_cast<Eigen::Index>(i)], f.lower) << names[i];
      EXPECT_LE(r.x[static_cast<Eigen::Index>(i)], f.upper) << names[i];
    }
  }
  EXPECT_DOUBLE_EQ(g.best_setup().control.vmc.roll.kp, trot().control.vmc.roll.kp);
  EXPECT_DOUBLE_EQ(g.best_setup().gait.cycle_fore_s, trot().gait.cycle_fore_s);
}

TEST(GaitOptimizer, CurriculumAdvancesWhenSolutionsSucceed) {
  OptimizationSettings o = four_gains();
  o.evaluations = 24;
  o.rollout_seconds = 1.0;
  o.curriculum = {{0.0, 0.0, 30.0}, {0.5, 0.02, 25.0}, {1.0, 0.05, 20.0}};
  GaitOptimizer g(starleth(), trot(), o, 2);
  EXPECT_EQ(g.stage(), 0);
  g.step();   // the trot stands 1 s in every candidate: everything succeeds
  EXPECT_EQ(g.stage(), 1);
  g.step();
  EXPECT_EQ(g.stage(), 2);
  g.step();
  EXPECT_EQ(g.stage(), 2);   // the last stage stays
}

// The start cost is the first stage's: a run resumed in a later stage (noisier sensors,
// tighter limits) reports the same one as the run it continues.
TEST(GaitOptimizer, AResumedRunInALaterStageReportsTheSameStartCost) {
  OptimizationSettings o = four_gains();
  o.evaluations = 16;
  o.rollout_seconds = 1.0;
  o.curriculum = {{0.0, 0.0, 30.0}, {1.0, 0.05, 20.0}};
  GaitOptimizer first(starleth(), trot(), o, 2);
  const double start = first.start_cost().total;
  first.step();
  ASSERT_EQ(first.stage(), 1);
  GaitOptimizer resumed(starleth(), trot(), o, 2);
  resumed.restore(first.save());
  EXPECT_EQ(resumed.stage(), 1);
  EXPECT_EQ(resumed.start_cost().total, start);
}

TEST(GaitOptimizer, BadSettingsAreErrorsNotCrashes) {
  OptimizationSettings o = four_gains();
  o.free.push_back({"gait.duty_fore", 0.2, 1.5});
  EXPECT_THROW(GaitOptimizer(starleth(), trot(), o, 1), ParamSpaceError);
  o = four_gains();
  o.free.clear();
  EXPECT_THROW(GaitOptimizer(starleth(), trot(), o, 1), ParamSpaceError);
  o = four_gains();
  o.evaluations = 0;
  EXPECT_THROW(GaitOptimizer(starleth(), trot(), o, 1), ParamSpaceError);
  // A second nominal roll-out in the other engine needs the other engine and a roll-out for it.
  o = four_gains();
  o.scenarios.rollouts = 4;
  o.scenarios.nominal_in_both_engines = 1;
  const auto errors = o.validate();
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].path, "optimization.scenarios.nominal_in_both_engines");
  EXPECT_NE(errors[0].message.find("expected cross_engine 1"), std::string::npos) << errors[0].message;
  o.scenarios.cross_engine = 1;
  EXPECT_TRUE(o.validate().empty() || !sim::mujoco_available());
}
