#include "closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/contact.hpp"
#include "crowdwalk/crowd/perception.hpp"
#include "crowdwalk/strategies/registry.hpp"

namespace crowdwalk::strategies::testing {

std::optional<Index> LoopResult::first_alarm() const {
  for (const LoopCycle& c : cycles) {
    if (c.alarm) return c.k;
  }
  return std::nullopt;
}

LoopResult run_loop(Strategy& strategy, const std::vector<crowd::Person>& people, const LoopOptions& options,
                    const walking::RobotSettings& robot) {
  strategy.reset();
  walking::Plant plant(robot);
  plant.reset(walking::initial_state(robot));
  Random random(options.seed);
  std::vector<crowd::Person> now(people.size());
  std::vector<crowd::PerceivedPerson> perceived;
  LoopResult result;
  const double T = robot.sampling_period;
  const auto cycles = static_cast<Index>(std::llround(options.duration / T));
  for (Index k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * T;
    for (std::size_t p = 0; p < people.size(); ++p) now[p] = people[p].at(t);
    const Vector2 c = plant.state().com_position();
    double nearest = std::numeric_limits<double>::infinity();
    for (const crowd::Person& p : now) nearest = std::min(nearest, crowd::true_distance(c, p.position));
    if (nearest < options.min_separation - options.tolerance) {
      result.collision_time = t;
      break;
    }
    if (!plant.check().feasible(options.tolerance)) {
      result.fall_time = t;
      break;
    }
    crowd::perceive(now, c, options.perception, random, perceived);
    const CycleInput input = make_cycle_input(plant, perceived, options.reference_velocity);
    const Decision& d = strategy.decide(input);

    LoopCycle& r = result.cycles.emplace_back();
    r.k = k;
    r.t = t;
    r.state = plant.state();
    r.standing = plant.standing();
    r.capture_point = plant.capture_point();
    r.capture_point_in_support = plant.support_polygon().contains(r.capture_point, 1e-9);
    r.min_distance = nearest;
    r.perceived = static_cast<Index>(perceived.size());
    r.people = perceived;
    r.command = d.command;
    r.jerk = d.jerk;
    r.alarm = d.alarm;
    r.following = d.following_stored_plan;
    r.horizon = d.horizon;
    r.plan_offset = d.plan_offset;
    r.plan_sample = d.plan != nullptr ? d.plan->absolute_sample : -1;
    r.solves = d.solves;
    r.solved_horizon = d.solved_horizon;
    r.level_satisfied = d.level_satisfied;
    if (options.keep_plans && d.plan != nullptr) r.plan = *d.plan;
    apply(d, plant);
  }
  result.final_state = plant.state();
  return result;
}

std::unique_ptr<Strategy> make(const std::string& name, StrategySettings settings) {
  settings.name = name;
  return make_strategy(walking::RobotSettings{}, walking::ControllerSettings{}, settings);
}

}  // namespace crowdwalk::strategies::testing
