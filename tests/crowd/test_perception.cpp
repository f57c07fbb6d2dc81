// Perception: the field-of-view filter on the true distance, error bounds and their
// distribution over many draws, and the documented consumption of random draws.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>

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
  const PerceptionSettings settings{.fov_radius = 4.0, .position_error_bound = 0.3, .velocity_error_bound = 0.1,
                                    .error_model = ErrorModel::kRedrawn};
  // Two disc draws of two uniforms each, per person, seen or not.
  Random a(5), b(5);
  (void)perceive(crowd.people, Vector2(100.0, 0.0), settings, a);  // nobody in view
  for (int i = 0; i < 16 * 4; ++i) (void)b.next_u64();
  EXPECT_EQ(a.next_u64(), b.next_u64());
  // Only the position bound: one disc per person.
  Random c(5), d(5);
  (void)perceive(crowd.people, Vector2::Zero(), PerceptionSettings{.position_error_bound = 0.3, .error_model = ErrorModel::kRedrawn}, c);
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
  const PerceptionSettings settings{.fov_radius = 10.0, .position_error_bound = 0.3, .velocity_error_bound = 0.1,
                                    .error_model = ErrorModel::kRedrawn};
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
    perceive(crowd.state_at(0.1 * i), Vector2(0.05 * i, 0.0), PerceptionSettings{.position_error_bound = 0.1, .error_model = ErrorModel::kRedrawn},
            random, out);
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

// ---- Error models (PerceptionSettings::error_model, crowd::Perception) ----
namespace models {

const PerceptionSettings kNoisy{.fov_radius = 4.0, .position_error_bound = 0.3, .velocity_error_bound = 0.1};

PerceptionSettings with(ErrorModel model, PerceptionSettings s = kNoisy) {
  s.error_model = model;
  return s;
}

TEST(ErrorModel, NamesRoundTripAndUnknownIsRefused) {
  for (const ErrorModel m : {ErrorModel::kRedrawn, ErrorModel::kPersistent, ErrorModel::kExact, ErrorModel::kTracked}) {
    EXPECT_EQ(error_model_from_string(to_string(m)), m);
  }
  EXPECT_FALSE(error_model_from_string("Exact").has_value());
  EXPECT_FALSE(error_model_from_string("").has_value());
  EXPECT_EQ(PerceptionSettings{}.error_model, ErrorModel::kExact);  // the identification study's choice
}

TEST(ErrorModel, RedrawnThroughPerceptionIsTheFreeFunctionBitForBit) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 21);
  Perception perception(with(ErrorModel::kRedrawn));
  Random a(77), b(77);
  std::vector<PerceivedPerson> x, y;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    const auto now = crowd.state_at(t);
    const Vector2 com(0.5 * t, 0.0);
    perception.perceive(t, now, com, a, x);
    perceive(now, com, with(ErrorModel::kRedrawn), b, y);
    ASSERT_EQ(x, y) << "cycle " << k;
  }
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(ErrorModel, ExactGivesTheTrueStateAndDrawsNothing) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 22);
  Perception perception(with(ErrorModel::kExact));
  Random used(5), fresh(5);
  std::vector<PerceivedPerson> out;
  Index seen = 0;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.1 * k;
    const auto now = crowd.state_at(t);
    perception.perceive(t, now, Vector2(0.5 * t, 0.0), used, out);
    for (const auto& e : out) {
      const Person& truth = now[static_cast<std::size_t>(e.id)];
      ASSERT_EQ(truth.id, e.id);
      EXPECT_EQ(e.position, truth.position);
      EXPECT_EQ(e.velocity, truth.velocity);
      // The bounds stay those of the settings: they only inflate the radii of eq. (9).
      EXPECT_EQ(e.position_error_bound, 0.3);
      EXPECT_EQ(e.velocity_error_bound, 0.1);
      ++seen;
    }
  }
  EXPECT_GT(seen, 0);
  EXPECT_EQ(used.next_u64(), fresh.next_u64());
  // The memoryless free function agrees.
  Random r(1);
  const auto now = crowd.state_at(1.0);
  const auto free = perceive(now, Vector2(0.5, 0.0), with(ErrorModel::kExact), r);
  perception.perceive(1.0, now, Vector2(0.5, 0.0), r, out);
  EXPECT_EQ(free, out);
}

