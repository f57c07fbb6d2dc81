// Collision geometry, eq. (9)–(11): inflated radii, predictions, the half-plane and its
// conservativeness over random points; and the failure geometry (collision velocities).
#include <gtest/gtest.h>

#include <cmath>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/collision.hpp"
#include "crowdwalk/crowd/contact.hpp"

namespace crowdwalk::crowd {
namespace {

TEST(Collision, InflatedRadiusIsEquation9) {
  EXPECT_EQ(inflated_radius(0.5, 0.0, 0.0, 1.8), 0.5);
  EXPECT_DOUBLE_EQ(inflated_radius(0.5, 0.15, 0.0, 1.8), 0.65);
  EXPECT_DOUBLE_EQ(inflated_radius(0.5, 0.30, 0.10, 0.0), 0.80);
  EXPECT_DOUBLE_EQ(inflated_radius(0.5, 0.30, 0.10, 1.8), 0.98);
  const PerceivedPerson p{3, Vector2(1, 2), Vector2(-0.5, 0.1), 0.15, 0.05};
  EXPECT_DOUBLE_EQ(inflated_radius(0.5, p, 1.0), 0.70);
}

TEST(Collision, PredictedPositionIsConstantVelocity) {
  const PerceivedPerson p{3, Vector2(4.0, 1.0), Vector2(-0.5, 0.2), 0.0, 0.0};
  EXPECT_EQ(predicted_position(p, 0.0), p.position);
  EXPECT_NEAR((predicted_position(p, 1.8) - Vector2(3.1, 1.36)).norm(), 0.0, 1e-15);
}

TEST(Collision, HalfPlaneOnAHandMadeCase) {
  // Person at (2, 0), reference CoM at the origin, radius 0.5: û = (−1, 0), c_x ≤ 1.5.
  const HalfPlane plane = collision_halfplane(Vector2::Zero(), Vector2(2.0, 0.0), 0.5);
  EXPECT_EQ(plane.normal, Vector2(-1.0, 0.0));
  EXPECT_EQ(plane.offset, -1.5);
  EXPECT_FALSE(plane.degenerate);
  EXPECT_TRUE(plane.contains(Vector2(1.5, 7.0)));
  EXPECT_FALSE(plane.contains(Vector2(1.5 + 1e-12, 0.0)));
  EXPECT_DOUBLE_EQ(plane.margin(Vector2(0.0, 0.0)), 1.5);
}

TEST(Collision, HalfPlaneIsConservativeAndTangent) {
  Random random(2016);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Vector2 person(random.uniform(-5, 5), random.uniform(-5, 5));
    const Vector2 reference = person + random.uniform_in_disc(3.0);
    const double d = random.uniform(0.0, 1.5);
    const HalfPlane plane = collision_halfplane(reference, person, d);
    ASSERT_NEAR(plane.normal.norm(), 1.0, 1e-15);
    // û points from the person toward the reference CoM (eq. 11).
    ASSERT_NEAR(plane.normal.dot(reference - person), (reference - person).norm(), 1e-12);
    // The boundary touches the disc: the point m̂ + d·û has margin 0 and distance d.
    ASSERT_NEAR(plane.margin(person + d * plane.normal), 0.0, 1e-12);
    // The reference itself satisfies the constraint exactly when it is outside the disc.
    if (std::abs((reference - person).norm() - d) > 1e-9) {
      ASSERT_EQ(plane.contains(reference), (reference - person).norm() >= d);
    }
    for (int j = 0; j < 10; ++j) {
      const Vector2 c = person + random.uniform_in_disc(4.0);
      if (plane.contains(c)) {
        ++inside;
        ASSERT_GE((c - person).norm(), d - 1e-12) << "a point of the half-plane is inside the disc";
      } else {
        ++outside;
      }
    }
  }
  // Both sides were exercised (the test could fail).
  EXPECT_GT(inside, 20000);
  EXPECT_GT(outside, 20000);
}

TEST(Collision, DegenerateReferenceUsesTheFallback) {
  const Vector2 person(3.0, 1.0);
  const HalfPlane plane = collision_halfplane(person, person, 0.5);
  EXPECT_TRUE(plane.degenerate);
  EXPECT_EQ(plane.normal, Vector2(-1.0, 0.0));
  EXPECT_DOUBLE_EQ(plane.offset, -3.0 + 0.5);
  const HalfPlane custom = collision_halfplane(person + Vector2(1e-10, 0.0), person, 0.5, Vector2(0.0, 1.0));
  EXPECT_TRUE(custom.degenerate);
  EXPECT_EQ(custom.normal, Vector2(0.0, 1.0));
  EXPECT_DOUBLE_EQ(custom.offset, 1.5);
  // Just above the threshold the true direction is used.
  EXPECT_FALSE(collision_halfplane(person + Vector2(0.0, 2e-9), person, 0.5).degenerate);
}

TEST(Collision, PerceivedPersonOverloadComposesEquations9To11) {
  const PerceivedPerson p{1, Vector2(4.0, 0.5), Vector2(-0.5, 0.1), 0.15, 0.05};
  const Vector2 reference(0.9, 0.0);
  const double t = 1.2;
  const HalfPlane a = collision_halfplane(reference, p, 0.5, t);
  const HalfPlane b = collision_halfplane(reference, predicted_position(p, t), inflated_radius(0.5, 0.15, 0.05, t));
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.offset, b.offset);
}

