// The paper's claims measured over stored crowd sets (crowd::generate_crowd_set, the Table III
// generator): Hierarchy 2 falls only when the present sample cannot be kept feasible, and not
// at all with a wider lateral step region (§IV-C, doc/strategies.md §2 and §6); emergency-stop
// without perception errors and with R above eq. (12) anticipates every failure by the horizon,
// raises no alarm for a far crowd and only near misses in a sparse one (§V-A). The checks read
// the records (levels, plant checks, alarms), not only the summary. Numbers: doc/strategies.md §8.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "crowdwalk/crowd/crowd_set.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {
namespace {

Scenario claims_scenario(const std::string& strategy, double duration) {
  Scenario s;
  s.source = "test";
  s.simulation.duration = duration;
  s.use_strategy = true;
  s.strategy.name = strategy;
  return s;
}

std::vector<crowd::Crowd> stored_crowds(Index count, std::uint64_t base_seed, Index size = 16) {
  crowd::CrowdSettings settings;  // Table III: 16 people at 0.5 m/s over 10 m × 8 m
  settings.size = size;
  return crowd::generate_crowd_set(settings, base_seed, count);
}

// The record whose decision led to the failure: the one before the failure's own row, or the
// last one when the failure was found by the end-of-run check.
const CycleRecord& deciding_record(const RunResult& run) {
  const auto& r = run.records;
  if (*run.summary.failure_time > r.back().t + 1e-9) return r.back();
  return r[r.size() - 2];
}

// Hierarchy 2 with perception errors (Table III, ‖m̃‖ = 0.15 m, ‖ṁ̃‖ = 0.05 m/s). With F_1 on its
// own first level [default], the plant is exactly feasible after every cycle whose F_1 was
// satisfied, so a fall comes only after a cycle where F_1 itself could not be satisfied (the
// solver minimizes F_1's violation first: the present was infeasible, the fall unavoidable).
// The literal layout ({F_1..N} one level) is run on the same crowds for comparison (printed):
// its falls come from the least-squares violation of F, largest at sample 1, being applied.
TEST(CrowdClaims, Hierarchy2FallsOnlyWhenThePresentSampleIsInfeasible) {
  const std::vector<crowd::Crowd> crowds = stored_crowds(6, 4242);
  int falls = 0, literal_falls = 0;
  int future_infeasible = 0;  // cycles with F_1 satisfied and F_2..N not
  int literal_applied = 0;    // literal cycles with F unsatisfied and the next CoP off the foot
  for (std::size_t c = 0; c < crowds.size(); ++c) {
    SCOPED_TRACE("crowd " + std::to_string(c));
    Scenario s = claims_scenario("relaxed-collisions", 10.0);
    s.perception.position_error_bound = 0.15;
    s.perception.error_model = crowd::ErrorModel::kRedrawn;  // as measured in doc/strategies.md §8
    s.perception.velocity_error_bound = 0.05;
    s.simulation.seed = 100 + c;
    const RunResult run = Simulation(s, crowds[c]).run();
    ASSERT_EQ(run.summary.level_names.front(), "F_1");
    const auto& r = run.records;
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
      ASSERT_FALSE(r[k].level_satisfied.empty());
      if (r[k].level_satisfied[0] == 0) continue;
      if (r[k].level_satisfied[1] == 0) ++future_infeasible;
      // F_1 satisfied at cycle k ⇒ the state at k + 1 is feasible to the solver's precision.
      EXPECT_LE(r[k + 1].cop_violation, 1e-6) << "t = " << r[k + 1].t;
      EXPECT_LE(r[k + 1].leg_excess, 1e-6) << "t = " << r[k + 1].t;
    }
    if (run.summary.outcome == Outcome::kFall) {
      ++falls;
      ASSERT_GE(r.size(), 2u);
      const CycleRecord& decided = deciding_record(run);
      EXPECT_EQ(decided.level_satisfied[0], 0) << "fall at t = " << *run.summary.failure_time
                                               << " after a cycle with F_1 satisfied";
      // Not a fall of a few tenths of a millimetre: the predicted violation was there before.
      ASSERT_TRUE(run.summary.first_alarm_time.has_value());
      EXPECT_GE(run.summary.anticipation_time.value_or(0.0), 0.1);
    }

    s.strategy.present_feasibility_first = false;
    const RunResult literal = Simulation(s, crowds[c]).run();
    ASSERT_EQ(literal.summary.level_names.front(), "F");
    if (literal.summary.outcome == Outcome::kFall) ++literal_falls;
    for (std::size_t k = 0; k + 1 < literal.records.size(); ++k) {
      const CycleRecord& d = literal.records[k];
      if (!d.level_satisfied.empty() && d.level_satisfied[0] == 0 && literal.records[k + 1].cop_violation > 1e-6) {
        ++literal_applied;
      }
    }
    std::printf("[ measured ] crowd %zu: literal Hierarchy 2: %s at %.1f s (CoP %.2e m, leg %.2e m over); with F_1 "
                "first: %s at %.1f s (CoP %.2e m, leg %.2e m over), anticipation %.1f s\n",
                c, std::string(to_string(literal.summary.outcome)).c_str(), literal.summary.end_time,
                literal.summary.max_cop_violation, literal.summary.max_leg_excess,
                std::string(to_string(run.summary.outcome)).c_str(), run.summary.end_time,
                run.summary.max_cop_violation, run.summary.max_leg_excess, run.summary.anticipation_time.value_or(0.0));
  }
  std::printf("[ measured ] Hierarchy 2, errors 0.15 m / 0.05 m/s, 6 crowds x 10 s: %d falls with F_1 first, %d with "
              "the literal layout; %d cycles with F_2..N infeasible and the plant exact (F_1 first); %d literal "
              "cycles applying a CoP off the foot\n",
              falls, literal_falls, future_infeasible, literal_applied);
  // The situation the split is for did occur, and the literal layout did apply the violation.
  EXPECT_GT(future_infeasible, 0);
  EXPECT_GT(literal_applied, 0);
  // Both layouts solve the same problems until F is first infeasible; after that the runs differ
  // (a literal collision can become a later fall), so the counts are reported, not compared.
  EXPECT_GT(literal_falls, 0);  // the crowds do exercise an infeasible F
}