TEST(ErrorModel, PersistentErrorIsConstantPerPersonAndInsideTheDiscs) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 23);
  Perception perception(with(ErrorModel::kPersistent));
  Random random(8);
  std::vector<PerceivedPerson> out;
  std::vector<std::optional<std::pair<Vector2, Vector2>>> first(crowd.people.size());
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    const auto now = crowd.state_at(t);
    // The robot wanders so people enter and leave the field of view.
    perception.perceive(t, now, Vector2(0.5 * t, 2.0 * std::sin(0.3 * t)), random, out);
    if (k == 0) {
      // Every person's two discs were drawn at the first call (seen or not), and nothing after.
      Random replay(8);
      for (std::size_t i = 0; i < now.size(); ++i) {
        (void)replay.uniform_in_disc(0.3);
        (void)replay.uniform_in_disc(0.1);
      }
      Random copy = random;
      EXPECT_EQ(copy.next_u64(), replay.next_u64());
    }
    for (const auto& e : out) {
      const Person& truth = now[static_cast<std::size_t>(e.id)];
      const Vector2 ep = e.position - truth.position;
      const Vector2 ev = e.velocity - truth.velocity;
      EXPECT_LE(ep.norm(), 0.3 + 1e-12);
      EXPECT_LE(ev.norm(), 0.1 + 1e-12);
      auto& f = first[static_cast<std::size_t>(e.id)];
      if (!f) {
        f = std::pair(ep, ev);
      } else {
        EXPECT_NEAR((ep - f->first).norm(), 0.0, 1e-12) << "person " << e.id << " at t = " << t;
        EXPECT_NEAR((ev - f->second).norm(), 0.0, 1e-12);
      }
    }
  }
  Index seen = 0;
  for (const auto& f : first) seen += f ? 1 : 0;
  EXPECT_GE(seen, 8);
  // Draws happen only at a person's first appearance.
  Random before = random;
  perception.perceive(10.0, crowd.state_at(10.0), Vector2::Zero(), random, out);
  EXPECT_EQ(before.next_u64(), random.next_u64());
}

TEST(ErrorModel, PersistentErrorsAreUniformInTheDiscsAcrossPeople) {
  // Many people, one call: each error is one uniform draw in the disc.
  std::vector<Person> people;
  for (Index i = 0; i < 40000; ++i) people.push_back(Person{i, Vector2(0.0, 0.0), Vector2(-0.5, 0.0)});
  Perception perception(with(ErrorModel::kPersistent, PerceptionSettings{.fov_radius = kInfinity,
                                                                         .position_error_bound = 0.3}));
  Random random(3);
  std::vector<PerceivedPerson> out;
  perception.perceive(0.0, people, Vector2::Zero(), random, out);
  ASSERT_EQ(out.size(), people.size());
  int inner_half = 0;
  double max_norm = 0.0;
  for (const auto& e : out) {
    inner_half += e.position.norm() <= 0.15 ? 1 : 0;
    max_norm = std::max(max_norm, e.position.norm());
    EXPECT_EQ(e.velocity, Vector2(-0.5, 0.0));  // zero velocity bound: no velocity error
  }
  EXPECT_LE(max_norm, 0.3 + 1e-15);
  EXPECT_GT(max_norm, 0.299);
  EXPECT_NEAR(inner_half / 40000.0, 0.25, 0.01);  // P(‖e‖ ≤ ρ/2) = 1/4
}

TEST(ErrorModel, TrackedWithUnitGainsIsRedrawn) {
  const Crowd crowd = generate_crowd(CrowdSettings{}, 24);
  PerceptionSettings s = with(ErrorModel::kTracked);
  s.tracking_position_gain = 1.0;
  s.tracking_velocity_gain = 1.0;
  Perception tracked(s);
  Random a(9), b(9);
  std::vector<PerceivedPerson> x, y;
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    const auto now = crowd.state_at(t);
    tracked.perceive(t, now, Vector2(0.5 * t, 0.0), a, x);
    perceive(now, Vector2(0.5 * t, 0.0), with(ErrorModel::kRedrawn), b, y);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].id, y[i].id);
      EXPECT_NEAR((x[i].position - y[i].position).norm(), 0.0, 1e-12);
      EXPECT_NEAR((x[i].velocity - y[i].velocity).norm(), 0.0, 1e-12);
      EXPECT_NEAR(x[i].position_error_bound, 0.3, 1e-15);
      EXPECT_NEAR(x[i].velocity_error_bound, 0.1, 1e-15);
    }
  }
  EXPECT_EQ(a.next_u64(), b.next_u64());  // the same measurement draws
}

