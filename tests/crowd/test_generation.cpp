// Crowd generation: determinism by seed, the distribution of positions and lateral speeds
// against their analytic values, the initial-distance rule, and settings validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/crowd_set.hpp"

namespace crowdwalk::crowd {
namespace {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
double normal_pdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }

/// Standard deviation of N(0, σ) clipped to [−a, a], analytically (k = a/σ):
/// E[Y²]/σ² = (2Φ(k) − 1) − 2kφ(k) + 2k²(1 − Φ(k)); the mean is 0 by symmetry.
double clipped_normal_stddev(double sigma, double a) {
  const double k = a / sigma;
  const double second_moment = (2.0 * normal_cdf(k) - 1.0) - 2.0 * k * normal_pdf(k) + 2.0 * k * k * (1.0 - normal_cdf(k));
  return sigma * std::sqrt(second_moment);
}

/// The same by the trapezoid rule over [−a, a] plus the two point masses (an independent check).
double clipped_normal_stddev_numeric(double sigma, double a) {
  const int n = 200000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double y = -a + 2.0 * a * i / n;
    const double w = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += w * y * y * normal_pdf(y / sigma) / sigma;
  }
  sum *= 2.0 * a / n;
  sum += 2.0 * a * a * (1.0 - normal_cdf(a / sigma));
  return std::sqrt(sum);
}

TEST(CrowdGeneration, ClippedNormalStddevFormulaMatchesQuadrature) {
  EXPECT_NEAR(clipped_normal_stddev(0.2, 0.2), clipped_normal_stddev_numeric(0.2, 0.2), 1e-9);
  EXPECT_NEAR(clipped_normal_stddev(0.2, 0.2), 0.14367, 1e-5);
  EXPECT_NEAR(clipped_normal_stddev(1.0, 30.0), 1.0, 1e-12);  // a clip far out changes nothing
}

TEST(CrowdGeneration, SameSeedSameCrowdDifferentSeedDifferentCrowd) {
  const CrowdSettings settings;
  const Crowd a = generate_crowd(settings, 123);
  const Crowd b = generate_crowd(settings, 123);
  const Crowd c = generate_crowd(settings, 124);
  EXPECT_EQ(a, b);
  ASSERT_EQ(a.size(), 16);
  ASSERT_TRUE(a.origin.has_value());
  EXPECT_EQ(a.origin->seed, 123u);
  EXPECT_EQ(a.origin->settings, settings);
  EXPECT_NE(a.people, c.people);
  for (Index k = 0; k < a.size(); ++k) EXPECT_EQ(a.people[static_cast<std::size_t>(k)].id, k);
}

// Regression values from an independent implementation (Python: std::mt19937_64 written out,
// checked against the standard's 10000th output of the default seed, then the draw order of
// generate_crowd). Positions use only uniform() (exact IEEE arithmetic on the 64-bit engine) and
// must be bit-identical on every machine; lateral speeds go through log/cos of the C library
// and are compared to 1e-15.
TEST(CrowdGeneration, GoldenValuesForSeed42) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 42);
  const Person& first = crowd.people[0];
  const Person& second = crowd.people[1];
  EXPECT_EQ(first.position.x(), 0x1.11a6575cca9f6p+3);
  EXPECT_EQ(first.position.y(), 0x1.1cbc7dcdc928p+0);
  EXPECT_EQ(first.velocity.x(), -0.5);
  EXPECT_EQ(first.velocity.y(), 0.2);  // the raw draw 0.21890396970012 is clipped
  EXPECT_EQ(second.position.x(), 0x1.410bcb31e083ap+3);
  EXPECT_EQ(second.position.y(), -0x1.9fac8e758e02ep+1);
  EXPECT_NEAR(second.velocity.y(), -0.18242503112882819, 1e-15);
}

