// The reference velocity schedule: step, linear and polar interpolation between keyframes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/sim/reference_schedule.hpp"

namespace crowdwalk::sim {
namespace {

TEST(ReferenceSchedule, ConstantStepLinearPolar) {
  EXPECT_EQ(ReferenceSchedule(Vector2(0.5, 0.0)).at(7.0), Vector2(0.5, 0.0));
  const ReferenceSchedule s({{1.0, {0.5, 0.0}},
                             {3.0, {0.0, 0.0}, Interpolation::kStep},
                             {5.0, {0.2, 0.4}, Interpolation::kLinear},
                             {6.0, {0.5, 0.0}},
                             {10.0, {0.0, 0.5}, Interpolation::kPolar}});
  EXPECT_EQ(s.at(0.0), Vector2(0.5, 0.0));    // before the first keyframe
  EXPECT_EQ(s.at(2.999), Vector2(0.5, 0.0));  // step: the previous value until the keyframe
  EXPECT_EQ(s.at(3.0), Vector2(0.0, 0.0));
  EXPECT_NEAR((s.at(4.0) - Vector2(0.1, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_EQ(s.at(5.5), Vector2(0.2, 0.4));  // step to (0.5, 0) at 6
  for (double t = 6.0; t <= 10.0; t += 0.25) {
    const Vector2 v = s.at(t);
    EXPECT_NEAR(v.norm(), 0.5, 1e-12) << t;  // a turn keeps the speed
    EXPECT_NEAR(std::atan2(v.y(), v.x()), (t - 6.0) / 4.0 * std::numbers::pi / 2.0, 1e-12) << t;
  }
  EXPECT_EQ(s.at(100.0), Vector2(0.0, 0.5));
}

TEST(ReferenceSchedule, PolarToZeroKeepsTheHeading) {
  const ReferenceSchedule s({{0.0, {0.0, 0.4}}, {2.0, {0.0, 0.0}, Interpolation::kPolar}});
  EXPECT_NEAR((s.at(1.0) - Vector2(0.0, 0.2)).norm(), 0.0, 1e-15);
}

TEST(ReferenceSchedule, RejectsBadKeyframes) {
  try {
    const ReferenceSchedule s({{2.0, {0.5, 0.0}}, {1.0, {0.0, 0.0}}}, "simulation.reference_velocity");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(),
                 "simulation.reference_velocity[1].time: expected a time >= the previous keyframe's (2), got 1");
  }
  EXPECT_THROW(ReferenceSchedule(std::vector<VelocityKeyframe>{}), InvalidInput);
  EXPECT_THROW(ReferenceSchedule({{-1.0, {0.5, 0.0}}}), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::sim
