// The scenario library's archetypes as seeded generators (doc/crowd.md §2.1): over many seeds and
// sizes every person is where and as fast as the documented ranges say (the ranges are written
// here again from the page, not taken from the code), everybody keeps the minimal distances, the
// draws fill their ranges, and a seed gives its crowd back exactly, also through a crowd file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_io.hpp"
#include "crowdwalk/crowd/crowd_set.hpp"

namespace crowdwalk::crowd {
namespace {

// doc/crowd.md §2.1, the table: the box of the start positions, the walking direction and the
// factor of the speed (speed = factor · u · crowd_speed, u ~ U[0.75, 1.25)).
struct Law {
  double x0, x1, y0, y1;
  double dx, dy;
  double factor;
};
constexpr Law kFrontal{3, 11, -1, 1, -1, 0, 1};
constexpr Law kPerpendicular{2, 9, -9, -2, 0, 1, 1};
constexpr Law kOvertaking{-8, -1, -1, 1, 1, 0, 2};
constexpr Law kCorridorLeft{1, 14, 0.3, 1.8, -1, 0, 1};
constexpr Law kCorridorRight{1, 14, -1.8, -0.3, 1, 0, 0.5};
constexpr Law kGroupCentre{4, 12, -2, 2, -1, 0, 1};
constexpr double kSpacing = 0.6;

CrowdSettings settings(CrowdArchetype a, Index size, double speed = 0.5) {
  CrowdSettings s;
  s.archetype = a;
  s.size = size;
  s.crowd_speed = speed;
  return s;
}

// Running extremes of one drawn quantity, to check that the draws fill their range.
struct Range {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
};

void expect_minimal_distances(const Crowd& crowd, double d0) {
  for (std::size_t i = 0; i < crowd.people.size(); ++i) {
    EXPECT_GE(crowd.people[i].position.norm(), d0) << "person " << i;
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((crowd.people[i].position - crowd.people[j].position).norm(), kSpacing) << i << ", " << j;
    }
  }
}

// Every person of `crowd` (the people [from, to)) obeys `law`: position in the box, velocity
// along the direction at a speed in [0.75, 1.25) · factor · v. Collects the draws' extremes.
void expect_law(const Crowd& crowd, std::size_t from, std::size_t to, const Law& law, double v, Range& x, Range& y,
                Range& u) {
  for (std::size_t k = from; k < to; ++k) {
    const Person& p = crowd.people[k];
    EXPECT_EQ(p.id, static_cast<Index>(k));
    EXPECT_GE(p.position.x(), law.x0);
    EXPECT_LT(p.position.x(), law.x1);
    EXPECT_GE(p.position.y(), law.y0);
    EXPECT_LT(p.position.y(), law.y1);
    const double speed = p.velocity.norm();
    // Along the direction: the velocity is speed · (dx, dy) exactly, one component 0.
    EXPECT_EQ(p.velocity.x(), law.dx * speed);
    EXPECT_EQ(p.velocity.y(), law.dy * speed);
    const double ratio = speed / (law.factor * v);
    EXPECT_GE(ratio, 0.75 - 1e-12);
    EXPECT_LT(ratio, 1.25 + 1e-12);
    x.add(p.position.x());
    y.add(p.position.y());
    u.add(ratio);
  }
}

void expect_filled(const Range& r, double low, double high, double slack, const char* what) {
  EXPECT_LT(r.low, low + slack) << what;
  EXPECT_GT(r.high, high - slack) << what;
}

TEST(Archetypes, StreamsHonourTheirRangesAndDistancesOverManySeeds) {
  const struct {
    CrowdArchetype archetype;
    Law law;
  } cases[] = {{CrowdArchetype::kFrontalApproach, kFrontal},
               {CrowdArchetype::kPerpendicularCrossing, kPerpendicular},
               {CrowdArchetype::kOvertaking, kOvertaking}};
  for (const auto& c : cases) {
    SCOPED_TRACE(std::string(to_string(c.archetype)));
    Range x, y, u;
    for (const Index size : {1, 4, 8, 16}) {
      for (Index k = 0; k < 150; ++k) {
        const double v = k % 3 == 0 ? 0.8 : 0.5;
        const Crowd crowd = generate_crowd(settings(c.archetype, size, v), crowd_set_seed(2016, k));
        ASSERT_EQ(crowd.size(), size);
        expect_law(crowd, 0, crowd.people.size(), c.law, v, x, y, u);
        expect_minimal_distances(crowd, 0.5);
      }
    }
    // 4350 people: the draws reach within 5 % of every end of their ranges.
    expect_filled(x, c.law.x0, c.law.x1, 0.05 * (c.law.x1 - c.law.x0), "x");
    expect_filled(y, c.law.y0, c.law.y1, 0.05 * (c.law.y1 - c.law.y0), "y");
    expect_filled(u, 0.75, 1.25, 0.025, "speed factor");
  }
}

TEST(Archetypes, TheCorridorSplitsItsPeopleIntoTwoOppositeStreams) {
  Range lx, ly, lu, rx, ry, ru;
  for (const Index size : {1, 2, 7, 20}) {
    for (Index k = 0; k < 150; ++k) {
      const Crowd crowd = generate_crowd(settings(CrowdArchetype::kBidirectionalCorridor, size), crowd_set_seed(7, k));
      ASSERT_EQ(crowd.size(), size);
      const auto left = static_cast<std::size_t>((size + 1) / 2);  // the first ⌈M/2⌉ walk toward −x on the left
      expect_law(crowd, 0, left, kCorridorLeft, 0.5, lx, ly, lu);
      expect_law(crowd, left, crowd.people.size(), kCorridorRight, 0.5, rx, ry, ru);
      expect_minimal_distances(crowd, 0.5);
    }
  }
  expect_filled(ly, 0.3, 1.8, 0.05, "left y");
  expect_filled(ry, -1.8, -0.3, 0.05, "right y");
  expect_filled(ru, 0.75, 1.25, 0.025, "right speed factor");
}

TEST(Archetypes, GroupsWalkAbreastWithTheirDocumentedSizesAndSpacings) {
  std::map<Index, Index> sizes;  // group size → count, over the first groups of crowds of ≥ 5 people
  Range cx, cy, spacing, u;
  for (const Index size : {1, 5, 8, 16}) {
    for (Index k = 0; k < 150; ++k) {
      const double v = 0.5;
      const Crowd crowd = generate_crowd(settings(CrowdArchetype::kGroup, size, v), crowd_set_seed(3, k));
      ASSERT_EQ(crowd.size(), size);
      expect_minimal_distances(crowd, 0.5);
      // A group: consecutive ids with one velocity and one x, abreast at one spacing.
      std::size_t begin = 0;
      while (begin < crowd.people.size()) {
        std::size_t end = begin + 1;
        while (end < crowd.people.size() && crowd.people[end].velocity == crowd.people[begin].velocity &&
               crowd.people[end].position.x() == crowd.people[begin].position.x()) {
          ++end;
        }
        const auto g = static_cast<Index>(end - begin);
        EXPECT_LE(g, 4);
        if (end < crowd.people.size()) {
          EXPECT_GE(g, 2);  // only a crowd's last group takes what is left
        }
        if (begin == 0 && size >= 5) ++sizes[g];          // never truncated: its size is the draw
        const Person& first = crowd.people[begin];
        const double ratio = -first.velocity.x() / v;
        EXPECT_EQ(first.velocity.y(), 0.0);
        EXPECT_GE(ratio, 0.75 - 1e-12);
        EXPECT_LT(ratio, 1.25 + 1e-12);
        u.add(ratio);
        const double centre_y = 0.5 * (first.position.y() + crowd.people[end - 1].position.y());
        EXPECT_GE(first.position.x(), kGroupCentre.x0);
        EXPECT_LT(first.position.x(), kGroupCentre.x1);
        EXPECT_GE(centre_y, kGroupCentre.y0 - 1e-12);
        EXPECT_LT(centre_y, kGroupCentre.y1 + 1e-12);
        cx.add(first.position.x());
        cy.add(centre_y);
        for (std::size_t j = begin + 1; j < end; ++j) {
          const double a = crowd.people[j].position.y() - crowd.people[j - 1].position.y();
          const double a0 = crowd.people[begin + 1].position.y() - first.position.y();
          EXPECT_NEAR(a, a0, 1e-12);
          EXPECT_GE(a, 0.6 - 1e-12);
          EXPECT_LT(a, 0.9 + 1e-12);
          spacing.add(a);
        }
        begin = end;
      }
    }
  }
  // Sizes 2, 3, 4 equally likely: each a third of the 450 first groups (σ of a share 0.022).
  Index total = 0;
  for (const auto& [g, n] : sizes) total += n;
  ASSERT_EQ(total, 450);
  ASSERT_EQ(sizes.size(), 3u);
  for (const Index g : {2, 3, 4}) {
    const double share = static_cast<double>(sizes[g]) / static_cast<double>(total);
    EXPECT_NEAR(share, 1.0 / 3.0, 0.07) << "size " << g;
  }
  expect_filled(cx, 4, 12, 0.4, "centre x");
  expect_filled(cy, -2, 2, 0.2, "centre y");
  expect_filled(spacing, 0.6, 0.9, 0.03, "spacing");
  expect_filled(u, 0.75, 1.25, 0.03, "speed factor");
}

TEST(Archetypes, ASeedGivesItsCrowdBackAndSeedsDiffer) {
  for (const CrowdArchetype a : {CrowdArchetype::kFrontalApproach, CrowdArchetype::kPerpendicularCrossing,
                                 CrowdArchetype::kOvertaking, CrowdArchetype::kBidirectionalCorridor,
                                 CrowdArchetype::kGroup}) {
    SCOPED_TRACE(std::string(to_string(a)));
    const CrowdSettings s = settings(a, 8);
    const std::vector<Crowd> set = generate_crowd_set(s, 2016, 20);
    for (Index k = 0; k < 20; ++k) {
      const Crowd again = generate_crowd(s, crowd_set_seed(2016, k));
      EXPECT_EQ(again.people, set[static_cast<std::size_t>(k)].people);
      ASSERT_TRUE(again.origin.has_value());
      EXPECT_EQ(again.origin->settings.archetype, a);
      if (k > 0) {
        EXPECT_NE(set[static_cast<std::size_t>(k)].people, set[0].people);
      }
    }
    // Through a crowd file: the archetype is written (a later setting) and read back, so the
    // seed and settings in the file give the crowd again.
    std::ostringstream out;
    write_crowd(out, set[3]);
    EXPECT_NE(out.str().find("# settings.archetype: " + std::string(to_string(a)) + "\n"), std::string::npos);
    std::istringstream in(out.str());
    const Crowd back = parse_crowd(in, "a.csv");
    EXPECT_EQ(back, set[3]);
    const Crowd regenerated = generate_crowd(back.origin->settings, back.origin->seed);
    EXPECT_EQ(regenerated.people, back.people);
    EXPECT_EQ(regenerated.origin, back.origin);
  }
  // The crossing crowd's file has no archetype line (version-1 files stay byte for byte).
  std::ostringstream out;
  write_crowd(out, generate_crowd(CrowdSettings{.size = 2}, 1));
  EXPECT_EQ(out.str().find("archetype"), std::string::npos);
}

std::string error_of(const CrowdSettings& s) {
  try {
    (void)generate_crowd(s, 1);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(Archetypes, RefusalsNameWhatWasExpected) {
  // Too many people for the box at 0.6 m from each other: a clear error, not a clamp.
  CrowdSettings crowded = settings(CrowdArchetype::kFrontalApproach, 200);
  crowded.max_placement_attempts = 100;
  EXPECT_NE(error_of(crowded).find("generate_crowd: archetype frontal-approach, person "), std::string::npos)
      << error_of(crowded);
  EXPECT_NE(error_of(crowded).find(": expected a place at >= 0.6 m from everyone placed and >= "
                                   "min_initial_distance = 0.5 m from the robot, got none in 100 tries over x in [3, "
                                   "11), y in [-1, 1) (reduce size)"),
            std::string::npos)
      << error_of(crowded);
  // A setting of the crossing crowd that an archetype does not read must keep its default.
  CrowdSettings area = settings(CrowdArchetype::kGroup, 4);
  area.area_y_max = 5;
  EXPECT_EQ(error_of(area),
            "CrowdSettings::area_y_max: expected the default 4 with archetype group (it draws in its own region, "
            "doc/crowd.md §2.1), got 5");
  CrowdSettings law = settings(CrowdArchetype::kOvertaking, 4);
  law.lateral_speed_distribution = LateralSpeedDistribution::kUniform;
  EXPECT_EQ(error_of(law),
            "CrowdSettings::lateral_speed_distribution: expected the default normal with archetype overtaking (it "
            "draws in its own region, doc/crowd.md §2.1), got uniform");
  EXPECT_EQ(error_of(settings(CrowdArchetype::kOvertaking, 4, 11)),
            "CrowdSettings::crowd_speed: expected a number <= 10 [m/s] with archetype overtaking (it draws in its own "
            "region, doc/crowd.md §2.1), got 11");
  CrowdArchetype parsed{};
  EXPECT_TRUE(parse_setting("bidirectional-corridor", parsed));
  EXPECT_EQ(parsed, CrowdArchetype::kBidirectionalCorridor);
  EXPECT_FALSE(parse_setting("corridor", parsed));
  EXPECT_EQ(expected_setting(parsed),
            "one of crossing, frontal-approach, perpendicular-crossing, overtaking, bidirectional-corridor, group");
}

}  // namespace
}  // namespace crowdwalk::crowd
