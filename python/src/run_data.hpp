// A finished run as the Python module holds it: the scenario it ran and its records.
#pragma once

#include <string>

#include "bindings.hpp"
#include "crowdwalk/sim/scenario.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::python {

struct RunData {
  sim::Scenario scenario;
  sim::RunResult result;

  /// summary.json's text, as `crowdwalk run` writes it (less its "rows").
  [[nodiscard]] std::string summary_json() const;
  /// trace, people, plan or footsteps as {column: numpy array} (csv_columns of the writer's text).
  [[nodiscard]] py::dict table(const std::string& name) const;
};

/// A copy of `scenario` with strategy.name and/or simulation.seed set (None: unchanged), as
/// `crowdwalk run --strategy --seed` does; crowdwalk::InvalidInput naming the bad value.
[[nodiscard]] sim::Scenario with_overrides(sim::Scenario scenario, py::handle strategy, py::handle seed);

}  // namespace crowdwalk::python
