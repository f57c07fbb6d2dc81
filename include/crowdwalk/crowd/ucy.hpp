// Recorded pedestrians of the UCY "Zara" data set (frame, person_id, x, y per line; see
// shared data/ucy/README.md): time-indexed tracks with finite-difference velocities, and
// snapshots of them turned into a Crowd placed in front of the robot.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/crowd.hpp"

namespace crowdwalk::crowd {

struct UcySample {
  double time = 0.0;                   ///< frame / frame_rate [s]
  Vector2 position = Vector2::Zero();  ///< [m], the data set's world frame
  /// [m/s] by finite differences: central (p_{i+1} − p_{i−1})/(t_{i+1} − t_{i−1}) inside the
  /// track, one-sided at its two ends.
  Vector2 velocity = Vector2::Zero();
};

struct UcyTrack {
  Index id = 0;                     ///< the data set's person_id
  std::vector<UcySample> samples;   ///< ≥ 2 samples, strictly increasing times

  [[nodiscard]] double start_time() const { return samples.front().time; }
  [[nodiscard]] double end_time() const { return samples.back().time; }
  /// True when start_time() ≤ t ≤ end_time().
  [[nodiscard]] bool covers(double t) const { return start_time() <= t && t <= end_time(); }
  /// Position and velocity at t (precondition covers(t)), both linearly interpolated between
  /// the two samples around t; `position` of the result is at time t.
  [[nodiscard]] Person state_at(double t) const;
};

struct UcyRecording {
  std::vector<UcyTrack> tracks;  ///< by increasing id
  std::string source;            ///< the file it was read from
  Index skipped_tracks = 0;      ///< people with a single sample (no velocity): left out
};

/// Parses a UCY file (frame, person_id, x, y separated by blanks; frame and person_id
/// integer-valued). Throws crowdwalk::InvalidInput "<source>:<line>: expected …, got …" for a
/// malformed line, and for two samples of one person at the same frame.
[[nodiscard]] UcyRecording parse_ucy(std::istream& in, std::string_view source_name, double frame_rate = 25.0);
/// Reads a UCY file (throws crowdwalk::InvalidInput if it cannot be opened).
[[nodiscard]] UcyRecording load_ucy(const std::filesystem::path& path, double frame_rate = 25.0);

/// How a snapshot of a recording is placed in the robot's world (robot at the origin, walking +x).
struct UcyPlacement {
  /// t0 [s]: the snapshot time; the crowd's t = 0 is the recording's t0.
  double time = 0.0;
  /// The recording point [m] that is mapped to `placed_anchor`. Default: the centroid of the
  /// people present at t0.
  std::optional<Vector2> world_anchor = std::nullopt;
  /// Where world_anchor lands in the robot's frame [m] [default (6, 0): the centre of the
  /// generator's default area].
  Vector2 placed_anchor{6.0, 0.0};
  /// Rotation [rad] applied to the recording. Default: the one that turns the mean velocity of
  /// the people present at t0 toward −x (the crowd walks against the robot); 0 if it is zero.
  std::optional<double> rotation = std::nullopt;
  /// People placed outside this area [m] are dropped [default: the generator's area].
  double area_x_min = 1.0;
  double area_x_max = 11.0;
  double area_y_min = -4.0;
  double area_y_max = 4.0;
  /// People placed within this distance [m] of the origin are dropped (d0).
  double min_initial_distance = 0.5;
};

/// The rigid motion p ↦ R(θ)(p − anchor) + placed of a placement, resolved on a recording
/// (UcyPlacement's defaults: the centroid of the people present at t0, θ turning their mean
/// velocity toward −x). Throws crowdwalk::InvalidInput if nobody is present at placement.time.
struct UcyMotion {
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Vector2 anchor = Vector2::Zero();
  Vector2 placed = Vector2::Zero();
  double angle = 0.0;  ///< θ [rad]

  [[nodiscard]] Vector2 position(const Vector2& p) const { return rotation * (p - anchor) + placed; }
  [[nodiscard]] Vector2 velocity(const Vector2& v) const { return rotation * v; }
};
[[nodiscard]] UcyMotion resolve_placement(const UcyRecording& recording, const UcyPlacement& placement);

/// The people of `recording` present at placement.time, moved by the rigid motion
/// p ↦ R(rotation)(p − world_anchor) + placed_anchor (velocities rotated), keeping those inside the
/// area and at ≥ min_initial_distance from the origin. Ids are the recording's; the description
/// names the source and the placement. Throws crowdwalk::InvalidInput if nobody is present at t0.
[[nodiscard]] Crowd crowd_from_ucy(const UcyRecording& recording, const UcyPlacement& placement);

}  // namespace crowdwalk::crowd
