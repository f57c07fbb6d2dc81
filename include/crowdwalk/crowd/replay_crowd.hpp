// A recorded crowd replayed (the UCY Zara data, ucy.hpp): people enter and leave as recorded,
// their positions interpolated between the 0.4 s samples; optionally each one hands over to a
// reactive rule (ORCA, social force) once the robot comes within a distance.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "crowdwalk/crowd/crowd_model.hpp"
#include "crowdwalk/crowd/steering.hpp"
#include "crowdwalk/crowd/ucy.hpp"

namespace crowdwalk::crowd {

/// Throws crowdwalk::InvalidInput "<source>: replay window [t0, t0 + duration] s: expected it
/// within the recording's [first, last] s, got …" when the window leaves the data.
void require_replay_window(const UcyRecording& recording, double start_time, double duration);

struct ReplayHandover {
  /// nullptr: nobody hands over (pure replay).
  std::unique_ptr<Steering> steering;
  /// A recorded person whose true distance to the robot is ≤ this [m] turns reactive.
  double distance = 2.0;
  /// The reactive rule sees the robot.
  bool sees_robot = true;
  /// r [m] of a person for the rule.
  double radius = 0.25;
};

class ReplayCrowd final : public CrowdModel {
 public:
  /// Time t of the run is t0 + t of the recording (t0 = placement.time). The people present at
  /// t0 within placement.min_initial_distance of the origin are left out of the whole run (the
  /// robot starts there); the area of the placement is not used (people come and go as
  /// recorded). A handed-over person walks toward the placed end of its track at the mean speed
  /// of its track and leaves at its track's end time, as recorded.
  ReplayCrowd(UcyRecording recording, const UcyPlacement& placement, ReplayHandover handover = {});

  [[nodiscard]] std::string_view name() const override { return "replay"; }
  void reset() override;
  void advance(double t, const RobotAgent& robot) override;

  [[nodiscard]] const UcyMotion& motion() const { return motion_; }
  /// Ids of the people handed over so far.
  [[nodiscard]] std::vector<Index> handed_over() const;

  /// Two recording times closer than this [s] are the same sample: the replay then gives the
  /// sample itself, exactly.
  static constexpr double kSampleTimeTolerance = 1e-9;

 private:
  enum class State : std::uint8_t { kRecorded, kReactive, kExcluded };
  void place(double recording_time);

  UcyRecording recording_;
  UcyMotion motion_;
  double start_time_ = 0.0;
  double min_initial_distance_ = 0.0;
  ReplayHandover handover_;
  std::vector<State> state_;
  std::vector<Person> reactive_;  // per track: the state of a handed-over person
  std::vector<Vector2> goal_;
  std::vector<double> speed_;
  std::vector<Agent> agents_;
  std::vector<std::size_t> agent_track_;
  std::vector<Vector2> velocities_;
};

}  // namespace crowdwalk::crowd