// What makes F infeasible in the first place: the robot dodges sideways (the C_i are above S_N)
// faster than steps within the footstep region (7) can follow. With a wider lateral region
// (robot.max_feet_separation 0.6 m instead of the 0.4 m [default]) the same crowds give no fall.
TEST(CrowdClaims, Hierarchy2DoesNotFallWithAWiderLateralStepRegion) {
  const std::vector<crowd::Crowd> crowds = stored_crowds(6, 4242);
  int falls = 0, failures = 0;
  for (std::size_t c = 0; c < crowds.size(); ++c) {
    Scenario s = claims_scenario("relaxed-collisions", 10.0);
    s.robot.max_feet_separation = 0.6;
    s.perception.position_error_bound = 0.15;
    s.perception.error_model = crowd::ErrorModel::kRedrawn;  // as measured in doc/strategies.md §8
    s.perception.velocity_error_bound = 0.05;
    s.simulation.seed = 100 + c;
    const RunResult run = Simulation(s, crowds[c]).run();
    if (run.summary.outcome == Outcome::kFall) ++falls;
    if (is_failure(run.summary.outcome)) ++failures;
    for (const CycleRecord& r : run.records) {
      if (!r.level_satisfied.empty()) {
        EXPECT_EQ(r.level_satisfied[0], 1) << "crowd " << c << ", t = " << r.t;
      }
    }
  }
  std::printf("[ measured ] Hierarchy 2, max_feet_separation 0.6 m, same 6 crowds: %d falls, %d failures\n", falls,
              failures);
  EXPECT_EQ(falls, 0);
}

