// emergency-stop and deferrable-stop in closed loop: the stored plan is followed exactly and to its
// end, the robot then stands 0-step capturable and walks on once a full plan is safe; the
// deferrable stop adopts the largest safe N′ (checked against a separate planner).
#include <gtest/gtest.h>

#include <optional>

#include "closed_loop.hpp"
#include "crowdwalk/strategies/layouts.hpp"
#include "crowdwalk/strategies/passive_safety.hpp"
#include "crowdwalk/walking/support_polygon.hpp"

namespace crowdwalk::strategies {
namespace {

using testing::LoopCycle;
using testing::LoopOptions;
using testing::LoopResult;
using testing::make;
using testing::run_loop;

constexpr Index kN = 18;

// A person 6 m ahead walking at the robot at 1 m/s: the robot dodges, then must stop (it is left
// with its capture point on the outer edge of the foot, from where it cannot walk on).
std::vector<crowd::Person> fast_head_on() { return {crowd::Person{0, Vector2(6.0, 0.0), Vector2(-1.0, 0.0)}}; }
// A person 3 m ahead walking at the robot at 0.5 m/s: the robot stops, then walks on.
std::vector<crowd::Person> slow_head_on() { return {crowd::Person{0, Vector2(3.0, 0.0), Vector2(-0.5, 0.0)}}; }

LoopOptions with_plans(double duration) {
  LoopOptions options;
  options.duration = duration;
  options.keep_plans = true;
  return options;
}

// The support polygon of a recorded state (what the plant checks).
walking::SupportPolygon support_of(const walking::RobotState& state) {
  const walking::RobotSettings robot;
  const walking::GaitState& g = state.gait;
  switch (g.support) {
    case walking::Support::kLeft: return walking::foot_polygon(g.foot(walking::Side::kLeft), robot.foot_half_size());
    case walking::Support::kRight: return walking::foot_polygon(g.foot(walking::Side::kRight), robot.foot_half_size());
    case walking::Support::kDouble: break;
  }
  return walking::double_support_polygon(g.feet[0], g.feet[1], robot.foot_half_size());
}

void expect_follows_stored_plan_to_a_stop(const LoopResult& run, Index& stop_cycle) {
  const auto alarm = run.first_alarm();
  ASSERT_TRUE(alarm.has_value());
  const auto ka = static_cast<std::size_t>(*alarm);
  ASSERT_GE(ka, 1u);
  // The last safe plan is the one made (and applied) at the previous cycle.
  const LoopCycle& before = run.cycles[ka - 1];
  ASSERT_TRUE(before.plan.has_value());
  ASSERT_FALSE(before.alarm);
  const walking::Plan stored = *before.plan;
  EXPECT_EQ(stored.absolute_sample, before.k);
  EXPECT_EQ(stored.num_samples, kN);
  EXPECT_TRUE(stored.satisfied(0));
  // Cycles ka .. ka + N − 2 follow it: jerks equal, offsets advance and the horizon shrinks by one.
  for (Index j = 1; j < kN; ++j) {
    const std::size_t i = ka - 1 + static_cast<std::size_t>(j);
    ASSERT_LT(i, run.cycles.size()) << "the run ended during the stop";
    const LoopCycle& c = run.cycles[i];
    EXPECT_TRUE(c.alarm) << "cycle " << c.k;
    EXPECT_TRUE(c.following) << "cycle " << c.k;
    EXPECT_EQ(c.command, Command::kWalk) << "cycle " << c.k;
    // The alarm cycle holds the failed full-horizon attempt; then no re-planning until stopped.
    EXPECT_EQ(c.solves, j == 1 ? 1 : 0) << "cycle " << c.k;
    EXPECT_EQ(c.plan_sample, stored.absolute_sample) << "cycle " << c.k;
    EXPECT_EQ(c.plan_offset, j) << "cycle " << c.k;
    EXPECT_EQ(c.horizon, kN - j) << "cycle " << c.k;
    EXPECT_EQ(c.jerk, Vector2(stored.jerk.row(j).transpose())) << "cycle " << c.k;
    // The plant is where the plan predicted (exact plant, same jerks).
    EXPECT_LT((c.state.com_position() - Vector2(stored.com.row(j - 1).transpose())).norm(), 1e-9) << c.k;
    EXPECT_LT((c.state.com_velocity() - Vector2(stored.com_velocity.row(j - 1).transpose())).norm(), 1e-9) << c.k;
  }
  // At the plan's end the robot stands, 0-step capturable: the capture point is in its support
  // foot, where S_N put it.
  const std::size_t ke = ka - 1 + static_cast<std::size_t>(kN);
  ASSERT_LT(ke, run.cycles.size());
  const LoopCycle& end = run.cycles[ke];
  EXPECT_EQ(end.command, Command::kStand);
  EXPECT_TRUE(end.alarm);
  EXPECT_EQ(end.solves, 0);
  EXPECT_LT((end.capture_point - Vector2(stored.capture_point.row(kN - 1).transpose())).norm(), 1e-9);
  EXPECT_TRUE(end.capture_point_in_support);
  EXPECT_NE(end.state.gait.support, walking::Support::kDouble);
  EXPECT_TRUE(support_of(end.state).contains(end.capture_point, 1e-9));
  stop_cycle = end.k;
}

TEST(EmergencyStop, FollowsTheLastSafePlanToItsEndAndStopsCapturable) {
  const auto strategy = make("emergency-stop");
  const LoopResult run = run_loop(*strategy, fast_head_on(), with_plans(8.0));
  Index stop = -1;
  expect_follows_stored_plan_to_a_stop(run, stop);
  EXPECT_FALSE(run.collision_time.has_value());
  EXPECT_FALSE(run.fall_time.has_value());
  // Then it stands; every cycle it tries a full plan (one solve), and keeps the alarm while none
  // is safe.
  for (const LoopCycle& c : run.cycles) {
    if (c.k <= stop) continue;
    EXPECT_TRUE(c.standing) << c.k;
    if (c.command == Command::kStand) {
      EXPECT_TRUE(c.alarm) << c.k;
      EXPECT_EQ(c.solves, 1) << c.k;
      EXPECT_EQ(c.solved_horizon, kN) << c.k;
    }
  }
}

TEST(EmergencyStop, WalksOnOnceAFullPlanIsSafe) {
  const auto strategy = make("emergency-stop");
  const LoopResult run = run_loop(*strategy, slow_head_on(), with_plans(12.0));
  Index stop = -1;
  expect_follows_stored_plan_to_a_stop(run, stop);
  EXPECT_FALSE(run.collision_time.has_value());
  EXPECT_FALSE(run.fall_time.has_value());
  std::optional<Index> resume;
  for (const LoopCycle& c : run.cycles) {
    if (c.k > stop && c.command == Command::kResume) {
      resume = c.k;
      EXPECT_TRUE(c.standing);
      EXPECT_FALSE(c.alarm);
      EXPECT_EQ(c.horizon, kN);
      ASSERT_TRUE(c.plan.has_value());
      EXPECT_TRUE(c.plan->satisfied(0));
      // The plan was made from the resumed state: double support at phase 0, same sample.
      EXPECT_EQ(c.plan->absolute_sample, c.k);
      break;
    }
  }
  ASSERT_TRUE(resume.has_value()) << "the robot never walked on";
  // After resuming it walks (the alarm may come back if the person is still in the way).
  const LoopCycle& next = run.cycles[static_cast<std::size_t>(*resume + 1)];
  EXPECT_FALSE(next.standing);
  EXPECT_EQ(next.state.gait.support, walking::Support::kDouble);
  EXPECT_EQ(next.state.gait.phase, 1);
}

TEST(EmergencyStop, StaysStoppedWhenReplanningIsOff) {
  StrategySettings settings;
  settings.replan_when_stopped = false;
  const auto strategy = make("emergency-stop", settings);
  const LoopResult run = run_loop(*strategy, slow_head_on(), with_plans(12.0));
  Index stop = -1;
  expect_follows_stored_plan_to_a_stop(run, stop);
  ASSERT_GT(static_cast<Index>(run.cycles.size()), stop + 10);
  for (const LoopCycle& c : run.cycles) {
    if (c.k <= stop) continue;
    EXPECT_EQ(c.command, Command::kStand) << c.k;
    EXPECT_EQ(c.solves, 0) << c.k;
    EXPECT_TRUE(c.alarm) << c.k;
  }
}

TEST(PassiveSafety, WithoutAlarmThePlanIsAFreshFullHorizonPlan) {
  for (const char* name : {"emergency-stop", "deferrable-stop"}) {
    const auto strategy = make(name);
    for (const auto& people : {fast_head_on(), slow_head_on()}) {
      const LoopResult run = run_loop(*strategy, people, with_plans(12.0));
      for (const LoopCycle& c : run.cycles) {
        if (c.alarm) continue;
        EXPECT_NE(c.command, Command::kStand) << name << " " << c.k;
        EXPECT_FALSE(c.following) << name << " " << c.k;
        EXPECT_EQ(c.horizon, kN) << name << " " << c.k;
        ASSERT_TRUE(c.plan.has_value());
        EXPECT_EQ(c.plan->absolute_sample, c.k);
        EXPECT_TRUE(c.plan->satisfied(0)) << name << " " << c.k;
      }
    }
  }
}

TEST(DeferrableStop, AdoptsTheLargestSafeHorizon) {
  const auto strategy = make("deferrable-stop");
  const LoopResult run = run_loop(*strategy, fast_head_on(), with_plans(8.0));
  ASSERT_TRUE(run.any_alarm());
  EXPECT_FALSE(run.collision_time.has_value());
  EXPECT_FALSE(run.fall_time.has_value());
  // An independent planner with the same layout, from the same state, people and reference plan.
  CrowdPlanner oracle(walking::RobotSettings{}, walking::ControllerSettings{}, StrategySettings{}, hierarchy1_layout());
  Index checked = 0;
  for (std::size_t i = 1; i < run.cycles.size(); ++i) {
    const LoopCycle& c = run.cycles[i];
    const LoopCycle& before = run.cycles[i - 1];
    if (!c.alarm || c.standing || c.command != Command::kWalk) continue;
    ASSERT_TRUE(before.plan.has_value());
    // Without perception errors the tail of the stored plan stays safe, so a scan always finds a
    // plan at least as long: the deferrable stop never falls back on the stored plan.
    EXPECT_FALSE(c.following) << c.k;
    EXPECT_GE(c.horizon, before.horizon - 1) << c.k;
    EXPECT_LT(c.horizon, kN) << c.k;
    EXPECT_EQ(c.solves, kN - c.horizon + 1) << c.k;  // N, N−1, …, N′
    ASSERT_TRUE(c.plan.has_value());
    EXPECT_TRUE(c.plan->satisfied(0));
    for (Index n = kN; n >= c.horizon; --n) {
      oracle.reset();
      const walking::Plan& p = oracle.plan(c.state, Vector2(0.5, 0.0), c.people, n, &*before.plan);
      EXPECT_EQ(p.satisfied(0), n == c.horizon) << "cycle " << c.k << ", N' = " << n;
    }
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(DeferrableStop, AFullSafePlanEndsTheStop) {
  const auto strategy = make("deferrable-stop");
  const LoopResult run = run_loop(*strategy, slow_head_on(), with_plans(12.0));
  ASSERT_TRUE(run.any_alarm());
  EXPECT_FALSE(run.collision_time.has_value());
  EXPECT_FALSE(run.fall_time.has_value());
  bool cleared = false;
  for (std::size_t i = 1; i < run.cycles.size(); ++i) {
    const LoopCycle& c = run.cycles[i];
    if (run.cycles[i - 1].alarm && !c.alarm) {
      cleared = true;
      EXPECT_EQ(c.horizon, kN) << c.k;
    }
    if (c.alarm) {
      EXPECT_TRUE(c.command == Command::kStand || c.horizon < kN) << c.k;
    }
  }
  EXPECT_TRUE(cleared);
}

TEST(DeferrableStop, MinimalHorizonBoundsTheScan) {
  StrategySettings settings;
  settings.min_deferred_horizon = kN;  // only full plans: the stored plan is followed as in emergency-stop
  const auto strategy = make("deferrable-stop", settings);
  const LoopResult run = run_loop(*strategy, fast_head_on(), with_plans(8.0));
  const auto alarm = run.first_alarm();
  ASSERT_TRUE(alarm.has_value());
  for (const LoopCycle& c : run.cycles) {
    if (!c.alarm || c.standing) continue;
    EXPECT_LE(c.solves, 1) << c.k;
    if (c.command == Command::kWalk) {
      EXPECT_TRUE(c.following) << c.k;
    }
  }
}

}  // namespace
}  // namespace crowdwalk::strategies
