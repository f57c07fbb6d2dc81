// One interface for every crowd model: the crowd advances itself by one sample given everyone's
// state, the robot's included (doc/crowd.md §9). The models: constant-velocity (the paper's),
// orca, social-force and replay (make_crowd_model, crowd_model_settings.hpp).
#pragma once

#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

/// The robot as the people see it: a disc of radius d0/2 [m] at the CoM, moving at the CoM
/// velocity [m/s].
struct RobotAgent {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
  double radius = 0.25;
};

class CrowdModel {
 public:
  virtual ~CrowdModel() = default;

  /// "constant-velocity", "orca", "social-force", "replay".
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Back to t = 0 (the state right after construction).
  virtual void reset() = 0;
  /// Advances the people from time() to t > time() [s], every reactive person deciding on the
  /// state of everyone (and of `robot`) at time(): one simultaneous update.
  virtual void advance(double t, const RobotAgent& robot) = 0;

  /// The true state of the people present at time(): positions [m] and velocities [m/s] at
  /// time(), in a fixed order (the crowd's order; a replay: by recorded id). Ids are unique.
  [[nodiscard]] const std::vector<Person>& people() const { return people_; }
  /// [s] since the start of the run.
  [[nodiscard]] double time() const { return time_; }

 protected:
  CrowdModel() = default;
  CrowdModel(const CrowdModel&) = default;
  CrowdModel& operator=(const CrowdModel&) = default;

  std::vector<Person> people_;
  double time_ = 0.0;
};

}  // namespace crowdwalk::crowd
