// Scenario files: defaults, every section read through visit(), and exact error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/sim/scenario.hpp"

namespace crowdwalk::sim {
namespace {

std::string error_of(const std::string& yaml) {
  try {
    (void)parse_scenario(yaml, "test.yaml");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scenario, EmptyFileGivesTheDefaults) {
  const Scenario s = parse_scenario("", "empty.yaml");
  EXPECT_DOUBLE_EQ(s.robot.com_height, 0.80);
  EXPECT_DOUBLE_EQ(s.controller.horizon, 1.8);
  EXPECT_DOUBLE_EQ(s.simulation.duration, 20.0);
  EXPECT_EQ(s.reference_schedule().at(5.0), Vector2(0.5, 0.0));
  EXPECT_EQ(s.source, "empty.yaml");
}

TEST(Scenario, ReadsEveryKindOfField) {
  const Scenario s = parse_scenario(R"(
robot:
  sampling_period: 0.05
  step_duration: 0.6
  leg_polygon_sides: 12
controller:
  horizon: 2.0
  warm_start: cold
  solver:
    least_norm: false
    iteration_limit_per_row: 7
simulation:
  duration: 4.5
  seed: 18446744073709551615
  first_support: left
  stand_when_stopped: false
  reference_velocity:
    - {time: 0, velocity: [0.3, 0]}
    - {time: 2, velocity: [0, 0.3], interpolation: polar}
)",
                                    "ok.yaml");
  EXPECT_DOUBLE_EQ(s.robot.sampling_period, 0.05);
  EXPECT_EQ(s.robot.leg_polygon_sides, 12);
  EXPECT_EQ(s.controller.warm_start, walking::WarmStartMode::kCold);
  EXPECT_FALSE(s.controller.solver.least_norm);
  EXPECT_EQ(s.controller.solver.iteration_limit_per_row, 7);
  EXPECT_EQ(s.simulation.seed, 18446744073709551615ULL);
  EXPECT_EQ(s.simulation.first_support, walking::Side::kLeft);
  EXPECT_FALSE(s.simulation.stand_when_stopped);
  ASSERT_EQ(s.simulation.reference_velocity.size(), 2u);
  EXPECT_EQ(s.simulation.reference_velocity[1].interpolation, Interpolation::kPolar);
  EXPECT_NEAR((s.reference_schedule().at(1.0) - Vector2(0.3 / std::sqrt(2.0), 0.3 / std::sqrt(2.0))).norm(), 0.0,
              1e-12);
  EXPECT_EQ(s.simulation.num_cycles(s.robot), 90);
}

// Turning feet (doc/walking.md §2): off by default, read as a nested section, echoed in the JSON.
TEST(Scenario, TurningFeetAreAControllerSection) {
  EXPECT_EQ(parse_scenario("", "empty.yaml").controller.turning.yaw_reference, walking::YawReference::kNone);
  const Scenario s = parse_scenario(
      "controller:\n  turning: {yaw_reference: planned_velocity, max_yaw_change: 0.3, heading: 1}\n", "t.yaml");
  EXPECT_EQ(s.controller.turning.yaw_reference, walking::YawReference::kPlannedVelocity);
  EXPECT_EQ(s.controller.turning.max_yaw_change, 0.3);
  EXPECT_EQ(s.controller.turning.max_relative_yaw, 0.4);
  EXPECT_EQ(s.controller.turning.heading, 1.0);
  const auto j = nlohmann::json::parse(scenario_to_json(s));
  EXPECT_EQ(j["controller"]["turning"]["yaw_reference"], "planned_velocity");
  EXPECT_EQ(parse_scenario(scenario_to_json(s), "echo.yaml").controller.turning, s.controller.turning);
}

TEST(Scenario, UnknownKeysAreErrors) {
  EXPECT_EQ(error_of("crowds: {}\n"),
            "test.yaml: unknown key 'crowds' (expected one of: robot, controller, simulation, crowd, perception, "
            "strategy, goal)");
  EXPECT_EQ(error_of("crowd:\n  generate:\n    speed: 1\n"),
            "test.yaml: unknown key 'crowd.generate.speed' (expected one of: size, crowd_speed, lateral_speed_stddev, "
            "clip_lateral_speed, lateral_speed_clip, lateral_speed_distribution, area_x_min, area_x_max, area_y_min, area_y_max, "
            "min_initial_distance, max_placement_attempts, archetype)");
  EXPECT_EQ(error_of("perception: {radius: 4}\n"),
            "test.yaml: unknown key 'perception.radius' (expected one of: fov_radius, position_error_bound, "
            "velocity_error_bound, error_model, tracking_position_gain, tracking_velocity_gain)");
  EXPECT_EQ(error_of("strategy: {d0: 0.5}\n"),
            "test.yaml: unknown key 'strategy.d0' (expected one of: name, min_separation, reference_com, "
            "replan_when_stopped, min_deferred_horizon, present_feasibility_first, stop_in_feasibility, "
            "adaptive_timing)");
  EXPECT_EQ(error_of("strategy:\n  adaptive_timing: {first_support: true, step: 1}\n"),
            "test.yaml: unknown key 'strategy.adaptive_timing.step' (expected one of: first_support, "
            "min_step_duration, max_step_duration)");
  EXPECT_EQ(error_of("strategy:\n  adaptive_timing: {max_step_duration: 0.7}\n"),
            "test.yaml: strategy.adaptive_timing: expected min_step_duration <= robot.step_duration (0.8 s) <= "
            "max_step_duration, got [0, 0.7]");
  EXPECT_EQ(error_of("controller:\n  turning: {yaw_reference: sideways}\n"),
            "test.yaml: controller.turning.yaw_reference: expected one of none, reference_velocity, planned_velocity, "
            "fixed, away_from_collision, got 'sideways'");
  EXPECT_EQ(error_of("controller:\n  turning: {yaw_reference: fixed, max_relative_yaw: 2}\n"),
            "test.yaml: controller.turning.max_relative_yaw: expected an angle in (0, pi/2] [rad], got 2");
  EXPECT_EQ(error_of("robot:\n  foo: 1\n"),
            "test.yaml: unknown key 'robot.foo' (expected one of: com_height, gravity, foot_length, foot_width, "
            "leg_length, feet_separation, max_feet_separation, max_step_length, leg_polygon_sides, step_duration, "
            "sampling_period)");
  EXPECT_EQ(error_of("controller:\n  solver:\n    tolerance: 1\n"),
            "test.yaml: unknown key 'controller.solver.tolerance' (expected one of: feasibility_tolerance, "
            "dual_tolerance, rank_tolerance, step_regularization, least_norm, iteration_limit_per_row, "
            "degenerate_steps_before_bland, refactorization_period, warm_start_rounds, dual_path, dual_probe_after)");
  EXPECT_EQ(error_of("simulation:\n  reference_velocity:\n    - {time: 0, velocity: [0.5, 0], speed: 1}\n"),
            "test.yaml: unknown key 'simulation.reference_velocity[0].speed' (expected one of: time, velocity, "
            "interpolation)");
}

TEST(Scenario, WrongTypesNameTheKeyAndTheExpectedValue) {
  EXPECT_EQ(error_of("robot:\n  com_height: tall\n"), "test.yaml: robot.com_height: expected a number, got 'tall'");
  EXPECT_EQ(error_of("robot:\n  com_height:\n"), "test.yaml: robot.com_height: expected a number, got nothing");
  EXPECT_EQ(error_of("robot:\n  leg_polygon_sides: 8.5\n"),
            "test.yaml: robot.leg_polygon_sides: expected an integer, got '8.5'");
  EXPECT_EQ(error_of("robot: [1, 2]\n"), "test.yaml: robot: expected a map, got a list");
  EXPECT_EQ(error_of("controller:\n  reference_velocity: [0.5]\n"),
            "test.yaml: controller.reference_velocity: expected a list of two numbers [x, y], got a list");
  EXPECT_EQ(error_of("controller:\n  warm_start: hot\n"),
            "test.yaml: controller.warm_start: expected one of cold, shifted_solution, shifted_working_set, got 'hot'");
  EXPECT_EQ(error_of("simulation:\n  stand_when_stopped: 1\n"),
            "test.yaml: simulation.stand_when_stopped: expected true or false, got '1'");
  EXPECT_EQ(error_of("simulation:\n  first_support: middle\n"),
            "test.yaml: simulation.first_support: expected one of left, right, got 'middle'");
  EXPECT_EQ(error_of("simulation:\n  seed: -3\n"), "test.yaml: simulation.seed: expected an integer >= 0, got '-3'");
  EXPECT_EQ(error_of("simulation:\n  reference_velocity:\n    - {velocity: [0.5, 0]}\n"),
            "test.yaml: simulation.reference_velocity[0].time: expected a number, got nothing");
  EXPECT_EQ(error_of("- 1\n- 2\n"), "test.yaml: the file: expected a map, got a list");
  EXPECT_EQ(error_of("robot: {com_height: [\n").rfind("test.yaml:2:1: expected valid YAML, got ", 0), 0u)
      << error_of("robot: {com_height: [\n");
}

TEST(Scenario, ImpossibleValuesNameTheKey) {
  EXPECT_EQ(error_of("robot:\n  sampling_period: -1\n"),
            "test.yaml: robot.sampling_period: expected a number > 0, got -1");
  EXPECT_EQ(error_of("robot:\n  sampling_period: 0\n"),
            "test.yaml: robot.sampling_period: expected a number > 0, got 0");
  EXPECT_EQ(error_of("controller:\n  horizon: 1.85\n"),
            "test.yaml: controller.horizon: expected a multiple of robot.sampling_period (0.1), got 1.85");
  EXPECT_EQ(error_of("robot:\n  foot_length: -0.24\n"),
            "test.yaml: robot.foot_length: expected a number > 0, got -0.24");
  EXPECT_EQ(error_of("robot:\n  max_feet_separation: 0.1\n"),
            "test.yaml: robot.max_feet_separation: expected a number >= robot.feet_separation (0.2), got 0.1");
  EXPECT_EQ(error_of("simulation:\n  duration: 2.05\n"),
            "test.yaml: simulation.duration: expected a multiple of robot.sampling_period (0.1), got 2.05");
  EXPECT_EQ(error_of("simulation:\n  reference_velocity:\n    - {time: 3, velocity: [0.5, 0]}\n    - {time: 1, "
                     "velocity: [0, 0]}\n"),
            "test.yaml: simulation.reference_velocity[1].time: expected a time >= the previous keyframe's (3), got 1");
  EXPECT_EQ(error_of("controller:\n  reference_velocity: [0.5, 0]\nsimulation:\n  reference_velocity:\n    - {time: "
                     "0, velocity: [0.5, 0]}\n"),
            "test.yaml: simulation.reference_velocity: expected either controller.reference_velocity (a constant) "
            "or simulation.reference_velocity (a schedule), got both");
  EXPECT_EQ(error_of("simulation:\n  walking_start: -1\n"),
            "test.yaml: simulation.walking_start: expected a number >= 0 (0: start at rest), got -1");
  EXPECT_EQ(error_of("simulation:\n  walking_start: 1e6\n"),
            "test.yaml: simulation.walking_start: expected at most 1000000 cycles of robot.sampling_period (0.1 s), "
            "got 1e+06 s (1e+07 cycles)");
  EXPECT_EQ(error_of("simulation:\n  walking_start: 0.85\n"),
            "test.yaml: simulation.walking_start: expected a multiple of robot.sampling_period (0.1), got 0.85");
  EXPECT_EQ(
      error_of("controller:\n  solver:\n    feasibility_tolerance: -1\n"),
      "test.yaml: controller.solver: lexls::Settings::feasibility_tolerance: expected a finite number > 0, got -1");
}

TEST(Scenario, JsonListsEveryField) {
  const Scenario s = parse_scenario("simulation:\n  seed: 5\n", "x.yaml");
  const auto j = nlohmann::json::parse(scenario_to_json(s));
  EXPECT_EQ(j["robot"].size(), 11u);
  EXPECT_EQ(j["controller"]["solver"].size(), 11u);
  EXPECT_EQ(j["simulation"]["seed"], 5);
  EXPECT_EQ(j["controller"]["warm_start"], "shifted_working_set");
  EXPECT_EQ(j["controller"]["reference_velocity"][0], 0.5);
  // JSON is YAML: reading it back gives the same scenario (an empty schedule means the constant
  // controller.reference_velocity).
  const Scenario back = parse_scenario(j.dump(), "back.yaml");
  EXPECT_EQ(scenario_to_json(back), scenario_to_json(s));
}

TEST(Scenario, CrowdPerceptionAndStrategySections) {
  const Scenario none = parse_scenario("", "test.yaml");
  EXPECT_EQ(none.crowd.source, CrowdKind::kNone);
  EXPECT_FALSE(none.use_strategy);
  EXPECT_EQ(none.make_crowd().size(), 0);

  const Scenario g = parse_scenario(
      "simulation: {seed: 5}\n"
      "crowd:\n  generate: {size: 4, crowd_speed: 1.0}\n"
      "perception: {fov_radius: .inf, position_error_bound: 0.15, velocity_error_bound: 0.05, error_model: tracked}\n"
      "strategy: {name: relaxed-all, min_separation: 0.4, reference_com: reference_velocity}\n",
      "dir/test.yaml");
  EXPECT_EQ(g.crowd.source, CrowdKind::kGenerated);
  EXPECT_FALSE(g.crowd.seed.has_value());
  EXPECT_EQ(g.crowd_seed(5), derive_seed(5, kCrowdStream));
  const crowd::Crowd c = g.make_crowd();
  EXPECT_EQ(c, crowd::generate_crowd(g.crowd.generate, derive_seed(5, kCrowdStream)));
  EXPECT_EQ(c.size(), 4);
  EXPECT_TRUE(std::isinf(g.perception.fov_radius));
  EXPECT_EQ(g.perception.position_error_bound, 0.15);
  EXPECT_EQ(g.perception.error_model, crowd::ErrorModel::kTracked);
  EXPECT_TRUE(g.use_strategy);
  EXPECT_EQ(g.strategy.name, "relaxed-all");
  EXPECT_EQ(g.strategy.min_separation, 0.4);
  EXPECT_EQ(g.strategy.reference_com, strategies::ReferenceCom::kReferenceVelocity);

  const Scenario fixed = parse_scenario("crowd: {seed: 9}\n", "test.yaml");
  EXPECT_EQ(fixed.crowd.source, CrowdKind::kGenerated);
  EXPECT_EQ(fixed.crowd_seed(123), 9u);

  const Scenario f = parse_scenario("crowd: {file: crowds/a.csv}\n", "scenarios/x.yaml");
  EXPECT_EQ(f.crowd.source, CrowdKind::kFile);
  EXPECT_EQ(f.crowd_path(), std::filesystem::path("scenarios/crowds/a.csv"));
}

// A generated crowd that cannot be drawn (too many people for the archetype's region) is refused
// with the file and the key, then the generator's own reason.
TEST(Scenario, AnUndrawableCrowdNamesTheFileAndKey) {
  const Scenario s = parse_scenario(
      "crowd:\n  generate: {size: 200, archetype: frontal-approach, max_placement_attempts: 100}\n  seed: 3\n",
      "dir/dense.yaml");
  try {
    (void)s.make_crowd();
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("dir/dense.yaml: crowd.generate: generate_crowd: archetype frontal-approach, person ", 0), 0U)
        << what;
    EXPECT_NE(what.find("(reduce size)"), std::string::npos) << what;
  }
}

TEST(Scenario, CrowdPerceptionAndStrategyErrors) {
  EXPECT_EQ(error_of("crowd: {file: a.csv, generate: {size: 3}}\n"),
            "test.yaml: crowd.generate: expected nothing with a stored crowd (crowd.file), got a value");
  EXPECT_EQ(error_of("crowd: {source: file}\n"),
            "test.yaml: crowd.file: expected the path of a crowd file with crowd.source file, got nothing");
  EXPECT_EQ(error_of("crowd: {source: many}\n"),
            "test.yaml: crowd.source: expected one of none, file, generated, got 'many'");
  EXPECT_EQ(error_of("crowd: {seed: -1}\n"), "test.yaml: crowd.seed: expected an integer >= 0, got '-1'");
  EXPECT_EQ(error_of("crowd:\n  generate: {size: -2}\n"),
            "test.yaml: crowd.generate.size: expected an integer >= 0, got -2");
  EXPECT_EQ(error_of("perception: {fov_radius: -1}\n").rfind("test.yaml: perception.fov_radius: expected", 0), 0u);
  EXPECT_EQ(error_of("perception: {error_model: true_state}\n"),
            "test.yaml: perception.error_model: expected one of redrawn, persistent, exact, tracked, got 'true_state'");
  EXPECT_EQ(error_of("perception: {tracking_velocity_gain: 0}\n"),
            "test.yaml: perception.tracking_velocity_gain: expected a number in (0, 1], got 0");
  EXPECT_EQ(error_of("strategy: {name: brave}\n"),
            "test.yaml: strategy.name: expected one of emergency-stop, deferrable-stop, relaxed-collisions, "
            "relaxed-all, got 'brave'");
  EXPECT_EQ(error_of("strategy: {min_separation: -1}\n"),
            "test.yaml: strategy.min_separation: expected a finite number >= 0, got -1");
  EXPECT_EQ(error_of("strategy: {reference_com: here}\n"),
            "test.yaml: strategy.reference_com: expected one of previous_plan, reference_velocity, current_com, got 'here'");
}

TEST(Scenario, CollisionDistanceFollowsThePlanningMarginUnlessGiven) {
  const Scenario plain = parse_scenario("strategy: {min_separation: 0.4}\n", "test.yaml");
  EXPECT_FALSE(plain.simulation.collision_distance.has_value());
  EXPECT_EQ(plain.collision_distance(), 0.4);
  const Scenario both = parse_scenario("simulation: {collision_distance: 0.3}\nstrategy: {min_separation: 0.6}\n", "test.yaml");
  EXPECT_EQ(both.collision_distance(), 0.3);
  EXPECT_EQ(both.strategy.min_separation, 0.6);
  // Written as null when not given, and read back as not given.
  const nlohmann::json j = nlohmann::json::parse(scenario_to_json(plain));
  EXPECT_TRUE(j["simulation"]["collision_distance"].is_null());
  EXPECT_FALSE(parse_scenario(j.dump(), "back.yaml").simulation.collision_distance.has_value());
  EXPECT_EQ(nlohmann::json::parse(scenario_to_json(both))["simulation"]["collision_distance"], 0.3);
  EXPECT_EQ(error_of("simulation: {collision_distance: -0.1}\n"),
            "test.yaml: simulation.collision_distance: expected a finite number >= 0 (or null: "
            "strategy.min_separation), got -0.1");
  EXPECT_EQ(error_of("simulation: {collision_distance: near}\n"),
            "test.yaml: simulation.collision_distance: expected a number, got 'near'");
}

}  // namespace
}  // namespace crowdwalk::sim