TEST(CrowdGeneration, SetMembersUseDerivedSeeds) {
  const CrowdSettings settings{.size = 4};
  const auto set = generate_crowd_set(settings, 7, 5);
  ASSERT_EQ(set.size(), 5u);
  std::set<std::uint64_t> seeds;
  for (Index k = 0; k < 5; ++k) {
    const Crowd& crowd = set[static_cast<std::size_t>(k)];
    EXPECT_EQ(crowd.origin->seed, derive_seed(7, static_cast<std::uint64_t>(k)));
    EXPECT_EQ(crowd.people, generate_crowd(settings, derive_seed(7, static_cast<std::uint64_t>(k))).people);
    seeds.insert(crowd.origin->seed);
  }
  EXPECT_EQ(seeds.size(), 5u);
  EXPECT_EQ(set[3].description, "crowd 3 of a set with base seed 7 (seed = derive_seed(base_seed, 3))");
  EXPECT_TRUE(generate_crowd_set(settings, 7, 0).empty());
  EXPECT_THROW((void)generate_crowd_set(settings, 7, -1), InvalidInput);
}

struct Moments {
  double mean = 0, stddev = 0, min = kInfinity, max = -kInfinity;
};
template <class Get>
Moments moments(const Crowd& crowd, Get get) {
  Moments m;
  double sum = 0, sum_sq = 0;
  for (const Person& p : crowd.people) {
    const double v = get(p);
    sum += v;
    sum_sq += v * v;
    m.min = std::min(m.min, v);
    m.max = std::max(m.max, v);
  }
  const double n = static_cast<double>(crowd.people.size());
  m.mean = sum / n;
  m.stddev = std::sqrt(sum_sq / n - m.mean * m.mean);
  return m;
}

TEST(CrowdGeneration, PositionsAreUniformOverTheArea) {
  const Crowd crowd = generate_crowd(CrowdSettings{.size = 50000}, 2016);
  const auto x = moments(crowd, [](const Person& p) { return p.position.x(); });
  const auto y = moments(crowd, [](const Person& p) { return p.position.y(); });
  // U[1, 11): mean 6, std 10/√12 = 2.887; U[−4, 4): mean 0, std 8/√12 = 2.309. Tolerances ≈ 4 standard errors.
  EXPECT_NEAR(x.mean, 6.0, 0.055);
  EXPECT_NEAR(y.mean, 0.0, 0.045);
  EXPECT_NEAR(x.stddev, 10.0 / std::sqrt(12.0), 0.025);
  EXPECT_NEAR(y.stddev, 8.0 / std::sqrt(12.0), 0.02);
  EXPECT_GE(x.min, 1.0);
  EXPECT_LT(x.max, 11.0);
  EXPECT_GE(y.min, -4.0);
  EXPECT_LT(y.max, 4.0);
  EXPECT_LT(x.min, 1.01);  // the whole area is covered
  EXPECT_GT(x.max, 10.99);
  EXPECT_LT(y.min, -3.99);
  EXPECT_GT(y.max, 3.99);
  for (const Person& p : crowd.people) ASSERT_EQ(p.velocity.x(), -0.5);
}

TEST(CrowdGeneration, LateralSpeedsAreAClippedNormal) {
  const Crowd crowd = generate_crowd(CrowdSettings{.size = 50000}, 99);
  const auto vy = moments(crowd, [](const Person& p) { return p.velocity.y(); });
  EXPECT_GE(vy.min, -0.2);
  EXPECT_LE(vy.max, 0.2);
  EXPECT_NEAR(vy.mean, 0.0, 0.003);
  EXPECT_NEAR(vy.stddev, clipped_normal_stddev(0.2, 0.2), 0.0025);
  const auto at_bound = std::count_if(crowd.people.begin(), crowd.people.end(),
                                      [](const Person& p) { return std::abs(p.velocity.y()) == 0.2; });
  // P(|N(0, σ)| ≥ σ) = 2(1 − Φ(1)) = 0.3173.
  EXPECT_NEAR(static_cast<double>(at_bound) / 50000.0, 2.0 * (1.0 - normal_cdf(1.0)), 0.01);
}

