// A gait change inside a Simulation (issue 12): it waits for the next LF touch-down, the
// command ramps from the speed of that moment to the new preset's over the blend, setup()
// is the new preset's afterwards, and reset() goes back to the setup as it was given.
#include <gtest/gtest.h>

#include <filesystem>

#include "command/eval.h"
#include "preset/preset.h"
#include "rollout/simulation.h"

using namespace pronk;

namespace {

preset::Preset load(const char* name) {
  return preset::load(std::filesystem::path(PRONK_SOURCE_DIR) / "presets" / (std::string(name) + ".json"));
}

}  // namespace

TEST(GaitChange, StartsAtTheNextStrideAndRampsTheCommand) {
  const model::RobotModel robot = model::RobotModel::load_default();
  const preset::Preset trot = load("walking_trot"), pronk = load("pronk");
  rollout::Setup setup = trot.setup();
  const double at = 4.1;
  setup.changes = {command::gait_change_to(pronk, "pronk", at, 1.0)};
  rollout::Simulation sim(robot, setup);
  while (sim.gait_time_s() < at - 0.01) sim.step();
  const double before = sim.command().forward_mps;   // the trot's ramp is over: 0.25
  EXPECT_NEAR(before, trot.command.forward_end_mps, 1e-9);
  const gait::GaitClock& clock = sim.controller().motion_generator().clock();
  // The change is asked for, and waits for LF's touch-down.
  while (sim.gait_time_s() < at + 0.005) sim.step();
  EXPECT_TRUE(sim.setup().gait == pronk.setup().gait);
  EXPECT_TRUE(clock.pending() || clock.in_transition());
  EXPECT_NEAR(sim.command_origin_s(), 4.8, 0.01);   // the next LF touch-down (below)
  EXPECT_NEAR(sim.command().forward_mps, before, 1e-9);   // held until then
  EXPECT_NEAR(sim.command_profile().forward_start_mps, before, 1e-9);
  EXPECT_EQ(sim.command_profile().forward_end_mps, pronk.command.forward_end_mps);
  // The walking trot's LF touches down every 0.8 s from t = 0: the blend starts at 4.8 s.
  // The command ramps over one stride of the new gait with the blend: between the two
  // speeds while it runs, the pronk's after.
  bool started = false, between = false;
  double start_s = 0.0;
  while (sim.gait_time_s() < 8.0) {
    sim.step();
    if (!started && clock.in_transition()) {
      started = true;
      start_s = sim.gait_time_s();
    }
    const double v = sim.command().forward_mps;
    if (clock.in_transition()) between |= v < before - 0.02 && v > pronk.command.forward_end_mps + 0.02;
  }
  ASSERT_TRUE(started);
  EXPECT_NEAR(start_s, 4.8, 0.01);
  EXPECT_TRUE(between);
  EXPECT_NEAR(sim.command().forward_mps, pronk.command.forward_end_mps, 1e-9);
  EXPECT_FALSE(sim.fall().fell) << sim.fall().reason;
  EXPECT_TRUE(clock.params() == pronk.setup().gait);
  // reset(): the walking trot again, with its own command.
  sim.reset();
  EXPECT_TRUE(sim.setup().gait == trot.setup().gait);
  EXPECT_EQ(sim.command_origin_s(), 0.0);
  EXPECT_TRUE(sim.command_profile() == trot.command);
  EXPECT_TRUE(sim.controller().motion_generator().clock().params() == trot.setup().gait);
}

