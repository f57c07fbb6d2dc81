// The settings of one run of a sweep: a strategy, a controller horizon, a field of view, a crowd
// (its set and index), perception errors, d0 and the seeds. A run is a pure function of these.
#pragma once

#include <cstdint>
#include <string>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::eval {

struct RunSpec {
  std::string strategy = "emergency-stop";  ///< a registered strategy (strategies/registry.hpp)
  double horizon = 1.8;                      ///< H, preview duration [s]
  double fov_radius = 4.0;                   ///< R, field of view [m] (+∞ allowed)
  double crowd_speed = 0.5;                  ///< ṁˣ of the crowd set [m/s]
  Index crowd_size = 16;                     ///< M of the crowd set
  double position_error = 0.0;               ///< ‖m̃‖, perception error bound on positions [m]
  double velocity_error = 0.0;               ///< ‖ṁ̃‖, perception error bound on velocities [m/s]
  std::string error_model = "exact";         ///< perception.error_model (crowd/perception_settings.hpp)
  double d0 = 0.5;                           ///< planning distance d0 of eq. (9), strategy.min_separation [m]
  double collision_d0 = 0.5;                 ///< distance of the collision test, simulation.collision_distance [m]
  std::string crowd_model = "constant-velocity";  ///< crowd.model: how the people move
  bool sees_robot = true;                    ///< crowd.sees_robot: reactive people avoid the robot
  Index crowd_index = 0;                     ///< k: the crowd crowd-<k>.csv of the set
  std::uint64_t crowd_seed = 0;              ///< the seed crowd k was generated from
  std::uint64_t run_seed = 0;                ///< the seed of every random draw of the run (perception)
  double duration = 20.0;                    ///< [s]

  /// Calls f(name, field) for every field in the order of the runs.csv columns.
  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }
  template <class S, class F>
  static void visit_fields(S& s, F& f) {
    f("strategy", s.strategy);
    f("horizon", s.horizon);
    f("fov_radius", s.fov_radius);
    f("crowd_speed", s.crowd_speed);
    f("crowd_size", s.crowd_size);
    f("position_error", s.position_error);
    f("velocity_error", s.velocity_error);
    f("error_model", s.error_model);
    f("d0", s.d0);
    f("collision_d0", s.collision_d0);
    f("crowd_model", s.crowd_model);
    f("sees_robot", s.sees_robot);
    f("crowd_index", s.crowd_index);
    f("crowd_seed", s.crowd_seed);
    f("run_seed", s.run_seed);
    f("duration", s.duration);
  }

  bool operator==(const RunSpec&) const = default;
};

/// "strategy=emergency-stop;horizon=1.8;…;duration=20": every field, numbers in their shortest
/// round-trip form (std::to_chars), in visit() order. Equal specs give equal texts and back.
[[nodiscard]] std::string canonical_text(const RunSpec& spec);

/// The run id: the first 16 hex characters of SHA-256(canonical_text(spec)). Stable across
/// machines, grid orders and shards; two runs of one sweep never share it (checked by expand_grid).
[[nodiscard]] std::string run_id(const RunSpec& spec);

/// The seed of every random draw of the runs on crowd k of a sweep: derive_seed(crowd_seed, 1),
/// the same for every strategy, H, R, error bound and d0 (common random numbers).
[[nodiscard]] std::uint64_t run_seed_for_crowd(std::uint64_t crowd_seed);

}  // namespace crowdwalk::eval
