#include "crowdwalk/sim/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace crowdwalk::sim {

using walking::Foot;
using walking::Plant;
using walking::Support;

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kCompleted:
      return "completed";
    case Outcome::kInfeasibleCop:
      return "infeasible_cop";
    case Outcome::kInfeasibleLeg:
      return "infeasible_leg_length";
  }
  return "unknown";
}

namespace {

const Scenario& validated(const Scenario& scenario) {
  scenario.validate();
  return scenario;
}

// Nearest-rank percentile.
double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// simulation.stand_when_stopped: stand (formulation §6) once the capture point lies in the
// support polygon, or, just after a landing, in the hull of both feet; resume when ċ_ref ≠ 0.
void stand_or_resume(const Scenario& scenario, const Vector2& reference, Plant& plant, walking::WalkingMpc& mpc) {
  if (!scenario.simulation.stand_when_stopped) return;
  const bool stop = reference.squaredNorm() == 0.0;
  if (plant.standing()) {
    if (!stop) {
      plant.resume();
      mpc.reset();  // the previous plan belongs to another gait
    }
    return;
  }
  if (!stop) return;
  const Vector2 xi = plant.capture_point();
  if (plant.support_polygon().contains(xi)) {
    plant.stand(false);
    return;
  }
  const walking::GaitState& gait = plant.state().gait;
  if (gait.support != Support::kDouble && gait.phase == 0) {  // a foot has just landed
    const auto hull = walking::double_support_polygon(gait.feet[0], gait.feet[1], scenario.robot.foot_half_size());
    if (hull.contains(xi)) plant.stand(true);
  }
}

}  // namespace

Simulation::Simulation(Scenario scenario)
    : scenario_(validated(scenario)),
      reference_(scenario_.reference_schedule()),
      mpc_(scenario_.robot, scenario_.controller),
      plant_(scenario_.robot) {}

RunResult Simulation::run(const CycleObserver& observer) {
  const walking::RobotSettings& robot = scenario_.robot;
  const SimulationSettings& settings = scenario_.simulation;
  const double T = robot.sampling_period;
  const Index cycles = settings.num_cycles(robot);
  plant_.reset(walking::initial_state(robot, settings.first_support));
  mpc_.reset();

  RunResult result;
  result.records.reserve(static_cast<std::size_t>(cycles));
  Outcome outcome = Outcome::kCompleted;
  double end_time = static_cast<double>(cycles) * T;

  const auto failure_of = [&](const walking::PlantCheck& check) {
    if (check.cop_violation > settings.feasibility_tolerance) return Outcome::kInfeasibleCop;
    if (check.leg_excess > settings.feasibility_tolerance) return Outcome::kInfeasibleLeg;
    return Outcome::kCompleted;
  };

  for (Index k = 0; k < cycles; ++k) {
    const double t = std::round(static_cast<double>(k) * T * 1e9) / 1e9;  // k·T without rounding noise
    const Vector2 reference = reference_.at(t);
    // (A strategy and a crowd plug in here: perceive, then decide from the state and the people.)
    stand_or_resume(scenario_, reference, plant_, mpc_);

    const walking::RobotState& state = plant_.state();
    CycleRecord& r = result.records.emplace_back();
    r.t = t;
    r.com = state.com_position();
    r.com_velocity = state.com_velocity();
    r.com_acceleration = state.com_acceleration();
    r.cop = plant_.cop();
    r.foot = plant_.support_centre();
    r.support = state.gait.support;
    r.mode = plant_.mode();
    r.reference_velocity = reference;
    const walking::PlantCheck check = plant_.check();
    r.cop_violation = check.cop_violation;
    r.leg_excess = check.leg_excess;
    if (const Outcome o = failure_of(check); is_failure(o)) {  // failure ends the run
      outcome = o;
      end_time = t;
      break;
    }

    if (plant_.standing()) {
      plant_.advance_standing();
      continue;
    }
    const walking::Plan& plan = mpc_.step(state, reference);
    r.solved = true;
    r.status = plan.status();
    r.iterations = plan.info.iterations;
    r.solve_time_us = plan.info.solve_time_us;
    r.build_time_us = plan.build_time_us;
    r.level_satisfied = plan.level_satisfied;
    if (observer) observer(k, mpc_);
    // The swing foot lands where the plan puts the next footstep (kept in place if the plan has
    // none, which happens only with a horizon shorter than the rest of the step).
    const walking::PlannedFootstep* next = plan.next_footstep();
    Foot landing;
    if (next != nullptr) {
      landing = next->foot;
    } else if (state.gait.support != Support::kDouble) {
      landing = state.gait.foot(state.gait.support == Support::kLeft ? walking::Side::kRight : walking::Side::kLeft);
    }
    plant_.advance(plan.jerk.row(0).transpose(), landing);
    // (People advance here; collisions are checked with the new state.)
  }
  // The state at the end of the run is checked too.
  const bool check_end = outcome == Outcome::kCompleted;
  const walking::PlantCheck end_check = plant_.check();
  if (check_end) outcome = failure_of(end_check);
  result.summary = summarize(result.records, scenario_, outcome, end_time, plant_.steps_taken());
  if (check_end) {
    result.summary.max_cop_violation = std::max(result.summary.max_cop_violation, end_check.cop_violation);
    result.summary.max_leg_excess = std::max(result.summary.max_leg_excess, end_check.leg_excess);
  }
  return result;
}

RunSummary summarize(const std::vector<CycleRecord>& records, const Scenario& scenario, Outcome outcome,
                     double end_time, Index steps) {
  RunSummary s;
  s.outcome = outcome;
  s.end_time = end_time;
  s.cycles = static_cast<Index>(records.size());
  s.steps = steps;
  std::vector<double> solve_times, cycle_times, iterations;
  Index averaged = 0;
  for (const CycleRecord& r : records) {
    s.max_cop_violation = std::max(s.max_cop_violation, r.cop_violation);
    s.max_leg_excess = std::max(s.max_leg_excess, r.leg_excess);
    if (r.t >= scenario.simulation.velocity_average_start - 1e-9) {
      s.mean_velocity += r.com_velocity;
      ++averaged;
    }
    if (!r.solved) continue;
    ++s.solves;
    if (r.status != lexls::Status::kSolved) ++s.solver_not_solved;
    if (s.level_unsatisfied.size() < r.level_satisfied.size()) s.level_unsatisfied.resize(r.level_satisfied.size(), 0);
    for (std::size_t j = 0; j < r.level_satisfied.size(); ++j) {
      if (r.level_satisfied[j] == 0) ++s.level_unsatisfied[j];
    }
    solve_times.push_back(r.solve_time_us);
    cycle_times.push_back(r.solve_time_us + r.build_time_us);
    iterations.push_back(static_cast<double>(r.iterations));
    s.iterations_max = std::max(s.iterations_max, r.iterations);
  }
  if (averaged > 0) s.mean_velocity /= static_cast<double>(averaged);
  s.solve_time_median_us = percentile(solve_times, 0.5);
  s.solve_time_p95_us = percentile(solve_times, 0.95);
  s.solve_time_max_us = solve_times.empty() ? 0.0 : *std::max_element(solve_times.begin(), solve_times.end());
  s.cycle_time_median_us = percentile(cycle_times, 0.5);
  s.iterations_median = percentile(iterations, 0.5);
  return s;
}

}  // namespace crowdwalk::sim
