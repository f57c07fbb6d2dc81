#include "crowdwalk/crowd/reactive_crowd.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::crowd {

Vector2 preferred_velocity(const Vector2& position, const std::optional<Vector2>& goal, double speed,
                           const Vector2& velocity) {
  if (!goal) return velocity;
  const Vector2 to_goal = *goal - position;
  const double distance = to_goal.norm();
  if (distance == 0.0) return Vector2::Zero();
  return to_goal * std::min(1.0, speed / distance);
}

ReactiveCrowd::ReactiveCrowd(Crowd crowd, std::unique_ptr<Steering> steering, bool sees_robot, double radius,
                             std::vector<std::optional<Vector2>> goals)
    : crowd_(std::move(crowd)),
      steering_(std::move(steering)),
      sees_robot_(sees_robot),
      radius_(radius),
      goals_(std::move(goals)) {
  require(steering_ != nullptr, "ReactiveCrowd: expected a steering rule, got none");
  if (goals_.empty()) goals_.resize(crowd_.people.size());
  require(goals_.size() == crowd_.people.size(), "ReactiveCrowd: goals: expected " +
                                                     std::to_string(crowd_.people.size()) + " (one per person), got " +
                                                     std::to_string(goals_.size()));
  people_.reserve(crowd_.people.size());
  agents_.reserve(crowd_.people.size() + 1);
  velocities_.reserve(crowd_.people.size() + 1);
  reset();
}

void ReactiveCrowd::reset() {
  time_ = 0.0;
  people_.assign(crowd_.people.begin(), crowd_.people.end());
}

void ReactiveCrowd::advance(double t, const RobotAgent& robot) {
  const double dt = t - time_;
  agents_.resize(people_.size());
  for (std::size_t k = 0; k < people_.size(); ++k) {
    const Person& p = people_[k];
    const Person& start = crowd_.people[k];
    Agent& a = agents_[k];
    a.position = p.position;
    a.velocity = p.velocity;
    a.preferred_velocity = preferred_velocity(p.position, goals_[k], start.velocity.norm(), start.velocity);
    a.radius = radius_;
    a.kind = AgentKind::kReactive;
  }
  if (sees_robot_) agents_.push_back(Agent{robot.position, robot.velocity, Vector2::Zero(), robot.radius, AgentKind::kRobot});
  steering_->steer(agents_, dt, velocities_);
  for (std::size_t k = 0; k < people_.size(); ++k) {
    people_[k].velocity = velocities_[k];
    people_[k].position += dt * velocities_[k];
  }
  time_ = t;
}

}  // namespace crowdwalk::crowd
