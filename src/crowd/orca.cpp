#include "crowdwalk/crowd/orca.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::crowd {

namespace {

constexpr double kEpsilon = 1e-12;

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

void require_positive(const std::string& name, double value) {
  require(std::isfinite(value) && value > 0.0, name + ": expected a finite number > 0, got " + format_double(value));
}

// The 2-D program: min ‖v − preferred‖ over ‖v‖ ≤ max_speed and normalᵢᵀ v ≥ offsetᵢ − shift.
// Incremental (de Berg et al., Computational Geometry, ch. 4): when constraint i cuts the current
// optimum off, the new optimum lies on its line, a 1-D problem under the constraints before it.
// Returns false when the constraints are infeasible.
bool solve_2d(const std::vector<HalfPlane>& planes, double shift, const Vector2& preferred, double max_speed,
              Vector2& v) {
  v = preferred;
  const double speed = preferred.norm();
  if (speed > max_speed) v = preferred * (max_speed / speed);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Vector2& n = planes[i].normal;
    const double c = planes[i].offset - shift;
    if (n.dot(v) >= c - kEpsilon) continue;
    // The line nᵀx = c: x = c·n + t·d, d ⟂ n (‖n‖ = 1).
    const Vector2 base = c * n;
    const Vector2 d(-n.y(), n.x());
    const double h2 = max_speed * max_speed - c * c;
    if (h2 < 0.0) return false;  // the line misses the velocity disc
    const double h = std::sqrt(h2);
    double lo = -h, hi = h;
    for (std::size_t j = 0; j < i; ++j) {
      const double denominator = planes[j].normal.dot(d);
      const double numerator = planes[j].offset - shift - planes[j].normal.dot(base);  // need t·denominator ≥ numerator
      if (std::abs(denominator) <= kEpsilon) {
        if (numerator > kEpsilon) return false;  // parallel and on the wrong side
        continue;
      }
      const double t = numerator / denominator;
      if (denominator > 0.0) {
        lo = std::max(lo, t);
      } else {
        hi = std::min(hi, t);
      }
      if (lo > hi + kEpsilon) return false;
    }
    const double t = std::clamp((preferred - base).dot(d), lo, std::max(lo, hi));
    v = base + t * d;
  }
  return true;
}

}  // namespace

void OrcaSettings::validate(const std::string& context) const {
  require_positive(context + ".neighbour_distance", neighbour_distance);
  require(max_neighbours >= 1,
          context + ".max_neighbours: expected an integer >= 1, got " + std::to_string(max_neighbours));
  require_positive(context + ".time_horizon", time_horizon);
  require_positive(context + ".radius", radius);
  require_positive(context + ".max_speed", max_speed);
  require(std::isfinite(robot_share) && robot_share > 0.0 && robot_share <= 1.0,
          context + ".robot_share: expected a number in (0, 1], got " + format_double(robot_share));
  require(std::isfinite(keep_right) && std::abs(keep_right) <= 0.5,
          context + ".keep_right: expected a number of radians in [-0.5, 0.5], got " + format_double(keep_right));
}

HalfPlane orca_halfplane(const Vector2& p, const Vector2& v, double r, double tau, double dt, const Vector2& own_velocity,
                         double share) {
  const double dist2 = p.squaredNorm();
  const double r2 = r * r;
  Vector2 u, n;
  if (dist2 > r2) {
    // VO^τ: the disc D(p/τ, r/τ) and the cone from the origin tangent to it.
    const Vector2 w = v - p / tau;  // from the disc's centre to v
    const double w2 = w.squaredNorm();
    const double wp = w.dot(p);
    if (wp < 0.0 && wp * wp > r2 * w2) {
      // v faces the truncating arc (angle between w and −p below 90° − α, sin α = r/‖p‖).
      const double wn = std::sqrt(w2);
      n = w / wn;
      u = (r / tau - wn) * n;
    } else {
      // The nearer leg of the cone: p turned by ±α.
      const double leg = std::sqrt(dist2 - r2);
      Vector2 d;
      if (cross(p, w) > 0.0) {  // v left of the axis: the counter-clockwise leg
        d = Vector2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / dist2;
        n = Vector2(-d.y(), d.x());
      } else {
        d = Vector2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / dist2;
        n = Vector2(d.y(), -d.x());
      }
      u = v.dot(d) * d - v;
    }
  } else {
    // Already overlapping: leave the disc D(p/dt, r/dt) of one step.
    const Vector2 w = v - p / dt;
    const double wn = w.norm();
    if (wn > kEpsilon) {
      n = w / wn;
    } else if (dist2 > 0.0) {
      n = -p / std::sqrt(dist2);
    } else {
      n = Vector2::UnitX();
    }
    u = (r / dt - wn) * n;
  }
  HalfPlane plane;
  plane.normal = n;
  plane.offset = n.dot(own_velocity + share * u);
  return plane;
}

