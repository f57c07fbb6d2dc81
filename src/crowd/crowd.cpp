#include "crowdwalk/crowd/crowd.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/archetypes.hpp"

namespace crowdwalk::crowd {

void Crowd::positions_at(double t, std::vector<Vector2>& out) const {
  out.resize(people.size());
  for (std::size_t k = 0; k < people.size(); ++k) out[k] = people[k].position_at(t);
}

std::vector<Vector2> Crowd::positions_at(double t) const {
  std::vector<Vector2> out;
  positions_at(t, out);
  return out;
}

void Crowd::state_at(double t, std::vector<Person>& out) const {
  out.resize(people.size());
  for (std::size_t k = 0; k < people.size(); ++k) out[k] = people[k].at(t);
}

std::vector<Person> Crowd::state_at(double t) const {
  std::vector<Person> out;
  state_at(t, out);
  return out;
}

Crowd generate_crowd(const CrowdSettings& settings, std::uint64_t seed) {
  settings.validate();
  Random random(seed);
  Crowd crowd;
  crowd.origin = CrowdOrigin{seed, settings};
  if (settings.archetype != CrowdArchetype::kCrossing) {
    crowd.people = generate_archetype_people(settings, seed);
    return crowd;
  }
  crowd.people.reserve(static_cast<std::size_t>(settings.size));
  const double d0 = settings.min_initial_distance;
  for (Index k = 0; k < settings.size; ++k) {
    Vector2 position;
    bool placed = false;
    for (Index attempt = 0; attempt < settings.max_placement_attempts && !placed; ++attempt) {
      // Two separate statements: the draw order (x, then y) is part of the format's contract.
      const double x = random.uniform(settings.area_x_min, settings.area_x_max);
      const double y = random.uniform(settings.area_y_min, settings.area_y_max);
      position = Vector2(x, y);
      placed = position.norm() >= d0;
    }
    if (!placed) {
      throw InvalidInput("generate_crowd: person " + std::to_string(k) + ": expected a position at distance >= " +
                         "min_initial_distance = " + format_double(d0) + " m from the robot at the origin, got none in " +
                         std::to_string(settings.max_placement_attempts) + " tries over x in [" +
                         format_double(settings.area_x_min) + ", " + format_double(settings.area_x_max) +
                         "), y in [" + format_double(settings.area_y_min) + ", " +
                         format_double(settings.area_y_max) + ") (enlarge the area or reduce min_initial_distance)");
    }
    double lateral = 0.0;
    if (settings.lateral_speed_distribution == LateralSpeedDistribution::kUniform) {
      lateral = random.uniform(-settings.lateral_speed_clip, settings.lateral_speed_clip);
    } else {
      lateral = random.normal(0.0, settings.lateral_speed_stddev);
      if (settings.clip_lateral_speed) {
        lateral = std::clamp(lateral, -settings.lateral_speed_clip, settings.lateral_speed_clip);
      }
    }
    crowd.people.push_back(Person{k, position, Vector2(-settings.crowd_speed, lateral)});
  }
  return crowd;
}

void validate_crowd(const Crowd& crowd, const std::string& what) {
  require(crowd.size() <= kMaxPeople, what + ": expected at most " + std::to_string(kMaxPeople) + " people, got " +
                                         std::to_string(crowd.size()));
  std::unordered_map<Index, std::size_t> seen;
  seen.reserve(crowd.people.size());
  for (std::size_t k = 0; k < crowd.people.size(); ++k) {
    const Person& p = crowd.people[k];
    const std::string item = what + ": people[" + std::to_string(k) + "]";
    require(p.id >= 0 && p.id <= kMaxPersonId, item + ".id: expected an integer in [0, " +
                                                   std::to_string(kMaxPersonId) + "], got " + std::to_string(p.id));
    const auto [it, inserted] = seen.emplace(p.id, k);
    require(inserted, item + ".id: expected a unique id, got " + std::to_string(p.id) + " (also people[" +
                          std::to_string(it->second) + "])");
    require_finite(item + ".position.x", p.position.x());
    require_finite(item + ".position.y", p.position.y());
    require_finite(item + ".velocity.x", p.velocity.x());
    require_finite(item + ".velocity.y", p.velocity.y());
    require(p.position.cwiseAbs().maxCoeff() <= kMaxCoordinate,
            item + ".position: expected coordinates within ±" + format_double(kMaxCoordinate) + " m, got (" +
                format_double(p.position.x()) + ", " + format_double(p.position.y()) + ")");
    require(p.velocity.cwiseAbs().maxCoeff() <= kMaxSpeed,
            item + ".velocity: expected components within ±" + format_double(kMaxSpeed) + " m/s, got (" +
                format_double(p.velocity.x()) + ", " + format_double(p.velocity.y()) + ")");
  }
  require(crowd.description.find_first_of("\r\n") == std::string::npos,
          what + ": description: expected a single line, got a line break");
  if (crowd.origin) {
    try {
      crowd.origin->settings.validate();
    } catch (const InvalidInput& e) {
      throw InvalidInput(what + ": origin.settings: " + e.what());
    }
    require(crowd.origin->settings.size == crowd.size(),
            what + ": expected " + std::to_string(crowd.origin->settings.size) + " people (origin.settings.size), got " +
                std::to_string(crowd.size()));
  }
}

}  // namespace crowdwalk::crowd
