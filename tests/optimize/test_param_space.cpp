#include <gtest/gtest.h>

#include "optimize/param_space.h"

using namespace pronk;
using namespace pronk::optimize;

TEST(ParamSpace, NamesEveryScalarOfTheSetup) {
  const rollout::Setup s;
  const ParamSpace space(s);
  EXPECT_TRUE(space.contains("gait.duty_fore"));
  EXPECT_TRUE(space.contains("motion.hip_height_fore_knots[3]"));
  EXPECT_TRUE(space.contains("control.vmc.kp_pitch"));
  EXPECT_TRUE(space.contains("control.force.s_torque_y"));
  EXPECT_TRUE(space.contains("command.forward_end_mps"));
  EXPECT_FALSE(space.contains("gait.nonsense"));
  EXPECT_TRUE(space.free_names().empty());
  EXPECT_DOUBLE_EQ(get_param(s, "control.vmc.kp_pitch"), 200.0);
  EXPECT_THROW(get_param(s, "gait.nonsense"), ParamSpaceError);
}

TEST(ParamSpace, VectorRoundTripAndTies) {
  rollout::Setup s;
  ParamSpace space(s);
  space.tie("gait.cycle_hind_s", "gait.cycle_fore_s");
  space.set_free("gait.cycle_fore_s", 0.3, 1.2);
  space.set_free("control.vmc.kp_pitch", 0, 1000);
  ASSERT_EQ(space.free_names().size(), 2u);
  const Eigen::VectorXd x = space.free_values(s);
  EXPECT_DOUBLE_EQ(x[0], 0.8);
  EXPECT_DOUBLE_EQ(x[1], 200.0);
  const rollout::Setup t = space.apply(Eigen::Vector2d(0.55, 321.0), s);
  EXPECT_DOUBLE_EQ(t.gait.cycle_fore_s, 0.55);
  EXPECT_DOUBLE_EQ(t.gait.cycle_hind_s, 0.55);   // tied
  EXPECT_DOUBLE_EQ(t.control.vmc.pitch.kp, 321.0);
  EXPECT_DOUBLE_EQ(t.gait.duty_fore, s.gait.duty_fore);   // fixed ones untouched
  const CmaesProblem p = space.problem(s, 0.25);
  EXPECT_DOUBLE_EQ(p.lower[0], 0.3);
  EXPECT_DOUBLE_EQ(p.upper[1], 1000.0);
  EXPECT_DOUBLE_EQ(p.sigma0, 0.25);
}

TEST(ParamSpace, RejectsBadBoundsAndNames) {
  ParamSpace space{rollout::Setup{}};
  EXPECT_THROW(space.set_free("gait.duty_fore", 0.2, 1.5), ParamSpaceError);   // duty in (0, 1)
  EXPECT_THROW(space.set_free("gait.duty_fore", 0.6, 0.4), ParamSpaceError);
  EXPECT_THROW(space.set_free("no.such", 0, 1), ParamSpaceError);
  space.tie("gait.duty_hind", "gait.duty_fore");
  EXPECT_THROW(space.set_free("gait.duty_hind", 0.2, 0.5), ParamSpaceError);
  EXPECT_THROW(space.tie("gait.lag_hind", "gait.duty_hind"), ParamSpaceError);   // chain of ties
  try {
    space.set_free("gait.lag_pair", -1, 0.5);
    FAIL();
  } catch (const ParamSpaceError& e) {
    EXPECT_NE(std::string(e.what()).find("gait.lag_pair"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("[0, 1]"), std::string::npos) << e.what();
  }
}
