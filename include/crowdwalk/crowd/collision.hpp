// Collision-avoidance geometry of the controller, paper eq. (9)–(11): predicted positions of
// perceived people, inflated radii, and the linearized (half-plane) constraint on the CoM.
#pragma once

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"

namespace crowdwalk::crowd {

/// Below this distance [m] between the reference CoM and a predicted person, the normal of
/// eq. (11) is undefined and collision_halfplane uses its fallback normal.
inline constexpr double kDegenerateDistance = 1e-9;

/// The fallback normal of collision_halfplane [default]: −x, i.e. the robot is taken to be on the
/// side it comes from (it walks toward +x into a crowd that comes toward −x).
inline Vector2 default_fallback_normal() { return {-1.0, 0.0}; }

/// Eq. (9): d(t) = d0 + ‖m̃‖ + ‖ṁ̃‖·t [m], with d0 [m], ‖m̃‖ [m], ‖ṁ̃‖ [m/s], t ≥ 0 [s] the
/// time since the perception.
[[nodiscard]] double inflated_radius(double d0, double position_error_bound, double velocity_error_bound, double t);
/// Eq. (9) with the bounds carried by `person`.
[[nodiscard]] double inflated_radius(double d0, const PerceivedPerson& person, double t);

/// Constant-velocity prediction m̂(t) = m̂ + t·ṁ̂ [m], t [s] since the perception.
[[nodiscard]] Vector2 predicted_position(const PerceivedPerson& person, double t);

/// The half-plane {c : normalᵀ c ≥ offset} in the plane of the CoM.
struct HalfPlane {
  /// û, unit normal pointing from the person toward the (reference) robot, eq. (11).
  Vector2 normal = Vector2::UnitX();
  /// ûᵀ m̂ + d [m], so that the constraint reads ûᵀ c ≥ offset, eq. (10).
  double offset = 0.0;
  /// True when the fallback normal was used (‖c̄ − m̂‖ < kDegenerateDistance).
  bool degenerate = false;

  /// normalᵀ c − offset [m]: ≥ 0 when c satisfies the constraint (then ‖c − m̂‖ ≥ d).
  [[nodiscard]] double margin(const Vector2& c) const { return normal.dot(c) - offset; }
  [[nodiscard]] bool contains(const Vector2& c) const { return margin(c) >= 0.0; }
};

/// Eq. (10)–(11): û = (c̄ − m̂)/‖c̄ − m̂‖ and the constraint ûᵀ c ≥ ûᵀ m̂ + d on the CoM c, for the
/// reference CoM c̄ [m], the predicted person m̂ [m] and the radius d ≥ 0 [m]. Conservative: every c
/// in the half-plane has ‖c − m̂‖ ≥ d (Cauchy–Schwarz). When ‖c̄ − m̂‖ < kDegenerateDistance,
/// û = fallback_normal (a unit vector, precondition) and `degenerate` is set.
[[nodiscard]] HalfPlane collision_halfplane(const Vector2& reference_com, const Vector2& predicted_person,
                                            double radius, const Vector2& fallback_normal = default_fallback_normal());
/// The constraint for `person` at time t [s] after its perception: m̂(t) = predicted_position(person, t)
/// and d = inflated_radius(d0, person, t).
[[nodiscard]] HalfPlane collision_halfplane(const Vector2& reference_com, const PerceivedPerson& person, double d0,
                                            double t, const Vector2& fallback_normal = default_fallback_normal());

}  // namespace crowdwalk::crowd
