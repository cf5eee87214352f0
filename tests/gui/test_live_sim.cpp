// The live simulation's clock: wall time times the speed factor, a cap on the physics
// steps of one frame that drops the backlog instead of owing it, pause and single step,
// live parameter changes without a reset, and a reset that keeps the terrain.
#include <gtest/gtest.h>

#include "gui/live_sim.h"
#include "preset/preset.h"

namespace pronk::gui {
namespace {

struct LiveSimTest : ::testing::Test {
  model::RobotModel model = model::RobotModel::load_default();
  rollout::Setup setup = preset::load(std::string(PRONK_SOURCE_DIR) + "/presets/walking_trot.json").setup();
};

TEST_F(LiveSimTest, StepsByWallTimeTimesSpeed) {
  LiveSim live(model, setup);
  EXPECT_EQ(live.advance(0.05), 50);  // 1 ms physics steps
  live.set_speed(2.0);
  EXPECT_EQ(live.advance(0.05), 100);
  live.set_speed(0.1);
  EXPECT_EQ(live.advance(0.05), 5);
  EXPECT_NEAR(live.time_s(), 0.155, 1e-9);
  live.set_speed(100.0);
  EXPECT_EQ(live.speed(), LiveSim::kMaxSpeed);
}

TEST_F(LiveSimTest, ASlowFrameDoesNotSpiral) {
  LiveSim live(model, setup);
  live.set_max_steps_per_frame(40);
  EXPECT_EQ(live.advance(1.0), 40);    // capped
  EXPECT_EQ(live.advance(0.01), 10);   // and the backlog was dropped, not carried
  EXPECT_NEAR(live.time_s(), 0.05, 1e-9);
}

TEST_F(LiveSimTest, PauseAndSingleStep) {
  LiveSim live(model, setup);
  live.set_playing(false);
  EXPECT_EQ(live.advance(0.1), 0);
  EXPECT_EQ(live.time_s(), 0.0);
  live.single_step();
  EXPECT_NEAR(live.time_s(), 0.0025, 1e-3);  // one 400 Hz control period
  EXPECT_EQ(live.real_time_factor(), 0.0);
}

TEST_F(LiveSimTest, EditsApplyLiveAndResetKeepsTheTerrain) {
  LiveSim live(model, setup);
  live.set_max_steps_per_frame(1000);
  live.advance(0.8);
  ASSERT_TRUE(live.sim().walking());
  const double t = live.time_s();
  rollout::Setup edited = setup;
  edited.gait.lag_pair = 0.75;
  live.set_setup(edited);
  EXPECT_EQ(live.time_s(), t);
  EXPECT_TRUE(live.setup() == edited);
  live.advance(0.1);
  EXPECT_GT(live.time_s(), t);
  EXPECT_EQ(live.resets(), 0);

  rollout::Setup bad = edited;
  bad.gait.duty_fore = -1.0;
  EXPECT_THROW(live.set_setup(bad), std::invalid_argument);
  EXPECT_TRUE(live.setup() == edited);

  live.drop_obstacle();
  live.lay_plank();
  ASSERT_EQ(live.sim().world().terrain().size(), 2u);
  EXPECT_TRUE(live.sim().world().terrain()[1].is_plank);
  EXPECT_LT(live.sim().world().terrain()[1].friction, 0.2);
  live.reset();
  EXPECT_EQ(live.time_s(), 0.0);
  EXPECT_EQ(live.resets(), 1);
  EXPECT_EQ(live.sim().world().terrain().size(), 2u);
  EXPECT_TRUE(live.setup() == edited);  // a reset keeps the edited parameters
  live.clear_terrain();
  EXPECT_TRUE(live.sim().world().terrain().empty());
}

TEST_F(LiveSimTest, TimedPushesEnd) {
  LiveSim live(model, setup);
  live.push_for(Eigen::Vector3d(100, 0, 0), 0.02);
  EXPECT_EQ(live.acting_push().x(), 100.0);
  live.advance(0.05);
  EXPECT_EQ(live.acting_push().norm(), 0.0);
}

}  // namespace
}  // namespace pronk::gui