// The oracle is the true state of a constant-velocity crowd: over many seeded runs (crowds,
// robot paths that make people leave and re-enter the view, both bounds and one at a time), the
// filter's error never exceeds the bound it reports, the bound converges to its fixed point, and
// the filter does filter (its RMS error is below the raw measurements').
TEST(ErrorModel, TrackedBoundHoldsAgainstTheTruthOverManySeededRuns) {
  const std::vector<std::pair<double, double>> bounds{{0.3, 0.1}, {0.15, 0.05}, {0.3, 0.0}, {0.0, 0.1}};
  Index checks = 0;
  double worst_ratio = 0.0;  // max over checks of error / reported bound
  double filtered_sq = 0.0, raw_sq = 0.0;
  Index filtered_n = 0;
  for (const auto& [bp, bv] : bounds) {
    PerceptionSettings s{.fov_radius = 4.0, .position_error_bound = bp, .velocity_error_bound = bv,
                         .error_model = ErrorModel::kTracked};
    const double alpha = s.tracking_position_gain, dt = 0.1;
    const double fixed_point = bp + (1.0 - alpha) / alpha * dt * bv;
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const Crowd crowd = generate_crowd(CrowdSettings{}, 100 + seed);
      Perception perception(s);
      Random random(derive_seed(seed, 7));
      std::vector<PerceivedPerson> out;
      for (int k = 0; k < 200; ++k) {
        const double t = 0.1 * k;
        const auto now = crowd.state_at(t);
        perception.perceive(t, now, Vector2(0.4 * t, 1.5 * std::sin(0.2 * t + static_cast<double>(seed))), random, out);
        for (const auto& e : out) {
          const Person& truth = now[static_cast<std::size_t>(e.id)];
          const double ep = (e.position - truth.position).norm();
          const double ev = (e.velocity - truth.velocity).norm();
          ASSERT_LE(ep, e.position_error_bound + 1e-12) << "seed " << seed << " t " << t << " person " << e.id;
          ASSERT_LE(ev, e.velocity_error_bound + 1e-12);
          ASSERT_LE(e.position_error_bound, fixed_point + 1e-12);  // the bound grows monotonically to it
          ASSERT_GE(e.position_error_bound, bp - 1e-12);
          if (e.position_error_bound > 0.0) worst_ratio = std::max(worst_ratio, ep / e.position_error_bound);
          if (bp == 0.3 && bv == 0.1) {
            filtered_sq += ep * ep;
            ++filtered_n;
          }
          ++checks;
        }
      }
    }
  }
  EXPECT_GT(checks, 50000);
  EXPECT_LE(worst_ratio, 1.0 + 1e-12);
  EXPECT_GT(worst_ratio, 0.5);  // the bound is not vacuous
  // Raw measurement error uniform in a disc of radius 0.3: E‖e‖² = 0.3² / 2.
  raw_sq = 0.3 * 0.3 / 2.0;
  EXPECT_LT(filtered_sq / static_cast<double>(filtered_n), 0.8 * raw_sq);
}

TEST(ErrorModel, TrackedBoundReachesItsFixedPointAndResetsOutOfView) {
  const std::vector<Person> person{Person{0, Vector2(3.0, 0.0), Vector2(-0.5, 0.0)}};
  PerceptionSettings s{.fov_radius = 4.0, .position_error_bound = 0.2, .velocity_error_bound = 0.1,
                       .error_model = ErrorModel::kTracked};
  Perception perception(s);
  Random random(1);
  std::vector<PerceivedPerson> out;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    std::vector<Person> now{person[0].at(t)};
    perception.perceive(t, now, now[0].position, random, out);  // always in view
  }
  ASSERT_EQ(out.size(), 1u);
  // B_p* = ‖m̃‖ + (1 − α)/α · Δt · ‖ṁ̃‖ = 0.2 + 1 · 0.1 · 0.1.
  EXPECT_NEAR(out[0].position_error_bound, 0.21, 1e-9);
  EXPECT_NEAR(out[0].velocity_error_bound, 0.1, 1e-12);
  // Out of view: the track is dropped; back in view it restarts at the measurement's bounds.
  std::vector<Person> away{Person{0, Vector2(100.0, 0.0), Vector2(-0.5, 0.0)}};
  perception.perceive(10.0, away, Vector2::Zero(), random, out);
  EXPECT_TRUE(out.empty());
  std::vector<Person> back{Person{0, Vector2(1.0, 0.0), Vector2(-0.5, 0.0)}};
  perception.perceive(10.1, back, Vector2::Zero(), random, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].position_error_bound, 0.2);
  EXPECT_EQ(out[0].velocity_error_bound, 0.1);
  EXPECT_LE((out[0].position - back[0].position).norm(), 0.2);
  perception.reset();
  perception.perceive(10.2, back, Vector2::Zero(), random, out);
  EXPECT_EQ(out[0].position_error_bound, 0.2);
}

TEST(ErrorModel, StatefulModelsNeedAPerceptionAndGainsAreValidated) {
  const std::vector<Person> people{Person{0, Vector2(1.0, 0.0), Vector2(-0.5, 0.0)}};
  Random random(1);
  EXPECT_THROW((void)perceive(people, Vector2::Zero(), with(ErrorModel::kPersistent), random), std::logic_error);
  EXPECT_THROW((void)perceive(people, Vector2::Zero(), with(ErrorModel::kTracked), random), std::logic_error);
  PerceptionSettings s;
  s.tracking_position_gain = 0.0;
  try {
    s.validate();
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "PerceptionSettings::tracking_position_gain: expected a number in (0, 1], got 0");
  }
  s.tracking_position_gain = 0.5;
  s.tracking_velocity_gain = 1.5;
  EXPECT_THROW(s.validate(), InvalidInput);
  EXPECT_THROW(Perception{s}, InvalidInput);
}

}  // namespace models

}  // namespace
}  // namespace crowdwalk::crowd
