#include "crowdwalk/eval/sim_runner.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::eval {

sim::Scenario sweep_base_scenario(const SweepSpec& spec) {
  if (spec.scenario_path.empty()) return sim::Scenario{};
  const std::string where = spec.source + ": scenario: " + spec.scenario_path;
  // The keys the sweep sets itself must not be in the base (they would be silently overridden).
  try {
    const YAML::Node root = YAML::Load(spec.scenario_text);
    const auto refuse = [&](const char* section, const char* key, const char* by) {
      const YAML::Node s = root[section];
      if (!s.IsDefined()) return;
      if (key == nullptr || (s.IsMap() && s[key].IsDefined())) {
        throw InvalidInput(where + ": " + section + (key ? std::string(".") + key : std::string()) +
                           ": expected no value in a sweep's base scenario (" + by + " sets it), got one");
      }
    };
    if (root.IsMap()) {
      refuse("crowd", nullptr, "the sweep's stored crowd sets");
      refuse("perception", nullptr, "grid.fov_radius, grid.uncertainty and grid.error_model");
      refuse("strategy", "name", "grid.strategy");
      refuse("strategy", "min_separation", "grid.d0");
      refuse("controller", "horizon", "grid.horizon");
      refuse("simulation", "duration", "the sweep's duration");
      refuse("simulation", "seed", "the run's seed");
      refuse("simulation", "collision_distance", "grid.collision_d0, or grid.d0 without it");
    }
  } catch (const YAML::Exception&) {
    // parse_scenario below reports the syntax error with its position.
  }
  return sim::parse_scenario(spec.scenario_text, spec.scenario_path);
}

sim::Scenario run_scenario(const sim::Scenario& base, const RunSpec& spec) {
  sim::Scenario s = base;
  s.use_strategy = true;
  s.strategy.name = spec.strategy;
  s.strategy.min_separation = spec.d0;
  s.simulation.collision_distance = spec.collision_d0;
  s.controller.horizon = spec.horizon;
  s.perception.fov_radius = spec.fov_radius;
  s.perception.position_error_bound = spec.position_error;
  s.perception.velocity_error_bound = spec.velocity_error;
  // RunSpec::error_model was checked by the sweep's parser; an unknown name is refused here too.
  const auto model = crowd::error_model_from_string(spec.error_model);
  if (!model) {
    throw InvalidInput("error_model: expected one of " + std::string(crowd::error_model_names()) + ", got '" +
                       spec.error_model + "'");
  }
  s.perception.error_model = *model;
  s.simulation.duration = spec.duration;
  s.simulation.seed = spec.run_seed;
  s.crowd = sim::CrowdSource{};  // the run's stored crowd is given to the simulation
  s.crowd.behaviour.model = spec.crowd_model;
  s.crowd.behaviour.sees_robot = spec.sees_robot;
  return s;
}

RunRecord record_of(const sim::RunSummary& s) { return RunRecord{static_cast<const sim::RunMetrics&>(s)}; }

void SimRunner::check(const RunSpec& spec) const { run_scenario(base_, spec).validate(); }

RunRecord SimRunner::run(const RunSpec& spec, const crowd::Crowd& crowd) {
  sim::Simulation simulation(run_scenario(base_, spec), crowd);
  const sim::RunResult result = simulation.run();
  return record_of(result.summary);
}

}  // namespace crowdwalk::eval
