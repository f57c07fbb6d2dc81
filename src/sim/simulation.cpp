#include "crowdwalk/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/contact.hpp"
#include "crowdwalk/crowd/crowd_model_settings.hpp"
#include "crowdwalk/crowd/perception.hpp"
#include "crowdwalk/strategies/registry.hpp"

namespace crowdwalk::sim {

using walking::Foot;
using walking::Plant;
using walking::Support;

std::string_view to_string(Outcome outcome) {
  switch (outcome) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kFall:
      return "fall";
  }
  return "unknown";
}

std::string_view to_string(FailureType type) {
  switch (type) {
    case FailureType::kNone:
      return "";
    case FailureType::kCollision:
      return "collision";
    case FailureType::kInfeasibleCop:
      return "infeasible_cop";
    case FailureType::kInfeasibleLeg:
      return "infeasible_leg";
    case FailureType::kInfeasibleCopAndLeg:
      return "infeasible_cop_and_leg";
  }
  return "unknown";
}

FailureType fall_type(double cop_violation, double leg_excess, double tolerance) {
  const bool cop = cop_violation > tolerance;
  const bool leg = leg_excess > tolerance;
  if (cop && leg) return FailureType::kInfeasibleCopAndLeg;
  if (cop) return FailureType::kInfeasibleCop;
  if (leg) return FailureType::kInfeasibleLeg;
  return FailureType::kNone;
}

