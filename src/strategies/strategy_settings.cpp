#include "crowdwalk/strategies/strategy_settings.hpp"

#include <cmath>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/strategies/registry.hpp"
#include "crowdwalk/walking/format.hpp"

namespace crowdwalk::strategies {

std::string_view to_string(ReferenceCom mode) {
  switch (mode) {
    case ReferenceCom::kPreviousPlan: return "previous_plan";
    case ReferenceCom::kReferenceVelocity: return "reference_velocity";
  }
  return "unknown";
}

std::optional<ReferenceCom> reference_com_from_string(std::string_view text) {
  if (text == "previous_plan") return ReferenceCom::kPreviousPlan;
  if (text == "reference_velocity") return ReferenceCom::kReferenceVelocity;
  return std::nullopt;
}

void StrategySettings::validate(const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
                                std::string_view context) const {
  const auto key = [&](std::string_view field) { return std::string(context) + "." + std::string(field); };
  require(find_strategy(name) != nullptr,
          key("name") + ": expected one of " + strategy_names() + ", got '" + name + "'");
  require(std::isfinite(min_separation) && min_separation >= 0.0,
          key("min_separation") + ": expected a finite number >= 0, got " + walking::format_number(min_separation));
  require(to_string(reference_com) != "unknown",
          key("reference_com") + ": expected one of previous_plan, reference_velocity");
  const Index N = controller.num_samples(robot);
  require(min_deferred_horizon >= 1 && min_deferred_horizon <= N,
          key("min_deferred_horizon") + ": expected an integer in [1, " + std::to_string(N) +
              "] (N = controller.horizon / robot.sampling_period), got " + std::to_string(min_deferred_horizon));
}

}  // namespace crowdwalk::strategies
