// The robot's perception of the crowd (paper §V, formulation §6): field-of-view filter on the
// true distance, no occlusion, estimates with errors within the bounds of eq. (8), following one
// of the error models of PerceptionSettings::error_model.
#pragma once

#include <span>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"
#include "crowdwalk/crowd/perception_settings.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

/// One cycle of a memoryless error model (kRedrawn or kExact; the others need a Perception).
/// Perceives `people` (their true state at the current time, e.g. Crowd::state_at(t)) from the
/// robot's CoM `robot_com` [m]. Writes into `out` (cleared; no allocation once its capacity
/// holds the crowd), in crowd order, one PerceivedPerson for each person with
/// ‖m_k − robot_com‖ ≤ settings.fov_radius, carrying the bounds of `settings`:
/// - kRedrawn: m̂ = m + e_p, ṁ̂ = ṁ + e_v, e_p and e_v uniform in the discs of radius
///   position_error_bound and velocity_error_bound, freshly drawn at each call;
/// - kExact: m̂ = m, ṁ̂ = ṁ, and `random` is untouched.
///
/// Random draws of kRedrawn [default]: when a bound is > 0, its error is drawn for EVERY person
/// (seen or not), in crowd order, position before velocity (2 uniforms per disc); a zero bound
/// draws nothing. So the number of draws per call is fixed by the crowd size and the settings,
/// and the error a person gets at a given call does not depend on where the robot is (common
/// random numbers across controllers); with both bounds 0 the estimates are exact and `random`
/// is untouched. Preconditions: settings valid (not checked here; call settings.validate() once).
/// Throws std::logic_error for kPersistent and kTracked.
void perceive(std::span<const Person> people, const Vector2& robot_com, const PerceptionSettings& settings,
              Random& random, std::vector<PerceivedPerson>& out);
/// As above, returning a new vector.
[[nodiscard]] std::vector<PerceivedPerson> perceive(std::span<const Person> people, const Vector2& robot_com,
                                                    const PerceptionSettings& settings, Random& random);

/// The perception of one run, for every error model (it keeps each person's error or track).
/// Random draws, all from the `random` passed to perceive() (the run's seeded stream):
/// - kRedrawn, kExact: as the free perceive() above.
/// - kPersistent: when a person id first appears in `people` (seen or not, so the draws do not
///   depend on the robot), its e_p then e_v are drawn (zero bounds draw nothing) and kept.
/// - kTracked: every call draws measurement errors exactly as kRedrawn does; a person in view is
///   measured, z_p = m + e_p, z_v = ṁ + e_v, and its α-β filter (α = tracking_position_gain,
///   β = tracking_velocity_gain) predicts p⁻ = p̂ + Δt·v̂, then updates p̂ = p⁻ + α (z_p − p⁻),
///   v̂ = v̂ + β (z_v − v̂); a new track starts at p̂ = z_p, v̂ = z_v; a person out of view loses
///   its track. The reported bounds follow the triangle inequality on the error recursion:
///   B_v ← (1 − β) B_v + β ‖ṁ̃‖ (= ‖ṁ̃‖ from the start), B_p ← (1 − α)(B_p + Δt B_v) + α ‖m̃‖,
///   starting from (‖m̃‖, ‖ṁ̃‖); they bound the true error whenever the person walks at
///   constant velocity (paper §III-B) and converge to B_p = ‖m̃‖ + (1 − α)/α Δt ‖ṁ̃‖.
///   With α = β = 1 the estimates and bounds are kRedrawn's.
/// No allocation once every person of the crowd has been seen and `out` holds the crowd.
class Perception {
 public:
  /// Throws crowdwalk::InvalidInput on invalid settings.
  explicit Perception(const PerceptionSettings& settings);

  /// Perceives the crowd `people` (true state at time t [s]; t increases between calls).
  void perceive(double t, std::span<const Person> people, const Vector2& robot_com, Random& random,
                std::vector<PerceivedPerson>& out);
  /// Forgets every person (a new run).
  void reset() { people_.clear(); }

  [[nodiscard]] const PerceptionSettings& settings() const { return settings_; }

 private:
  struct Memory {
    Index id = 0;
    Vector2 position_error = Vector2::Zero();  ///< kPersistent
    Vector2 velocity_error = Vector2::Zero();
    bool tracking = false;  ///< kTracked: a track exists (the person was in view at the last call)
    double t = 0.0;
    Vector2 position = Vector2::Zero();
    Vector2 velocity = Vector2::Zero();
    double position_bound = 0.0;
    double velocity_bound = 0.0;
  };
  /// The person's memory, created (kept sorted by id) on first use; `created` tells.
  Memory& memory(Index id, bool& created);

  PerceptionSettings settings_;
  std::vector<Memory> people_;  // sorted by id
};

}  // namespace crowdwalk::crowd
