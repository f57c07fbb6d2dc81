#include "crowdwalk/crowd/archetypes.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/format.hpp"
#include "crowdwalk/core/random.hpp"

namespace crowdwalk::crowd {

namespace {

// A stream: its people start uniformly in the box x ∈ [x0, x1), y ∈ [y0, y1) and walk along
// `direction` at factor · u · crowd_speed, u ~ U[0.75, 1.25) per person (doc/crowd.md §2.1).
struct Stream {
  double x0, x1, y0, y1;
  Vector2 direction;
  double factor;
};

constexpr double kSpeedLow = 0.75;
constexpr double kSpeedHigh = 1.25;
// Groups: their size g ~ U{2, 3, 4} (the last group takes what is left), their centre in this
// box, their members abreast (along y) at a spacing a ~ U[0.6, 0.9) m.
constexpr Index kGroupMin = 2;
constexpr Index kGroupMax = 4;
constexpr double kGroupSpacingLow = kArchetypeMinSpacing;
constexpr double kGroupSpacingHigh = 0.9;
const Stream kGroupCentres{4.0, 12.0, -2.0, 2.0, Vector2(-1.0, 0.0), 1.0};

Stream stream_of(CrowdArchetype archetype, bool second_half) {
  switch (archetype) {
    case CrowdArchetype::kFrontalApproach: return {3.0, 11.0, -1.0, 1.0, Vector2(-1.0, 0.0), 1.0};
    case CrowdArchetype::kPerpendicularCrossing: return {2.0, 9.0, -9.0, -2.0, Vector2(0.0, 1.0), 1.0};
    case CrowdArchetype::kOvertaking: return {-8.0, -1.0, -1.0, 1.0, Vector2(1.0, 0.0), 2.0};
    case CrowdArchetype::kBidirectionalCorridor:
      return second_half ? Stream{1.0, 14.0, -1.8, -0.3, Vector2(1.0, 0.0), 0.5}
                         : Stream{1.0, 14.0, 0.3, 1.8, Vector2(-1.0, 0.0), 1.0};
    case CrowdArchetype::kCrossing:
    case CrowdArchetype::kGroup: break;
  }
  throw std::logic_error("generate_archetype_people: no stream for this archetype");
}

bool clear_of(const std::vector<Person>& people, const Vector2& p, double d0) {
  if (p.norm() < d0) return false;
  return std::all_of(people.begin(), people.end(),
                     [&](const Person& q) { return (q.position - p).norm() >= kArchetypeMinSpacing; });
}

[[noreturn]] void unplaced(const CrowdSettings& s, Index k, const char* what, const Stream& box) {
  throw InvalidInput("generate_crowd: archetype " + std::string(to_string(s.archetype)) + ", " + what + " " +
                     std::to_string(k) + ": expected a place at >= " + format_number(kArchetypeMinSpacing) +
                     " m from everyone placed and >= min_initial_distance = " + format_number(s.min_initial_distance) +
                     " m from the robot, got none in " + std::to_string(s.max_placement_attempts) + " tries over x in [" +
                     format_number(box.x0) + ", " + format_number(box.x1) + "), y in [" + format_number(box.y0) + ", " +
                     format_number(box.y1) + ") (reduce size)");
}

void streams(const CrowdSettings& s, Random& random, std::vector<Person>& people) {
  const Index first_half = (s.size + 1) / 2;
  for (Index k = 0; k < s.size; ++k) {
    const Stream stream = stream_of(s.archetype, k >= first_half);
    Vector2 p;
    bool placed = false;
    for (Index attempt = 0; attempt < s.max_placement_attempts && !placed; ++attempt) {
      const double x = random.uniform(stream.x0, stream.x1);  // x, then y: the order of the draws
      const double y = random.uniform(stream.y0, stream.y1);
      p = Vector2(x, y);
      placed = clear_of(people, p, s.min_initial_distance);
    }
    if (!placed) unplaced(s, k, "person", stream);
    const double u = random.uniform(kSpeedLow, kSpeedHigh);
    people.push_back(Person{k, p, stream.direction * (stream.factor * u * s.crowd_speed)});
  }
}

void groups(const CrowdSettings& s, Random& random, std::vector<Person>& people) {
  std::vector<Vector2> members;
  for (Index group = 0; static_cast<Index>(people.size()) < s.size; ++group) {
    const Index left = s.size - static_cast<Index>(people.size());
    const Index drawn = kGroupMin + std::min<Index>(kGroupMax - kGroupMin,
                                                    static_cast<Index>(random.uniform() * (kGroupMax - kGroupMin + 1)));
    const Index g = std::min(left, drawn);
    bool placed = false;
    for (Index attempt = 0; attempt < s.max_placement_attempts && !placed; ++attempt) {
      const double cx = random.uniform(kGroupCentres.x0, kGroupCentres.x1);
      const double cy = random.uniform(kGroupCentres.y0, kGroupCentres.y1);
      const double a = random.uniform(kGroupSpacingLow, kGroupSpacingHigh);
      members.clear();
      placed = true;
      for (Index j = 0; j < g && placed; ++j) {
        members.emplace_back(cx, cy + (static_cast<double>(j) - 0.5 * static_cast<double>(g - 1)) * a);
        placed = clear_of(people, members.back(), s.min_initial_distance);
      }
    }
    if (!placed) unplaced(s, group, "group", kGroupCentres);
    const double u = random.uniform(kSpeedLow, kSpeedHigh);
    for (const Vector2& m : members) {
      const auto id = static_cast<Index>(people.size());
      people.push_back(Person{id, m, kGroupCentres.direction * (u * s.crowd_speed)});
    }
  }
}

}  // namespace

std::vector<Person> generate_archetype_people(const CrowdSettings& settings, std::uint64_t seed) {
  require(settings.archetype != CrowdArchetype::kCrossing,
          "generate_archetype_people: expected an archetype other than crossing (generate_crowd draws it)");
  Random random(seed);
  std::vector<Person> people;
  people.reserve(static_cast<std::size_t>(settings.size));
  if (settings.archetype == CrowdArchetype::kGroup) {
    groups(settings, random, people);
  } else {
    streams(settings, random, people);
  }
  return people;
}

}  // namespace crowdwalk::crowd
