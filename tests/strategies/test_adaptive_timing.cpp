// Adaptive step timing by candidates (issue 19 item 2): the candidate set, the lexicographic
// choice, the settings, and in closed loop two dodges, one that another first foot or another
// length makes and one that only a period shorter than the paper's 0.8 s makes, with the plant
// following the chosen timing sample by sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>

#include "closed_loop.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd_io.hpp"
#include "crowdwalk/strategies/planning_strategy.hpp"
#include "crowdwalk/strategies/registry.hpp"

namespace crowdwalk::strategies {
namespace {

using testing::LoopCycle;
using testing::LoopOptions;
using testing::LoopResult;

walking::GaitState gait(walking::Support support, Index phase, Index current_period = 0) {
  walking::GaitState g;
  g.support = support;
  g.phase = phase;
  g.current_period = current_period;
  g.first_support = walking::Side::kRight;
  return g;
}

std::string text(const std::vector<TimingCandidate>& c) {
  std::string out;
  for (const TimingCandidate& t : c) {
    out += (out.empty() ? "" : " ") + std::string(t.first_support == walking::Side::kLeft ? "L" : "R") +
           std::to_string(t.current_period);
  }
  return out;
}

TEST(AdaptiveTiming, CandidatesStartWithTheCurrentTimingThenTheNearestLengths) {
  const walking::RobotSettings robot;  // K = 8
  AdaptiveTiming a;
  std::vector<TimingCandidate> c;
  timing_candidates(gait(walking::Support::kLeft, 0), a, robot, c);
  EXPECT_EQ(text(c), "R0");  // off: the nominal timing only
  a.first_support = true;
  timing_candidates(gait(walking::Support::kLeft, 0), a, robot, c);
  EXPECT_EQ(text(c), "R0");  // single support: its foot is on the ground
  timing_candidates(gait(walking::Support::kDouble, 3), a, robot, c);
  EXPECT_EQ(text(c), "R0 L0");
  a.min_step_duration = 0.5;
  a.max_step_duration = 1.0;
  timing_candidates(gait(walking::Support::kDouble, 0), a, robot, c);
  EXPECT_EQ(text(c), "R0 L0 R7 L7 R9 L9 R6 L6 R10 L10 R5 L5");  // 0 stands for K = 8
  a.first_support = false;
  timing_candidates(gait(walking::Support::kRight, 6), a, robot, c);
  EXPECT_EQ(text(c), "R0 R7 R9 R10");  // L > phase
  timing_candidates(gait(walking::Support::kRight, 6, 9), a, robot, c);
  EXPECT_EQ(text(c), "R9 R0 R10 R7");  // the current (retimed) length first
  timing_candidates(gait(walking::Support::kRight, 9, 10), a, robot, c);
  EXPECT_EQ(text(c), "R10");
}

walking::Plan planted(std::vector<double> violations) {  // per level; the last is O
  walking::Plan p;
  p.info.status = lexls::Status::kSolved;
  p.level_violation_sq.resize(static_cast<Index>(violations.size()));
  for (std::size_t j = 0; j < violations.size(); ++j) {
    p.level_satisfied.push_back(violations[j] == 0.0 ? 1 : 0);
    p.level_violation_sq[static_cast<Index>(j)] = violations[j] * violations[j];
  }
  return p;
}

TEST(AdaptiveTiming, TheLexicographicOrderComparesConstraintLevelsInPriorityOrderWithinTheTolerance) {
  const double tol = 1e-7;
  EXPECT_TRUE(better_timing(planted({0, 0.1, 5}), planted({0, 0.2, 1}), tol));
  EXPECT_FALSE(better_timing(planted({0, 0.2, 1}), planted({0, 0.1, 5}), tol));
  EXPECT_TRUE(better_timing(planted({0, 0.3, 0}), planted({1e-3, 0, 0}), tol));  // level 1 first
  EXPECT_FALSE(better_timing(planted({0, 0.1, 1}), planted({0, 0.1 + 0.5e-7, 9}), tol));  // a tie
  EXPECT_FALSE(better_timing(planted({0, 0, 1}), planted({0, 0, 9}), tol));  // O is not compared
  walking::Plan failed = planted({0, 0, 0});
  failed.info.status = lexls::Status::kNumericalFailure;
  EXPECT_TRUE(better_timing(planted({1, 1, 1}), failed, tol));
  EXPECT_FALSE(better_timing(failed, planted({1, 1, 1}), tol));
}

std::string message_of(const AdaptiveTiming& a) {
  StrategySettings s;
  s.adaptive_timing = a;
  try {
    s.validate(walking::RobotSettings{}, walking::ControllerSettings{});
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(AdaptiveTiming, SettingsAreValidatedWithTheKeyAndTheExpectedValue) {
  AdaptiveTiming a;
  EXPECT_EQ(message_of(a), "");
  a.min_step_duration = 0.55;
  EXPECT_EQ(message_of(a),
            "strategy.adaptive_timing.min_step_duration: expected a multiple of robot.sampling_period (0.1 s), got 0.55");
  a.min_step_duration = -0.5;
  EXPECT_EQ(message_of(a),
            "strategy.adaptive_timing.min_step_duration: expected 0 (robot.step_duration) or a duration in (0, 100] "
            "[s], got -0.5");
  a.min_step_duration = 0.9;
  a.max_step_duration = 1.0;
  EXPECT_EQ(message_of(a),
            "strategy.adaptive_timing: expected min_step_duration <= robot.step_duration (0.8 s) <= "
            "max_step_duration, got [0.9, 1]");
  a.min_step_duration = 0.5;
  a.max_step_duration = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of(a).find("strategy.adaptive_timing.max_step_duration: expected 0"), std::string::npos);
  a.max_step_duration = 0.0;
  EXPECT_EQ(message_of(a), "");
  EXPECT_TRUE(a.enabled(walking::RobotSettings{}));
  EXPECT_FALSE(AdaptiveTiming{}.enabled(walking::RobotSettings{}));
}

// The lead's crowd (tests/data/gait/README.md): relaxed-collisions, D_max = 0.6 m, H = 1.8 s,
// R = 4 m, exact perception. A person is within reach at t = 0; with the paper's timing the left
// foot must swing first, the footstep region keeps it from the right, and the robot falls at
// t = 2.0 s after one step.
struct Dodge {
  LoopResult run;
  walking::RobotSettings robot;
};

// relaxed-collisions with D_max = 0.6 m and `timing`, among `people`, for `duration` [s].
Dodge dodge(const AdaptiveTiming& timing, const std::vector<crowd::Person>& people, double duration) {
  Dodge d;
  d.robot.max_feet_separation = 0.6;
  StrategySettings settings;
  settings.name = "relaxed-collisions";
  settings.adaptive_timing = timing;
  const auto strategy = make_strategy(d.robot, walking::ControllerSettings{}, settings);
  LoopOptions options;
  options.duration = duration;
  options.keep_plans = true;
  d.run = testing::run_loop(*strategy, people, options, d.robot);
  return d;
}

Dodge dodge(const AdaptiveTiming& timing) {
  const crowd::Crowd crowd =
      crowd::load_crowd(std::filesystem::path(CROWDWALK_SOURCE_DIR) / "tests/data/gait/tables-crowd-002.csv");
  return dodge(timing, crowd.people, 6.0);
}

// Sample by sample: the support at k + 1 is the one the plan adopted at k was made for (the
// plant follows the chosen timing), and the CoP is in the support polygon and the legs within
// length on the plant (to the loop's 1 mm, measured here, not only through the loop's check).
void expect_plant_follows_the_chosen_timing(const Dodge& d) {
  const Index K = d.robot.samples_per_step();
  const double k_cop = d.robot.com_height / d.robot.gravity;
  for (std::size_t n = 0; n + 1 < d.run.cycles.size(); ++n) {
    const LoopCycle& c = d.run.cycles[n];
    const LoopCycle& next = d.run.cycles[n + 1];
    ASSERT_TRUE(c.plan.has_value()) << c.k;
    ASSERT_EQ(c.plan_sample, c.k) << "relaxed-collisions adopts a fresh plan every cycle";
    const walking::GaitState& g = c.state.gait;
    walking::GaitState planned = g;
    planned.first_support = c.plan->first_support;
    planned.current_period = c.plan->current_period;
    const bool ends = g.phase + 1 == planned.period_samples(K);
    EXPECT_EQ(next.state.gait.phase, ends ? 0 : g.phase + 1) << next.k;
    if (!ends) {
      EXPECT_EQ(next.state.gait.support, g.support) << next.k;
    } else if (g.support == walking::Support::kDouble) {
      EXPECT_EQ(next.state.gait.support, walking::support_of(planned.first_support)) << next.k;
    } else {
      EXPECT_NE(next.state.gait.support, g.support) << next.k;
      const walking::PlannedFootstep* f = c.plan->next_footstep();
      ASSERT_NE(f, nullptr);
      EXPECT_EQ(f->absolute_first_sample, next.k);  // the plan's footstep lands at that sample
      EXPECT_EQ(next.state.gait.foot(f->side).position, f->foot.position);
    }
    const walking::RobotState& s = next.state;
    const Vector2 cop = s.com_position() - k_cop * s.com_acceleration();
    EXPECT_LE(walking::support_polygon(s.gait, d.robot.foot_half_size()).violation(cop), 1e-3) << next.k;
    const Vector2 c_pos = s.com_position();
    double leg = (c_pos - s.gait.feet[0].position).norm();
    if (s.gait.support == walking::Support::kRight) leg = (c_pos - s.gait.feet[1].position).norm();
    if (s.gait.support == walking::Support::kDouble) leg = std::min(leg, (c_pos - s.gait.feet[1].position).norm());
    EXPECT_LE(leg, d.robot.leg_length + 1e-3) << next.k;
  }
}

// The first sample of the first single support, and its foot.
std::pair<Index, walking::Support> first_single_support(const LoopResult& run) {
  for (const LoopCycle& c : run.cycles) {
    if (c.state.gait.support != walking::Support::kDouble) return {c.k, c.state.gait.support};
  }
  return {-1, walking::Support::kDouble};
}

TEST(AdaptiveTiming, WithThePapersTimingTheRobotFallsAfterOneStep) {
  const Dodge d = dodge(AdaptiveTiming{});
  ASSERT_TRUE(d.run.fall_time.has_value());
  EXPECT_NEAR(*d.run.fall_time, 2.0, 1e-9);
  EXPECT_FALSE(d.run.collision_time.has_value());
  EXPECT_EQ(first_single_support(d.run), std::make_pair(Index{8}, walking::Support::kRight));
}

TEST(AdaptiveTiming, ChoosingTheFirstFootDodgesOnTheOtherSide) {
  AdaptiveTiming timing;
  timing.first_support = true;
  const Dodge d = dodge(timing);
  EXPECT_FALSE(d.run.fall_time.has_value());
  EXPECT_FALSE(d.run.collision_time.has_value());
  EXPECT_NEAR(d.run.cycles.back().t, 5.9, 1e-9);
  // The left foot supports first (the right one swings to the right); the durations stay nominal.
  EXPECT_EQ(first_single_support(d.run), std::make_pair(Index{8}, walking::Support::kLeft));
  expect_plant_follows_the_chosen_timing(d);
}

TEST(AdaptiveTiming, AFasterStartDodgesWithTheSameFirstFoot) {
  AdaptiveTiming timing;
  timing.min_step_duration = 0.5;
  timing.max_step_duration = 1.0;
  const Dodge d = dodge(timing);
  EXPECT_FALSE(d.run.fall_time.has_value());
  EXPECT_FALSE(d.run.collision_time.has_value());
  EXPECT_NEAR(d.run.cycles.back().t, 5.9, 1e-9);
  const auto [sample, support] = first_single_support(d.run);
  EXPECT_EQ(support, walking::Support::kRight);  // the paper's first foot
  EXPECT_LT(sample, 8);                          // the double support ended early: a faster first step
  Index solves_max = 0;
  for (const LoopCycle& c : d.run.cycles) solves_max = std::max(solves_max, c.solves);
  EXPECT_EQ(solves_max, 6);  // at most 6 candidate lengths in [0.5, 1.0] s
  expect_plant_follows_the_chosen_timing(d);
}

// A dodge that only the faster step makes (the issue's test list), designed from the geometry: a
// person at (0, −1.5) m walking +y at 1 m/s heads for the robot's start, is within d0 = 0.5 m of it
// from t = 1.0 s and on it at t = 1.5 s. The robot starts at rest in double support (relaxed-
// collisions, D_max = 0.6 m, ċ_ref = (0.5, 0) m/s). With the paper's 0.8 s its first foot lifts at
// 0.8 s and lands at 1.6 s, after she has arrived, and over its feet alone the CoM cannot get 0.5 m
// from her path; a range that only lengthens periods (0.8–1.0 s) is no faster. A range reaching
// below 0.8 s lifts the first foot at 0.5 s and lands it at 1.2 s, ahead and away from her.
Dodge side_arrival(const AdaptiveTiming& timing) {
  return dodge(timing, {crowd::Person{0, Vector2(0.0, -1.5), Vector2(0.0, 1.0)}}, 4.0);
}

// The samples at which the support changes, with the new support.
std::vector<std::pair<Index, walking::Support>> support_changes(const LoopResult& run) {
  std::vector<std::pair<Index, walking::Support>> out;
  for (std::size_t n = 1; n < run.cycles.size(); ++n) {
    const walking::Support s = run.cycles[n].state.gait.support;
    if (s != run.cycles[n - 1].state.gait.support) out.emplace_back(run.cycles[n].k, s);
  }
  return out;
}

AdaptiveTiming durations(double min, double max) {
  AdaptiveTiming a;
  a.min_step_duration = min;
  a.max_step_duration = max;
  return a;
}

TEST(AdaptiveTiming, APersonArrivingFromTheSideIsHitWithThePapersTimingAndWithLongerPeriodsOnly) {
  for (const AdaptiveTiming& timing : {AdaptiveTiming{}, durations(0.8, 1.0)}) {
    SCOPED_TRACE(timing.max_step_duration);
    const Dodge d = side_arrival(timing);
    ASSERT_TRUE(d.run.collision_time.has_value());
    EXPECT_FALSE(d.run.fall_time.has_value());
    // She is hit in the first single support, before the first footstep lands.
    EXPECT_GE(*d.run.collision_time, 1.0 - 1e-9);
    EXPECT_LT(*d.run.collision_time, 1.6);
    const auto changes = support_changes(d.run);
    ASSERT_EQ(changes.size(), 1U);
    EXPECT_GE(changes[0].first, 8);  // the double support lasted 0.8 s or more
    EXPECT_NE(changes[0].second, walking::Support::kDouble);
  }
}

TEST(AdaptiveTiming, APersonArrivingFromTheSideIsDodgedOnlyByAPeriodShorterThanThePapers) {
  for (const AdaptiveTiming& timing : {durations(0.5, 0.8), durations(0.5, 1.0)}) {
    SCOPED_TRACE(timing.max_step_duration);
    const Dodge d = side_arrival(timing);
    EXPECT_FALSE(d.run.collision_time.has_value());
    EXPECT_FALSE(d.run.fall_time.has_value());
    EXPECT_NEAR(d.run.cycles.back().t, 3.9, 1e-9);
    // The reason: the double support ends after 0.5 s and the dodging step, the first, lands after a
    // single support of 0.7 s, at 1.2 s, where the paper's timing lands it at 1.6 s; it lands ahead
    // and to the left, away from her.
    const auto changes = support_changes(d.run);
    ASSERT_GE(changes.size(), 2U);
    EXPECT_EQ(changes[0], std::make_pair(Index{5}, walking::Support::kRight));
    EXPECT_EQ(changes[1], std::make_pair(Index{12}, walking::Support::kLeft));
    const LoopCycle& at_landing = d.run.cycles[12];
    ASSERT_EQ(at_landing.k, 12);
    const walking::Foot& landed = at_landing.state.gait.foot(walking::Side::kLeft);
    EXPECT_GT(landed.position.x(), 0.3);
    EXPECT_GT(landed.position.y(), 0.1);
    for (const LoopCycle& c : d.run.cycles) EXPECT_GE(c.min_distance, 0.5 - 1e-3) << c.k;
    expect_plant_follows_the_chosen_timing(d);
  }
}

}  // namespace
}  // namespace crowdwalk::strategies