// The automatic gait inside a Simulation (presets/auto.json): the static walk until the
// command passes the middle of the walk's and the trot's speeds (plus the hysteresis),
// then one transition to the walking trot, starting at LF's touch-down; the command waits
// while the class changes and goes on from the speed it had; reset() returns to the walk.
TEST(GaitChange, TheAutomaticGaitFollowsTheCommandedSpeed) {
  const model::RobotModel robot = model::RobotModel::load_default();
  const preset::Preset automatic = load("auto"), walk = load("static_walk"), trot = load("walking_trot");
  rollout::Simulation sim(robot, automatic.setup());
  const gait::GaitClock& clock = sim.controller().motion_generator().clock();
  // walk 0.1 | trot 0.15: the trot from 0.125 + 10 % of 0.05 on the way up.
  const double up = 0.125 + 0.1 * 0.05;
  double decided_s = -1.0, speed_then = 0.0;
  bool first_done = false;
  while (sim.gait_time_s() < 20.0) {
    sim.step();
    first_done |= decided_s >= 0 && !clock.pending() && !clock.in_transition();
    if (decided_s < 0 && (clock.pending() || clock.in_transition())) {
      decided_s = sim.gait_time_s();
      speed_then = sim.command().forward_mps;
      EXPECT_TRUE(sim.setup().gait == trot.gait);
      EXPECT_EQ(sim.family_member(), trot.name);
    }
    if (decided_s < 0) {
      EXPECT_TRUE(sim.setup().gait == walk.gait) << sim.gait_time_s();
    } else if (!first_done) {
      // (The wait moves on at the control ticks; the physics steps between them read
      // the ramp up to two steps on, 5e-5 m/s.)
      EXPECT_NEAR(sim.command().forward_mps, speed_then, 1e-4) << "the command waits, at " << sim.gait_time_s();
    }
  }
  ASSERT_GT(decided_s, 0.0);
  EXPECT_NEAR(speed_then, up, 0.002);   // decided at the first tick past the switch speed
  EXPECT_FALSE(sim.fall().fell) << sim.fall().reason;
  // The schedule went on after the wait: later than planned by the time the change took.
  EXPECT_GT(sim.command_origin_s(), 0.5);
  EXPECT_NEAR(sim.command().forward_mps, automatic.command.at(20.0 - sim.command_origin_s(), 1.0).forward_mps, 1e-9);
  sim.reset();
  EXPECT_TRUE(sim.setup().gait == walk.gait);
  EXPECT_EQ(sim.command_origin_s(), 0.0);
}

// Within one gait class a family interpolates as the speed changes, one short blend after
// another, and the command does not wait: only a change of class holds it.
TEST(GaitChange, AFamilyOfOneClassInterpolatesWithoutHoldingTheCommand) {
  const model::RobotModel robot = model::RobotModel::load_default();
  const preset::Preset trot = load("walking_trot");
  rollout::Setup setup = trot.setup();
  rollout::FamilyMember slow{"", "", "slow", 0.1, trot.gait, trot.motion, trot.control};
  rollout::FamilyMember fast = slow;
  fast.name = "fast";
  fast.speed_mps = 0.4;
  fast.gait.cycle_fore_s = fast.gait.cycle_hind_s = 0.6;
  setup.family.members = {slow, fast};
  setup.command.schedule = {{0.0, 0.1}, {8.0, 0.4}};
  rollout::Simulation sim(robot, setup);
  int blends = 0;
  bool was_blending = false;
  const gait::GaitClock& clock = sim.controller().motion_generator().clock();
  while (sim.gait_time_s() < 12.0) {
    sim.step();
    const bool blending = clock.pending() || clock.in_transition();
    blends += blending && !was_blending;
    was_blending = blending;
  }
  EXPECT_FALSE(sim.fall().fell) << sim.fall().reason;
  EXPECT_EQ(sim.command_origin_s(), 0.0);
  EXPECT_NEAR(sim.command().forward_mps, 0.4, 1e-9);
  // From 0.8 s to 0.6 s in steps of at most 5 % of the way: many blends, and the last at
  // the fast member.
  EXPECT_GE(blends, 5);
  EXPECT_NEAR(sim.setup().gait.cycle_fore_s, 0.6, 1e-9);
  EXPECT_EQ(sim.family_member(), "fast");
}
