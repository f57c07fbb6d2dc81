// Validation messages of the walking settings name the field and the expected value.
#include <gtest/gtest.h>

#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/controller_settings.hpp"
#include "crowdwalk/walking/format.hpp"
#include "crowdwalk/walking/robot_settings.hpp"

namespace crowdwalk::walking {
namespace {

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(RobotSettings, DefaultsAreTableOne) {
  const RobotSettings r;
  EXPECT_NO_THROW(r.validate());
  EXPECT_EQ(r.samples_per_step(), 8);
  EXPECT_DOUBLE_EQ(r.foot_half_size().x(), 0.12);
  EXPECT_DOUBLE_EQ(r.foot_half_size().y(), 0.07);
  EXPECT_NEAR(r.omega(), std::sqrt(9.81 / 0.8), 1e-15);
  int fields = 0;
  r.visit([&](const char*, const auto&) { ++fields; });
  EXPECT_EQ(fields, 11);
}

TEST(RobotSettings, MessagesNameTheField) {
  RobotSettings r;
  r.sampling_period = -1;
  EXPECT_EQ(message_of([&] { r.validate(); }), "robot.sampling_period: expected a number > 0, got -1");
  r = {};
  r.step_duration = 0.75;
  EXPECT_EQ(message_of([&] { r.validate(); }),
            "robot.step_duration: expected a multiple of robot.sampling_period (0.1), got 0.75");
  r = {};
  r.max_feet_separation = 0.1;
  EXPECT_EQ(message_of([&] { r.validate(); }),
            "robot.max_feet_separation: expected a number >= robot.feet_separation (0.2), got 0.1");
  r = {};
  r.foot_width = -0.14;
  EXPECT_EQ(message_of([&] { r.validate(); }), "robot.foot_width: expected a number > 0, got -0.14");
  r = {};
  r.leg_polygon_sides = 2;
  EXPECT_EQ(message_of([&] { r.validate(); }), "robot.leg_polygon_sides: expected an integer in [3, 64], got 2");
  r = {};
  r.feet_separation = -0.2;
  EXPECT_EQ(message_of([&] { r.validate("x"); }), "x.feet_separation: expected a number >= 0, got -0.2");
  // 0.3 / 0.1 is not exactly 3 in binary, but within 1e-9.
  r = {};
  r.step_duration = 0.3;
  EXPECT_NO_THROW(r.validate());
}

TEST(ControllerSettings, MessagesNameTheField) {
  const RobotSettings r;
  ControllerSettings c;
  EXPECT_NO_THROW(c.validate(r));
  EXPECT_EQ(c.num_samples(r), 18);
  c.horizon = 1.85;
  EXPECT_EQ(message_of([&] { c.validate(r); }),
            "controller.horizon: expected a multiple of robot.sampling_period (0.1), got 1.85");
  c = {};
  c.horizon = 0;
  EXPECT_EQ(message_of([&] { c.validate(r); }), "controller.horizon: expected a number > 0, got 0");
  c = {};
  c.jerk_weight = 0;
  EXPECT_EQ(message_of([&] { c.validate(r); }), "controller.jerk_weight: expected a number > 0, got 0");
  c = {};
  c.cop_centering_weight = -1;
  EXPECT_EQ(message_of([&] { c.validate(r); }), "controller.cop_centering_weight: expected a number >= 0, got -1");
  c = {};
  c.solver.feasibility_tolerance = 0;
  EXPECT_EQ(message_of([&] { c.validate(r); }).rfind("controller.solver: ", 0), 0u);
  EXPECT_EQ(warm_start_mode_from_string("cold"), WarmStartMode::kCold);
  EXPECT_EQ(warm_start_mode_from_string("shifted_working_set"), WarmStartMode::kShiftedWorkingSet);
  EXPECT_FALSE(warm_start_mode_from_string("warm").has_value());
}

TEST(Format, ShortestRoundTrip) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-1.0), "-1");
  EXPECT_EQ(format_number(1e-6), "1e-06");
  EXPECT_EQ(format_number(kInfinity), "inf");
}

}  // namespace
}  // namespace crowdwalk::walking
