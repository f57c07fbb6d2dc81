// Settings of the safe-navigation strategies (paper §IV, formulation §3 C and §5): the minimal
// separation d0, the reference CoM of the collision rows, and the stop rules; fields listed once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/walking/controller_settings.hpp"
#include "crowdwalk/walking/robot_settings.hpp"

namespace crowdwalk::strategies {

/// Where the collision rows take their reference CoM c̄_i, whose direction to the predicted
/// person gives the normal û of eq. (11).
enum class ReferenceCom : std::uint8_t {
  /// [default] The plan the robot is following, shifted by one sample (c̄_i = its prediction at
  /// the absolute sample k + i; past its last sample, its last CoM moved at its last CoM
  /// velocity). With no such plan (first cycle, after a stop): the current CoM moved at ċ_ref.
  kPreviousPlan,
  /// Always the current CoM moved at the reference velocity: c̄_i = c_k + t_i ċ_ref.
  kReferenceVelocity,
};
[[nodiscard]] std::string_view to_string(ReferenceCom mode);
/// Parses "previous_plan", "reference_velocity"; nullopt otherwise.
[[nodiscard]] std::optional<ReferenceCom> reference_com_from_string(std::string_view text);

/// One struct for every strategy: each strategy reads the fields it needs (see doc/strategies.md;
/// a field a strategy does not read is ignored by it, never an error).
struct StrategySettings {
  /// The registered strategy to build (see registry.hpp): emergency-stop, deferrable-stop,
  /// relaxed-collisions, relaxed-all.
  std::string name = "emergency-stop";
  /// d0, minimal separation between the robot's CoM and a person's centre (9) [m]. Not legible in
  /// the paper: 0.5 m [default] (robot half-width plus a person's radius). All strategies.
  double min_separation = 0.5;
  /// Reference CoM of the collision rows [default: previous_plan]. All strategies.
  ReferenceCom reference_com = ReferenceCom::kPreviousPlan;
  /// emergency-stop, deferrable-stop: once the robot has stopped (the stored plan is consumed),
  /// try a full plan each cycle and walk on once one is safe [default: true]; false: stay stopped
  /// for the rest of the run.
  bool replan_when_stopped = true;
  /// deferrable-stop: the smallest N′ of the scan N, N−1, …, min_deferred_horizon [samples]
  /// [default: 1].
  Index min_deferred_horizon = 1;
  /// relaxed-collisions: F_1, the sample the plant executes, on its own level above F_2..N
  /// [default: true] (doc/strategies.md §2); false: Hierarchy 2 read literally, {F_1..N} as one
  /// level, whose least-squares violation, when F cannot be satisfied, is largest at sample 1.
  bool present_feasibility_first = true;

  template <class F>
  void visit(F&& f) { visit_fields(*this, f); }
  template <class F>
  void visit(F&& f) const { visit_fields(*this, f); }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("name", s.name);
    f("min_separation", s.min_separation);
    f("reference_com", s.reference_com);
    f("replan_when_stopped", s.replan_when_stopped);
    f("min_deferred_horizon", s.min_deferred_horizon);
    f("present_feasibility_first", s.present_feasibility_first);
  }

  /// Throws crowdwalk::InvalidInput "<context>.<field>: expected ..., got ...": name not a
  /// registered strategy, min_separation not a finite number ≥ 0, reference_com unknown,
  /// min_deferred_horizon not in [1, N] (N = controller.num_samples(robot)).
  void validate(const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
                std::string_view context = "strategy") const;

  bool operator==(const StrategySettings&) const = default;
};

}  // namespace crowdwalk::strategies
