// The scenario library (scenarios/library/): every file loads, makes its crowd model, and runs
// (2 s of each here, to keep the suite short) with people around the robot from the start.
#include <gtest/gtest.h>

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
  }
  EXPECT_EQ(names, (std::set<std::string>{"bidirectional-corridor", "crossing-crowd", "dense-random-field",
                                          "frontal-approach", "group", "overtaking", "perpendicular-crossing",
                                          "zara01-window", "zara02-window"}));
}

}  // namespace
}  // namespace crowdwalk::sim
