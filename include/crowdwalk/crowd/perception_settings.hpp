// Settings of the robot's perception of the crowd (paper §V, formulation §6): field of view and
// error bounds; an aggregate with in-class defaults, its fields listed once in visit().
#pragma once

namespace crowdwalk::crowd {

struct PerceptionSettings {
  /// R ≥ 0 [m]: people at a true distance ≤ R from the robot's CoM are perceived, with no
  /// occlusion (+∞ allowed: everybody is seen). Default 4 m (Table III).
  double fov_radius = 4.0;
  /// ‖m̃‖ ≥ 0 [m]: the position error is drawn uniformly in the disc of this radius.
  double position_error_bound = 0.0;
  /// ‖ṁ̃‖ ≥ 0 [m/s]: the velocity error is drawn uniformly in the disc of this radius.
  double velocity_error_bound = 0.0;

  /// Calls f(name, field) for every field, in declaration order (drives files, CLI, printing).
  template <class F>
  void visit(F&& f) {
    f("fov_radius", fov_radius);
    f("position_error_bound", position_error_bound);
    f("velocity_error_bound", velocity_error_bound);
  }
  template <class F>
  void visit(F&& f) const {
    f("fov_radius", fov_radius);
    f("position_error_bound", position_error_bound);
    f("velocity_error_bound", velocity_error_bound);
  }

  /// Throws crowdwalk::InvalidInput "PerceptionSettings::<field>: expected …, got …".
  void validate() const;

  bool operator==(const PerceptionSettings&) const = default;
};

}  // namespace crowdwalk::crowd
