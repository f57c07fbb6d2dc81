#include "crowdwalk/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace crowdwalk {
namespace {

TEST(Random, SameSeedSameStream) {
  Random a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.normal(), b.normal());
}

TEST(Random, UniformMomentsAndRange) {
  Random r(1);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12.0, 0.003);
}

TEST(Random, NormalMoments) {
  Random r(7);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal(1.0, 2.0);
    sum += z;
    sum_sq += z * z;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.03);
  EXPECT_NEAR(sum_sq / n - mean * mean, 4.0, 0.06);
}

TEST(Random, DiscIsAreaUniform) {
  Random r(3);
  int inner = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const Vector2 p = r.uniform_in_disc(2.0);
    ASSERT_LE(p.norm(), 2.0 + 1e-12);
    if (p.norm() <= std::sqrt(2.0)) ++inner;  // half the area
  }
  EXPECT_NEAR(static_cast<double>(inner) / n, 0.5, 0.01);
}

TEST(Random, DerivedSeedsDiffer) {
  EXPECT_NE(derive_seed(1, 0), derive_seed(1, 1));
  EXPECT_NE(derive_seed(1, 0), derive_seed(2, 0));
  EXPECT_EQ(derive_seed(5, 3), derive_seed(5, 3));
}

}  // namespace
}  // namespace crowdwalk
