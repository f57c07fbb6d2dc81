// Relaxed passive safety (paper §IV-C; formulation §5): Hierarchy 2 (relaxed collisions) or
// Hierarchy 3 (relaxed feasibility and collisions); the solution is always applied.
#pragma once

#include <cstdint>

#include "crowdwalk/strategies/planning_strategy.hpp"

namespace crowdwalk::strategies {

enum class Relaxation : std::uint8_t {
  /// relaxed-collisions, Hierarchy 2: {F_1..N}, {C_1}, …, {C_N}, {S_N}, {O} (N+3 levels).
  kCollisions,
  /// relaxed-all, Hierarchy 3: {F_1, C_1}, …, {F_N, C_N}, {S_N}, {O} (N+2 levels).
  kAll,
};

/// Each cycle: solve with horizon N and apply the plan's first jerk, whatever is violated. The
/// alarm is raised whenever a level other than O (any C_i, S_N, or a feasibility level) is not
/// satisfied. Under kAll the robot may plan an infeasible motion (it may fall; the simulation
/// counts that as a failure). When the plant is standing (e.g. stood by the simulation), the plan
/// is made from the resumed state and the command is kResume.
class RelaxedSafety final : public PlanningStrategy {
 public:
  /// Throws crowdwalk::InvalidInput on invalid settings.
  RelaxedSafety(const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
                const StrategySettings& settings, Relaxation relaxation);

  const Decision& decide(const CycleInput& input) override;

  [[nodiscard]] Relaxation relaxation() const { return relaxation_; }

 private:
  Relaxation relaxation_;
};

}  // namespace crowdwalk::strategies
