#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/foot_orientation.hpp"
#include "crowdwalk/walking/format.hpp"
#include "crowdwalk/walking/turning_settings.hpp"

namespace crowdwalk::walking {

std::string_view to_string(YawReference reference) {
  switch (reference) {
    case YawReference::kNone: return "none";
    case YawReference::kReferenceVelocity: return "reference_velocity";
    case YawReference::kPlannedVelocity: return "planned_velocity";
    case YawReference::kFixed: return "fixed";
    case YawReference::kAwayFromCollision: return "away_from_collision";
  }
  return "unknown";
}

namespace {
constexpr YawReference kYawReferences[] = {YawReference::kNone, YawReference::kReferenceVelocity,
                                           YawReference::kPlannedVelocity, YawReference::kFixed,
                                           YawReference::kAwayFromCollision};
}  // namespace

std::optional<YawReference> yaw_reference_from_string(std::string_view text) {
  return named_value(text, kYawReferences);
}

std::string_view yaw_reference_names() {
  static const std::string names = names_of(kYawReferences);
  return names;
}

bool parse_setting(std::string_view text, YawReference& out) { return parse_named(text, out, yaw_reference_from_string); }

std::string expected_setting(const YawReference&) { return "one of " + std::string(yaw_reference_names()); }

void TurningSettings::validate(std::string_view context) const {
  const auto key = [&](std::string_view field) { return std::string(context) + "." + std::string(field); };
  require(to_string(yaw_reference) != "unknown",
          key("yaw_reference") + ": expected one of " + std::string(yaw_reference_names()));
  for (const auto& [field, value] : {std::pair<const char*, double>{"max_relative_yaw", max_relative_yaw},
                                     std::pair<const char*, double>{"max_yaw_change", max_yaw_change}}) {
    require(std::isfinite(value) && value > 0.0 && value <= 0.5 * std::numbers::pi,
            key(field) + ": expected an angle in (0, pi/2] [rad], got " + format_number(value));
  }
  require(std::isfinite(min_speed) && min_speed >= 0.0,
          key("min_speed") + ": expected a finite number >= 0 [m/s], got " + format_number(min_speed));
  require(std::isfinite(heading), key("heading") + ": expected a finite angle [rad], got " + format_number(heading));
}

double angle_difference(double a, double b) { return std::remainder(a - b, 2.0 * std::numbers::pi); }

double yaw_target(const TurningSettings& settings, const Vector2& reference_velocity, const Vector2* planned) {
  constexpr double kHold = std::numeric_limits<double>::quiet_NaN();
  Vector2 v = reference_velocity;
  switch (settings.yaw_reference) {
    case YawReference::kNone: return kHold;
    case YawReference::kFixed: return settings.heading;
    case YawReference::kReferenceVelocity:
    case YawReference::kAwayFromCollision:  // the caller's target, when it gives one, is used before
      break;
    case YawReference::kPlannedVelocity:
      if (planned != nullptr) v = *planned;
      break;
  }
  if (!(v.norm() >= settings.min_speed) || v.squaredNorm() == 0.0) return kHold;
  return std::atan2(v.y(), v.x());
}

void orient_footsteps(SupportSchedule& schedule, const GaitState& gait, double target, const TurningSettings& settings) {
  const double r = settings.max_relative_yaw;
  const double delta = settings.max_yaw_change;
  const bool axis = settings.yaw_reference == YawReference::kPlannedVelocity ||
                    settings.yaw_reference == YawReference::kAwayFromCollision;
  // The yaw of each side's last foot on the ground as the horizon unfolds, and of the support
  // the next footstep steps from.
  std::array<double, 2> last{gait.feet[0].yaw, gait.feet[1].yaw};
  double previous = 0.0;
  const auto& intervals = schedule.intervals();
  for (std::size_t j = 0; j < intervals.size(); ++j) {
    const SupportInterval& s = intervals[j];
    if (s.is_double()) continue;  // only at j = 0; the first single support after it is fixed
    const Side side = s.kind == Support::kLeft ? Side::kLeft : Side::kRight;
    if (!s.is_variable()) {
      previous = s.foot.yaw;
      last[index_of(side)] = previous;
      continue;
    }
    const double same = last[index_of(side)];
    double turn = std::isnan(target) ? 0.0 : angle_difference(target, previous);
    // planned_velocity, away_from_collision: the heading is an axis. A foot walks backward as well as
    // forward (the region (7) is symmetric along the foot, ±ℓ), so the feet turn to the nearer of
    // ψ and ψ + π: a retreat is walked backward instead of turning around, 0.4 rad per step.
    if (axis && std::abs(turn) > 0.5 * std::numbers::pi) turn = angle_difference(target + std::numbers::pi, previous);
    const double wanted = previous + turn;
    double yaw = std::clamp(wanted, same - delta, same + delta);
    yaw = std::clamp(yaw, previous - r, previous + r);
    schedule.set_variable_yaw(s.variable, yaw);
    previous = yaw;
    last[index_of(side)] = yaw;
  }
}

}  // namespace crowdwalk::walking
