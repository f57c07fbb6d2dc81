// The rule by which reactive people choose their velocity (ORCA, social force): one call gives
// every reactive agent its velocity for the next step, from everyone's state at the same instant.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::crowd {

/// Who an agent is, for the others.
enum class AgentKind : std::uint8_t {
  kReactive,  ///< steered by the rule
  kRecorded,  ///< moves on its own (a replayed person): does not react, others avoid it fully
  kRobot,     ///< the robot (radius d0/2)
};

struct Agent {
  Vector2 position = Vector2::Zero();            ///< [m]
  Vector2 velocity = Vector2::Zero();            ///< [m/s], at the same instant
  Vector2 preferred_velocity = Vector2::Zero();  ///< [m/s] (reactive agents only)
  double radius = 0.25;                          ///< [m]
  AgentKind kind = AgentKind::kReactive;
};

class Steering {
 public:
  virtual ~Steering() = default;
  /// "orca", "social-force".
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// For every agent i of kind kReactive, its velocity [m/s] over the next `dt` [s] into
  /// velocities[i] (resized to agents.size(); other entries are their current velocity). The
  /// integration is then p ← p + dt·v for everyone. No allocation once the buffers have grown to
  /// the largest crowd met.
  virtual void steer(const std::vector<Agent>& agents, double dt, std::vector<Vector2>& velocities) = 0;

 protected:
  Steering() = default;
  Steering(const Steering&) = default;
  Steering& operator=(const Steering&) = default;
};

}  // namespace crowdwalk::crowd
