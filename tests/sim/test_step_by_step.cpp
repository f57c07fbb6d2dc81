// A run driven step by step (Simulation::start/step/finish, what Python's crowdwalk.Env calls):
// fed the schedule's reference it is run() bit for bit; fed another reference, the trace records
// that one and the robot follows it; misuse is a logic error.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>

#include "crowdwalk/sim/closed_loop.hpp"
#include "crowdwalk/sim/run_output.hpp"
#include "crowdwalk/sim/simulation.hpp"
#include "test_data.hpp"

namespace crowdwalk::sim {
namespace {

// Every output of a run as text, the wall-clock timings zeroed (they are not part of the run).
std::string outputs(const Scenario& s, RunResult r) {
  for (CycleRecord& c : r.records) c.solve_time_us = c.build_time_us = 0.0;
  std::size_t i = 0;  // the timing fields of the declarations (sim/run_metrics.hpp)
  r.summary.visit([&](const char*, auto& field) {
    if (RunMetrics::fields()[i++].kind == FieldKind::kTiming) field = {};
  });
  std::ostringstream out;
  write_trace_csv(out, r.records);
  write_people_csv(out, r.people, s.robot.sampling_period);
  write_plan_csv(out, r.plan);
  write_footsteps_csv(out, r.footsteps);
  out << summary_json(s, r.summary);
  return out.str();
}

Scenario crowd_demo(const std::string& strategy) {
  Scenario s = load_scenario(testing::repository_path("scenarios/crowd-demo.yaml"));
  s.strategy.name = strategy;
  s.simulation.duration = 8.0;
  return s;
}

TEST(StepByStep, FedTheScheduleItIsRunBitForBit) {
  for (const char* strategy : {"emergency-stop", "relaxed-collisions"}) {
    const Scenario s = crowd_demo(strategy);
    Simulation whole(s), stepped(s);
    const RunResult expected = whole.run();
    stepped.start();
    Index steps = 0;
    while (!stepped.finished()) {
      stepped.step(stepped.reference().at(stepped.loop().time()));
      ++steps;
    }
    const RunResult got = stepped.finish();
    EXPECT_FALSE(stepped.started());
    EXPECT_EQ(steps + (got.summary.failure_time ? 1 : 0), static_cast<Index>(got.records.size())) << strategy;
    EXPECT_EQ(outputs(s, got), outputs(s, expected)) << strategy;
    EXPECT_GT(expected.summary.alarm_cycles + static_cast<Index>(expected.people.size()), 0) << "a crowd run";
  }
}

TEST(StepByStep, TheTraceRecordsTheReferenceTheStepWasGiven) {
  Scenario s;
  s.simulation.duration = 6.0;
  s.source = "test";
  Simulation sim(s);
  const Vector2 commanded(0.3, 0.2);  // the schedule says (0.5, 0): the default constant
  ASSERT_NE(sim.reference().at(0.0), commanded);
  sim.start();
  while (!sim.finished()) {
    sim.step(commanded);
    const auto& rows = sim.recorded().records;
    ASSERT_EQ(static_cast<Index>(rows.size()), std::min(sim.loop().sample() + 1, Index{60}));
    EXPECT_EQ(rows[static_cast<std::size_t>(sim.loop().sample() - 1)].reference_velocity, commanded);
  }
  const RunResult r = sim.finish();
  ASSERT_EQ(r.summary.outcome, Outcome::kSuccess);
  for (const CycleRecord& c : r.records) EXPECT_EQ(c.reference_velocity, commanded) << c.t;
  ASSERT_TRUE(r.summary.mean_velocity_x.has_value() && r.summary.mean_velocity_y.has_value());
  // It walks as commanded, not as the schedule says: forward at 0.3 m/s, and to the left (sideways
  // as fast as the feet allow, which is less than 0.2 m/s: test_simulation.cpp).
  EXPECT_NEAR(*r.summary.mean_velocity_x, commanded.x(), 0.05);
  EXPECT_GT(*r.summary.mean_velocity_y, 0.05);
}

TEST(StepByStep, AStartRestartsAndMisuseIsALogicError) {
  Scenario s;
  s.simulation.duration = 0.5;
  s.source = "test";
  Simulation sim(s);
  EXPECT_THROW(sim.step(Vector2(0.5, 0.0)), std::logic_error);
  EXPECT_THROW((void)sim.finished(), std::logic_error);
  sim.start();
  EXPECT_THROW((void)sim.finish(), std::logic_error);
  sim.step(Vector2(0.5, 0.0));
  sim.start();  // discards the run in progress
  EXPECT_EQ(sim.loop().sample(), 0);
  while (!sim.finished()) sim.step(Vector2(0.5, 0.0));
  EXPECT_THROW(sim.step(Vector2(0.5, 0.0)), std::logic_error);
  const RunResult r = sim.finish();
  EXPECT_EQ(r.records.size(), 5u);
  const RunResult again = sim.run();  // run() after a stepped run is a fresh run
  EXPECT_EQ(outputs(s, again), outputs(s, r));
}

}  // namespace
}  // namespace crowdwalk::sim
