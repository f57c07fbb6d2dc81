// The closed loop with a crowd and the strategies (formulation §5–6): alarms before collisions,
// no alarm for a person passing aside, determinism, and the paper's claims on seeded crowds,
// checked on the records (the distance, the mode, the alarm), independently of the summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/sim/run_output.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {
namespace {

Scenario crowd_scenario(const std::string& strategy, double duration) {
  Scenario s;
  s.source = "test";
  s.simulation.duration = duration;
  s.use_strategy = true;
  s.strategy.name = strategy;
  return s;
}

crowd::Crowd one_person(const Vector2& position, const Vector2& velocity) {
  crowd::Crowd c;
  c.people.push_back(crowd::Person{0, position, velocity});
  return c;
}

// The index of the first record with the alarm, or records.size().
std::size_t first_alarm(const std::vector<CycleRecord>& records) {
  for (std::size_t k = 0; k < records.size(); ++k) {
    if (records[k].alarm) return k;
  }
  return records.size();
}

TEST(CrowdLoop, APersonWalkingAtTheRobotRaisesTheAlarmBeforeAnyCollision) {
  for (const char* name : {"emergency-stop", "deferrable-stop", "relaxed-collisions", "relaxed-all"}) {
    SCOPED_TRACE(name);
    Simulation sim(crowd_scenario(name, 8.0), one_person({6.0, 0.0}, {-1.0, 0.0}));
    const RunResult run = sim.run();
    const std::size_t alarm = first_alarm(run.records);
    ASSERT_LT(alarm, run.records.size()) << "no alarm";
    ASSERT_TRUE(run.summary.first_alarm_time.has_value());
    EXPECT_DOUBLE_EQ(*run.summary.first_alarm_time, run.records[alarm].t);
    // No record before the alarm is closer than d0 (the check is on the records' distances).
    for (std::size_t k = 0; k <= alarm; ++k) EXPECT_GE(run.records[k].min_distance, 0.5 - 1e-3) << "t = " << run.records[k].t;
    if (run.summary.outcome == Outcome::kCollision) {
      EXPECT_GT(*run.summary.failure_time, *run.summary.first_alarm_time);
      EXPECT_GT(run.summary.anticipation_time.value_or(0.0), 0.0);
      EXPECT_LT(run.records.back().min_distance, 0.5 - 1e-3);
      EXPECT_EQ(run.summary.collided_person, 0);
    }
    EXPECT_EQ(run.records[0].perceived, 0);  // 6 m away, R = 4 m
  }
}

TEST(CrowdLoop, APersonPassingThreeMetresAsideRaisesNoAlarm) {
  for (const char* name : {"emergency-stop", "relaxed-collisions"}) {
    SCOPED_TRACE(name);
    Simulation sim(crowd_scenario(name, 8.0), one_person({5.0, 3.0}, {-0.5, 0.0}));
    const RunResult run = sim.run();
    EXPECT_EQ(run.summary.outcome, Outcome::kSuccess);
    EXPECT_FALSE(run.summary.first_alarm_time.has_value());
    EXPECT_FALSE(run.summary.false_alarm);
    Index seen = 0;
    for (const CycleRecord& r : run.records) seen = std::max(seen, r.perceived);
    EXPECT_EQ(seen, 1);  // it was perceived, and still no alarm
  }
}

// Everything but the wall-clock timings.
void expect_same_records(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    const CycleRecord& x = a.records[k];
    const CycleRecord& y = b.records[k];
    ASSERT_EQ(x.com, y.com) << k;
    ASSERT_EQ(x.com_velocity, y.com_velocity) << k;
    ASSERT_EQ(x.cop, y.cop) << k;
    ASSERT_EQ(x.alarm, y.alarm) << k;
    ASSERT_EQ(x.perceived, y.perceived) << k;
    ASSERT_EQ(x.level_satisfied, y.level_satisfied) << k;
    ASSERT_EQ(x.horizon, y.horizon) << k;
    ASSERT_EQ(x.iterations, y.iterations) << k;
  }
  ASSERT_EQ(a.people.size(), b.people.size());
  for (std::size_t k = 0; k < a.people.size(); ++k) ASSERT_EQ(a.people[k].est_position, b.people[k].est_position);
}

