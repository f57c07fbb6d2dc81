// Adaptive step timing in the walking module: the plant retimes the current support period and
// follows it; a walk whose every period has its own length, checked sample by sample on the plant.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace crowdwalk::walking {
namespace {

TEST(PlantTiming, RetimeChangesTheCurrentPeriodOnlyAndValidates) {
  const RobotSettings robot;  // K = 8
  Plant plant(robot);
  plant.retime(Side::kLeft, 5);  // double support of 5 samples, then the left foot supports
  for (Index k = 1; k <= 4; ++k) {
    plant.advance({0.0, 0.0}, Foot{});
    EXPECT_EQ(plant.state().gait.support, Support::kDouble) << k;
  }
  plant.advance({0.0, 0.0}, Foot{});
  EXPECT_EQ(plant.state().gait.support, Support::kLeft);
  EXPECT_EQ(plant.state().gait.phase, 0);
  EXPECT_EQ(plant.state().gait.current_period, 0);  // the next period is nominal
  EXPECT_THROW(plant.retime(Side::kRight, 0), InvalidInput);  // single support keeps its foot
  plant.advance({0.0, 0.0}, Foot{});
  plant.advance({0.0, 0.0}, Foot{});
  EXPECT_THROW(plant.retime(Side::kLeft, 2), InvalidInput);  // phase 2 already elapsed
  Foot landing;
  landing.position = {0.2, -0.1};
  plant.retime(Side::kLeft, 3);
  plant.advance({0.0, 0.0}, landing);  // period ends after its 3rd sample: the right foot lands
  EXPECT_EQ(plant.state().gait.support, Support::kRight);
  EXPECT_EQ(plant.state().gait.foot(Side::kRight).position, landing.position);
  EXPECT_EQ(plant.steps_taken(), 1);
  plant.stand();
  EXPECT_THROW(plant.retime(Side::kLeft, 0), std::logic_error);
}

// The closed loop of the walking module alone with a chosen length for every support period
// (set at its first sample): the plan is made for that timing, the plant is retimed to it, the
// swing foot lands on the plan's footstep. Checked at every sample: the support switches exactly
// where the chosen lengths put them, the CoP is in the support polygon and the legs within length
// on the plant, level 1 {F, S_N} is satisfied, and the plant's CoP is the plan's prediction.
TEST(PlantTiming, WalkWithAChosenLengthPerPeriodStaysFeasibleSampleBySample) {
  const RobotSettings robot;
  const ControllerSettings controller;
  WalkingMpc mpc(robot, controller);
  Plant plant(robot);
  const std::vector<Index> lengths{5, 5, 10, 6, 8, 7, 9, 5, 10, 5, 6, 7};  // samples, 0.5–1.0 s
  std::size_t period = 0;
  Index next_switch = lengths[0];
  Index switches = 0;
  const Vector2 reference(0.4, 0.05);
  while (period < lengths.size()) {
    const RobotState& now = plant.state();
    const Index k = now.sample;
    if (now.gait.phase == 0) {  // a new period: choose its length
      const Index L = lengths[period];
      plant.retime(now.gait.first_support, L == robot.samples_per_step() ? 0 : L);
    }
    const Plan& plan = mpc.step(plant.state(), reference);
    ASSERT_TRUE(plan.satisfied(0)) << "sample " << k;
    EXPECT_EQ(plan.current_period, plant.state().gait.current_period);
    Foot landing = plant.state().gait.foot(plant.state().gait.support == Support::kLeft ? Side::kRight : Side::kLeft);
    const PlannedFootstep* step = plan.next_footstep();
    if (step != nullptr && step->absolute_first_sample == k + 1) landing = step->foot;
    const Vector2 predicted_cop = plan.cop.row(0).transpose();
    const Vector2 predicted_com = plan.com.row(0).transpose();
    plant.advance(plan.jerk.row(0).transpose(), landing);
    EXPECT_LT((plant.cop() - predicted_cop).norm(), 1e-9) << "sample " << k + 1;
    EXPECT_LT((plant.state().com_position() - predicted_com).norm(), 1e-9) << "sample " << k + 1;
    const PlantCheck check = plant.check();
    EXPECT_TRUE(check.feasible(1e-6)) << "sample " << k + 1 << ": CoP " << check.cop_violation << " leg "
                                      << check.leg_excess;
    if (k + 1 == next_switch) {
      EXPECT_EQ(plant.state().gait.phase, 0) << "sample " << k + 1;
      ++switches;
      ++period;
      if (period < lengths.size()) next_switch += lengths[period];
      const Side landed = plant.state().gait.support == Support::kLeft ? Side::kLeft : Side::kRight;
      if (period >= 2) {
        EXPECT_EQ(plant.state().gait.foot(landed).position, landing.position);
      }
    } else {
      EXPECT_NE(plant.state().gait.phase, 0) << "sample " << k + 1;
    }
  }
  EXPECT_EQ(switches, static_cast<Index>(lengths.size()));
  EXPECT_EQ(plant.steps_taken(), static_cast<Index>(lengths.size()) - 1);  // the first period is the double support
  EXPECT_GT(plant.state().com_position().x(), 1.0);
}

}  // namespace
}  // namespace crowdwalk::walking
