#include "crowdwalk/walking/support_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/format.hpp"

namespace crowdwalk::walking {

double SupportPolygon::violation(const Vector2& p) const {
  double worst = 0.0;
  for (Index r = 0; r < num_strips; ++r) {
    const auto k = static_cast<std::size_t>(r);
    worst = std::max(worst, std::abs(normal[k].dot(p - centre)) - half_width[k]);
  }
  return worst;
}

Vector2 direction(double angle) {
  Vector2 u(std::cos(angle), std::sin(angle));
  for (Index a = 0; a < 2; ++a) {
    if (std::abs(u[a]) < 1e-15) u[a] = 0.0;
  }
  return u;
}

SupportPolygon foot_polygon(const Foot& foot, const Vector2& half_size) {
  SupportPolygon s;
  s.centre = foot.position;
  s.normal[0] = direction(foot.yaw);
  s.normal[1] = direction(foot.yaw + 0.5 * std::numbers::pi);
  if (foot.yaw == 0.0) {
    s.normal[0] = {1.0, 0.0};
    s.normal[1] = {0.0, 1.0};
  }
  s.half_width[0] = half_size.x();
  s.half_width[1] = half_size.y();
  s.num_strips = 2;
  return s;
}

SupportPolygon double_support_polygon(const Foot& a, const Foot& b, const Vector2& half_size) {
  if (!(a.yaw == b.yaw)) {
    throw InvalidInput("double_support_polygon: expected feet of equal yaw, got " + format_number(a.yaw) + " and " +
                       format_number(b.yaw));
  }
  SupportPolygon s = foot_polygon(a, half_size);
  s.centre = 0.5 * (a.position + b.position);
  const Vector2 d = b.position - a.position;
  const Vector2 d_foot(s.normal[0].dot(d), s.normal[1].dot(d));  // d in the feet's frame
  s.half_width[0] += 0.5 * std::abs(d_foot.x());
  s.half_width[1] += 0.5 * std::abs(d_foot.y());
  constexpr double kAligned = 1e-9;
  if (std::abs(d_foot.x()) > kAligned && std::abs(d_foot.y()) > kAligned) {
    const Vector2 n_foot = Vector2(-d_foot.y(), d_foot.x()) / d_foot.norm();
    s.normal[2] = n_foot.x() * s.normal[0] + n_foot.y() * s.normal[1];
    s.half_width[2] = half_size.x() * std::abs(n_foot.x()) + half_size.y() * std::abs(n_foot.y());
    s.num_strips = 3;
  }
  return s;
}

}  // namespace crowdwalk::walking
