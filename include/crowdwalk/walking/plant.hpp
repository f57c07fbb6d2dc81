// The simulated robot: exact integration of the CoM triple integrator under piecewise-constant
// jerk, support switches under the fixed step timing, and a standing mode (formulation §6).
#pragma once

#include <cstdint>
#include <string_view>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/walking/robot_settings.hpp"
#include "crowdwalk/walking/robot_state.hpp"
#include "crowdwalk/walking/support_polygon.hpp"

namespace crowdwalk::walking {

enum class PlantMode : std::uint8_t {
  kWalking,   ///< driven by the controller's jerks; support switches every step period
  kStanding,  ///< CoP held at a fixed point of the support polygon; step timing paused
};
[[nodiscard]] std::string_view to_string(PlantMode mode);

/// What actually happened at the current sample, measured on the plant.
struct PlantCheck {
  double cop_violation = 0.0;  ///< how far the CoP lies outside the support polygon [m] (0 inside)
  double leg_excess = 0.0;     ///< ‖c − s‖ − L, clipped at 0 [m]
  [[nodiscard]] bool feasible(double tolerance) const { return cop_violation <= tolerance && leg_excess <= tolerance; }
};

/// ξ = c + ċ/ω, the capture point of a state (ω = robot.omega()) [m].
[[nodiscard]] Vector2 capture_point(const RobotState& state, double omega);
/// The support polygon of a gait state: the supporting foot, or the hull of both feet in double
/// support (half_size = robot.foot_half_size()).
[[nodiscard]] SupportPolygon support_polygon(const GaitState& gait, const Vector2& half_size);

/// Walking: x⁺ = A x + B u per axis (exact). The CoP p = c − (h/g) c̈ and the support are those
/// of the sample instants (the CoP is constrained there only; formulation §2). When a single
/// support period ends, the swing foot lands at the landing foot given to advance(); after the
/// initial double support, `first_support` (already on the ground) supports.
///
/// Standing [default, formulation §6]: stand() holds the CoP at the current capture point ξ;
/// the CoM then follows the pendulum c̈ = ω²(c − ξ) exactly (ċ → 0, c → ξ) and the step timing
/// is paused. The robot stands on its current support, or on both feet (stand(true), e.g. at
/// the sample where the swing foot has just landed). resume() restarts walking from a double
/// support of one step period, as at the start of a run.
class Plant {
 public:
  explicit Plant(const RobotSettings& robot);

  /// Throws crowdwalk::InvalidInput on a phase out of [0, K) or a non-finite CoM state.
  void reset(const RobotState& state);
  [[nodiscard]] const RobotState& state() const { return state_; }
  [[nodiscard]] PlantMode mode() const { return mode_; }
  [[nodiscard]] bool standing() const { return mode_ == PlantMode::kStanding; }
  /// Time t = k·T [s].
  [[nodiscard]] double time() const;

  /// Walking only (std::logic_error when standing): applies jerk u [m/s³] over one period; when
  /// the support period ends and the next support is a new single support, the swing foot lands
  /// on `landing` (ignored otherwise).
  void advance(const Vector2& jerk, const Foot& landing);
  /// Walking only (std::logic_error when standing): changes the timing of the current period
  /// (adaptive timing, walking.md §2): its length L = current_period (0: nominal K), which must
  /// exceed the elapsed phase, and in double support the foot that supports next. Throws
  /// crowdwalk::InvalidInput otherwise (a first foot changed in single support included).
  void retime(Side first_support, Index current_period);
  /// Standing only (std::logic_error when walking): one period of the pendulum about the held CoP.
  void advance_standing();

  /// Enters standing with the CoP held at the current capture point; on both feet when
  /// `double_support` (the support becomes the hull of both feet). The caller checks that ξ lies
  /// in the support polygon (check() reports it otherwise).
  void stand(bool double_support = false);
  /// Leaves standing: double support at phase 0 on the current feet. The foot stood on supports
  /// first; after standing on both feet, the foot nearer to the CoM (ties: first_support kept).
  void resume();

  /// Current CoP [m]: c − (h/g) c̈ (= the held point when standing).
  [[nodiscard]] Vector2 cop() const;
  /// Current capture point ξ = c + ċ/ω [m].
  [[nodiscard]] Vector2 capture_point() const;
  /// Polygon of the current support (a foot, or the hull of both feet).
  [[nodiscard]] SupportPolygon support_polygon() const;
  /// Centre of the current support (the feet's midpoint in double support).
  [[nodiscard]] Vector2 support_centre() const;
  /// The CoP against the current support polygon, the leg length against the support foot (in
  /// double support, against the nearer foot).
  [[nodiscard]] PlantCheck check() const;
  /// Number of footsteps taken (landings) since reset.
  [[nodiscard]] Index steps_taken() const { return steps_taken_; }

 private:
  RobotSettings robot_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d B_;
  double omega_;
  RobotState state_{};
  PlantMode mode_ = PlantMode::kWalking;
  Vector2 held_cop_{0.0, 0.0};
  Index steps_taken_ = 0;
};

}  // namespace crowdwalk::walking