TEST(CrowdLoop, SameScenarioAndSeedGiveTheSameRun) {
  Scenario s = crowd_scenario("relaxed-collisions", 4.0);
  s.crowd.source = CrowdKind::kGenerated;
  s.perception.position_error_bound = 0.15;
  s.perception.velocity_error_bound = 0.05;
  s.perception.error_model = crowd::ErrorModel::kRedrawn;  // other seeds, other errors
  s.simulation.seed = 11;
  Simulation first(s);
  Simulation second(s);
  const RunResult a = first.run();
  expect_same_records(a, second.run());
  expect_same_records(a, first.run());  // a second run of the same object too
  EXPECT_EQ(a.summary.crowd_seed, derive_seed(11, kCrowdStream));

  // Another seed: another crowd and other errors.
  s.simulation.seed = 12;
  const RunResult c = Simulation(s).run();
  EXPECT_NE(a.people.front().position, c.people.front().position);
  // The same stored crowd with another seed: same people, other perception errors.
  Scenario t = s;
  t.simulation.seed = 13;
  const crowd::Crowd stored = Simulation(s).crowd();
  const RunResult d = Simulation(t, stored).run();
  EXPECT_EQ(c.people.front().position, d.people.front().position);
  bool differs = false;
  for (std::size_t k = 0; k < std::min(c.people.size(), d.people.size()); ++k) {
    differs = differs || (c.people[k].perceived && d.people[k].perceived &&
                          c.people[k].est_position != d.people[k].est_position);
  }
  EXPECT_TRUE(differs);
}

// Every error model replays from the run's seed; exact gives the controller the true state with
// the radii of eq. (9) inflated by the bounds; persistent keeps each person's error; tracked's
// estimates stay within the bounds it reports (the people walk at constant velocity).
TEST(CrowdLoop, ErrorModelsReplayFromTheSeedAndKeepTheirContracts) {
  for (const crowd::ErrorModel model : {crowd::ErrorModel::kRedrawn, crowd::ErrorModel::kPersistent,
                                        crowd::ErrorModel::kExact, crowd::ErrorModel::kTracked}) {
    SCOPED_TRACE(std::string(crowd::to_string(model)));
    Scenario s = crowd_scenario("emergency-stop", 4.0);
    s.crowd.source = CrowdKind::kGenerated;
    s.perception.position_error_bound = 0.15;
    s.perception.velocity_error_bound = 0.05;
    s.perception.error_model = model;
    s.simulation.seed = 21;
    s.simulation.duration = 6.0;
    const RunResult a = Simulation(s).run();
    expect_same_records(a, Simulation(s).run());
    std::map<Index, Vector2> first_error;
    Index perceived = 0;
    for (const PersonSample& p : a.people) {
      if (!p.perceived) continue;
      ++perceived;
      const Vector2 e = p.est_position - p.position;
      const double radius_bound = p.radius0 - s.strategy.min_separation;  // the reported ‖m̃‖
      EXPECT_LE(e.norm(), radius_bound + 1e-12);
      EXPECT_LE((p.est_velocity - p.velocity).norm(), p.radius_rate + 1e-12);
      if (model == crowd::ErrorModel::kExact) {
        EXPECT_EQ(p.est_position, p.position);
        EXPECT_NEAR(radius_bound, 0.15, 1e-12);
      }
      if (model == crowd::ErrorModel::kPersistent) {
        const auto [it, fresh] = first_error.emplace(p.id, e);
        if (!fresh) {
          EXPECT_NEAR((e - it->second).norm(), 0.0, 1e-12);
        }
      }
    }
    EXPECT_GT(perceived, 0);
  }
}

TEST(CrowdLoop, AnticipationTimeIsTheStandingAlarm) {
  std::vector<CycleRecord> r(6);
  for (std::size_t k = 0; k < r.size(); ++k) r[k].t = 0.1 * static_cast<double>(k);
  EXPECT_EQ(anticipation_time(r, 0.6), 0.0);
  r[1].alarm = true;  // an alarm that ended: not standing
  EXPECT_EQ(anticipation_time(r, 0.6), 0.0);
  r[3].alarm = r[4].alarm = r[5].alarm = true;
  EXPECT_NEAR(anticipation_time(r, 0.6), 0.3, 1e-12);
}

