// What a strategy reads and returns each control cycle (formulation §6): the robot's state and
// the perceived people in; the command for the plant, the alarm and the solve report out.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"
#include "crowdwalk/lexls/result.hpp"
#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/robot_state.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace crowdwalk::strategies {

/// The inputs of one cycle at t_k = k·T. `people` must stay valid during decide().
struct CycleInput {
  /// The plant's state at t_k (before this cycle's command).
  walking::RobotState state{};
  /// The plant is standing (walking::PlantMode::kStanding): the robot has stopped.
  bool standing = false;
  /// Read only when `standing`: the state the plant would have after walking::Plant::resume()
  /// (double support at phase 0), from which a plan to walk on is made.
  walking::RobotState resume_state{};
  /// The people perceived at t_k (crowd::perceive), with their error bounds.
  std::span<const crowd::PerceivedPerson> people{};
  /// ċ_ref at t_k [m/s].
  Vector2 reference_velocity{0.5, 0.0};
};

/// Fills state, standing and resume_state from a plant (copies it to compute resume_state).
[[nodiscard]] CycleInput make_cycle_input(const walking::Plant& plant, std::span<const crowd::PerceivedPerson> people,
                                          const Vector2& reference_velocity);

/// What the plant does this cycle.
enum class Command : std::uint8_t {
  /// plant.advance(jerk, landing) (the plant walks).
  kWalk,
  /// The robot stops or stays stopped: if walking, plant.stand(stand_on_both_feet); then
  /// plant.advance_standing().
  kStand,
  /// The robot walks on after a stop: plant.resume(), then plant.advance(jerk, landing) (the plan
  /// was made from CycleInput::resume_state).
  kResume,
};
[[nodiscard]] std::string_view to_string(Command command);

/// The decision of one cycle. Owned by the strategy: valid until its next decide() or reset().
struct Decision {
  Command command = Command::kStand;
  /// kWalk, kResume: the jerk applied over [t_k, t_k + T) [m/s³] (= plan->jerk.row(plan_offset)).
  Vector2 jerk{0.0, 0.0};
  /// kWalk, kResume: where the swing foot lands if the support period ends at t_k + T (the
  /// plan's footstep supporting from sample k + 1; the swing foot's lift-off place if none).
  walking::Foot landing{};
  /// kStand: stand on both feet (always false for the built-in strategies).
  bool stand_on_both_feet = false;

  /// The alarm (formulation §5): an emergency stop is under way, or a relaxed level is violated.
  bool alarm = false;
  /// The jerk comes from a stored plan made at an earlier cycle (no new plan was adopted).
  bool following_stored_plan = false;
  /// The plan the jerk comes from (new or stored; nullptr for kStand).
  const walking::Plan* plan = nullptr;
  /// Row of plan->jerk applied this cycle (0 for a plan made this cycle).
  Index plan_offset = 0;
  /// Samples of `plan` from t_k on: plan->num_samples − plan_offset (0 for kStand).
  Index horizon = 0;

  /// Hierarchies solved this cycle (0 while following a stored plan; up to N − N_min + 1 for
  /// deferrable-stop).
  Index solves = 0;
  /// The solve that decided this cycle (the adopted plan's, else the first attempt's, i.e. the full
  /// horizon's); meaningful when solves > 0.
  Index solved_horizon = 0;                  ///< its N′
  std::vector<std::uint8_t> level_satisfied; ///< per level, most important first
  Vector level_violation_sq;                 ///< per level ‖v_j‖²
  lexls::Info info{};
  /// Sums over this cycle's solves.
  Index iterations = 0;
  double solve_time_us = 0.0;
  double build_time_us = 0.0;

  /// Back to a default decision (kStand, no plan, nothing solved), keeping the storage.
  void clear();
};

/// The landing rule (one for every strategy): the footstep of `plan` that supports from absolute
/// sample state.sample + 1 (it lands at the end of this cycle); without one, the swing foot's
/// lift-off place (walking::Plant::advance ignores the landing unless a single support ends).
[[nodiscard]] walking::Foot landing_of(const walking::Plan& plan, const walking::RobotState& state);

/// Carries out `decision` on `plant` (advance, stand, resume, as documented in Command). A plan
/// made this cycle (plan_offset 0) whose timing (Plan::first_support, current_period) differs
/// from the plant's retimes it first (walking::Plant::retime). Throws
/// std::logic_error when the command does not fit the plant's mode (kWalk while standing).
void apply(const Decision& decision, walking::Plant& plant);

}  // namespace crowdwalk::strategies