// One emergency-stop run, as the claims need it.
struct StopRun {
  Outcome outcome = Outcome::kSuccess;
  bool alarm = false, false_alarm = false;
  double end_time = 0.0, first_alarm = 0.0, anticipation = 0.0;
  double min_distance = kInfinity;  // true distance to the nearest person over the run [m]
  Index max_perceived = 0;
  // Stops: cycles the robot stood; whether it stood at the end of the run (never walked on); the
  // lateral offset of the held CoP (= the capture point) from the support centre when it last
  // stood, signed outward (+: toward the foot's outer side) [m].
  Index standing_cycles = 0;
  bool stuck = false;
  double stand_offset = 0.0;
  walking::Support stand_support = walking::Support::kDouble;
};

// emergency-stop, no perception error, R = 4 m ≥ R_min + d0 = H(ṁˣ + ċˣ_ref) + d0 = 2.3 m.
std::vector<StopRun> run_emergency_stop(const std::vector<crowd::Crowd>& crowds, double duration, Index& N) {
  std::vector<StopRun> runs;
  for (std::size_t c = 0; c < crowds.size(); ++c) {
    Scenario s = claims_scenario("emergency-stop", duration);
    s.perception.fov_radius = 4.0;
    Simulation sim(s, crowds[c]);
    const RunResult run = sim.run();
    N = sim.controller().num_samples();
    const RunSummary& m = run.summary;
    StopRun& out = runs.emplace_back();
    out.outcome = m.outcome;
    out.alarm = m.first_alarm_time.has_value();
    out.false_alarm = m.false_alarm;
    out.end_time = m.end_time;
    out.first_alarm = m.first_alarm_time.value_or(0.0);
    out.anticipation = m.anticipation_time.value_or(0.0);
    out.min_distance = m.min_distance.value_or(kInfinity);
    for (const CycleRecord& r : run.records) {
      out.max_perceived = std::max(out.max_perceived, r.perceived);
      if (r.mode != walking::PlantMode::kStanding) continue;
      ++out.standing_cycles;
      out.stand_support = r.support;
      const double dy = r.cop.y() - r.foot.y();
      out.stand_offset = r.support == walking::Support::kRight ? -dy : dy;
    }
    out.stuck = !run.records.empty() && run.records.back().mode == walking::PlantMode::kStanding;
    // The summary's alarm and anticipation, recomputed from the records: the alarm standing
    // without a break up to the last decision before the failure.
    const auto& rec = run.records;
    EXPECT_EQ(out.alarm, std::any_of(rec.begin(), rec.end(), [](const CycleRecord& r) { return r.alarm; }));
    if (is_failure(m.outcome)) {
      const std::size_t end = *m.failure_time > rec.back().t + 1e-9 ? rec.size() : rec.size() - 1;
      std::size_t first = end;
      while (first > 0 && rec[first - 1].alarm) --first;
      EXPECT_DOUBLE_EQ(out.anticipation, first == end ? 0.0 : *m.failure_time - rec[first].t);
    }
    if (out.alarm || is_failure(m.outcome)) {
      std::printf("[ measured ] crowd %zu: %s at %.1f s, first alarm %.1f s, anticipation %.1f s, min distance "
                  "%.3f m%s; stood %td cycles%s, last on %s with the capture point %+.4f m outward of the centre\n",
                  c, std::string(to_string(m.outcome)).c_str(), m.end_time, out.first_alarm, out.anticipation,
                  out.min_distance, m.false_alarm ? ", false alarm" : "", out.standing_cycles,
                  out.stuck ? " (still standing at the end)" : "",
                  std::string(walking::to_string(out.stand_support)).c_str(), out.stand_offset);
    }
  }
  return runs;
}

int count(const std::vector<StopRun>& runs, bool (*pred)(const StopRun&)) {
  return static_cast<int>(std::count_if(runs.begin(), runs.end(), pred));
}

