#include "crowdwalk/sim/social_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {

std::optional<double> time_to_collision(const Vector2& p, const Vector2& v, double distance) {
  // ‖p + v t‖² = d²: (v·v) t² + 2 (p·v) t + (p·p − d²) = 0, the smaller root.
  const double c = p.squaredNorm() - distance * distance;
  if (c <= 0.0) return 0.0;
  const double a = v.squaredNorm();
  const double b = p.dot(v);
  if (a == 0.0 || b >= 0.0) return std::nullopt;  // not approaching
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return std::nullopt;  // passes farther than `distance`
  return (-b - std::sqrt(discriminant)) / a;
}

std::optional<double> min_time_to_collision(const std::vector<CycleRecord>& records,
                                            const std::vector<PersonSample>& people, double distance) {
  std::optional<double> smallest;
  for (const PersonSample& p : people) {
    if (p.cycle < 0 || static_cast<std::size_t>(p.cycle) >= records.size()) continue;
    const CycleRecord& r = records[static_cast<std::size_t>(p.cycle)];
    const auto t = time_to_collision(p.position - r.com, p.velocity - r.com_velocity, distance);
    if (t && (!smallest || *t < *smallest)) smallest = t;
  }
  return smallest;
}

void PeopleDeviation::add(const Vector2& robot, std::span<const crowd::Person> with_robot,
                          std::span<const crowd::Person> without) {
  for (const crowd::Person& p : with_robot) {
    const auto twin = std::find_if(without.begin(), without.end(), [&](const crowd::Person& q) { return q.id == p.id; });
    if (twin == without.end()) continue;
    Track& t = tracks_[p.id];
    if (t.last_sample < 0) {
      t.first_with_robot = p.position;
      t.first_without = twin->position;
    } else if (t.last_sample == sample_ - 1) {  // present at the previous sample in both crowds
      t.path_with += (p.position - t.with_robot).norm();
      t.path_without += (twin->position - t.without).norm();
    }
    t.with_robot = p.position;
    t.without = twin->position;
    t.last_sample = sample_;
    t.near = t.near || (p.position - robot).norm() < kDeviationRadius;
  }
  ++sample_;
}

double PeopleDeviation::extra_path() const {
  double sum = 0.0;
  for (const auto& [id, t] : tracks_) {
    if (!t.near) continue;
    const double detour_with = t.path_with - (t.with_robot - t.first_with_robot).norm();
    const double detour_without = t.path_without - (t.without - t.first_without).norm();
    sum += detour_with - detour_without;
  }
  return sum;
}

void PeopleDeviationObserver::observed(const ClosedLoop& loop) {
  if (loop.sample() == 0) {
    without_->reset();
    deviation_ = PeopleDeviation{};
  } else {
    // The robot out of everyone's reach: no person sees it, no replayed person is handed over.
    const double far = std::numeric_limits<double>::infinity();
    without_->advance(loop.time(), crowd::RobotAgent{Vector2(far, far), Vector2::Zero(), 0.0});
  }
  deviation_.add(loop.plant().state().com_position(), loop.people(), without_->people());
}

}  // namespace crowdwalk::sim