// The paper's claim for passive safety without uncertainty and R ≥ H(ṁˣ + ċˣ_ref) + d0 (§IV-A,
// eq. 12): no collision while the robot executes a safe plan; a collision comes only once the
// robot stands, at least (N − 1)·T after the alarm.
TEST(CrowdLoop, EmergencyStopCollidesOnlyOnceStopped) {
  const int crowds = 10;
  int collisions = 0;
  std::vector<double> velocities;
  for (int seed = 1; seed <= crowds; ++seed) {
    Scenario s = crowd_scenario("emergency-stop", 12.0);
    s.crowd.source = CrowdKind::kGenerated;
    s.perception.fov_radius = 1.8 * (0.5 + 0.5) + 0.5 + 1.0;  // R_min + d0 + 1 m = 3.3 m
    s.simulation.seed = static_cast<std::uint64_t>(seed);
    Simulation sim(s);
    const RunResult run = sim.run();
    const Index N = sim.controller().num_samples();
    EXPECT_NE(run.summary.outcome, Outcome::kFall) << "seed " << seed;
    if (run.summary.outcome != Outcome::kCollision) continue;
    ++collisions;
    const CycleRecord& at = run.records.back();
    ASSERT_GE(run.records.size(), 2u);
    const CycleRecord& before = run.records[run.records.size() - 2];
    // The robot had completed its stop: it stands at the collision (or the last decision was to stand).
    EXPECT_TRUE(at.mode == walking::PlantMode::kStanding || before.command == strategies::Command::kStand)
        << "seed " << seed << ": collision at t = " << at.t << " while walking";
    ASSERT_TRUE(run.summary.first_alarm_time.has_value()) << "seed " << seed;
    EXPECT_GE(run.summary.anticipation_time.value_or(0.0), static_cast<double>(N - 1) * 0.1 - 1e-9) << "seed " << seed;
    velocities.push_back(*run.summary.collision_robot_velocity);
  }
  std::sort(velocities.begin(), velocities.end());
  std::printf("[ measured ] emergency-stop, R = 3.3 m, no uncertainty: %d collisions in %d crowds; robot velocity "
              "toward the person at each collision [m/s]:",
              collisions, crowds);
  for (const double v : velocities) std::printf(" %.4f", v);
  std::printf("\n");
  // A standing robot's CoM creeps toward its capture point: at most ω·‖ξ − c‖, a few cm/s.
  for (const double v : velocities) EXPECT_LT(std::abs(v), 0.1);
}

// Relaxed collisions (Hierarchy 2): a fall only after the robot gave up S_N (or a C_i): some
// level other than O unsatisfied, i.e. the alarm, before the fall.
TEST(CrowdLoop, RelaxedCollisionsFallsOnlyAfterGivingUpALevel) {
  int falls = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    Scenario s = crowd_scenario("relaxed-collisions", 10.0);
    s.crowd.source = CrowdKind::kGenerated;
    s.simulation.seed = static_cast<std::uint64_t>(seed);
    const RunResult run = Simulation(s).run();
    if (run.summary.outcome != Outcome::kFall) continue;
    ++falls;
    EXPECT_TRUE(run.summary.failure_type == to_string(FailureType::kInfeasibleCop) ||
                run.summary.failure_type == to_string(FailureType::kInfeasibleLeg) ||
                run.summary.failure_type == to_string(FailureType::kInfeasibleCopAndLeg));
    bool gave_up = false;
    for (std::size_t k = 0; k + 1 < run.records.size(); ++k) {
      const auto& levels = run.records[k].level_satisfied;
      for (std::size_t j = 0; j + 1 < levels.size(); ++j) gave_up = gave_up || levels[j] == 0;
    }
    EXPECT_TRUE(gave_up) << "seed " << seed << ": fall at t = " << *run.summary.failure_time
                         << " with every constraint level satisfied";
    EXPECT_TRUE(run.summary.first_alarm_time.has_value());
    std::printf("[ measured ] relaxed-collisions seed %d: %s at t = %.1f s, first alarm %.1f s, anticipation %.1f s\n",
                seed, run.summary.failure_type.c_str(), *run.summary.failure_time,
                *run.summary.first_alarm_time, *run.summary.anticipation_time);
  }
  std::printf("[ measured ] relaxed-collisions: %d falls in 6 crowds\n", falls);
}

}  // namespace
}  // namespace crowdwalk::sim
