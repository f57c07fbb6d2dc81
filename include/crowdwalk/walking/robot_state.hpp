// The state of the robot that the controller reads and the plant advances: the CoM state per
// axis, the feet on the ground and the position in the fixed step timing (formulation §1–2).
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/walking/robot_settings.hpp"

namespace crowdwalk::walking {

enum class Side : std::uint8_t { kLeft = 0, kRight = 1 };
/// What holds the robot during a support period.
enum class Support : std::uint8_t { kLeft = 0, kRight = 1, kDouble = 2 };

[[nodiscard]] std::string_view to_string(Side side);
[[nodiscard]] std::string_view to_string(Support support);
[[nodiscard]] inline Side other(Side side) { return side == Side::kLeft ? Side::kRight : Side::kLeft; }
[[nodiscard]] inline Support support_of(Side side) { return side == Side::kLeft ? Support::kLeft : Support::kRight; }
[[nodiscard]] inline std::size_t index_of(Side side) { return static_cast<std::size_t>(side); }

/// A foot on the ground: centre of its rectangle [m] and yaw [rad]. Feet keep yaw 0 [default];
/// the field is kept so that rotated rectangles can come later.
struct Foot {
  Vector2 position{0.0, 0.0};
  double yaw = 0.0;
};

/// Where the robot is in the step timing. A support period lasts K = samples_per_step samples,
/// except the current one, which lasts L = period_samples(K) (`current_period`, 0: nominal K;
/// set by an adaptive-timing strategy, walking.md §2); `phase` ∈ [0, L) counts the samples of the
/// current one already elapsed, so absolute sample k + (L − phase) is the first of the next period.
struct GaitState {
  Support support = Support::kDouble;
  Index phase = 0;
  /// Length L of the current support period [samples]; 0: the nominal K. The plant resets it to
  /// 0 when the period ends, so later periods are nominal.
  Index current_period = 0;
  /// Feet on the ground, indexed by Side. In single support, the swing foot's entry is where it
  /// lifted off (it lands where the controller's plan says when the period ends).
  std::array<Foot, 2> feet{};
  /// In double support: the foot that supports next (the other foot makes the first step).
  Side first_support = Side::kRight;

  [[nodiscard]] const Foot& foot(Side side) const { return feet[index_of(side)]; }
  [[nodiscard]] Foot& foot(Side side) { return feet[index_of(side)]; }
  /// L, the length of the current period, given the nominal K [samples].
  [[nodiscard]] Index period_samples(Index K) const { return current_period > 0 ? current_period : K; }
};

/// The robot at absolute sample k (time t = k·T).
struct RobotState {
  Index sample = 0;
  /// Column a = axis (0: x, 1: y); rows (c, ċ, c̈) [m, m/s, m/s²].
  Eigen::Matrix<double, 3, 2> com = Eigen::Matrix<double, 3, 2>::Zero();
  GaitState gait{};

  [[nodiscard]] Vector2 com_position() const { return com.row(0).transpose(); }
  [[nodiscard]] Vector2 com_velocity() const { return com.row(1).transpose(); }
  [[nodiscard]] Vector2 com_acceleration() const { return com.row(2).transpose(); }
};

/// Start of a run [default]: at rest, CoM at the origin, feet at (0, ±D/2) (left at +D/2),
/// double support at phase 0 (one whole step period), then `first_support` supports first.
[[nodiscard]] RobotState initial_state(const RobotSettings& robot, Side first_support = Side::kRight);

}  // namespace crowdwalk::walking
