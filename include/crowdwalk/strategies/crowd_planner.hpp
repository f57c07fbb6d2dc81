// The walking controller with the collision block C registered (formulation §3, §5): fills C from
// the perceived people and a reference CoM, then builds and solves the hierarchy of one cycle.
#pragma once

#include <span>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"
#include "crowdwalk/strategies/collision_block.hpp"
#include "crowdwalk/strategies/reference_com.hpp"
#include "crowdwalk/strategies/strategy_settings.hpp"
#include "crowdwalk/walking/level_layout.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace crowdwalk::strategies {

/// Owns a walking::WalkingMpc with the blocks F, S_N, O (built in) and C (this module) and one
/// level layout. Not copyable or movable (the controller keeps a pointer to the C block).
class CrowdPlanner {
 public:
  /// Validates the settings (crowdwalk::InvalidInput) and sets `layout` (which may name F, S_N,
  /// O and C).
  CrowdPlanner(const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
               const StrategySettings& settings, const walking::LevelLayout& layout);
  CrowdPlanner(const CrowdPlanner&) = delete;
  CrowdPlanner& operator=(const CrowdPlanner&) = delete;

  /// One build and solve at `state` over num_samples = N′ ∈ [1, N] samples: c̄ from `previous`
  /// (reference_com_trajectory with settings.reference_com; nullptr: none), C from `people`
  /// (d0 = settings.min_separation, error bounds from each person), then WalkingMpc::build and
  /// solve (warm-started from the controller's last solve). The plan is valid until the next
  /// call. Throws crowdwalk::InvalidInput on a horizon out of range or bad people (see
  /// CollisionBlock::update). `verdict_only`: WalkingMpc::solve(true), for a caller that keeps
  /// only whether the levels above the last can be satisfied.
  const walking::Plan& plan(const walking::RobotState& state, const Vector2& reference_velocity,
                            std::span<const crowd::PerceivedPerson> people, Index num_samples,
                            const walking::Plan* previous, bool verdict_only = false);

  /// Forgets the warm start (the next solve is cold).
  void reset() { mpc_.reset(); }
  /// The same, but the next (cold) solve skips the dual path when the last answer's levels above
  /// the last conflicted (walking::WalkingMpc::restart).
  void restart() { mpc_.restart(); }

  /// N, the nominal horizon.
  [[nodiscard]] Index num_samples() const { return mpc_.num_samples(); }
  [[nodiscard]] const walking::WalkingMpc& controller() const { return mpc_; }
  [[nodiscard]] const CollisionBlock& collisions() const { return collisions_; }
  /// c̄ of the last plan(): its first N′ rows [m].
  [[nodiscard]] const Trajectory2& reference_com() const { return reference_; }
  [[nodiscard]] const StrategySettings& settings() const { return settings_; }

 private:
  StrategySettings settings_;
  double sampling_period_;
  CollisionBlock collisions_;  // declared before mpc_: it outlives the controller that points to it
  walking::WalkingMpc mpc_;
  Trajectory2 reference_;
};

}  // namespace crowdwalk::strategies
