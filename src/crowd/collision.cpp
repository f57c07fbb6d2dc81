#include "crowdwalk/crowd/collision.hpp"

#include <cassert>
#include <cmath>

namespace crowdwalk::crowd {

double inflated_radius(double d0, double position_error_bound, double velocity_error_bound, double t) {
  assert(d0 >= 0.0 && position_error_bound >= 0.0 && velocity_error_bound >= 0.0 && t >= 0.0);
  return d0 + position_error_bound + velocity_error_bound * t;
}

double inflated_radius(double d0, const PerceivedPerson& person, double t) {
  return inflated_radius(d0, person.position_error_bound, person.velocity_error_bound, t);
}

Vector2 predicted_position(const PerceivedPerson& person, double t) { return person.position + t * person.velocity; }

HalfPlane collision_halfplane(const Vector2& reference_com, const Vector2& predicted_person, double radius,
                              const Vector2& fallback_normal) {
  assert(std::abs(fallback_normal.norm() - 1.0) < 1e-12);
  HalfPlane plane;
  const Vector2 difference = reference_com - predicted_person;
  const double distance = difference.norm();
  if (distance < kDegenerateDistance) {
    plane.normal = fallback_normal;
    plane.degenerate = true;
  } else {
    plane.normal = difference / distance;
  }
  plane.offset = plane.normal.dot(predicted_person) + radius;
  return plane;
}

HalfPlane collision_halfplane(const Vector2& reference_com, const PerceivedPerson& person, double d0, double t,
                              const Vector2& fallback_normal) {
  return collision_halfplane(reference_com, predicted_position(person, t), inflated_radius(d0, person, t),
                             fallback_normal);
}

}  // namespace crowdwalk::crowd
