// Perception: the field-of-view filter on the true distance, error bounds and their
// distribution over many draws, and the documented consumption of random draws.
#include <gtest/gtest.h>

#include <cmath>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/perception.hpp"

namespace crowdwalk::crowd {
namespace {

TEST(Perception, FieldOfViewUsesTheTrueDistance) {
  const double R = 4.0, eps = 1e-9;
  const Vector2 robot(0.3, -0.2);
  const Vector2 direction = Vector2(0.6, 0.8);
  const std::vector<Person> people = {
      Person{0, robot + (R - eps) * direction, Vector2(-0.5, 0.0)},
      Person{1, robot + (R + eps) * direction, Vector2(-0.5, 0.0)},
      Person{2, robot + Vector2(0.0, -(R - eps)), Vector2(-0.5, 0.1)},
      Person{3, robot + Vector2(-(R + eps), 0.0), Vector2(-0.5, 0.1)},
      Person{4, robot, Vector2(0.0, 0.0)},
  };
  Random random(1);
  const auto seen = perceive(people, robot, PerceptionSettings{.fov_radius = R}, random);
  ASSERT_EQ(seen.size(), 3u);
  EXPECT_EQ(seen[0].id, 0);
  EXPECT_EQ(seen[1].id, 2);
  EXPECT_EQ(seen[2].id, 4);
  // No error bounds: exact estimates.
  EXPECT_EQ(seen[1].position, people[2].position);
  EXPECT_EQ(seen[1].velocity, people[2].velocity);
  EXPECT_EQ(seen[1].position_error_bound, 0.0);
  // An infinite field of view sees everybody; R = 0 only who stands on the robot.
  EXPECT_EQ(perceive(people, robot, PerceptionSettings{.fov_radius = kInfinity}, random).size(), 5u);
  EXPECT_EQ(perceive(people, robot, PerceptionSettings{.fov_radius = 0.0}, random).size(), 1u);
}

TEST(Perception, ZeroBoundsConsumeNoDraws) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 3);
  Random used(11), fresh(11);
  std::vector<PerceivedPerson> out;
  for (int i = 0; i < 10; ++i) perceive(crowd.people, Vector2::Zero(), PerceptionSettings{}, used, out);
  EXPECT_EQ(used.next_u64(), fresh.next_u64());
}

TEST(Perception, DrawsPerCallAreFixedAndIndependentOfTheRobot) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 4);
  const PerceptionSettings settings{.fov_radius = 4.0, .position_error_bound = 0.3, .velocity_error_bound = 0.1};
  // Two disc draws of two uniforms each, per person, seen or not.
  Random a(5), b(5);
  (void)perceive(crowd.people, Vector2(100.0, 0.0), settings, a);  // nobody in view
  for (int i = 0; i < 16 * 4; ++i) (void)b.next_u64();
  EXPECT_EQ(a.next_u64(), b.next_u64());
  // Only the position bound: one disc per person.
  Random c(5), d(5);
  (void)perceive(crowd.people, Vector2::Zero(), PerceptionSettings{.position_error_bound = 0.3}, c);
  for (int i = 0; i < 16 * 2; ++i) (void)d.next_u64();
  EXPECT_EQ(c.next_u64(), d.next_u64());
  // A person gets the same estimate wherever the robot stands, as long as it is seen.
  Random e(6), f(6);
  const auto near = perceive(crowd.people, crowd.people[7].position, settings, e);
  PerceptionSettings everybody = settings;
  everybody.fov_radius = kInfinity;
  const auto far = perceive(crowd.people, Vector2(0.0, 0.0), everybody, f);
  const auto find = [](const std::vector<PerceivedPerson>& list, Index id) {
    for (const auto& p : list)
      if (p.id == id) return p;
    return PerceivedPerson{-1};
  };
  EXPECT_EQ(far.size(), 16u);
  EXPECT_LT(near.size(), 16u);
  for (const auto& p : near) EXPECT_EQ(find(far, p.id), p);
  // Same seed, same estimates.
  Random g(6);
  EXPECT_EQ(perceive(crowd.people, crowd.people[7].position, settings, g), near);
}

TEST(Perception, ErrorsStayWithinTheBoundsAndAverageToZero) {
  const std::vector<Person> people = {Person{0, Vector2(2.0, 1.0), Vector2(-0.5, 0.1)},
                                      Person{1, Vector2(1.0, -1.0), Vector2(-0.5, -0.2)}};
  const PerceptionSettings settings{.fov_radius = 10.0, .position_error_bound = 0.3, .velocity_error_bound = 0.1};
  Random random(2016);
  std::vector<PerceivedPerson> out;
  const int calls = 50000;
  Vector2 position_sum = Vector2::Zero(), velocity_sum = Vector2::Zero();
  double max_position = 0.0, max_velocity = 0.0;
  int inner_half = 0;
  const double bound_slack = 1e-15;
  for (int i = 0; i < calls; ++i) {
    perceive(people, Vector2::Zero(), settings, random, out);
    ASSERT_EQ(out.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      const Vector2 ep = out[k].position - people[k].position;
      const Vector2 ev = out[k].velocity - people[k].velocity;
      max_position = std::max(max_position, ep.norm());
      max_velocity = std::max(max_velocity, ev.norm());
      position_sum += ep;
      velocity_sum += ev;
      inner_half += ep.norm() <= 0.15 ? 1 : 0;
      ASSERT_EQ(out[k].position_error_bound, 0.3);
      ASSERT_EQ(out[k].velocity_error_bound, 0.1);
    }
  }
  const double n = 2.0 * calls;
  EXPECT_LE(max_position, 0.3 + bound_slack);
  EXPECT_LE(max_velocity, 0.1 + bound_slack);
  EXPECT_GT(max_position, 0.299);  // the whole disc is used
  EXPECT_GT(max_velocity, 0.0999);
  // Mean of a uniform disc of radius ρ: 0, each coordinate with std ρ/2; 5 standard errors.
  EXPECT_NEAR(position_sum.x() / n, 0.0, 5 * 0.15 / std::sqrt(n));
  EXPECT_NEAR(position_sum.y() / n, 0.0, 5 * 0.15 / std::sqrt(n));
  EXPECT_NEAR(velocity_sum.x() / n, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(velocity_sum.y() / n, 0.0, 5 * 0.05 / std::sqrt(n));
  // Uniform over the area: P(‖e‖ ≤ ρ/2) = 1/4.
  EXPECT_NEAR(inner_half / n, 0.25, 0.007);
}

TEST(Perception, ReusedOutputDoesNotReallocate) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 9);
  std::vector<PerceivedPerson> out;
  out.reserve(16);
  const auto* data = out.data();
  Random random(1);
  for (int i = 0; i < 20; ++i) {
    perceive(crowd.state_at(0.1 * i), Vector2(0.05 * i, 0.0), PerceptionSettings{.position_error_bound = 0.1}, random, out);
  }
  EXPECT_EQ(out.data(), data);
}

TEST(PerceptionSettings, ValidateNamesTheField) {
  EXPECT_NO_THROW(PerceptionSettings{}.validate());
  EXPECT_NO_THROW(PerceptionSettings{.fov_radius = kInfinity}.validate());
  try {
    PerceptionSettings{.fov_radius = -1}.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "PerceptionSettings::fov_radius: expected a number >= 0 (inf allowed), got -1");
  }
  try {
    PerceptionSettings{.velocity_error_bound = kInfinity}.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "PerceptionSettings::velocity_error_bound: expected a finite number >= 0, got inf");
  }
  EXPECT_THROW(PerceptionSettings{.position_error_bound = -0.1}.validate(), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::crowd
