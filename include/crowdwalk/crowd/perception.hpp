// The robot's perception of the crowd (paper §V, formulation §6): field-of-view filter on the
// true distance, no occlusion, estimates with errors drawn uniformly in discs.
#pragma once

#include <span>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"
#include "crowdwalk/crowd/perception_settings.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

/// Perceives `people` (their true state at the current time, e.g. Crowd::state_at(t)) from the
/// robot's CoM `robot_com` [m]. Writes into `out` (cleared; no allocation once its capacity
/// holds the crowd), in crowd order, one PerceivedPerson for each person with
/// ‖m_k − robot_com‖ ≤ settings.fov_radius: m̂ = m + e_p, ṁ̂ = ṁ + e_v, e_p and e_v uniform in the
/// discs of radius position_error_bound and velocity_error_bound, freshly drawn at each call.
///
/// Random draws [default]: when a bound is > 0, its error is drawn for EVERY person (seen or not),
/// in crowd order, position before velocity (2 uniforms per disc); a zero bound draws nothing.
/// So the number of draws per call is fixed by the crowd size and the settings, and the error a
/// person gets at a given call does not depend on where the robot is (common random numbers
/// across controllers); with both bounds 0 the estimates are exact and `random` is untouched.
/// Preconditions: settings valid (not checked here; call settings.validate() once).
void perceive(std::span<const Person> people, const Vector2& robot_com, const PerceptionSettings& settings,
              Random& random, std::vector<PerceivedPerson>& out);
/// As above, returning a new vector.
[[nodiscard]] std::vector<PerceivedPerson> perceive(std::span<const Person> people, const Vector2& robot_com,
                                                    const PerceptionSettings& settings, Random& random);

}  // namespace crowdwalk::crowd