OrcaSolution solve_orca_program(const std::vector<HalfPlane>& planes, const Vector2& preferred, double max_speed) {
  OrcaSolution solution;
  if (solve_2d(planes, 0.0, preferred, max_speed, solution.velocity)) return solution;
  solution.feasible = false;
  // The 3-D program min s over ‖v‖ ≤ v_max, nᵢᵀv ≥ cᵢ − s: s = 0 is infeasible, and at v = 0
  // s = max cᵢ is feasible.
  double lo = 0.0, hi = 0.0;
  for (const HalfPlane& p : planes) hi = std::max(hi, p.offset);
  Vector2 v;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-9; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    if (solve_2d(planes, mid, preferred, max_speed, v)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  const bool found = solve_2d(planes, hi, preferred, max_speed, v);
  solution.velocity = found ? v : Vector2::Zero();
  solution.violation = hi;
  return solution;
}

OrcaSteering::OrcaSteering(const OrcaSettings& settings)
    : settings_(settings), cos_(std::cos(settings.keep_right)), sin_(std::sin(settings.keep_right)) {
  settings_.validate();
  neighbours_.reserve(static_cast<std::size_t>(settings_.max_neighbours) + 1);
  planes_.reserve(static_cast<std::size_t>(settings_.max_neighbours));
}

void OrcaSteering::steer(const std::vector<Agent>& agents, double dt, std::vector<Vector2>& velocities) {
  const std::size_t n = agents.size();
  velocities.resize(n);
  positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    positions_[i] = agents[i].position;
    velocities[i] = agents[i].velocity;
  }
  grid_.build(positions_, settings_.neighbour_distance);
  infeasible_ = 0;
  const auto max_neighbours = static_cast<std::size_t>(settings_.max_neighbours);
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = agents[i];
    if (a.kind != AgentKind::kReactive) continue;
    // The nearest max_neighbours within neighbour_distance, nearest first (ties by index).
    neighbours_.clear();
    grid_.for_each_within(a.position, settings_.neighbour_distance, [&](Index j, double d2) {
      if (static_cast<std::size_t>(j) == i) return;
      const std::pair<double, Index> entry{d2, j};
      if (neighbours_.size() == max_neighbours && !(entry < neighbours_.back())) return;
      auto at = std::upper_bound(neighbours_.begin(), neighbours_.end(), entry);
      neighbours_.insert(at, entry);
      if (neighbours_.size() > max_neighbours) neighbours_.pop_back();
    });
    planes_.clear();
    for (const auto& [d2, j] : neighbours_) {
      const Agent& b = agents[static_cast<std::size_t>(j)];
      const double share = b.kind == AgentKind::kReactive ? 0.5
                           : b.kind == AgentKind::kRobot  ? settings_.robot_share
                                                          : 1.0;
      planes_.push_back(orca_halfplane(b.position - a.position, a.velocity - b.velocity, a.radius + b.radius,
                                       settings_.time_horizon, dt, a.velocity, share));
    }
    const Vector2& w = a.preferred_velocity;
    const Vector2 preferred(cos_ * w.x() + sin_ * w.y(), -sin_ * w.x() + cos_ * w.y());  // turned by −keep_right
    const OrcaSolution s = solve_orca_program(planes_, preferred, settings_.max_speed);
    if (!s.feasible) ++infeasible_;
    velocities[i] = s.velocity;
  }
}

}  // namespace crowdwalk::crowd