TEST(CrowdGeneration, LateralSpeedsWithoutClipAreNormal) {
  const Crowd crowd = generate_crowd(CrowdSettings{.size = 50000, .clip_lateral_speed = false}, 99);
  const auto vy = moments(crowd, [](const Person& p) { return p.velocity.y(); });
  EXPECT_NEAR(vy.mean, 0.0, 0.004);
  EXPECT_NEAR(vy.stddev, 0.2, 0.003);
  EXPECT_LT(vy.min, -0.6);  // beyond 3σ happens for ~135 of 50000
  EXPECT_GT(vy.max, 0.6);
}

TEST(CrowdGeneration, UniformLateralSpeedsFillTheBoundEvenly) {
  // U[−a, a]: mean 0, standard deviation a/√3, a tenth of the people in each tenth of the range,
  // nobody at the bound itself (the uniform draw is half-open), positions as with the normal law.
  const CrowdSettings settings{.size = 50000, .lateral_speed_clip = 0.2,
                               .lateral_speed_distribution = LateralSpeedDistribution::kUniform};
  const Crowd crowd = generate_crowd(settings, 99);
  const auto vy = moments(crowd, [](const Person& p) { return p.velocity.y(); });
  EXPECT_GE(vy.min, -0.2);
  EXPECT_LT(vy.max, 0.2);
  EXPECT_NEAR(vy.mean, 0.0, 0.003);
  EXPECT_NEAR(vy.stddev, 0.2 / std::sqrt(3.0), 0.0015);
  std::array<int, 10> bins{};
  for (const Person& p : crowd.people) ++bins[static_cast<std::size_t>(std::floor((p.velocity.y() + 0.2) / 0.04))];
  for (int b : bins) EXPECT_NEAR(b / 50000.0, 0.1, 0.006);  // ±4.5 standard errors of a tenth
  EXPECT_EQ(std::count_if(crowd.people.begin(), crowd.people.end(),
                          [](const Person& p) { return std::abs(p.velocity.y()) == 0.2; }),
            0);
  EXPECT_THROW(generate_crowd(CrowdSettings{.clip_lateral_speed = false, .lateral_speed_clip = 0,
                                            .lateral_speed_distribution = LateralSpeedDistribution::kUniform},
                              1),
               InvalidInput);
}

TEST(CrowdGeneration, NobodyStartsWithinD0OfTheRobot) {
  // An area around the robot, so that rejection actually happens (π/16 ≈ 20 % of draws).
  const CrowdSettings settings{.size = 20000, .area_x_min = -2, .area_x_max = 2, .area_y_min = -2, .area_y_max = 2,
                               .min_initial_distance = 1.0};
  const Crowd crowd = generate_crowd(settings, 5);
  double closest = kInfinity;
  Index per_quadrant[4] = {0, 0, 0, 0};
  for (const Person& p : crowd.people) {
    closest = std::min(closest, p.position.norm());
    ++per_quadrant[(p.position.x() >= 0 ? 1 : 0) + (p.position.y() >= 0 ? 2 : 0)];
  }
  EXPECT_GE(closest, 1.0);
  EXPECT_LT(closest, 1.01);  // the disc edge is reached: rejection, not a shifted area
  for (Index q : per_quadrant) EXPECT_NEAR(static_cast<double>(q) / 20000.0, 0.25, 0.015);
  // The default settings: d0 = 0.5 is also respected (the area starts at x = 1 anyway).
  for (const Person& p : generate_crowd(CrowdSettings{}, 1).people) EXPECT_GE(p.position.norm(), 0.5);
}