// §V-A: "all failures are anticipated as early as permitted by the limits of the FoV and the
// prediction horizon". The alarm of cycle k follows the plan of cycle k − 1, which ends at
// k − 1 + N, so a collision after the stop comes at least (N − 1)·T after the alarm.
TEST(CrowdClaims, EmergencyStopAnticipatesEveryFailureByTheHorizon) {
  Index N = 0;
  const std::vector<StopRun> runs = run_emergency_stop(stored_crowds(24, 2016), 20.0, N);
  std::printf("[ measured ] emergency-stop, 24 crowds of 16 at 0.5 m/s, R = 4 m, no error, 20 s: %d collisions, "
              "%d falls, %d runs with an alarm, %d false alarms; anticipation of each failure [s]:",
              count(runs, [](const StopRun& r) { return r.outcome == Outcome::kCollision; }),
              count(runs, [](const StopRun& r) { return r.outcome == Outcome::kFall; }),
              count(runs, [](const StopRun& r) { return r.alarm; }),
              count(runs, [](const StopRun& r) { return r.false_alarm; }));
  for (const StopRun& r : runs) {
    if (is_failure(r.outcome)) std::printf(" %.1f", r.anticipation);
  }
  std::printf("\n");
  EXPECT_EQ(count(runs, [](const StopRun& r) { return r.outcome == Outcome::kFall; }), 0);
  EXPECT_GT(count(runs, [](const StopRun& r) { return r.outcome == Outcome::kCollision; }), 0);  // a real test
  for (const StopRun& r : runs) {
    if (!is_failure(r.outcome)) continue;
    EXPECT_TRUE(r.alarm);
    EXPECT_GE(r.anticipation, static_cast<double>(N - 1) * 0.1 - 1e-9) << "failure at " << r.end_time;
  }
}

// A far crowd: everybody walks straight (no lateral speed) at least 2.5 m to the side of the
// robot's path, within the FoV: perceived, never near, no alarm at all.
TEST(CrowdClaims, EmergencyStopRaisesNoAlarmWhenTheCrowdIsFar) {
  crowd::CrowdSettings settings;
  settings.size = 8;
  settings.lateral_speed_stddev = 0.0;
  settings.area_y_min = 2.5;
  settings.area_y_max = 4.0;
  std::vector<crowd::Crowd> crowds = crowd::generate_crowd_set(settings, 99, 6);
  for (crowd::Crowd& c : crowd::generate_crowd_set(settings, 98, 6)) {  // and mirrored, on the right
    for (crowd::Person& p : c.people) p.position.y() = -p.position.y();
    crowds.push_back(std::move(c));
  }
  Index N = 0;
  const std::vector<StopRun> runs = run_emergency_stop(crowds, 20.0, N);
  for (const StopRun& r : runs) {
    EXPECT_GT(r.max_perceived, 0);
    EXPECT_FALSE(r.alarm);
    EXPECT_EQ(r.outcome, Outcome::kSuccess);
  }
}

// A sparse crowd (2 people, Table III otherwise): no failure; an alarm, when there is one, is a
// near miss: the stop it starts keeps a person at d0 (the stop plan's active constraint).
TEST(CrowdClaims, EmergencyStopAlarmsInASparseCrowdAreNearMisses) {
  Index N = 0;
  const std::vector<StopRun> runs = run_emergency_stop(stored_crowds(24, 7, 2), 20.0, N);
  const int near_misses = count(runs, [](const StopRun& r) { return r.alarm && r.min_distance < 0.5 + 0.01; });
  std::printf("[ measured ] emergency-stop, 24 crowds of 2 at 0.5 m/s, R = 4 m, no error, 20 s: %d failures, %d runs "
              "with an alarm (%d false alarms), %d of them near misses (a person within d0 + 1 cm)\n",
              count(runs, [](const StopRun& r) { return is_failure(r.outcome); }),
              count(runs, [](const StopRun& r) { return r.alarm; }),
              count(runs, [](const StopRun& r) { return r.false_alarm; }), near_misses);
  EXPECT_EQ(count(runs, [](const StopRun& r) { return is_failure(r.outcome); }), 0);
  EXPECT_EQ(near_misses, count(runs, [](const StopRun& r) { return r.alarm; }));
}

}  // namespace
}  // namespace crowdwalk::sim
