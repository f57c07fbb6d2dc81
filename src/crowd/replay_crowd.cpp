#include "crowdwalk/crowd/replay_crowd.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/reactive_crowd.hpp"

namespace crowdwalk::crowd {

namespace {

// The state of a recorded track at recording time t (precondition: covers t within the
// tolerance), a sample itself when t is one.
Person recorded_state(const UcyTrack& track, double t) {
  const auto near = std::lower_bound(track.samples.begin(), track.samples.end(),
                                     t - ReplayCrowd::kSampleTimeTolerance,
                                     [](const UcySample& s, double value) { return s.time < value; });
  if (near != track.samples.end() && std::abs(near->time - t) <= ReplayCrowd::kSampleTimeTolerance) {
    return Person{track.id, near->position, near->velocity};
  }
  return track.state_at(t);
}

bool covers(const UcyTrack& track, double t) {
  return track.start_time() - ReplayCrowd::kSampleTimeTolerance <= t &&
         t <= track.end_time() + ReplayCrowd::kSampleTimeTolerance;
}

double mean_speed(const UcyTrack& track) {
  double length = 0.0;
  for (std::size_t i = 1; i < track.samples.size(); ++i) {
    length += (track.samples[i].position - track.samples[i - 1].position).norm();
  }
  return length / (track.end_time() - track.start_time());
}

}  // namespace

void require_replay_window(const UcyRecording& recording, double start_time, double duration) {
  double first = kInfinity, last = -kInfinity;
  for (const UcyTrack& track : recording.tracks) {
    first = std::min(first, track.start_time());
    last = std::max(last, track.end_time());
  }
  const bool inside = std::isfinite(start_time) && std::isfinite(duration) && duration >= 0.0 && first <= start_time &&
                      start_time + duration <= last;
  require(inside, recording.source + ": replay window [" + format_double(start_time) + ", " +
                      format_double(start_time + duration) + "] s: expected it within the recording's [" +
                      format_double(first) + ", " + format_double(last) + "] s");
}

ReplayCrowd::ReplayCrowd(UcyRecording recording, const UcyPlacement& placement, ReplayHandover handover)
    : recording_(std::move(recording)),
      motion_(resolve_placement(recording_, placement)),
      start_time_(placement.time),
      min_initial_distance_(placement.min_initial_distance),
      handover_(std::move(handover)) {
  const std::size_t n = recording_.tracks.size();
  state_.resize(n);
  reactive_.resize(n);
  goal_.resize(n);
  speed_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const UcyTrack& track = recording_.tracks[k];
    goal_[k] = motion_.position(track.samples.back().position);
    speed_[k] = mean_speed(track);
  }
  people_.reserve(n);
  agents_.reserve(n + 1);
  agent_track_.reserve(n + 1);
  velocities_.reserve(n + 1);
  reset();
}

void ReplayCrowd::reset() {
  time_ = 0.0;
  for (std::size_t k = 0; k < recording_.tracks.size(); ++k) {
    const UcyTrack& track = recording_.tracks[k];
    state_[k] = State::kRecorded;
    if (covers(track, start_time_) &&
        motion_.position(recorded_state(track, start_time_).position).norm() < min_initial_distance_) {
      state_[k] = State::kExcluded;
    }
  }
  place(start_time_);
}

void ReplayCrowd::place(double recording_time) {
  people_.clear();
  for (std::size_t k = 0; k < recording_.tracks.size(); ++k) {
    const UcyTrack& track = recording_.tracks[k];
    if (state_[k] == State::kExcluded || !covers(track, recording_time)) continue;
    if (state_[k] == State::kReactive) {
      people_.push_back(reactive_[k]);
      continue;
    }
    const Person p = recorded_state(track, recording_time);
    people_.push_back(Person{p.id, motion_.position(p.position), motion_.velocity(p.velocity)});
  }
}

void ReplayCrowd::advance(double t, const RobotAgent& robot) {
  const double dt = t - time_;
  const double now = start_time_ + time_;
  if (handover_.steering) {
    // Who turns reactive, on the state at time(); then one step of the rule for them, with the
    // recorded people present (and the robot) as agents that do not react.
    agents_.clear();
    agent_track_.clear();
    for (std::size_t k = 0; k < recording_.tracks.size(); ++k) {
      const UcyTrack& track = recording_.tracks[k];
      if (state_[k] == State::kExcluded || !covers(track, now)) continue;
      Person p = reactive_[k];
      if (state_[k] == State::kRecorded) {
        const Person r = recorded_state(track, now);
        p = Person{r.id, motion_.position(r.position), motion_.velocity(r.velocity)};
        if ((p.position - robot.position).norm() <= handover_.distance) {
          state_[k] = State::kReactive;
          reactive_[k] = p;
        }
      }
      const bool reacts = state_[k] == State::kReactive;
      agents_.push_back(Agent{p.position, p.velocity,
                              reacts ? preferred_velocity(p.position, goal_[k], speed_[k], p.velocity) : Vector2::Zero(),
                              handover_.radius, reacts ? AgentKind::kReactive : AgentKind::kRecorded});
      agent_track_.push_back(k);
    }
    if (handover_.sees_robot) {
      agents_.push_back(Agent{robot.position, robot.velocity, Vector2::Zero(), robot.radius, AgentKind::kRobot});
    }
    handover_.steering->steer(agents_, dt, velocities_);
    for (std::size_t i = 0; i < agent_track_.size(); ++i) {
      const std::size_t k = agent_track_[i];
      if (state_[k] != State::kReactive) continue;
      reactive_[k].velocity = velocities_[i];
      reactive_[k].position += dt * velocities_[i];
    }
  }
  time_ = t;
  place(start_time_ + t);
}

std::vector<Index> ReplayCrowd::handed_over() const {
  std::vector<Index> ids;
  for (std::size_t k = 0; k < state_.size(); ++k) {
    if (state_[k] == State::kReactive) ids.push_back(recording_.tracks[k].id);
  }
  return ids;
}

}  // namespace crowdwalk::crowd
