#include "crowdwalk/walking/robot_state.hpp"

namespace crowdwalk::walking {

std::string_view to_string(Side side) { return side == Side::kLeft ? "left" : "right"; }

std::string_view to_string(Support support) {
  switch (support) {
    case Support::kLeft:
      return "left";
    case Support::kRight:
      return "right";
    case Support::kDouble:
      return "double";
  }
  return "unknown";
}

RobotState initial_state(const RobotSettings& robot, Side first_support) {
  RobotState state;
  state.sample = 0;
  state.com.setZero();
  state.gait.support = Support::kDouble;
  state.gait.phase = 0;
  state.gait.foot(Side::kLeft).position = {0.0, 0.5 * robot.feet_separation};
  state.gait.foot(Side::kRight).position = {0.0, -0.5 * robot.feet_separation};
  state.gait.first_support = first_support;
  return state;
}

}  // namespace crowdwalk::walking
