// Settings of the random crowd generator (paper §V, formulation §6): an aggregate with in-class
// defaults, its fields listed once in visit().
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "crowdwalk/core/setting_text.hpp"
#include "crowdwalk/core/types.hpp"

namespace crowdwalk::crowd {

/// How the lateral speeds ṁʸ are drawn. The paper says both "speeds along y follow a normal
/// distribution N(0, 0.2)" (§V) and "[−0.2, 0.2] m/s" (Table III); doc/results.md compares them.
enum class LateralSpeedDistribution : std::uint8_t {
  /// ṁʸ ~ N(0, lateral_speed_stddev), clipped to ±lateral_speed_clip when clip_lateral_speed.
  kNormal,
  /// ṁʸ ~ U[−lateral_speed_clip, lateral_speed_clip] (lateral_speed_stddev and
  /// clip_lateral_speed are not read).
  kUniform,
};

[[nodiscard]] std::string_view to_string(LateralSpeedDistribution distribution);
/// "normal", "uniform"; nullopt for anything else.
[[nodiscard]] std::optional<LateralSpeedDistribution> lateral_speed_distribution_from_string(std::string_view text);
/// "normal, uniform" (messages).
[[nodiscard]] std::string_view lateral_speed_distribution_names();
/// The setting read by name (core/setting_text.hpp), and "one of normal, uniform". (The using
/// declarations keep core's overloads visible beside these inside this namespace.)
using crowdwalk::expected_setting;
using crowdwalk::parse_setting;
bool parse_setting(std::string_view text, LateralSpeedDistribution& out);
[[nodiscard]] std::string expected_setting(const LateralSpeedDistribution&);

/// What the generator draws (doc/crowd.md §2, §2.1): the paper's crossing crowd, or one of the
/// scenario library's archetypes as a seeded stream. Added after crowd file version 1 (written
/// only away from its default, as lateral_speed_distribution).
enum class CrowdArchetype : std::uint8_t {
  kCrossing,               ///< the paper's: M people over the area, toward −x (the fields below)
  kFrontalApproach,        ///< a stream walking at the robot in its lane
  kPerpendicularCrossing,  ///< a stream crossing the robot's path from its right, toward +y
  kOvertaking,             ///< a stream from behind, faster than the robot, toward +x
  kBidirectionalCorridor,  ///< two opposite streams side by side
  kGroup,                  ///< groups of 2–4 walking abreast at the robot
};

[[nodiscard]] std::string_view to_string(CrowdArchetype archetype);
/// The largest crowd_speed an archetype takes [m/s] (its fastest person walks at 2.5 × it).
inline constexpr double kMaxArchetypeSpeed = 10.0;
/// "crossing", "frontal-approach", …; nullopt for anything else.
[[nodiscard]] std::optional<CrowdArchetype> crowd_archetype_from_string(std::string_view text);
/// "crossing, frontal-approach, …" (messages).
[[nodiscard]] std::string_view crowd_archetype_names();
bool parse_setting(std::string_view text, CrowdArchetype& out);
[[nodiscard]] std::string expected_setting(const CrowdArchetype&);

/// M people placed uniformly over an axis-aligned area ahead of the robot, walking toward −x at
/// velocity (−crowd_speed, ṁʸ), ṁʸ ~ N(0, lateral_speed_stddev) (clipped to ±lateral_speed_clip
/// when clip_lateral_speed) or ṁʸ ~ U[−lateral_speed_clip, lateral_speed_clip]
/// (lateral_speed_distribution). Nobody starts within min_initial_distance of the robot at the
/// origin.
struct CrowdSettings {
  /// M, number of people.
  Index size = 16;
  /// ṁˣ ≥ 0 [m/s]: every person's speed toward −x (velocity x-component is −crowd_speed).
  double crowd_speed = 0.5;
  /// Standard deviation of the lateral speed ṁʸ [m/s] before clipping (paper: N(0, 0.2)).
  double lateral_speed_stddev = 0.2;
  /// Clip ṁʸ to [−lateral_speed_clip, lateral_speed_clip] [default: on; Table III gives
  /// [−0.2, 0.2]]. Clipping maps a draw beyond the bound to the bound (no redraw).
  bool clip_lateral_speed = true;
  /// The bound > 0 [m/s]: the clip of the normal draw (read only when clip_lateral_speed) or the
  /// half-width of the uniform draw.
  double lateral_speed_clip = 0.2;
  /// The law of ṁʸ [default: normal, the text of §V]. Added after crowd file version 1: a crowd
  /// file without the line has the default, and the default is not written (crowd_io.hpp).
  LateralSpeedDistribution lateral_speed_distribution = LateralSpeedDistribution::kNormal;
  /// Area of the initial positions [m], x ∈ [area_x_min, area_x_max), y ∈ [area_y_min, area_y_max)
  /// [default: the 10 m × 8 m area x ∈ [1, 11], y ∈ [−4, 4]].
  double area_x_min = 1.0;
  double area_x_max = 11.0;
  double area_y_min = -4.0;
  double area_y_max = 4.0;
  /// d0 ≥ 0 [m]: nobody starts at a distance < d0 from the robot's CoM at the origin
  /// [default 0.5 m, the minimal separation distance of formulation §3 C].
  double min_initial_distance = 0.5;
  /// Rejection sampling gives up on a person after this many rejected positions (≥ 1) and
  /// generate_crowd throws.
  Index max_placement_attempts = 10000;
  /// What is generated [default: crossing, the paper's]. Another archetype draws its people in
  /// its own region at speeds around crowd_speed (doc/crowd.md §2.1) and reads size, crowd_speed,
  /// min_initial_distance and max_placement_attempts only: the crossing crowd's other fields
  /// must keep their defaults (validate()).
  CrowdArchetype archetype = CrowdArchetype::kCrossing;

  /// Calls f(name, field) for every field, in declaration order (drives files, CLI, printing).
  /// Every reader of these settings (scenario files, a sweep's crowd section, a crowd file's
  /// header) visits them and reads each field with parse_setting (core/setting_text.hpp): a field
  /// of a new type needs its parse_setting and expected_setting, nothing in the readers.
  template <class F>
  void visit(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void visit(F&& f) const {
    visit_fields(*this, f);
  }

  /// Throws crowdwalk::InvalidInput "CrowdSettings::<field>: expected …, got …" for a value
  /// out of its range.
  void validate() const;

  bool operator==(const CrowdSettings&) const = default;

 private:
  template <class Self, class F>
  static void visit_fields(Self& self, F& f) {
    f("size", self.size);
    f("crowd_speed", self.crowd_speed);
    f("lateral_speed_stddev", self.lateral_speed_stddev);
    f("clip_lateral_speed", self.clip_lateral_speed);
    f("lateral_speed_clip", self.lateral_speed_clip);
    f("lateral_speed_distribution", self.lateral_speed_distribution);
    f("area_x_min", self.area_x_min);
    f("area_x_max", self.area_x_max);
    f("area_y_min", self.area_y_min);
    f("area_y_max", self.area_y_max);
    f("min_initial_distance", self.min_initial_distance);
    f("max_placement_attempts", self.max_placement_attempts);
    f("archetype", self.archetype);
  }
};

}  // namespace crowdwalk::crowd
