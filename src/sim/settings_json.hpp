// Internal: settings structs to JSON through their visit(), for run summaries.
#pragma once

#include <nlohmann/json.hpp>

#include "crowdwalk/sim/scenario.hpp"

namespace crowdwalk::sim::detail {

[[nodiscard]] nlohmann::ordered_json to_json(const Scenario& scenario);

}  // namespace crowdwalk::sim::detail
