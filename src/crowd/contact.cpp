#include "crowdwalk/crowd/contact.hpp"

namespace crowdwalk::crowd {

double true_distance(const Vector2& robot_com, const Vector2& person_position) {
  return (person_position - robot_com).norm();
}

CollisionVelocities collision_velocities(const Vector2& robot_com, const Vector2& robot_velocity,
                                         const Vector2& person_position, const Vector2& person_velocity) {
  CollisionVelocities result;
  const Vector2 difference = person_position - robot_com;
  const double distance = difference.norm();
  if (distance < kDegenerateDistance) {
    result.normal = Vector2::UnitX();
    result.degenerate = true;
  } else {
    result.normal = difference / distance;
  }
  result.robot_velocity = robot_velocity.dot(result.normal);
  result.person_velocity = -person_velocity.dot(result.normal);
  return result;
}

}  // namespace crowdwalk::crowd