double anticipation_time(const std::vector<CycleRecord>& records, double failure_time) {
  std::size_t first = records.size();
  while (first > 0 && records[first - 1].alarm) --first;
  if (first == records.size()) return 0.0;
  return failure_time - records[first].t;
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

namespace {
crowd::Crowd crowd_of(const Scenario& scenario) {
  scenario.validate();  // messages naming the key before anything is loaded
  return scenario.make_crowd();
}

std::unique_ptr<crowd::CrowdModel> crowd_model_of(const Scenario& scenario, const crowd::Crowd& people) {
  const crowd::CrowdModelSettings& settings = scenario.crowd.behaviour;
  crowd::CrowdModelInput input;
  input.crowd = &people;
  input.duration = scenario.simulation.duration;
  input.min_separation = scenario.collision_distance();  // the bodies: the robot is a disc of radius d0/2
  std::optional<crowd::UcyRecording> recording;
  if (settings.model == "replay") {
    recording = crowd::load_ucy(scenario.replay_path());
    input.recording = &*recording;
  }
  return crowd::make_crowd_model(settings, input);
}
}  // namespace

Simulation::Simulation(Scenario scenario) : Simulation(scenario, crowd_of(scenario)) {}

Simulation::Simulation(Scenario scenario, crowd::Crowd crowd)
    : scenario_(validated(scenario)),
      crowd_(std::move(crowd)),
      reference_(scenario_.reference_schedule()),
      plant_(scenario_.robot) {
  crowd::validate_crowd(crowd_, "crowd");
  crowd_model_ = crowd_model_of(scenario_, crowd_);
  if (scenario_.use_strategy) {
    strategy_ = strategies::make_strategy(scenario_.robot, scenario_.controller, scenario_.strategy);
  } else {
    mpc_ = std::make_unique<walking::WalkingMpc>(scenario_.robot, scenario_.controller);
  }
}

Simulation::~Simulation() = default;

const walking::WalkingMpc& Simulation::controller() const {
  return strategy_ ? strategy_->planner().controller() : *mpc_;
}

namespace {

std::vector<std::string> level_names(const walking::LevelLayout& layout) {
  std::vector<std::string> names;
  for (const auto& level : layout.levels) {
    std::string name;
    for (const walking::LevelEntry& e : level) {
      if (!name.empty()) name += "+";
      name += e.block;
      if (e.first_part != 0 || e.num_parts != walking::kAllParts) {
        // Per-sample blocks: part p is sample p + 1.
        if (e.num_parts == 1) {
          name += "_" + std::to_string(e.first_part + 1);
        } else {
          name += "_" + std::to_string(e.first_part + 1) + ".." +
                  (e.num_parts == walking::kAllParts ? std::string("N") : std::to_string(e.first_part + e.num_parts));
        }
      }
    }
    names.push_back(name);
  }
  return names;
}

void record_plan(Index cycle, const walking::Plan& plan, Index offset, Index horizon, std::vector<PlanSample>& out) {
  for (Index i = 1; i <= horizon; ++i) {
    const Index row = offset + i - 1;
    if (row >= plan.com.rows()) break;
    PlanSample& p = out.emplace_back();
    p.cycle = cycle;
    p.i = i;
    p.com = plan.com.row(row).transpose();
    p.cop = plan.cop.row(row).transpose();
  }
}

}  // namespace

RunResult Simulation::run(const CycleObserver& observer) {
  const walking::RobotSettings& robot = scenario_.robot;
  const SimulationSettings& settings = scenario_.simulation;
  const double T = robot.sampling_period;
  const double tolerance = settings.feasibility_tolerance;
  // d0 of the collision check (a property of the bodies) and d0 of the strategy's planning
  // margin (eq. 9, the people's drawn radius d0 + ‖m̃‖): equal unless simulation.collision_distance is given.
  const double d0 = scenario_.collision_distance();
  const double planning_d0 = scenario_.strategy.min_separation;
  const Index cycles = settings.num_cycles(robot);
  plant_.reset(walking::initial_state(robot, settings.first_support));
  if (mpc_) mpc_->reset();
  if (strategy_) strategy_->reset();
  Random random(derive_seed(settings.seed, kPerceptionStream));
  crowd::Perception perception(scenario_.perception);

  crowd_model_->reset();
  const std::vector<crowd::Person>& now = crowd_model_->people();
  // The robot as the people see it at the last cycle (a disc of radius d0/2 at the CoM): the
  // crowd's step from t to t + T decides on everyone's state at t.
  crowd::RobotAgent robot_agent{plant_.state().com_position(), plant_.state().com_velocity(), 0.5 * d0};
  const auto advance_crowd = [&](double t) {
    if (t > crowd_model_->time()) crowd_model_->advance(t, robot_agent);
  };

  RunResult result;
  result.records.reserve(static_cast<std::size_t>(cycles));
  result.people.reserve(static_cast<std::size_t>(cycles) * now.size());
  std::vector<crowd::PerceivedPerson> perceived;
  perceived.reserve(now.size());

  // footsteps.csv: the initial feet, each landing (when the trace has the cycle it is on the
  // ground from), and the future footsteps of each cycle's applied plan.
  const auto round_time = [T](Index cycle) { return std::round(static_cast<double>(cycle) * T * 1e9) / 1e9; };
  const auto record_footstep = [&](Index cycle, bool planned, double t, walking::Side side, const Foot& foot) {
    result.footsteps.push_back(FootstepSample{cycle, planned, t, side, foot});
  };
  record_footstep(0, false, 0.0, walking::Side::kLeft, plant_.state().gait.foot(walking::Side::kLeft));
  record_footstep(0, false, 0.0, walking::Side::kRight, plant_.state().gait.foot(walking::Side::kRight));
  const auto record_planned = [&](Index cycle, Index sample, const walking::Plan& plan) {
    for (const walking::PlannedFootstep& f : plan.footsteps) {
      if (f.absolute_first_sample <= sample) continue;  // already on the ground
      record_footstep(cycle, true, round_time(cycle + f.absolute_first_sample - sample), f.side, f.foot);
    }
  };
  const auto record_landing = [&](Index cycle, Index steps_before) {
    if (plant_.steps_taken() == steps_before || cycle + 1 >= cycles) return;  // no record at cycle + 1
    const walking::GaitState& gait = plant_.state().gait;
    const walking::Side side = gait.support == Support::kLeft ? walking::Side::kLeft : walking::Side::kRight;
    record_footstep(cycle + 1, false, round_time(cycle + 1), side, gait.foot(side));
  };

  Outcome outcome = Outcome::kSuccess;
  FailureType failure = FailureType::kNone;
  double end_time = static_cast<double>(cycles) * T;
  RunSummary extra;
  double min_distance = kInfinity;  // over the run

  // The failure checks at time t on what actually happened (formulation §6): collision first
  // (true distance < d0 − tolerance), then the plant (CoP, leg length beyond the tolerance).
  const auto check_failure = [&](double t, CycleRecord& r) {
    advance_crowd(t);
    const Vector2 c = plant_.state().com_position();
    std::size_t nearest = now.size();
    for (std::size_t p = 0; p < now.size(); ++p) {
      const double d = crowd::true_distance(c, now[p].position);
      if (d < r.min_distance) {
        r.min_distance = d;
        nearest = p;
      }
    }
    min_distance = std::min(min_distance, r.min_distance);
    const walking::PlantCheck check = plant_.check();
    r.cop_violation = check.cop_violation;
    r.leg_excess = check.leg_excess;
    if (nearest < now.size() && r.min_distance < d0 - tolerance) {
      const crowd::Person& m = now[nearest];
      const crowd::CollisionVelocities v =
          crowd::collision_velocities(c, plant_.state().com_velocity(), m.position, m.velocity);
      outcome = Outcome::kCollision;
      failure = FailureType::kCollision;
      extra.collided_person = m.id;
      extra.collision_robot_velocity = v.robot_velocity;
      extra.collision_person_velocity = v.person_velocity;
      extra.collision_distance = r.min_distance;
      return true;
    }
    const FailureType fall = fall_type(check.cop_violation, check.leg_excess, tolerance);
    if (fall != FailureType::kNone) {
      outcome = Outcome::kFall;
      failure = fall;
      return true;
    }
    return false;
  };

  for (Index k = 0; k < cycles; ++k) {
    const double t = std::round(static_cast<double>(k) * T * 1e9) / 1e9;  // k·T without rounding noise
    const Vector2 reference = reference_.at(t);
    // The sim's own stand/resume rule serves the plain controller only: a strategy decides
    // walking and standing itself.
    if (!strategy_) stand_or_resume(scenario_, reference, plant_, *mpc_);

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
    if (check_failure(t, r)) {  // failure ends the run
      end_time = t;
      break;
    }
    robot_agent.position = r.com;
    robot_agent.velocity = r.com_velocity;

    perception.perceive(t, now, r.com, random, perceived);
    r.perceived = static_cast<Index>(perceived.size());
    {
      std::size_t q = 0;  // perceived people come in crowd order
      for (const crowd::Person& p : now) {
        PersonSample& ps = result.people.emplace_back();
        ps.cycle = k;
        ps.id = p.id;
        ps.position = p.position;
        ps.velocity = p.velocity;
        if (q < perceived.size() && perceived[q].id == p.id) {
          const crowd::PerceivedPerson& e = perceived[q++];
          ps.perceived = true;
          ps.est_position = e.position;
          ps.est_velocity = e.velocity;
          ps.radius0 = planning_d0 + e.position_error_bound;
          ps.radius_rate = e.velocity_error_bound;
        }
      }
    }

    if (strategy_) {
      const strategies::Decision& d =
          strategy_->decide(strategies::make_cycle_input(plant_, perceived, reference));
      r.command = d.command;
      r.alarm = d.alarm;
      r.following_stored_plan = d.following_stored_plan;
      r.horizon = d.horizon;
      r.solves = d.solves;
      r.solved = d.solves > 0;
      if (r.solved) {
        r.status = d.info.status;
        r.iterations = d.iterations;
        r.solve_time_us = d.solve_time_us;
        r.build_time_us = d.build_time_us;
        r.level_satisfied = d.level_satisfied;
        if (observer) observer(k, strategy_->planner().controller());
      }
      if (d.plan != nullptr) {
        record_plan(k, *d.plan, d.plan_offset, d.horizon, result.plan);
        record_planned(k, plant_.state().sample, *d.plan);
      }
      const Index steps_before = plant_.steps_taken();
      strategies::apply(d, plant_);  // the landing is d.landing (not plan.next_footstep())
      record_landing(k, steps_before);
      continue;
    }

    if (plant_.standing()) {
      r.command = strategies::Command::kStand;
      plant_.advance_standing();
      continue;
    }
    const walking::Plan& plan = mpc_->step(state, reference);
    r.solved = true;
    r.solves = 1;
    r.horizon = plan.num_samples;
    r.status = plan.status();
    r.iterations = plan.info.iterations;
    r.solve_time_us = plan.info.solve_time_us;
    r.build_time_us = plan.build_time_us;
    r.level_satisfied = plan.level_satisfied;
    if (observer) observer(k, *mpc_);
    record_plan(k, plan, 0, plan.num_samples, result.plan);
    record_planned(k, state.sample, plan);
    // The swing foot lands where the plan puts the next footstep (kept in place if the plan has
    // none, which happens only with a horizon shorter than the rest of the step).
    const walking::PlannedFootstep* next = plan.next_footstep();
    Foot landing;
    if (next != nullptr) {
      landing = next->foot;
    } else if (state.gait.support != Support::kDouble) {
      landing = state.gait.foot(state.gait.support == Support::kLeft ? walking::Side::kRight : walking::Side::kLeft);
    }
    const Index steps_before = plant_.steps_taken();
    plant_.advance(plan.jerk.row(0).transpose(), landing);
    record_landing(k, steps_before);
  }
  // The state at the end of the run is checked too (not a row of the trace).
  CycleRecord end_check;
  const bool check_end = outcome == Outcome::kSuccess;
  if (check_end && check_failure(end_time, end_check)) {
    // end_time stays the duration: the failure happened during the last cycle.
  }
  result.summary = summarize(result.records, scenario_, outcome, end_time, plant_.steps_taken());
  RunSummary& s = result.summary;
  if (check_end) {
    s.max_cop_violation = std::max(s.max_cop_violation, end_check.cop_violation);
    s.max_leg_excess = std::max(s.max_leg_excess, end_check.leg_excess);
  }
  s.failure_type = std::string(to_string(failure));
  s.collided_person = extra.collided_person;
  s.collision_robot_velocity = extra.collision_robot_velocity;
  s.collision_person_velocity = extra.collision_person_velocity;
  s.collision_distance = extra.collision_distance;
  if (std::isfinite(min_distance)) s.min_distance = min_distance;
  s.final_com_x = plant_.state().com_position().x();
  s.final_com_y = plant_.state().com_position().y();
  if (is_failure(outcome)) {
    s.failure_time = end_time;
    // The alarms standing before the failure: the records before the failure's own row (which
    // holds the state at the failure and no decision), or every record after the end check.
    std::vector<CycleRecord> before(result.records.begin(),
                                    result.records.end() - (check_end ? 0 : 1));
    s.anticipation_time = anticipation_time(before, end_time);
  }
  for (const CycleRecord& r : result.records) {
    if (!r.alarm) continue;
    ++s.alarm_cycles;
    if (!s.first_alarm_time) s.first_alarm_time = r.t;
  }
  s.false_alarm = !is_failure(outcome) && s.first_alarm_time.has_value();
  s.seed = settings.seed;
  if (crowd_.origin) s.crowd_seed = crowd_.origin->seed;
  s.strategy = strategy_ ? std::string(strategy_->name()) : std::string();
  s.crowd_size = crowd_.size();
  if (crowd_.people.empty() && !result.people.empty()) {  // a replay: everybody who appeared
    std::vector<Index> ids;
    for (const PersonSample& p : result.people) ids.push_back(p.id);
    std::sort(ids.begin(), ids.end());
    s.crowd_size = static_cast<Index>(std::unique(ids.begin(), ids.end()) - ids.begin());
  }
  s.level_names = level_names(strategy_ ? strategy_->layout() : mpc_->layout());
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
  Vector2 mean_velocity = Vector2::Zero();
  Index averaged = 0;
  constexpr double kPersonalZone = 1.2;  // [m], Hall's personal distance (its far phase ends at 1.2 m)
  Index in_personal_zone = 0;
  for (const CycleRecord& r : records) {
    if (r.t < end_time - 1e-9 && r.min_distance < kPersonalZone) ++in_personal_zone;
    s.max_cop_violation = std::max(s.max_cop_violation, r.cop_violation);
    s.max_leg_excess = std::max(s.max_leg_excess, r.leg_excess);
    if (r.t >= scenario.simulation.velocity_average_start - 1e-9) {
      mean_velocity += r.com_velocity;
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
  if (averaged > 0) mean_velocity /= static_cast<double>(averaged);
  s.mean_velocity_x = mean_velocity.x();
  s.mean_velocity_y = mean_velocity.y();
  s.solve_time_median_us = percentile(solve_times, 0.5);
  s.solve_time_p95_us = percentile(solve_times, 0.95);
  s.solve_time_max_us = solve_times.empty() ? 0.0 : *std::max_element(solve_times.begin(), solve_times.end());
  s.cycle_time_median_us = percentile(cycle_times, 0.5);
  s.iterations_median = percentile(iterations, 0.5);
  s.personal_zone_time = static_cast<double>(in_personal_zone) * scenario.robot.sampling_period;
  return s;
}

}  // namespace crowdwalk::sim
