#include "crowdwalk/strategies/cycle.hpp"

#include <stdexcept>

namespace crowdwalk::strategies {

std::string_view to_string(Command command) {
  switch (command) {
    case Command::kWalk: return "walk";
    case Command::kStand: return "stand";
    case Command::kResume: return "resume";
  }
  return "unknown";
}

CycleInput make_cycle_input(const walking::Plant& plant, std::span<const crowd::PerceivedPerson> people,
                            const Vector2& reference_velocity) {
  CycleInput input;
  input.state = plant.state();
  input.standing = plant.standing();
  if (input.standing) {
    walking::Plant resumed = plant;
    resumed.resume();
    input.resume_state = resumed.state();
  }
  input.people = people;
  input.reference_velocity = reference_velocity;
  return input;
}

void Decision::clear() {
  command = Command::kStand;
  jerk.setZero();
  landing = walking::Foot{};
  stand_on_both_feet = false;
  alarm = false;
  following_stored_plan = false;
  plan = nullptr;
  plan_offset = 0;
  horizon = 0;
  solves = 0;
  solved_horizon = 0;
  level_satisfied.clear();
  level_violation_sq.setZero();
  info = lexls::Info{};
  iterations = 0;
  solve_time_us = 0.0;
  build_time_us = 0.0;
}

walking::Foot landing_of(const walking::Plan& plan, const walking::RobotState& state) {
  const Index next = state.sample + 1;
  for (const walking::PlannedFootstep& f : plan.footsteps) {
    if (f.absolute_first_sample == next) return f.foot;
  }
  const walking::GaitState& gait = state.gait;
  if (gait.support == walking::Support::kDouble) return gait.foot(walking::other(gait.first_support));
  return gait.foot(gait.support == walking::Support::kLeft ? walking::Side::kRight : walking::Side::kLeft);
}

namespace {

// A plan made this cycle carries the timing it was made for (adaptive timing may have changed it).
void retime(const Decision& decision, walking::Plant& plant) {
  if (decision.plan == nullptr || decision.plan_offset != 0) return;
  const walking::GaitState& gait = plant.state().gait;
  if (decision.plan->first_support == gait.first_support && decision.plan->current_period == gait.current_period) {
    return;
  }
  plant.retime(decision.plan->first_support, decision.plan->current_period);
}

}  // namespace

void apply(const Decision& decision, walking::Plant& plant) {
  switch (decision.command) {
    case Command::kWalk:
      if (plant.standing()) throw std::logic_error("strategies::apply: command 'walk' while the plant is standing");
      retime(decision, plant);
      plant.advance(decision.jerk, decision.landing);
      return;
    case Command::kStand:
      if (!plant.standing()) plant.stand(decision.stand_on_both_feet);
      plant.advance_standing();
      return;
    case Command::kResume:
      if (!plant.standing()) throw std::logic_error("strategies::apply: command 'resume' while the plant is walking");
      plant.resume();
      retime(decision, plant);
      plant.advance(decision.jerk, decision.landing);
      return;
  }
}

}  // namespace crowdwalk::strategies
