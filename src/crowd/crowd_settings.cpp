#include "crowdwalk/crowd/crowd_settings.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/format.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

namespace {

constexpr LateralSpeedDistribution kDistributions[] = {LateralSpeedDistribution::kNormal,
                                                       LateralSpeedDistribution::kUniform};

constexpr CrowdArchetype kArchetypes[] = {CrowdArchetype::kCrossing,
                                          CrowdArchetype::kFrontalApproach,
                                          CrowdArchetype::kPerpendicularCrossing,
                                          CrowdArchetype::kOvertaking,
                                          CrowdArchetype::kBidirectionalCorridor,
                                          CrowdArchetype::kGroup};

std::string field(const char* name) { return std::string("CrowdSettings::") + name; }

void require_nonnegative(const char* name, double value) {
  require(std::isfinite(value) && value >= 0.0,
          field(name) + ": expected a finite number >= 0, got " + format_double(value));
}

void require_finite_named(const char* name, double value) {
  require(std::isfinite(value), field(name) + ": expected a finite number, got " + format_double(value));
}

}  // namespace

std::string_view to_string(LateralSpeedDistribution distribution) {
  switch (distribution) {
    case LateralSpeedDistribution::kNormal: return "normal";
    case LateralSpeedDistribution::kUniform: return "uniform";
  }
  return "unknown";
}

std::optional<LateralSpeedDistribution> lateral_speed_distribution_from_string(std::string_view text) {
  return named_value(text, kDistributions);
}

std::string_view lateral_speed_distribution_names() {
  static const std::string names = names_of(kDistributions);
  return names;
}

bool parse_setting(std::string_view text, LateralSpeedDistribution& out) {
  return parse_named(text, out, lateral_speed_distribution_from_string);
}

std::string expected_setting(const LateralSpeedDistribution&) {
  return "one of " + std::string(lateral_speed_distribution_names());
}

std::string_view to_string(CrowdArchetype archetype) {
  switch (archetype) {
    case CrowdArchetype::kCrossing: return "crossing";
    case CrowdArchetype::kFrontalApproach: return "frontal-approach";
    case CrowdArchetype::kPerpendicularCrossing: return "perpendicular-crossing";
    case CrowdArchetype::kOvertaking: return "overtaking";
    case CrowdArchetype::kBidirectionalCorridor: return "bidirectional-corridor";
    case CrowdArchetype::kGroup: return "group";
  }
  return "unknown";
}

std::optional<CrowdArchetype> crowd_archetype_from_string(std::string_view text) {
  return named_value(text, kArchetypes);
}

std::string_view crowd_archetype_names() {
  static const std::string names = names_of(kArchetypes);
  return names;
}

bool parse_setting(std::string_view text, CrowdArchetype& out) {
  return parse_named(text, out, crowd_archetype_from_string);
}

std::string expected_setting(const CrowdArchetype&) { return "one of " + std::string(crowd_archetype_names()); }

void CrowdSettings::validate() const {
  // kMaxPeople bounds the crowds a run takes (Scenario::validate, validate_crowd), not the generator.
  require(size >= 0, field("size") + ": expected an integer >= 0, got " + std::to_string(size));
  require_nonnegative("crowd_speed", crowd_speed);
  require(crowd_speed <= kMaxSpeed, field("crowd_speed") + ": expected a number <= " + format_double(kMaxSpeed) +
                                        " [m/s], got " + format_double(crowd_speed));
  require_nonnegative("lateral_speed_stddev", lateral_speed_stddev);
  require(lateral_speed_stddev <= kMaxSpeed, field("lateral_speed_stddev") + ": expected a number <= " +
                                                 format_double(kMaxSpeed) + " [m/s], got " +
                                                 format_double(lateral_speed_stddev));
  require(lateral_speed_distribution_from_string(to_string(lateral_speed_distribution)).has_value(),
          field("lateral_speed_distribution") + ": expected one of " + std::string(lateral_speed_distribution_names()) +
              ", got " + std::to_string(static_cast<int>(lateral_speed_distribution)));
  const bool uniform = lateral_speed_distribution == LateralSpeedDistribution::kUniform;
  if (clip_lateral_speed || uniform) {
    require(std::isfinite(lateral_speed_clip) && lateral_speed_clip > 0.0 && lateral_speed_clip <= kMaxSpeed,
            field("lateral_speed_clip") + ": expected a finite number in (0, " + format_double(kMaxSpeed) + "] (" +
                (uniform ? "lateral_speed_distribution is uniform" : "clip_lateral_speed is true") + "), got " +
                format_double(lateral_speed_clip));
  }
  require_finite_named("area_x_min", area_x_min);
  require_finite_named("area_x_max", area_x_max);
  require_finite_named("area_y_min", area_y_min);
  require_finite_named("area_y_max", area_y_max);
  for (const auto& [name, value] : {std::pair{"area_x_min", area_x_min}, std::pair{"area_x_max", area_x_max},
                                    std::pair{"area_y_min", area_y_min}, std::pair{"area_y_max", area_y_max}}) {
    require(std::abs(value) <= kMaxCoordinate, field(name) + ": expected a number within ±" +
                                                   format_double(kMaxCoordinate) + " [m], got " + format_double(value));
  }
  require(area_x_max > area_x_min, field("area_x_max") + ": expected a number > area_x_min = " +
                                       format_double(area_x_min) + ", got " + format_double(area_x_max));
  require(area_y_max > area_y_min, field("area_y_max") + ": expected a number > area_y_min = " +
                                       format_double(area_y_min) + ", got " + format_double(area_y_max));
  require_nonnegative("min_initial_distance", min_initial_distance);
  require(max_placement_attempts >= 1,
          field("max_placement_attempts") + ": expected an integer >= 1, got " + std::to_string(max_placement_attempts));
  require(crowd_archetype_from_string(to_string(archetype)).has_value(),
          field("archetype") + ": expected one of " + std::string(crowd_archetype_names()) + ", got " +
              std::to_string(static_cast<int>(archetype)));
  if (archetype == CrowdArchetype::kCrossing) return;
  // An archetype draws in its own region at its own speeds (doc/crowd.md §2.1): the crossing
  // crowd's fields are not read, so a value away from its default would be silently ignored.
  const CrowdSettings defaults;
  const std::string with = " with archetype " + std::string(to_string(archetype)) +
                           " (it draws in its own region, doc/crowd.md §2.1), got ";
  const auto same = [&](const char* name, double value, double expected) {
    require(value == expected, field(name) + ": expected the default " + format_number(expected) + with +
                                   format_number(value));
  };
  same("lateral_speed_stddev", lateral_speed_stddev, defaults.lateral_speed_stddev);
  same("lateral_speed_clip", lateral_speed_clip, defaults.lateral_speed_clip);
  same("area_x_min", area_x_min, defaults.area_x_min);
  same("area_x_max", area_x_max, defaults.area_x_max);
  same("area_y_min", area_y_min, defaults.area_y_min);
  same("area_y_max", area_y_max, defaults.area_y_max);
  require(clip_lateral_speed == defaults.clip_lateral_speed,
          field("clip_lateral_speed") + ": expected the default true" + with + "false");
  require(lateral_speed_distribution == defaults.lateral_speed_distribution,
          field("lateral_speed_distribution") + ": expected the default normal" + with +
              std::string(to_string(lateral_speed_distribution)));
  require(crowd_speed <= kMaxArchetypeSpeed, field("crowd_speed") + ": expected a number <= " +
                                                 format_number(kMaxArchetypeSpeed) + " [m/s]" + with +
                                                 format_number(crowd_speed));
}

}  // namespace crowdwalk::crowd
