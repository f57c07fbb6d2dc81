#include "crowdwalk/strategies/registry.hpp"

#include <array>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/strategies/passive_safety.hpp"
#include "crowdwalk/strategies/relaxed_safety.hpp"

namespace crowdwalk::strategies {
namespace {

using walking::ControllerSettings;
using walking::RobotSettings;

const std::array<StrategyEntry, 4> kRegistry{{
    {"emergency-stop", "IV-A",
     "Hierarchy 1; when level 1 fails, alarm and follow the last safe plan to a stop",
     [](Index) -> Index { return 2; },
     [](const RobotSettings& r, const ControllerSettings& c, const StrategySettings& s) -> std::unique_ptr<Strategy> {
       return std::make_unique<PassiveSafety>(r, c, s, StopRule::kEmergencyStop);
     }},
    {"deferrable-stop", "IV-B",
     "Hierarchy 1; during a stop, adopt the largest safe horizon N' <= N found by a linear scan",
     [](Index) -> Index { return 2; },
     [](const RobotSettings& r, const ControllerSettings& c, const StrategySettings& s) -> std::unique_ptr<Strategy> {
       return std::make_unique<PassiveSafety>(r, c, s, StopRule::kDeferrableStop);
     }},
    {"relaxed-collisions", "IV-C",
     "Hierarchy 2: {F_1}, {F_2..N}, {C_1}, ..., {C_N}, {S_N}, {O}; always applied",
     [](Index n) -> Index { return n + 4; },  // N + 3 with present_feasibility_first = false
     [](const RobotSettings& r, const ControllerSettings& c, const StrategySettings& s) -> std::unique_ptr<Strategy> {
       return std::make_unique<RelaxedSafety>(r, c, s, Relaxation::kCollisions);
     }},
    {"relaxed-all", "IV-C",
     "Hierarchy 3: {F_1, C_1}, ..., {F_N, C_N}, {S_N}, {O}; always applied, may fall",
     [](Index n) -> Index { return n + 2; },
     [](const RobotSettings& r, const ControllerSettings& c, const StrategySettings& s) -> std::unique_ptr<Strategy> {
       return std::make_unique<RelaxedSafety>(r, c, s, Relaxation::kAll);
     }},
}};

}  // namespace

std::span<const StrategyEntry> strategy_registry() { return kRegistry; }

const StrategyEntry* find_strategy(std::string_view name) {
  for (const StrategyEntry& entry : kRegistry) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::string strategy_names() {
  std::string out;
  for (const StrategyEntry& entry : kRegistry) {
    if (!out.empty()) out += ", ";
    out += entry.name;
  }
  return out;
}

std::unique_ptr<Strategy> make_strategy(const RobotSettings& robot, const ControllerSettings& controller,
                                        const StrategySettings& settings) {
  robot.validate();
  controller.validate(robot);
  settings.validate(robot, controller);
  return find_strategy(settings.name)->make(robot, controller, settings);
}

}  // namespace crowdwalk::strategies
