// The contract every registered strategy meets, run over the registry (not a hard-coded list):
// unique names, walking alone without alarm, determinism, the documented number of levels, an
// alarm for a person walking straight at the robot and none for a person passing 3 m aside.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "closed_loop.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/strategies/registry.hpp"

namespace crowdwalk::strategies {
namespace {

using testing::LoopOptions;
using testing::LoopResult;
using testing::make;
using testing::run_loop;

std::vector<std::string> registered_names() {
  std::vector<std::string> names;
  for (const StrategyEntry& entry : strategy_registry()) names.emplace_back(entry.name);
  return names;
}

// The level counts that doc/strategies.md documents (formulation §5), for N samples.
Index documented_levels(const std::string& name, Index N) {
  if (name == "emergency-stop" || name == "deferrable-stop") return 2;
  if (name == "relaxed-collisions") return N + 4;  // F_1, F_2..N, C_1..C_N, S_N, O
  if (name == "relaxed-all") return N + 2;
  return -1;  // a strategy the documentation does not know
}

bool is_passive(const std::string& name) { return name == "emergency-stop" || name == "deferrable-stop"; }

TEST(StrategyRegistry, NamesAreUniqueNonEmptyAndResolve) {
  std::set<std::string> seen;
  ASSERT_GE(strategy_registry().size(), 4u);
  for (const StrategyEntry& entry : strategy_registry()) {
    const std::string name(entry.name);
    EXPECT_FALSE(name.empty());
    EXPECT_FALSE(entry.paper_section.empty()) << name;
    EXPECT_FALSE(entry.summary.empty()) << name;
    EXPECT_TRUE(seen.insert(name).second) << "duplicate name " << name;
    EXPECT_EQ(find_strategy(name), &entry);
    const auto strategy = make(name);
    EXPECT_EQ(strategy->name(), name);
    EXPECT_EQ(strategy->settings().name, name);
    EXPECT_NE(strategy_names().find(name), std::string::npos);
  }
  EXPECT_EQ(find_strategy("no-such-strategy"), nullptr);
  EXPECT_EQ(find_strategy(""), nullptr);
}

TEST(StrategyRegistry, TheFourStrategiesOfThePaperAreRegistered) {
  for (const char* name : {"emergency-stop", "deferrable-stop", "relaxed-collisions", "relaxed-all"}) {
    EXPECT_NE(find_strategy(name), nullptr) << name;
  }
}

TEST(StrategyRegistry, UnknownNameIsRejectedWithTheKnownOnes) {
  StrategySettings settings;
  settings.name = "nope";
  try {
    (void)make_strategy(walking::RobotSettings{}, walking::ControllerSettings{}, settings);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "strategy.name: expected one of emergency-stop, deferrable-stop, relaxed-collisions, relaxed-all, "
              "got 'nope'");
  }
}

class StrategyContract : public ::testing::TestWithParam<std::string> {};

TEST_P(StrategyContract, LayoutHasTheDocumentedNumberOfLevels) {
  const std::string& name = GetParam();
  const StrategyEntry* entry = find_strategy(name);
  ASSERT_NE(entry, nullptr);
  for (const double horizon : {1.8, 1.0, 2.6}) {
    walking::ControllerSettings controller;
    controller.horizon = horizon;
    const walking::RobotSettings robot;
    const Index N = controller.num_samples(robot);
    StrategySettings settings;
    settings.name = name;
    const auto strategy = make_strategy(robot, controller, settings);
    ASSERT_NE(documented_levels(name, N), -1) << name << " is not documented";
    EXPECT_EQ(strategy->num_levels(), documented_levels(name, N)) << name << " H = " << horizon;
    EXPECT_EQ(entry->num_levels(N), documented_levels(name, N)) << name;
    // The hierarchy actually built has that many levels, people or not.
    const crowd::PerceivedPerson person{0, Vector2(3.0, 0.4), Vector2(-0.5, 0.0), 0.0, 0.0};
    for (const Index people : {0, 1}) {
      CycleInput input;
      input.state = walking::initial_state(robot);
      input.people = std::span<const crowd::PerceivedPerson>(&person, static_cast<std::size_t>(people));
      const Decision& d = strategy->decide(input);
      EXPECT_EQ(strategy->planner().controller().hierarchy().num_levels(), documented_levels(name, N)) << name;
      EXPECT_EQ(static_cast<Index>(d.level_satisfied.size()), documented_levels(name, N)) << name;
    }
  }
}

TEST_P(StrategyContract, WalksAloneWithoutAlarmAndItsPlansSatisfyLevel1) {
  const auto strategy = make(GetParam());
  LoopOptions options;
  options.duration = 4.0;
  const LoopResult run = run_loop(*strategy, {}, options);
  ASSERT_EQ(run.cycles.size(), 40u) << "the run ended early";
  EXPECT_FALSE(run.fall_time.has_value());
  for (const testing::LoopCycle& c : run.cycles) {
    EXPECT_FALSE(c.alarm) << "t = " << c.t;
    EXPECT_EQ(c.command, Command::kWalk) << "t = " << c.t;
    EXPECT_FALSE(c.following) << "t = " << c.t;
    EXPECT_EQ(c.solves, 1) << "t = " << c.t;
    EXPECT_EQ(c.horizon, 18) << "t = " << c.t;
    ASSERT_FALSE(c.level_satisfied.empty());
    EXPECT_TRUE(c.level_satisfied[0]) << "t = " << c.t;
    // Every constraint level (all but O) is satisfied.
    for (std::size_t j = 0; j + 1 < c.level_satisfied.size(); ++j) EXPECT_TRUE(c.level_satisfied[j]) << j;
  }
  // It walks: at 0.5 m/s from rest, well over a metre in 4 s, along x.
  EXPECT_GT(run.final_state.com(0, 0), 1.2);
  EXPECT_LT(std::abs(run.final_state.com(0, 1)), 0.15);
  EXPECT_NEAR(run.final_state.com(1, 0), 0.5, 0.1);
}

std::vector<crowd::Person> a_few_people() {
  return {crowd::Person{0, Vector2(4.0, 0.3), Vector2(-0.5, 0.0)}, crowd::Person{1, Vector2(3.0, -1.5), Vector2(-0.5, 0.2)},
          crowd::Person{2, Vector2(6.0, 1.0), Vector2(-1.0, -0.1)}};
}

void expect_same(const LoopResult& a, const LoopResult& b) {
  ASSERT_EQ(a.cycles.size(), b.cycles.size());
  for (std::size_t i = 0; i < a.cycles.size(); ++i) {
    const auto& x = a.cycles[i];
    const auto& y = b.cycles[i];
    EXPECT_EQ(x.command, y.command) << i;
    EXPECT_EQ(x.jerk, y.jerk) << i;  // bit for bit
    EXPECT_EQ(x.alarm, y.alarm) << i;
    EXPECT_EQ(x.horizon, y.horizon) << i;
    EXPECT_EQ(x.following, y.following) << i;
    EXPECT_EQ(x.solves, y.solves) << i;
    EXPECT_EQ(x.level_satisfied, y.level_satisfied) << i;
    EXPECT_EQ(x.state.com, y.state.com) << i;
  }
  EXPECT_EQ(a.collision_time, b.collision_time);
  EXPECT_EQ(a.fall_time, b.fall_time);
}

TEST_P(StrategyContract, DecideIsDeterministicAndResetEqualsFresh) {
  LoopOptions options;
  options.duration = 4.0;
  options.perception.position_error_bound = 0.15;  // random perception errors, from the seed
  options.perception.error_model = crowd::ErrorModel::kRedrawn;
  options.perception.velocity_error_bound = 0.05;
  const auto first = make(GetParam());
  const auto second = make(GetParam());
  const LoopResult a = run_loop(*first, a_few_people(), options);
  const LoopResult b = run_loop(*second, a_few_people(), options);
  expect_same(a, b);
  // run_loop resets the strategy first: a used strategy replays the fresh one.
  const LoopResult c = run_loop(*first, a_few_people(), options);
  expect_same(a, c);
  EXPECT_GT(a.cycles.size(), 5u);
}

// A person 6 m ahead walking straight at the robot at 1 m/s (relative speed 1.5 m/s).
std::vector<crowd::Person> head_on() { return {crowd::Person{0, Vector2(6.0, 0.0), Vector2(-1.0, 0.0)}}; }

TEST_P(StrategyContract, APersonWalkingStraightAtTheRobotRaisesTheAlarm) {
  const std::string& name = GetParam();
  const auto strategy = make(name);
  LoopOptions options;
  options.duration = 8.0;
  const LoopResult run = run_loop(*strategy, head_on(), options);
  const auto alarm = run.first_alarm();
  ASSERT_TRUE(alarm.has_value()) << name << ": no alarm";
  const testing::LoopCycle& at = run.cycles[static_cast<std::size_t>(*alarm)];
  // Raised before any collision, while the person is still beyond d0.
  EXPECT_GT(at.min_distance, 0.5) << name;
  if (run.collision_time) {
    EXPECT_LT(at.t, *run.collision_time) << name;
  }
  if (is_passive(name)) {
    // Passive safety: nothing happens while the robot moves; a collision can come only once it
    // stands (the person does not react), no earlier than the end of the last safe plan.
    EXPECT_FALSE(run.fall_time.has_value()) << name;
    if (run.collision_time) {
      EXPECT_TRUE(run.cycles.back().standing) << name;
      EXPECT_GE(*run.collision_time, at.t + (18 - 1) * 0.1 - 1e-9) << name;
    }
  }
}

TEST_P(StrategyContract, APersonPassingThreeMetresAsideRaisesNoAlarm) {
  const auto strategy = make(GetParam());
  LoopOptions options;
  options.duration = 8.0;
  const LoopResult run = run_loop(*strategy, {crowd::Person{0, Vector2(6.0, 3.0), Vector2(-1.0, 0.0)}}, options);
  ASSERT_EQ(run.cycles.size(), 80u) << "the run ended early";
  EXPECT_FALSE(run.any_alarm());
  Index seen = 0;
  for (const testing::LoopCycle& c : run.cycles) {
    seen += c.perceived;
    EXPECT_EQ(c.command, Command::kWalk);
  }
  EXPECT_GT(seen, 0) << "the person was never perceived: the test would prove nothing";
}

std::string printable(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Registry, StrategyContract, ::testing::ValuesIn(registered_names()), printable);

}  // namespace
}  // namespace crowdwalk::strategies
