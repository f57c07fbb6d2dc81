// A crowd of reactive people (ORCA or social force): each person walks at its preferred velocity
// (its initial velocity, or toward its goal) and adapts it to the others, and to the robot when
// sees_robot.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_model.hpp"
#include "crowdwalk/crowd/steering.hpp"

namespace crowdwalk::crowd {

/// The preferred velocity of a person at `position` [m]: toward `goal` at `speed` [m/s], slowing
/// within `speed`·1 s of it: (goal − p)·min(1, speed/‖goal − p‖); without a goal, `velocity`.
[[nodiscard]] Vector2 preferred_velocity(const Vector2& position, const std::optional<Vector2>& goal, double speed,
                                         const Vector2& velocity);

class ReactiveCrowd final : public CrowdModel {
 public:
  /// `crowd`: the people at t = 0 (their velocity is also their preferred velocity when they have
  /// no goal); `goals`: empty, or one optional goal per person [m] (preferred speed: the norm of
  /// the initial velocity); `radius` [m] of every person. Throws crowdwalk::InvalidInput when
  /// goals has another size than the crowd.
  ReactiveCrowd(Crowd crowd, std::unique_ptr<Steering> steering, bool sees_robot, double radius,
                std::vector<std::optional<Vector2>> goals = {});

  [[nodiscard]] std::string_view name() const override { return steering_->name(); }
  void reset() override;
  void advance(double t, const RobotAgent& robot) override;
  [[nodiscard]] bool sees_robot() const { return sees_robot_; }

 private:
  Crowd crowd_;
  std::unique_ptr<Steering> steering_;
  bool sees_robot_;
  double radius_;
  std::vector<std::optional<Vector2>> goals_;
  std::vector<Agent> agents_;
  std::vector<Vector2> velocities_;
};

}  // namespace crowdwalk::crowd
