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

namespace crowdwalk::walking {
namespace {

// The oracle of a retimed current period: walk through the samples one by one as the plant does
// (the current period ends after L samples counted from its start, every later one after K) and
// number the periods met; then the schedule's sample → period, the kinds, fixed feet and
// variables must follow from it.
std::vector<Index> periods_by_counting(Index phase, Index L, Index K, Index N) {
  std::vector<Index> out;
  Index period = 0;
  Index elapsed = phase;
  for (Index i = 1; i <= N; ++i) {
    ++elapsed;
    if (elapsed == (period == 0 ? L : K)) {
      ++period;
      elapsed = 0;
    }
    out.push_back(period);
  }
  return out;
}

TEST(SupportSchedule, RetimedCurrentPeriodFollowsTheCountingOracle) {
  const Index K = 8;
  for (const Index N : {Index{18}, Index{7}}) {
    SupportSchedule s(18, K);
    for (const Support support : {Support::kLeft, Support::kRight, Support::kDouble}) {
      for (Index L = 1; L <= 12; ++L) {
        for (Index phase = 0; phase < L; ++phase) {
          GaitState g = single(support, phase);
          if (support == Support::kDouble) g.feet[1].position = {1.0, -0.1};
          g.first_support = Side::kLeft;
          g.current_period = L;
          s.build(g, N);
          const std::vector<Index> expected = periods_by_counting(phase, L, K, N);
          const std::string where = "N " + std::to_string(N) + " L " + std::to_string(L) + " phase " +
                                    std::to_string(phase) + " support " + std::string(to_string(support));
          ASSERT_EQ(s.intervals().size(), static_cast<std::size_t>(expected.back() + 1)) << where;
          Side side = support == Support::kLeft ? Side::kRight : Side::kLeft;  // the first foot to move
          if (support == Support::kDouble) side = Side::kLeft;                 // first_support
          Index variables = 0;
          for (Index j = 1; j <= expected.back(); ++j) {
            const SupportInterval& in = s.intervals()[static_cast<std::size_t>(j)];
            EXPECT_EQ(in.kind, support_of(side)) << where << " period " << j;
            const bool fixed = support == Support::kDouble && j == 1;
            EXPECT_EQ(in.is_variable(), !fixed) << where << " period " << j;
            if (fixed) {
              EXPECT_EQ(in.foot.position, g.foot(Side::kLeft).position) << where;
            } else {
              EXPECT_EQ(in.variable, variables++) << where;
            }
            side = other(side);
          }
          EXPECT_EQ(s.num_variables(), variables) << where;
          for (Index i = 1; i <= N; ++i) {
            const Index j = expected[static_cast<std::size_t>(i - 1)];
            EXPECT_EQ(s.interval_index_of_sample(i), j) << where << " sample " << i;
            const SupportInterval& in = s.intervals()[static_cast<std::size_t>(j)];
            EXPECT_LE(in.first_sample, i) << where;
            EXPECT_GE(in.last_sample, i) << where;
            if (j > 0 && (i == 1 || expected[static_cast<std::size_t>(i - 2)] != j)) {
              EXPECT_EQ(in.first_sample, i) << where;  // a period starts where the counting starts it
            }
          }
          // L = K is the nominal timing, bit for bit the fixed schedule.
          if (L == K) {
            GaitState nominal = g;
            nominal.current_period = 0;
            SupportSchedule t(18, K);
            t.build(nominal, N);
            for (Index i = 1; i <= N; ++i) EXPECT_EQ(t.interval_index_of_sample(i), s.interval_index_of_sample(i));
            EXPECT_EQ(t.num_variables(), s.num_variables());
          }
        }
      }
    }
  }
}

TEST(SupportSchedule, RetimedPeriodRejectsAPhaseBeyondItsEnd) {
  SupportSchedule s(18, 8);
  GaitState g = single(Support::kLeft, 5);
  g.current_period = 5;
  EXPECT_THROW(s.build(g, 18), InvalidInput);
  g.current_period = 6;
  EXPECT_NO_THROW(s.build(g, 18));
  EXPECT_EQ(s.variable_interval(0).first_sample, 1);  // the swing foot lands at the next sample
  g.current_period = -1;
  EXPECT_THROW(s.build(g, 18), InvalidInput);
  g = single(Support::kLeft, 9);  // a longer period may run past K
  g.current_period = 10;
  EXPECT_NO_THROW(s.build(g, 18));
  EXPECT_EQ(s.variable_interval(0).first_sample, 1);
}

}  // namespace
}  // namespace crowdwalk::walking
