// Passive safety (paper §IV-A, B; formulation §5): Hierarchy 1 with an emergency stop that follows
// the last safe plan, either to its end (emergency-stop) or deferred when possible (deferrable-stop).
#pragma once

#include <cstdint>

#include "crowdwalk/strategies/planning_strategy.hpp"

namespace crowdwalk::strategies {

enum class StopRule : std::uint8_t {
  /// emergency-stop (§IV-A): during a stop, no re-planning until the robot has stopped.
  kEmergencyStop,
  /// deferrable-stop (§IV-B): during a stop, each cycle look for the largest N′ ≤ N whose level 1
  /// is satisfied, scanning N, N−1, …, min_deferred_horizon (feasibility is not monotone in N′).
  kDeferrableStop,
};

/// Hierarchy 1: level 1 {F_1..N, C_1..N, S_N}, level 2 {O}. Each cycle:
/// - walking: solve with horizon N; level 1 satisfied → apply it (alarm off). Otherwise raise the
///   alarm and start an emergency stop: follow the last safe plan (its jerks, its footsteps; the
///   horizon shrinks by one sample per cycle). deferrable-stop first scans N′ = N−1, …, N_min and
///   adopts the first safe plan (alarm kept).
/// - during a stop: emergency-stop follows the stored plan; deferrable-stop scans N′ = N, …, N_min
///   and adopts the first safe plan (N′ = N ends the stop and clears the alarm), else follows
///   the stored plan. When the stored plan is consumed, the robot stands (0-step capturable by
///   S_N; command kStand).
/// - standing: [default, settings.replan_when_stopped] try a full plan from the resumed state
///   each cycle; safe → kResume (alarm off), else keep standing (alarm on).
/// - with no stored plan at all (the very first cycle): stand if the capture point lies in the
///   current support, else apply the unsafe plan (alarm on).
class PassiveSafety final : public PlanningStrategy {
 public:
  /// Throws crowdwalk::InvalidInput on invalid settings.
  PassiveSafety(const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
                const StrategySettings& settings, StopRule rule);

  const Decision& decide(const CycleInput& input) override;
  void reset() override;

  [[nodiscard]] StopRule rule() const { return rule_; }
  /// An emergency stop is under way (from the first failed cycle to the next safe full plan).
  [[nodiscard]] bool stopping() const { return stopping_; }

 private:
  bool scan(const walking::RobotState& state, const CycleInput& input, Index from);
  void follow_or_stand(const walking::RobotState& state);

  StopRule rule_;
  walking::RobotSettings robot_;
  bool stopping_ = false;
};

}  // namespace crowdwalk::strategies
