// The scenario library's archetypes as seeded generators (doc/crowd.md §2.1): a stream of people
// whose positions, speeds and lateral offsets (and, for groups, sizes) a seed draws.
#pragma once

#include <cstdint>
#include <vector>

#include "crowdwalk/crowd/crowd_settings.hpp"
#include "crowdwalk/crowd/person.hpp"

namespace crowdwalk::crowd {

/// The smallest distance between two people of an archetype at t = 0 [m] [default]: a 0.25 m
/// radius each (the reactive models' body, §9) plus 0.1 m.
inline constexpr double kArchetypeMinSpacing = 0.6;

/// The people of settings.archetype (not kCrossing) drawn with `random` (doc/crowd.md §2.1 gives
/// every range and the order of the draws). Throws crowdwalk::InvalidInput naming the person and
/// the region when a person (or a group) cannot be placed in settings.max_placement_attempts
/// tries at kArchetypeMinSpacing from everyone and settings.min_initial_distance from the robot.
[[nodiscard]] std::vector<Person> generate_archetype_people(const CrowdSettings& settings, std::uint64_t seed);

}  // namespace crowdwalk::crowd
