// A crowd: its people (constant-velocity walkers) and, for generated crowds, the seed and
// settings they came from; generate_crowd draws one from a seed (paper §V, formulation §6).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/crowd_settings.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

/// Where a generated crowd came from: generate_crowd(settings, seed) gives it back exactly.
struct CrowdOrigin {
  std::uint64_t seed = 0;
  CrowdSettings settings;

  bool operator==(const CrowdOrigin&) const = default;
};

struct Crowd {
  /// The people, in file/generation order; ids are unique.
  std::vector<Person> people;
  /// Set by generate_crowd; absent for hand-made or recorded (UCY) crowds.
  std::optional<CrowdOrigin> origin;
  /// Free one-line text (no newline) saved in the crowd file, e.g. where a recorded crowd came from.
  std::string description;

  [[nodiscard]] Index size() const { return static_cast<Index>(people.size()); }

  /// Positions m_k(t) = m_k + t·ṁ_k [m] of every person at time t [s], into `out` (resized;
  /// no allocation once its capacity suffices).
  void positions_at(double t, std::vector<Vector2>& out) const;
  [[nodiscard]] std::vector<Vector2> positions_at(double t) const;
  /// Every person advanced to time t (position m_k(t), same id and velocity), into `out`.
  /// This is the "crowd state at t" that perceive() and the failure checks take.
  void state_at(double t, std::vector<Person>& out) const;
  [[nodiscard]] std::vector<Person> state_at(double t) const;

  bool operator==(const Crowd&) const = default;
};

/// Draws a crowd from `seed` with crowdwalk::Random (bit-identical on any IEEE-754 machine for
/// positions; lateral speeds go through Random::normal's log/cos, see doc/crowd.md).
/// For k = 0..M−1, in order: draw x ~ U[area_x_min, area_x_max), y ~ U[area_y_min, area_y_max)
/// until ‖(x, y)‖ ≥ min_initial_distance (rejection sampling), then ṁʸ ~ N(0, σ) (clipped when
/// settings.clip_lateral_speed); person k gets id k, position (x, y), velocity (−ṁˣ, ṁʸ).
/// Throws crowdwalk::InvalidInput if the settings are invalid, or when a person cannot be placed
/// in settings.max_placement_attempts tries (area (nearly) inside the disc of radius d0).
/// Another settings.archetype than crossing draws its people by generate_archetype_people
/// (archetypes.hpp, doc/crowd.md §2.1) instead.
[[nodiscard]] Crowd generate_crowd(const CrowdSettings& settings, std::uint64_t seed);

/// Throws crowdwalk::InvalidInput (prefixed by `what`) if a person has a negative or repeated id
/// or a non-finite entry, or the description holds a newline, or the origin's settings are
/// invalid, or the origin's settings.size differs from the number of people.
void validate_crowd(const Crowd& crowd, const std::string& what);

}  // namespace crowdwalk::crowd