TEST(CrowdGeneration, ImpossiblePlacementThrowsAClearError) {
  const CrowdSettings settings{.size = 3, .area_x_min = -1, .area_x_max = 1, .area_y_min = -1, .area_y_max = 1,
                               .min_initial_distance = 2.0, .max_placement_attempts = 50};
  try {
    (void)generate_crowd(settings, 1);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "generate_crowd: person 0: expected a position at distance >= min_initial_distance = 2 m from the "
                 "robot at the origin, got none in 50 tries over x in [-1, 1), y in [-1, 1) (enlarge the area or "
                 "reduce min_initial_distance)");
  }
}

TEST(CrowdGeneration, PositionsAtAdvanceAtConstantVelocity) {
  const Crowd crowd = generate_crowd(CrowdSettings{.size = 5}, 8);
  const auto positions = crowd.positions_at(2.5);
  const auto state = crowd.state_at(2.5);
  ASSERT_EQ(positions.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const Person& p = crowd.people[k];
    EXPECT_EQ(positions[k], (p.position + 2.5 * p.velocity).eval());
    EXPECT_EQ(state[k].position, positions[k]);
    EXPECT_EQ(state[k].velocity, p.velocity);
    EXPECT_EQ(state[k].id, p.id);
    // Forward simulation in 25 steps of 0.1 s agrees with the closed form.
    Vector2 m = p.position;
    for (int i = 0; i < 25; ++i) m += 0.1 * p.velocity;
    EXPECT_NEAR((m - positions[k]).norm(), 0.0, 1e-12);
  }
  std::vector<Vector2> reused;
  reused.reserve(5);
  const auto* data = reused.data();
  crowd.positions_at(1.0, reused);
  EXPECT_EQ(reused.data(), data);  // no reallocation
}

TEST(CrowdSettings, ValidateNamesTheField) {
  const auto message = [](CrowdSettings s) {
    try {
      s.validate();
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(CrowdSettings{}), "no error");
  EXPECT_EQ(message(CrowdSettings{.size = -1}), "CrowdSettings::size: expected an integer >= 0, got -1");
  EXPECT_EQ(message(CrowdSettings{.crowd_speed = -0.5}), "CrowdSettings::crowd_speed: expected a finite number >= 0, got -0.5");
  EXPECT_EQ(message(CrowdSettings{.lateral_speed_clip = 0}),
            "CrowdSettings::lateral_speed_clip: expected a finite number in (0, 100] (clip_lateral_speed is true), got 0");
  EXPECT_EQ(message(CrowdSettings{.clip_lateral_speed = false, .lateral_speed_clip = 0}), "no error");
  EXPECT_EQ(message(CrowdSettings{.area_x_min = 3, .area_x_max = 3}),
            "CrowdSettings::area_x_max: expected a number > area_x_min = 3, got 3");
  EXPECT_EQ(message(CrowdSettings{.area_y_min = std::nan("")}), "CrowdSettings::area_y_min: expected a finite number, got nan");
  EXPECT_EQ(message(CrowdSettings{.min_initial_distance = -1}),
            "CrowdSettings::min_initial_distance: expected a finite number >= 0, got -1");
  EXPECT_EQ(message(CrowdSettings{.max_placement_attempts = 0}),
            "CrowdSettings::max_placement_attempts: expected an integer >= 1, got 0");
}

TEST(CrowdSettings, VisitListsEveryFieldOnce) {
  std::vector<std::string> names;
  CrowdSettings{}.visit([&](const char* name, const auto&) { names.emplace_back(name); });
  const std::set<std::string> unique(names.begin(), names.end());
  EXPECT_EQ(names.size(), unique.size());
  EXPECT_EQ(names.size(), 13u);
  // Writing through visit changes the struct.
  CrowdSettings s;
  s.visit([](const char* name, auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, double>) {
      if (std::string(name) == "crowd_speed") field = 1.5;
    }
  });
  EXPECT_EQ(s.crowd_speed, 1.5);
}

}  // namespace
}  // namespace crowdwalk::crowd
