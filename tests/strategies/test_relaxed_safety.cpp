// relaxed-collisions and relaxed-all in closed loop: the solution is always applied, the alarm is
// exactly "a level other than O is not satisfied", and the relaxation acts level by level in time.
#include <gtest/gtest.h>

#include "closed_loop.hpp"

namespace crowdwalk::strategies {
namespace {

using testing::LoopCycle;
using testing::LoopOptions;
using testing::LoopResult;

std::vector<crowd::Person> fast_head_on() { return {crowd::Person{0, Vector2(6.0, 0.0), Vector2(-1.0, 0.0)}}; }

class Relaxed : public ::testing::TestWithParam<const char*> {};

TEST_P(Relaxed, AlwaysAppliesAFreshPlanAndRaisesTheAlarmExactlyWhenAConstraintLevelIsViolated) {
  const auto strategy = testing::make(GetParam());
  LoopOptions options;
  options.duration = 8.0;
  const LoopResult run = testing::run_loop(*strategy, fast_head_on(), options);
  Index alarms = 0;
  for (const LoopCycle& c : run.cycles) {
    EXPECT_EQ(c.command, Command::kWalk) << c.k;
    EXPECT_FALSE(c.following) << c.k;
    EXPECT_EQ(c.solves, 1) << c.k;
    EXPECT_EQ(c.horizon, 18) << c.k;
    EXPECT_EQ(c.plan_sample, c.k) << c.k;
    bool violated = false;
    for (std::size_t j = 0; j + 1 < c.level_satisfied.size(); ++j) violated = violated || c.level_satisfied[j] == 0;
    EXPECT_EQ(c.alarm, violated) << c.k;
    alarms += c.alarm ? 1 : 0;
  }
  EXPECT_GT(alarms, 3);
}

TEST_P(Relaxed, TheFirstLevelsGivenUpAreTheFarFutureOnes) {
  // When the alarm is first raised, the levels lost are at the end of the horizon (S_N and the
  // last samples), the near present (level 1, and C_1/F_1) is kept.
  const auto strategy = testing::make(GetParam());
  LoopOptions options;
  options.duration = 8.0;
  const LoopResult run = testing::run_loop(*strategy, fast_head_on(), options);
  const auto alarm = run.first_alarm();
  ASSERT_TRUE(alarm.has_value());
  const LoopCycle& c = run.cycles[static_cast<std::size_t>(*alarm)];
  const std::size_t P = c.level_satisfied.size();
  EXPECT_TRUE(c.level_satisfied[0]);
  EXPECT_TRUE(c.level_satisfied[1]);
  EXPECT_FALSE(c.level_satisfied[P - 2]) << "S_N";
}

std::string printable(const ::testing::TestParamInfo<const char*>& param) {
  return std::string(param.param) == "relaxed-all" ? "all" : "collisions";
}

INSTANTIATE_TEST_SUITE_P(Strategies, Relaxed, ::testing::Values("relaxed-collisions", "relaxed-all"), printable);

TEST(RelaxedAll, GivesUpLateSamplesWhileKeepingThePresent) {
  // Hierarchy 3 relaxes {F_i, C_i} sample by sample: in the head-on case some plans keep level 1
  // ({F_1, C_1}) and lose level 10 ({F_10, C_10}), i.e. they plan an unsafe or infeasible future
  // (the robot may then fall, which the simulation counts as a failure).
  LoopOptions options;
  options.duration = 8.0;
  const auto strategy = testing::make("relaxed-all");
  const LoopResult run = testing::run_loop(*strategy, fast_head_on(), options);
  Index cycles = 0;
  for (const LoopCycle& c : run.cycles) {
    ASSERT_EQ(c.level_satisfied.size(), 20u);
    if (c.level_satisfied[0] && !c.level_satisfied[9]) ++cycles;
  }
  EXPECT_GT(cycles, 0);
}

}  // namespace
}  // namespace crowdwalk::strategies