TEST(Contact, TrueDistance) {
  EXPECT_EQ(true_distance(Vector2(1, 1), Vector2(4, 5)), 5.0);
  EXPECT_EQ(true_distance(Vector2(1, 1), Vector2(1, 1)), 0.0);
}

TEST(Contact, CollisionVelocitySigns) {
  const Vector2 robot = Vector2::Zero();
  const Vector2 person(0.5, 0.0);
  // Robot walking into a person who walks toward it: both positive.
  auto v = collision_velocities(robot, Vector2(0.5, 0.1), person, Vector2(-0.5, 0.2));
  EXPECT_EQ(v.normal, Vector2(1.0, 0.0));
  EXPECT_DOUBLE_EQ(v.robot_velocity, 0.5);
  EXPECT_DOUBLE_EQ(v.person_velocity, 0.5);
  // Robot backing away (negative), person walking away too (negative).
  v = collision_velocities(robot, Vector2(-0.1, 0.0), person, Vector2(0.3, 0.0));
  EXPECT_DOUBLE_EQ(v.robot_velocity, -0.1);
  EXPECT_DOUBLE_EQ(v.person_velocity, -0.3);
  // Standing robot, person coming from the side at 45°.
  v = collision_velocities(Vector2(1, 1), Vector2::Zero(), Vector2(1.3, 1.4), Vector2(-0.3, -0.4));
  EXPECT_EQ(v.robot_velocity, 0.0);
  EXPECT_DOUBLE_EQ(v.person_velocity, 0.5);
  EXPECT_NEAR((v.normal - Vector2(0.6, 0.8)).norm(), 0.0, 1e-15);
  // Motion perpendicular to the contact direction counts as zero.
  v = collision_velocities(robot, Vector2(0.0, 0.4), person, Vector2(0.0, -0.2));
  EXPECT_EQ(v.robot_velocity, 0.0);
  EXPECT_EQ(v.person_velocity, 0.0);
  // Degenerate: n = +x.
  v = collision_velocities(robot, Vector2(0.5, 0.0), robot, Vector2(-0.5, 0.0));
  EXPECT_TRUE(v.degenerate);
  EXPECT_DOUBLE_EQ(v.robot_velocity, 0.5);
  EXPECT_DOUBLE_EQ(v.person_velocity, 0.5);
}

}  // namespace
}  // namespace crowdwalk::crowd
