// What the robot knows of one person: estimated position and velocity with their error bounds
// (paper eq. 8: m̃ = m − m̂, ṁ̃ = ṁ − ṁ̂, with ‖m̃‖ and ‖ṁ̃‖ bounded).
#pragma once

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::crowd {

struct PerceivedPerson {
  /// The person's id in the crowd.
  Index id = 0;
  /// m̂, estimated position at the time of perception [m].
  Vector2 position = Vector2::Zero();
  /// ṁ̂, estimated velocity [m/s].
  Vector2 velocity = Vector2::Zero();
  /// ‖m̃‖: the true position is within this distance of m̂ [m].
  double position_error_bound = 0.0;
  /// ‖ṁ̃‖: the true velocity is within this distance of ṁ̂ [m/s].
  double velocity_error_bound = 0.0;

  bool operator==(const PerceivedPerson&) const = default;
};

}  // namespace crowdwalk::crowd
