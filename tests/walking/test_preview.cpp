// Preview matrices against an independent forward simulation of the plant.
#include <gtest/gtest.h>

#include <cmath>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/walking/preview.hpp"

namespace crowdwalk::walking {
namespace {

struct Sim {
  double c, v, a;
};

// One period of constant jerk u, written from the polynomial c(t) = c + v t + a t²/2 + u t³/6.
Sim integrate(Sim s, double u, double T) {
  return {s.c + s.v * T + s.a * T * T / 2.0 + u * T * T * T / 6.0, s.v + s.a * T + u * T * T / 2.0, s.a + u * T};
}

double value(Quantity q, const Sim& s, double h, double g) {
  switch (q) {
    case Quantity::kPosition:
      return s.c;
    case Quantity::kVelocity:
      return s.v;
    case Quantity::kAcceleration:
      return s.a;
    case Quantity::kCop:
      return s.c - h / g * s.a;
    case Quantity::kCapturePoint:
      return s.c + s.v / std::sqrt(g / h);
  }
  return NAN;
}

TEST(Preview, MatchesForwardSimulation) {
  const double h = 0.80, g = 9.81;
  Random rng(42);
  for (const Index N : {1, 5, 18, 26}) {
    for (const double T : {0.1, 0.05}) {
      const Preview preview(N, T, h, g);
      for (int trial = 0; trial < 20; ++trial) {
        const AxisState x0(rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-3, 3));
        Vector u(N);
        for (Index j = 0; j < N; ++j) u[j] = rng.uniform(-20, 20);
        Sim s{x0[0], x0[1], x0[2]};
        for (Index i = 1; i <= N; ++i) {
          s = integrate(s, u[i - 1], T);
          for (const Quantity q : kAllQuantities) {
            const double predicted = preview.P(q).row(i - 1).dot(x0) + preview.U(q).row(i - 1).dot(u);
            const double expected = value(q, s, h, g);
            EXPECT_NEAR(predicted, expected, 1e-12 * std::max(1.0, std::abs(expected)))
                << "N " << N << " T " << T << " sample " << i << " quantity " << static_cast<int>(q);
          }
        }
      }
    }
  }
}

TEST(Preview, ToeplitzLowerTriangularAndPrefix) {
  const Preview long_preview(18, 0.1, 0.8, 9.81);
  const Preview short_preview(7, 0.1, 0.8, 9.81);
  for (const Quantity q : kAllQuantities) {
    const RowMatrix& U = long_preview.U(q);
    for (Index i = 0; i < 18; ++i) {
      for (Index j = 0; j < 18; ++j) {
        if (j > i) {
          EXPECT_EQ(U(i, j), 0.0);
        }
        if (i > 0 && j > 0) {
          EXPECT_DOUBLE_EQ(U(i, j), U(i - 1, j - 1));
        }
      }
    }
    EXPECT_EQ(RowMatrix(U.topLeftCorner(7, 7)), short_preview.U(q));
    EXPECT_EQ(RowMatrix(long_preview.P(q).topRows(7)), short_preview.P(q));
  }
}

TEST(Preview, TransitionIsExact) {
  // A and B against the same forward simulation.
  const double T = 0.1;
  const Eigen::Matrix3d A = transition_matrix(T);
  const Eigen::Vector3d B = input_vector(T);
  const Eigen::Vector3d x(0.3, -0.2, 1.5);
  const Eigen::Vector3d next = A * x + B * 4.0;
  const Sim s = integrate({0.3, -0.2, 1.5}, 4.0, T);
  EXPECT_NEAR(next[0], s.c, 1e-15);
  EXPECT_NEAR(next[1], s.v, 1e-15);
  EXPECT_NEAR(next[2], s.a, 1e-15);
  // The first CoP coefficient of the paper set-up (as in the shared MPC sequence).
  const Preview preview(18, 0.1, 0.8, 9.81);
  EXPECT_NEAR(preview.U(Quantity::kCop)(0, 0), 0.1 * 0.1 * 0.1 / 6.0 - 0.8 / 9.81 * 0.1, 1e-16);
  EXPECT_NEAR(preview.U(Quantity::kVelocity)(7, 0), 0.075, 1e-15);
}

TEST(Preview, RejectsBadArguments) {
  EXPECT_THROW(Preview(0, 0.1, 0.8, 9.81), InvalidInput);
  EXPECT_THROW(Preview(18, -0.1, 0.8, 9.81), InvalidInput);
  EXPECT_THROW(Preview(18, 0.1, 0.0, 9.81), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::walking
