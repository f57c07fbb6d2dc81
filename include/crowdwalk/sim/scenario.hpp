// A scenario file (YAML, doc/scenario-format.md): the settings of the robot, the controller and
// the simulation, read through each settings' visit() so that every field is listed once.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "crowdwalk/sim/reference_schedule.hpp"
#include "crowdwalk/sim/simulation_settings.hpp"
#include "crowdwalk/walking/controller_settings.hpp"
#include "crowdwalk/walking/robot_settings.hpp"

namespace crowdwalk::sim {

struct Scenario {
  walking::RobotSettings robot{};
  walking::ControllerSettings controller{};
  SimulationSettings simulation{};
  /// Where it was read from (for messages and the summary); not a setting.
  std::string source{};

  /// The sections of a scenario file, in order. (crowd, perception and strategy come later.)
  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("robot", s.robot);
    f("controller", s.controller);
    f("simulation", s.simulation);
  }

  /// Validates every section (crowdwalk::InvalidInput naming the key).
  void validate() const;
  /// The reference velocity schedule of the run (a constant when simulation.reference_velocity
  /// is empty).
  [[nodiscard]] ReferenceSchedule reference_schedule() const;
};

/// Parses YAML text. Every error is crowdwalk::InvalidInput "<source>: <key>: expected ..., got
/// ..." or "<source>: unknown key '<key>' (expected one of: ...)"; missing keys keep their
/// defaults. Giving both controller.reference_velocity and simulation.reference_velocity is an
/// error.
[[nodiscard]] Scenario parse_scenario(std::string_view text, std::string_view source);
/// Reads and parses a file (crowdwalk::InvalidInput "<path>: cannot open" when unreadable).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path);

/// The scenario as JSON text (every field, defaults included), for run summaries.
[[nodiscard]] std::string scenario_to_json(const Scenario& scenario, int indent = 2);

}  // namespace crowdwalk::sim
