// The collision distance d0 (simulation.collision_distance) is the bodies' distance that ends a run,
// separate from the strategy's planning margin (strategy.min_separation, eq. 9): changing one
// leaves what the other governs alone. Checked against the true distances of the records.
#include <gtest/gtest.h>

#include <cstddef>

#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {
namespace {

crowd::Crowd one_person(const Vector2& position, const Vector2& velocity) {
  crowd::Crowd c;
  c.people.push_back(crowd::Person{0, position, velocity});
  return c;
}

// Everything the plan decides, timings aside.
void expect_same_cycle(const CycleRecord& a, const CycleRecord& b) {
  EXPECT_EQ(a.com, b.com);
  EXPECT_EQ(a.com_velocity, b.com_velocity);
  EXPECT_EQ(a.cop, b.cop);
  EXPECT_EQ(a.alarm, b.alarm);
  EXPECT_EQ(a.command, b.command);
  EXPECT_EQ(a.min_distance, b.min_distance);
}

TEST(CollisionDistance, ABlindRobotCollidesAtTheFirstRecordCloserThanTheGivenDistance) {
  // The robot walks alone (blind) past a person standing 0.6 m beside its path.
  Scenario s;
  s.source = "test";
  s.simulation.duration = 12.0;
  const crowd::Crowd person = one_person({4.0, 0.6}, {0.0, 0.0});
  const RunResult wide_margin = Simulation(s, person).run();
  ASSERT_EQ(wide_margin.summary.outcome, Outcome::kSuccess);  // d0 = strategy.min_separation = 0.5
  ASSERT_LT(wide_margin.summary.min_distance.value(), 0.699);

  s.simulation.collision_distance = 0.7;
  const RunResult run = Simulation(s, person).run();
  ASSERT_EQ(run.summary.outcome, Outcome::kCollision);
  // The first record of the same (blind) walk whose true distance is below d0 − tolerance.
  std::size_t first = 0;
  while (wide_margin.records[first].min_distance >= 0.7 - 1e-3) ++first;
  EXPECT_EQ(*run.summary.failure_time, wide_margin.records[first].t);
  EXPECT_EQ(*run.summary.collision_distance, wide_margin.records[first].min_distance);
  ASSERT_EQ(run.records.size(), first + 1);
  for (std::size_t k = 0; k < first; ++k) expect_same_cycle(run.records[k], wide_margin.records[k]);
  EXPECT_EQ(run.records[first].com, wide_margin.records[first].com);
}

TEST(CollisionDistance, AStrategyPlansWithItsMarginWhateverCountsAsACollision) {
  // A person walking at the robot: emergency-stop, planning with d0 = 0.5, keeps it away.
  Scenario s;
  s.source = "test";
  s.simulation.duration = 8.0;
  s.use_strategy = true;
  s.strategy.name = "emergency-stop";
  const crowd::Crowd person = one_person({6.0, 0.0}, {-1.0, 0.0});
  const RunResult planned = Simulation(s, person).run();
  ASSERT_EQ(planned.summary.outcome, Outcome::kSuccess);
  ASSERT_LT(planned.summary.min_distance.value(), 1.499);

  // Counting 1.5 m as a collision changes no decision: the run stops at the first record of the
  // same run closer than 1.5 m − tolerance.
  s.simulation.collision_distance = 1.5;
  const RunResult run = Simulation(s, person).run();
  ASSERT_EQ(run.summary.outcome, Outcome::kCollision);
  std::size_t first = 0;
  while (planned.records[first].min_distance >= 1.5 - 1e-3) ++first;
  EXPECT_EQ(*run.summary.failure_time, planned.records[first].t);
  ASSERT_EQ(run.records.size(), first + 1);
  for (std::size_t k = 0; k < first; ++k) expect_same_cycle(run.records[k], planned.records[k]);
  EXPECT_EQ(run.records[first].com, planned.records[first].com);  // the failure's row: a state, no decision
  // The people drawn for the viewer keep the planning radius d0 + ‖m̃‖ of eq. (9).
  for (const PersonSample& p : run.people) {
    if (p.perceived) {
      EXPECT_EQ(p.radius0, 0.5);
    }
  }
}

}  // namespace
}  // namespace crowdwalk::sim
