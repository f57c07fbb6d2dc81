// The scenario library (scenarios/library/): every file loads, makes its crowd model, and runs
// (2 s of each here, to keep the suite short) with people around the robot from the start; the
// goal variants' goals are checked at t = 0 and reached in full runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {
namespace {

TEST(ScenarioLibrary, EveryScenarioRuns) {
  const std::filesystem::path folder = std::filesystem::path(CROWDWALK_SOURCE_DIR) / "scenarios" / "library";
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Scenario s = load_scenario(entry.path());
    names.insert(entry.path().stem().string());
    s.simulation.duration = 2.0;
    Simulation sim(s);
    EXPECT_EQ(sim.crowd_model().name(), s.crowd.behaviour.model);
    const RunResult run = sim.run();
    EXPECT_FALSE(run.people.empty());
    EXPECT_GT(run.records.size(), 10u);  // no failure at the start
    // The goal variants (<name>-goal.yaml): a goal, so SPL is given (0 for this 2 s timeout).
    const bool goal_variant = entry.path().stem().string().ends_with("-goal");
    EXPECT_EQ(s.goal.enabled(), goal_variant);
    EXPECT_EQ(run.summary.spl.has_value(), goal_variant);
  }
  EXPECT_EQ(names, (std::set<std::string>{"bidirectional-corridor", "crossing-crowd", "crossing-crowd-goal",
                                          "dense-random-field", "dense-random-field-goal", "frontal-approach", "group",
                                          "overtaking", "perpendicular-crossing", "perpendicular-crossing-goal",
                                          "zara01-window", "zara02-window", "frontal-approach-seeded",
                                          "perpendicular-crossing-seeded", "overtaking-seeded",
                                          "bidirectional-corridor-seeded", "group-seeded", "zara01-window-seeded",
                                          "zara02-window-seeded"}));
}

// The goal variants in full: every strategy reaches the goal of the two sparse ones, and the results
// agree with the trace (time_to_goal is the last row's time, SPL = ℓ/max(p, ℓ) with p from the rows).
TEST(ScenarioLibrary, SparseGoalVariantsReachTheirGoals) {
  const std::filesystem::path folder = std::filesystem::path(CROWDWALK_SOURCE_DIR) / "scenarios" / "library";
  for (const char* name : {"crossing-crowd-goal", "perpendicular-crossing-goal"}) {
    SCOPED_TRACE(name);
    Simulation sim(load_scenario(folder / (std::string(name) + ".yaml")));
    const RunResult run = sim.run();
    const RunSummary& s = run.summary;
    ASSERT_EQ(s.outcome, Outcome::kSuccess);
    ASSERT_TRUE(s.time_to_goal.has_value());
    EXPECT_DOUBLE_EQ(*s.time_to_goal, run.records.back().t);
    const Vector2 goal = *sim.scenario().goal.position;
    EXPECT_LE((run.records.back().com - goal).norm(), sim.scenario().goal.radius);
    double p = 0.0;
    for (std::size_t k = 1; k < run.records.size(); ++k) p += (run.records[k].com - run.records[k - 1].com).norm();
    const double ell = (goal - run.records.front().com).norm();
    ASSERT_TRUE(s.spl.has_value());
    EXPECT_NEAR(*s.spl, ell / std::max(p, ell), 1e-12);
  }
}

}  // namespace
}  // namespace crowdwalk::sim
