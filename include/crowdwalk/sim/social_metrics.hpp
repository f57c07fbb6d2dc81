// Social-navigation metrics of a run (issue 17 item 5; Francis et al., "Principles and guidelines
// for evaluating social robot navigation algorithms", 2023, Table 1, where they apply to a robot
// without a goal): the pieces that need the people's states, not only the trace. The run fields
// they fill are declared in run_metrics.hpp; sim::summarize and sim::Simulation::run compute them.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/person.hpp"
#include "crowdwalk/sim/closed_loop.hpp"

namespace crowdwalk::sim {

struct CycleRecord;
struct PersonSample;

/// Hall's proxemic zones [m], measured from the robot's CoM to a person's centre: intimate below
/// 0.45 m, personal below 1.2 m (E. T. Hall, The Hidden Dimension, 1966).
inline constexpr double kIntimateZone = 0.45;
inline constexpr double kPersonalZone = 1.2;
/// People who come this near the robot's CoM [m] count in people_extra_path (issue 17 item 5).
inline constexpr double kDeviationRadius = 3.0;

/// Time to collision at constant velocities: the smallest t ≥ 0 with ‖p + v·t‖ ≤ `distance`,
/// p the person's position relative to the robot [m] and v its relative velocity [m/s]; 0 when
/// ‖p‖ ≤ distance already; nullopt when the two never come that near.
[[nodiscard]] std::optional<double> time_to_collision(const Vector2& relative_position,
                                                      const Vector2& relative_velocity, double distance);

/// The smallest time_to_collision over every person and cycle of a run at the collision
/// distance `distance` [m] (the robot's CoM and velocity of records[p.cycle], the person's true
/// state of p); nullopt when nobody was ever on a collision course.
[[nodiscard]] std::optional<double> min_time_to_collision(const std::vector<CycleRecord>& records,
                                                          const std::vector<PersonSample>& people, double distance);

/// How far the people went out of their way because of the robot: for every person who came
/// within kDeviationRadius of the robot's CoM, the detour walked in the run (path length less the
/// straight distance between its first and last samples) less the detour walked over the same
/// samples in a second crowd of the same model and people that does not see the robot
/// (sim::Simulation makes it), summed [m]. A detour, not the distance covered: a person who only
/// slows down for the robot walks no extra path.
class PeopleDeviation {
 public:
  /// One sample: the robot's CoM, the people of the run and those of the crowd without the robot
  /// (each in any order, matched by id; a person absent from either is skipped at this sample).
  void add(const Vector2& robot, std::span<const crowd::Person> with_robot, std::span<const crowd::Person> without);
  /// Σ over the people who came within kDeviationRadius of (detour with the robot − detour without) [m].
  [[nodiscard]] double extra_path() const;

 private:
  struct Track {
    Vector2 with_robot, without;               ///< at the last sample
    Vector2 first_with_robot, first_without;   ///< at the first sample
    double path_with = 0.0, path_without = 0.0;
    bool near = false;
    Index last_sample = -1;
  };
  std::map<Index, Track> tracks_;
  Index sample_ = 0;
};

/// PeopleDeviation as an observer of the loop: advances the crowd without the robot to each
/// observed sample (the robot out of its reach), then adds the sample.
class PeopleDeviationObserver final : public StepObserver {
 public:
  /// `without_robot` is not owned; it is reset with the loop.
  explicit PeopleDeviationObserver(crowd::CrowdModel& without_robot) : without_(&without_robot) {}
  void observed(const ClosedLoop& loop) override;
  [[nodiscard]] const PeopleDeviation& deviation() const { return deviation_; }

 private:
  crowd::CrowdModel* without_;
  PeopleDeviation deviation_;
};

}  // namespace crowdwalk::sim
