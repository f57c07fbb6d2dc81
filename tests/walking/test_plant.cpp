// The plant: exact integration, support switches under fixed timing, standing mode.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/preview.hpp"

namespace crowdwalk::walking {
namespace {

TEST(Plant, IntegrationMatchesPreview) {
  const RobotSettings robot;
  Plant plant(robot);
  RobotState s = initial_state(robot);
  s.com << 0.1, -0.05, 0.3, 0.02, 1.0, -0.7;
  plant.reset(s);
  const Preview preview(18, robot.sampling_period, robot.com_height, robot.gravity);
  Random rng(1);
  Eigen::Matrix<double, 18, 2> u;
  for (Index j = 0; j < 18; ++j) u.row(j) << rng.uniform(-5, 5), rng.uniform(-5, 5);
  for (Index i = 1; i <= 18; ++i) {
    plant.advance(u.row(i - 1).transpose(), Foot{});
    for (Index a = 0; a < 2; ++a) {
      for (const auto& [q, row] :
           {std::pair{Quantity::kPosition, 0}, {Quantity::kVelocity, 1}, {Quantity::kAcceleration, 2}}) {
        const double predicted = preview.P(q).row(i - 1).dot(s.com.col(a)) + preview.U(q).row(i - 1).dot(u.col(a));
        EXPECT_NEAR(plant.state().com(row, a), predicted, 1e-12);
      }
      const double cop =
          preview.P(Quantity::kCop).row(i - 1).dot(s.com.col(a)) + preview.U(Quantity::kCop).row(i - 1).dot(u.col(a));
      EXPECT_NEAR(plant.cop()[a], cop, 1e-12);
    }
  }
  EXPECT_EQ(plant.state().sample, 18);
  EXPECT_NEAR(plant.time(), 1.8, 1e-12);
}

TEST(Plant, SupportSwitchesAtStepBoundaries) {
  const RobotSettings robot;
  Plant plant(robot);
  EXPECT_EQ(plant.state().gait.support, Support::kDouble);
  Foot landing_left;
  landing_left.position = {0.3, 0.12};
  Foot landing_right;
  landing_right.position = {0.6, -0.1};
  for (Index k = 1; k <= 24; ++k) {
    plant.advance({0.0, 0.0}, k <= 16 ? landing_left : landing_right);
    const GaitState& g = plant.state().gait;
    EXPECT_EQ(g.phase, k % 8);
    if (k < 8)
      EXPECT_EQ(g.support, Support::kDouble);
    else if (k < 16 || k == 24)
      EXPECT_EQ(g.support, Support::kRight);
    else
      EXPECT_EQ(g.support, Support::kLeft);
  }
  EXPECT_EQ(plant.state().gait.support, Support::kRight);  // sample 24: the right foot landed
  EXPECT_EQ(plant.state().gait.foot(Side::kLeft).position, landing_left.position);
  EXPECT_EQ(plant.state().gait.foot(Side::kRight).position, landing_right.position);
  EXPECT_EQ(plant.steps_taken(), 2);
  EXPECT_EQ(plant.support_centre(), landing_right.position);
}

TEST(Plant, CheckMeasuresCopAndLeg) {
  const RobotSettings robot;
  Plant plant(robot);
  RobotState s = initial_state(robot);
  s.gait.support = Support::kLeft;  // left foot at (0, 0.1)
  s.com.row(0) << 0.0, 0.1;
  s.com.row(2) << -9.81 / 0.8 * 0.15, 0.0;  // CoP at x = 0.15: 0.03 beyond the toe
  plant.reset(s);
  EXPECT_NEAR(plant.check().cop_violation, 0.03, 1e-12);
  EXPECT_EQ(plant.check().leg_excess, 0.0);
  s.com.row(0) << 0.35, 0.1;
  s.com.row(2) << 9.81 / 0.8 * 0.35, 0.0;  // CoP back on the foot centre, CoM 0.35 away
  plant.reset(s);
  EXPECT_NEAR(plant.check().cop_violation, 0.0, 1e-12);
  EXPECT_NEAR(plant.check().leg_excess, 0.05, 1e-12);
  EXPECT_FALSE(plant.check().feasible(1e-3));
}

TEST(Plant, StandingHoldsTheCapturePointAndComesToRest) {
  const RobotSettings robot;
  Plant plant(robot);
  RobotState s = initial_state(robot);
  s.gait.support = Support::kLeft;
  s.gait.phase = 5;
  s.com.row(0) << -0.05, 0.06;  // moving towards the left foot centre (0, 0.1)
  s.com.row(1) << 0.1, 0.05;
  s.com.row(2) << 0.2, -0.1;
  plant.reset(s);
  const Vector2 xi = plant.capture_point();
  ASSERT_TRUE(plant.support_polygon().contains(xi));
  plant.stand();
  EXPECT_TRUE(plant.standing());
  EXPECT_EQ(plant.cop(), xi);
  EXPECT_THROW(plant.advance({0.0, 0.0}, Foot{}), std::logic_error);
  for (int k = 0; k < 30; ++k) {
    plant.advance_standing();
    EXPECT_EQ(plant.state().gait.phase, 5);                 // timing paused
    EXPECT_LE((plant.capture_point() - xi).norm(), 1e-12);  // ξ stays at the held CoP
    EXPECT_TRUE(plant.check().feasible(0.0));
  }
  EXPECT_LT(plant.state().com_velocity().norm(), 1e-3);
  EXPECT_LT((plant.state().com_position() - xi).norm(), 1e-3);
  EXPECT_NEAR(plant.time(), 3.0, 1e-12);
  // Exact pendulum: e(t) = e0 e^{−ωt} since ξ is held.
  const double decay = std::exp(-robot.omega() * 3.0);
  EXPECT_NEAR(plant.state().com(0, 0), xi.x() + (-0.05 - xi.x()) * decay, 1e-12);
  plant.resume();
  EXPECT_FALSE(plant.standing());
  EXPECT_EQ(plant.state().gait.support, Support::kDouble);
  EXPECT_EQ(plant.state().gait.phase, 0);
  EXPECT_EQ(plant.state().gait.first_support, Side::kLeft);
  EXPECT_THROW(plant.advance_standing(), std::logic_error);
  plant.advance({0.0, 0.0}, Foot{});
  EXPECT_EQ(plant.state().gait.phase, 1);
}

// Regression: the divergent mode used to be propagated with cosh/sinh, so its rounding grew by
// e^{ωT} ≈ 1.42 per period and a standing robot fell after ~10–12 s. Standing 60 s must keep the
// CoM and the capture point on the held CoP.
TEST(Plant, StandingSixtySecondsStaysOnTheCapturePoint) {
  const RobotSettings robot;
  Plant plant(robot);
  RobotState s = initial_state(robot);
  s.gait.support = Support::kRight;
  s.gait.phase = 3;
  s.com.row(0) << 0.013, -0.071;  // near the right foot centre (0, −0.1), moving
  s.com.row(1) << 0.07, -0.03;
  s.com.row(2) << -0.1, 0.3;
  plant.reset(s);
  const Vector2 xi = plant.capture_point();
  ASSERT_TRUE(plant.support_polygon().contains(xi));
  plant.stand();
  const auto cycles = static_cast<int>(std::lround(60.0 / robot.sampling_period));
  double worst = 0.0;
  for (int k = 0; k < cycles; ++k) {
    plant.advance_standing();
    worst = std::max(worst, (plant.capture_point() - xi).norm());
    ASSERT_TRUE(plant.check().feasible(0.0)) << "at t = " << plant.time();
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE((plant.state().com_position() - xi).norm(), 1e-9);
  EXPECT_LE(plant.state().com_velocity().norm(), 1e-9);
  EXPECT_EQ(plant.cop(), xi);
}

}  // namespace
}  // namespace crowdwalk::walking
