// What one run of a sweep produced: its outcome (success, collision, fall), failure and alarm
// times, collision velocities along the contact direction (Tables IV–V), solver statistics.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/sim/run_metrics.hpp"

namespace crowdwalk::eval {

/// How a run ended (formulation §6): the simulation's outcome, written "success", "collision",
/// "fall" (sim::to_string).
using sim::Outcome;
using sim::outcome_from_string;
using sim::to_string;

/// One run's results: the declared per-run fields (sim::RunMetrics, sim/run_metrics.hpp; the
/// runs.csv columns after the settings), with the checks a reader of runs.csv makes.
struct RunRecord : sim::RunMetrics {
  /// Throws crowdwalk::InvalidInput "<context>: <field>: expected …, got …" when the fields
  /// contradict each other (a success with a failure time, a collision without velocities, an
  /// anticipation time beyond the failure time, a false alarm in a failed run, …) or a number is
  /// not finite.
  void validate(std::string_view context = "run record") const;

  bool operator==(const RunRecord&) const = default;
};

}  // namespace crowdwalk::eval
