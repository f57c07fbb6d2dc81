#include "crowdwalk/strategies/planning_strategy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

namespace crowdwalk::strategies {
namespace {

StrategySettings named(StrategySettings settings, const std::string& name) {
  settings.name = name;
  return settings;
}

double level_violation(const walking::Plan& plan, Index level) {
  return plan.satisfied(level) ? 0.0 : std::sqrt(plan.level_violation_sq[level]);
}

}  // namespace

void timing_candidates(const walking::GaitState& gait, const AdaptiveTiming& timing,
                       const walking::RobotSettings& robot, std::vector<TimingCandidate>& out) {
  out.clear();
  const Index K = robot.samples_per_step();
  const Index current = gait.period_samples(K);
  const bool both_feet = timing.first_support && gait.support == walking::Support::kDouble;
  const auto add = [&](Index length) {
    const Index encoded = length == K ? 0 : length;  // nominal stays 0, as in the fixed timing
    out.push_back({gait.first_support, encoded});
    if (both_feet) out.push_back({walking::other(gait.first_support), encoded});
  };
  add(current);
  const Index lo = std::max(timing.min_samples(robot), gait.phase + 1);
  const Index hi = timing.max_samples(robot);
  for (Index d = 1; current - d >= lo || current + d <= hi; ++d) {
    if (current - d >= lo) add(current - d);  // shorter first: the faster step
    if (current + d <= hi) add(current + d);
  }
}

bool better_timing(const walking::Plan& a, const walking::Plan& b, double tolerance) {
  const bool a_failed = a.status() == lexls::Status::kNumericalFailure;
  const bool b_failed = b.status() == lexls::Status::kNumericalFailure;
  if (a_failed != b_failed) return b_failed;
  const auto levels = static_cast<Index>(std::min(a.level_satisfied.size(), b.level_satisfied.size()));
  for (Index j = 0; j + 1 < levels; ++j) {
    const double va = level_violation(a, j);
    const double vb = level_violation(b, j);
    if (va < vb - tolerance) return true;
    if (va > vb + tolerance) return false;
  }
  return false;
}

PlanningStrategy::PlanningStrategy(std::string name, const walking::RobotSettings& robot,
                                   const walking::ControllerSettings& controller, const StrategySettings& settings,
                                   walking::LevelLayout layout)
    : name_(std::move(name)), layout_(std::move(layout)), planner_(robot, controller, named(settings, name_), layout_) {
  decision_.level_satisfied.reserve(layout_.levels.size());
  decision_.level_violation_sq.setZero(static_cast<Index>(layout_.levels.size()));
  adaptive_ = settings.adaptive_timing.enabled(robot);
}

void PlanningStrategy::reset() {
  planner_.reset();
  has_followed_ = false;
  begin_cycle();
}

void PlanningStrategy::begin_cycle() { decision_.clear(); }

void PlanningStrategy::restart_planner() { planner_.restart(); }

const walking::Plan& PlanningStrategy::solve(const walking::RobotState& state, const CycleInput& input,
                                             Index num_samples, bool with_reference, bool verdict_only) {
  const bool first = decision_.solves == 0;
  if (!adaptive_) {
    const walking::Plan& plan = solve_once(state, input, num_samples, with_reference, verdict_only);
    if (first) report(plan);
    return plan;
  }
  timing_candidates(state.gait, settings().adaptive_timing, planner_.controller().robot(), candidates_);
  const double tolerance = planner_.controller().controller().satisfaction_tolerance;
  walking::RobotState candidate = state;
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    candidate.gait.first_support = candidates_[c].first_support;
    candidate.gait.current_period = candidates_[c].current_period;
    const walking::Plan& plan = solve_once(candidate, input, num_samples, with_reference, verdict_only);
    if (c == 0 || better_timing(plan, best_, tolerance)) best_ = plan;
  }
  if (first) report(best_);
  return best_;
}

const walking::Plan& PlanningStrategy::solve_once(const walking::RobotState& state, const CycleInput& input,
                                                  Index num_samples, bool with_reference, bool verdict_only) {
  const walking::Plan& plan = planner_.plan(state, input.reference_velocity, input.people, num_samples,
                                            with_reference ? followed_plan() : nullptr, verdict_only);
  Decision& d = decision_;
  ++d.solves;
  d.iterations += plan.info.iterations;
  d.solve_time_us += plan.info.solve_time_us;
  d.build_time_us += plan.build_time_us;
  return plan;
}

void PlanningStrategy::report(const walking::Plan& plan) {
  Decision& d = decision_;
  d.solved_horizon = plan.num_samples;
  d.level_satisfied.assign(plan.level_satisfied.begin(), plan.level_satisfied.end());
  d.level_violation_sq = plan.level_violation_sq;
  d.info = plan.info;
}

void PlanningStrategy::adopt(const walking::Plan& plan, const walking::RobotState& state, Command command) {
  followed_ = plan;
  has_followed_ = true;
  report(followed_);
  Decision& d = decision_;
  d.command = command;
  d.jerk = followed_.jerk.row(0).transpose();
  d.landing = landing_of(followed_, state);
  d.plan = &followed_;
  d.plan_offset = 0;
  d.horizon = followed_.num_samples;
  d.following_stored_plan = false;
}

void PlanningStrategy::apply_unstored(const walking::Plan& plan, const walking::RobotState& state) {
  Decision& d = decision_;
  d.command = Command::kWalk;
  d.jerk = plan.jerk.row(0).transpose();
  d.landing = landing_of(plan, state);
  d.plan = &plan;
  d.plan_offset = 0;
  d.horizon = plan.num_samples;
  d.following_stored_plan = false;
}

Index PlanningStrategy::remaining(Index k) const {
  if (!has_followed_ || k < followed_.absolute_sample) return 0;
  return std::max<Index>(0, followed_.num_samples - (k - followed_.absolute_sample));
}

void PlanningStrategy::follow(const walking::RobotState& state) {
  const Index offset = state.sample - followed_.absolute_sample;
  Decision& d = decision_;
  d.command = Command::kWalk;
  d.jerk = followed_.jerk.row(offset).transpose();
  d.landing = landing_of(followed_, state);
  d.plan = &followed_;
  d.plan_offset = offset;
  d.horizon = followed_.num_samples - offset;
  d.following_stored_plan = true;
}

void PlanningStrategy::stand() {
  Decision& d = decision_;
  d.command = Command::kStand;
  d.stand_on_both_feet = false;
  d.plan = nullptr;
  d.plan_offset = 0;
  d.horizon = 0;
  d.following_stored_plan = false;
  has_followed_ = false;
}

bool PlanningStrategy::level1_safe(const walking::Plan& plan) {
  return plan.status() != lexls::Status::kNumericalFailure && !plan.level_satisfied.empty() && plan.satisfied(0);
}

bool PlanningStrategy::constraints_satisfied(const walking::Plan& plan) {
  if (plan.status() == lexls::Status::kNumericalFailure) return false;
  const auto levels = static_cast<Index>(plan.level_satisfied.size());
  for (Index j = 0; j + 1 < levels; ++j) {
    if (!plan.satisfied(j)) return false;
  }
  return true;
}

}  // namespace crowdwalk::strategies
