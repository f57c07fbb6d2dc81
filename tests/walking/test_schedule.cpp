// Supports over the horizon under fixed timing (formulation §2).
#include <gtest/gtest.h>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/support_schedule.hpp"

namespace crowdwalk::walking {
namespace {

GaitState single(Support support, Index phase) {
  GaitState g;
  g.support = support;
  g.phase = phase;
  g.feet[0].position = {1.0, 0.1};
  g.feet[1].position = {1.2, -0.1};
  return g;
}

TEST(SupportSchedule, StartInDoubleSupport) {
  SupportSchedule s(18, 8);
  GaitState g;  // double support, phase 0, right foot first
  g.feet[0].position = {0.0, 0.1};
  g.feet[1].position = {0.0, -0.1};
  s.build(g, 18);
  ASSERT_EQ(s.intervals().size(), 3u);
  EXPECT_EQ(s.num_variables(), 1);
  for (Index i = 1; i <= 7; ++i) EXPECT_TRUE(s.at_sample(i).is_double()) << i;
  for (Index i = 8; i <= 15; ++i) {
    EXPECT_EQ(s.at_sample(i).kind, Support::kRight) << i;
    EXPECT_FALSE(s.at_sample(i).is_variable());
    EXPECT_EQ(s.at_sample(i).foot.position, Vector2(0.0, -0.1));
  }
  for (Index i = 16; i <= 18; ++i) {
    EXPECT_EQ(s.at_sample(i).kind, Support::kLeft);
    EXPECT_EQ(s.at_sample(i).variable, 0);
  }
  EXPECT_EQ(s.variable_interval(0).first_sample, 16);
  EXPECT_EQ(s.variable_interval(0).last_sample, 18);
}

TEST(SupportSchedule, FootstepCountsOverOneCycle) {
  // H = 1.8 s, T = 0.1, K = 8: m = 2, and 3 at phases 6 and 7 (as in the shared MPC sequence,
  // whose cycles 14 and 15 have 42 variables).
  SupportSchedule s(18, 8);
  for (Index phase = 0; phase < 8; ++phase) {
    s.build(single(Support::kLeft, phase), 18);
    EXPECT_EQ(s.num_variables(), phase >= 6 ? 3 : 2) << phase;
    // Alternating sides, starting with the swing foot.
    Support expected = Support::kRight;
    for (Index v = 0; v < s.num_variables(); ++v) {
      EXPECT_EQ(s.variable_interval(v).kind, expected);
      EXPECT_EQ(s.variable_interval(v).first_sample, 8 - phase + 8 * v);
      expected = expected == Support::kRight ? Support::kLeft : Support::kRight;
    }
    for (Index i = 1; i <= 18; ++i) {
      EXPECT_EQ(s.interval_index_of_sample(i), (phase + i) / 8);
    }
    GaitState ds = single(Support::kDouble, phase);
    ds.feet[1].position = {1.0, -0.1};
    s.build(ds, 18);
    EXPECT_EQ(s.num_variables(), phase >= 6 ? 2 : 1) << phase;
  }
}

TEST(SupportSchedule, ShortHorizon) {
  SupportSchedule s(18, 8);
  s.build(single(Support::kRight, 3), 4);
  EXPECT_EQ(s.num_variables(), 0);
  s.build(single(Support::kRight, 3), 5);
  EXPECT_EQ(s.num_variables(), 1);
  EXPECT_EQ(s.at_sample(5).kind, Support::kLeft);
  EXPECT_THROW(s.build(single(Support::kRight, 3), 19), InvalidInput);
  EXPECT_THROW(s.build(single(Support::kRight, 8), 18), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::walking
