// Failure geometry of the simulation (formulation §6): true robot–person distance and the
// velocities of both along the direction of contact (Tables IV, V).
#pragma once

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/collision.hpp"  // kDegenerateDistance

namespace crowdwalk::crowd {

/// ‖c − m‖ [m], the true distance between the robot's CoM and a person.
[[nodiscard]] double true_distance(const Vector2& robot_com, const Vector2& person_position);

/// Velocities along the direction of contact n, the unit vector from the robot to the person.
struct CollisionVelocities {
  /// ċ·n [m/s]: positive = the robot moves toward the person, negative = away.
  double robot_velocity = 0.0;
  /// −ṁ·n [m/s]: positive = the person approaches the robot.
  double person_velocity = 0.0;
  /// n (unit).
  Vector2 normal = Vector2::UnitX();
  /// True when ‖m − c‖ < kDegenerateDistance and n = +x was used.
  bool degenerate = false;
};

/// n = (m − c)/‖m − c‖ [default when ‖m − c‖ < kDegenerateDistance: n = +x, the direction the robot
/// walks], robot_velocity = ċ·n, person_velocity = −ṁ·n. Positions [m], velocities [m/s].
[[nodiscard]] CollisionVelocities collision_velocities(const Vector2& robot_com, const Vector2& robot_velocity,
                                                       const Vector2& person_position, const Vector2& person_velocity);

}  // namespace crowdwalk::crowd
