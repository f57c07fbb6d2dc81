// Rows of the blocks F, S_N, O and of the half-plane block, checked by hand and against an
// independent forward simulation of the decision vector.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/walking/feasibility_block.hpp"
#include "crowdwalk/walking/half_plane_block.hpp"
#include "crowdwalk/walking/objective_block.hpp"
#include "crowdwalk/walking/stop_block.hpp"
#include "crowdwalk/walking/support_polygon.hpp"

namespace crowdwalk::walking {
namespace {

struct Rig {
  RobotSettings robot{};
  ControllerSettings controller{};
  Preview preview{18, 0.1, 0.8, 9.81};
  HorizonProblem problem{robot, controller, preview};
};

// Writes one part of a block into a fresh one-level hierarchy.
lexls::Hierarchy write_part(const Block& block, const HorizonProblem& problem, Index part,
                            std::vector<RowKey>* keys = nullptr) {
  const Index rows = block.num_rows(problem, part);
  const std::vector<Index> sizes{rows};
  lexls::Hierarchy h(problem.num_variables(), sizes);
  std::vector<RowKey> k(static_cast<std::size_t>(rows));
  block.write(problem, part, h, 0, k);
  if (keys != nullptr) *keys = k;
  return h;
}

// Independent forward simulation of a decision vector: CoM state per axis after each sample.
struct Trajectory {
  std::vector<Eigen::Matrix<double, 3, 2>> x;  // x[i] = state at sample i (x[0] the current)
  double h_over_g = 0.8 / 9.81;
  [[nodiscard]] Vector2 com(Index i) const { return x[static_cast<std::size_t>(i)].row(0).transpose(); }
  [[nodiscard]] Vector2 vel(Index i) const { return x[static_cast<std::size_t>(i)].row(1).transpose(); }
  [[nodiscard]] Vector2 cop(Index i) const {
    return com(i) - h_over_g * x[static_cast<std::size_t>(i)].row(2).transpose();
  }
  [[nodiscard]] Vector2 capture(Index i) const { return com(i) + vel(i) / std::sqrt(1.0 / h_over_g); }
};

Trajectory simulate(const HorizonProblem& p, const Vector& X) {
  Trajectory t;
  const double T = p.robot().sampling_period;
  t.x.push_back(p.state().com);
  for (Index j = 0; j < p.num_samples(); ++j) {
    Eigen::Matrix<double, 3, 2> s = t.x.back();
    for (Index a = 0; a < 2; ++a) {
      const double u = X[p.jerk_column(a, j)];
      const double c = s(0, a), v = s(1, a), acc = s(2, a);
      s(0, a) = c + v * T + acc * T * T / 2 + u * T * T * T / 6;
      s(1, a) = v + acc * T + u * T * T / 2;
      s(2, a) = acc + u * T;
    }
    t.x.push_back(s);
  }
  return t;
}

Vector2 footstep(const HorizonProblem& p, const Vector& X, Index v) {
  return {X[p.footstep_column(0, v)], X[p.footstep_column(1, v)]};
}

// Centre of the support of sample i under X.
Vector2 support_centre(const HorizonProblem& p, const Vector& X, Index i) {
  const SupportInterval& s = p.schedule().at_sample(i);
  if (s.is_variable()) return footstep(p, X, s.variable);
  if (s.is_double()) return 0.5 * (s.feet[0].position + s.feet[1].position);
  return s.foot.position;
}

Vector random_x(const HorizonProblem& p, Random& rng) {
  Vector X(p.num_variables());
  for (Index c = 0; c < X.size(); ++c) X[c] = rng.uniform(-3, 3);
  for (Index v = 0; v < p.num_footsteps(); ++v) {
    X[p.footstep_column(0, v)] = rng.uniform(-0.5, 1.5);
    X[p.footstep_column(1, v)] = rng.uniform(-0.4, 0.4);
  }
  return X;
}

RobotState walking_state(Support support, Index phase) {
  RobotState s;
  s.sample = 37;
  s.com.col(0) << 0.9, 0.05, 0.45;  // (c, ċ, c̈) of x
  s.com.col(1) << -0.1, 0.3, 0.6;   // of y
  s.gait.support = support;
  s.gait.phase = phase;
  s.gait.feet[0].position = {1.0, 0.1};    // left
  s.gait.feet[1].position = {0.7, -0.12};  // right
  return s;
}

TEST(FeasibilityBlock, CopRowByHand) {
  Rig s;
  s.problem.set(walking_state(Support::kLeft, 2), {0.5, 0.0}, 18);
  const auto h = write_part(FeasibilityBlock{}, s.problem, 0);  // sample 1
  ASSERT_EQ(h.num_rows(), 2 + 4);
  const double T = 0.1, k = 0.8 / 9.81;
  // p_1x = c + Tċ + (T²/2 − h/g) c̈ + (T³/6 − (h/g)T) u_0x, in [s_x − 0.12, s_x + 0.12].
  const double constant = 0.9 + T * 0.05 + (T * T / 2 - k) * 0.45;
  EXPECT_NEAR(h.A(0, 0), T * T * T / 6 - k * T, 1e-16);
  EXPECT_EQ(h.A.row(0).tail(h.num_variables() - 1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NEAR(h.lower[0], 1.0 - 0.12 - constant, 1e-15);
  EXPECT_NEAR(h.upper[0], 1.0 + 0.12 - constant, 1e-15);
  // y: only u_0y, bounds around the left foot's y = 0.1, half width 0.07.
  const double constant_y = -0.1 + T * 0.3 + (T * T / 2 - k) * 0.6;
  EXPECT_NEAR(h.A(1, s.problem.jerk_column(1, 0)), T * T * T / 6 - k * T, 1e-16);
  EXPECT_NEAR(h.lower[1], 0.1 - 0.07 - constant_y, 1e-15);
  EXPECT_NEAR(h.upper[1], 0.1 + 0.07 - constant_y, 1e-15);
}

TEST(FeasibilityBlock, RowsMeanWhatTheySay) {
  // For random decision vectors, every row of every sample equals its geometric meaning computed
  // by forward simulation.
  Rig s;
  Random rng(7);
  const Index sides = s.robot.leg_polygon_sides;
  const double apothem = 0.30 * std::cos(std::numbers::pi / 8);
  for (const Support support : {Support::kLeft, Support::kRight}) {
    for (Index phase = 0; phase < 8; ++phase) {
      s.problem.set(walking_state(support, phase), {0.5, 0.0}, 18);
      const FeasibilityBlock F;
      for (int trial = 0; trial < 3; ++trial) {
        const Vector X = random_x(s.problem, rng);
        const Trajectory t = simulate(s.problem, X);
        for (Index i = 1; i <= 18; ++i) {
          const auto h = write_part(F, s.problem, i - 1);
          const Vector ax = h.A * X;
          const Vector2 centre = support_centre(s.problem, X, i);
          const Vector2 dp = t.cop(i) - centre;
          // CoP rows: a·X − mid = (p − s)_axis; half width = half foot size.
          EXPECT_NEAR(ax[0] - 0.5 * (h.lower[0] + h.upper[0]), dp.x(), 1e-12);
          EXPECT_NEAR(0.5 * (h.upper[0] - h.lower[0]), 0.12, 1e-12);
          EXPECT_NEAR(ax[1] - 0.5 * (h.lower[1] + h.upper[1]), dp.y(), 1e-12);
          EXPECT_NEAR(0.5 * (h.upper[1] - h.lower[1]), 0.07, 1e-12);
          // Leg rows: n_k·(c − s), half width L cos(π/S).
          const Vector2 dc = t.com(i) - centre;
          for (Index k = 0; k < sides / 2; ++k) {
            const double angle = 2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(sides);
            const Vector2 n(std::cos(angle), std::sin(angle));
            EXPECT_NEAR(ax[2 + k] - 0.5 * (h.lower[2 + k] + h.upper[2 + k]), n.dot(dc), 1e-12);
            EXPECT_NEAR(0.5 * (h.upper[2 + k] - h.lower[2 + k]), apothem, 1e-12);
          }
          // Footstep region rows, when a footstep starts here.
          const SupportInterval& si = s.problem.schedule().at_sample(i);
          const bool starts = si.is_variable() && si.first_sample == i;
          ASSERT_EQ(h.num_rows(), 2 + sides / 2 + (starts ? 2 : 0)) << "sample " << i;
          if (starts) {
            const Vector2 prev = si.variable == 0 ? s.problem.schedule().intervals()[0].foot.position
                                                  : footstep(s.problem, X, si.variable - 1);
            const Vector2 d = footstep(s.problem, X, si.variable) - prev;
            const Index r = 2 + sides / 2;
            // lower ≤ a·X ≤ upper  ⟺  −ℓ ≤ Δx ≤ ℓ and the lateral band on Δy.
            EXPECT_NEAR(ax[r] - h.lower[r], d.x() + 0.5, 1e-12);
            EXPECT_NEAR(h.upper[r] - ax[r], 0.5 - d.x(), 1e-12);
            const double lo = si.kind == Support::kLeft ? 0.2 : -0.4;
            const double up = si.kind == Support::kLeft ? 0.4 : -0.2;
            EXPECT_NEAR(ax[r + 1] - h.lower[r + 1], d.y() - lo, 1e-12);
            EXPECT_NEAR(h.upper[r + 1] - ax[r + 1], up - d.y(), 1e-12);
          }
        }
      }
    }
  }
}

TEST(FeasibilityBlock, FootstepRegionByHand) {
  Rig s;
  s.problem.set(walking_state(Support::kRight, 0), {0.5, 0.0}, 18);  // right foot at (0.7, −0.12)
  ASSERT_EQ(s.problem.num_footsteps(), 2);
  const FeasibilityBlock F;
  const auto h8 = write_part(F, s.problem, 7);  // sample 8: the left foot s₁ lands
  const Index r = h8.num_rows() - 2;
  const Index c0x = s.problem.footstep_column(0, 0), c0y = s.problem.footstep_column(1, 0);
  EXPECT_EQ(h8.A.row(r).cwiseAbs().sum(), 1.0);
  EXPECT_EQ(h8.A(r, c0x), 1.0);
  EXPECT_DOUBLE_EQ(h8.lower[r], 0.7 - 0.5);
  EXPECT_DOUBLE_EQ(h8.upper[r], 0.7 + 0.5);
  EXPECT_EQ(h8.A(r + 1, c0y), 1.0);
  EXPECT_DOUBLE_EQ(h8.lower[r + 1], -0.12 + 0.2);
  EXPECT_DOUBLE_EQ(h8.upper[r + 1], -0.12 + 0.4);
  const auto h16 = write_part(F, s.problem, 15);  // sample 16: the right foot s₂, relative to s₁
  const Index q = h16.num_rows() - 2;
  EXPECT_EQ(h16.A(q + 1, s.problem.footstep_column(1, 1)), 1.0);
  EXPECT_EQ(h16.A(q + 1, c0y), -1.0);
  EXPECT_DOUBLE_EQ(h16.lower[q + 1], -0.4);
  EXPECT_DOUBLE_EQ(h16.upper[q + 1], -0.2);
  EXPECT_EQ(h16.A(q, s.problem.footstep_column(0, 1)), 1.0);
  EXPECT_EQ(h16.A(q, c0x), -1.0);
}

// Puts c_i at `target` (x and y) by the last jerk alone; the others are zero.
Vector reach(const HorizonProblem& p, Index i, const Vector2& target) {
  Vector X = Vector::Zero(p.num_variables());
  const Preview& pv = p.preview();
  for (Index a = 0; a < 2; ++a) {
    const double free = pv.P(Quantity::kPosition).row(i - 1).dot(p.state().com.col(a));
    X[p.jerk_column(a, i - 1)] = (target[a] - free) / pv.U(Quantity::kPosition)(i - 1, i - 1);
  }
  return X;
}

TEST(FeasibilityBlock, LegPolygonIsConservativeAndTight) {
  for (const Index sides : {8, 5, 6, 12}) {
    Rig s;
    s.robot.leg_polygon_sides = sides;
    s.problem.set(walking_state(Support::kLeft, 0), {0.5, 0.0}, 18);
    const Index i = 4;
    const auto h = write_part(FeasibilityBlock{}, s.problem, i - 1);
    const Index first = 2, count = FeasibilityBlock::leg_rows(sides);
    const Vector2 foot(1.0, 0.1);
    const auto leg_ok = [&](const Vector2& c, double tol) {
      const Vector ax = h.A * reach(s.problem, i, c);
      for (Index r = first; r < first + count; ++r) {
        if (ax[r] < h.lower[r] - tol || ax[r] > h.upper[r] + tol) return false;
      }
      return true;
    };
    Random rng(static_cast<std::uint64_t>(sides));
    int inside = 0;
    for (int trial = 0; trial < 4000; ++trial) {
      const Vector2 c = foot + Vector2(rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35));
      if (leg_ok(c, 0.0)) {
        ++inside;
        EXPECT_LE((c - foot).norm(), 0.30 + 1e-12) << "sides " << sides;
      }
    }
    EXPECT_GT(inside, 1000);
    // Inscribed: every vertex (at angles π/S + 2πk/S, distance L) satisfies the rows (tight),
    // and the disc's point along an edge normal does not.
    for (Index k = 0; k < sides; ++k) {
      const double angle = std::numbers::pi * (1.0 + 2.0 * static_cast<double>(k)) / static_cast<double>(sides);
      EXPECT_TRUE(leg_ok(foot + 0.30 * Vector2(std::cos(angle), std::sin(angle)), 1e-9)) << sides << " " << k;
      EXPECT_FALSE(leg_ok(foot + 0.30 * Vector2(std::cos(angle), std::sin(angle)) * 1.001, 1e-9));
      const double normal = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(sides);
      EXPECT_FALSE(leg_ok(foot + 0.30 * Vector2(std::cos(normal), std::sin(normal)), 1e-9));
    }
  }
}

TEST(FeasibilityBlock, DoubleSupportRectangleAtTheStart) {
  Rig s;
  s.problem.set(initial_state(s.robot), {0.5, 0.0}, 18);
  const FeasibilityBlock F;
  for (Index i = 1; i <= 7; ++i) {
    const auto h = write_part(F, s.problem, i - 1);
    ASSERT_EQ(h.num_rows(), 2) << "no leg rows in double support";
    EXPECT_DOUBLE_EQ(h.lower[0], -0.12);
    EXPECT_DOUBLE_EQ(h.upper[0], 0.12);
    EXPECT_DOUBLE_EQ(h.lower[1], -0.17);
    EXPECT_DOUBLE_EQ(h.upper[1], 0.17);
  }
  EXPECT_EQ(F.num_rows(s.problem, 7), 6);       // sample 8: right foot, CoP + leg
  EXPECT_EQ(F.num_rows(s.problem, 15), 6 + 2);  // sample 16: the left foot s₁ lands
}

// Exact membership in the hull of two equal axis-aligned rectangles: some λ ∈ [0, 1] puts
// p − (a + λd) in the rectangle.
bool in_hull(const Vector2& p, const Vector2& a, const Vector2& b, const Vector2& half) {
  double lo = 0.0, hi = 1.0;
  for (Index k = 0; k < 2; ++k) {
    const double d = b[k] - a[k], r = p[k] - a[k];
    if (std::abs(d) < 1e-15) {
      if (std::abs(r) > half[k]) return false;
      continue;
    }
    double l1 = (r - half[k]) / d, l2 = (r + half[k]) / d;
    if (l1 > l2) std::swap(l1, l2);
    lo = std::max(lo, l1);
    hi = std::min(hi, l2);
  }
  return lo <= hi;
}

TEST(SupportPolygon, DoubleSupportHullIsExact) {
  const Vector2 half(0.12, 0.07);
  Random rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    Foot a, b;
    a.position = {rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)};
    b.position = a.position + Vector2(rng.uniform(-0.5, 0.5), rng.uniform(-0.4, 0.4));
    if (trial == 0) b.position = a.position + Vector2(0.0, 0.3);  // aligned: 2 strips
    const SupportPolygon poly = double_support_polygon(a, b, half);
    if (trial == 0) {
      EXPECT_EQ(poly.num_strips, 2);
    }
    for (int k = 0; k < 400; ++k) {
      const Vector2 p = 0.5 * (a.position + b.position) + Vector2(rng.uniform(-0.6, 0.6), rng.uniform(-0.5, 0.5));
      double margin = -kInfinity;  // unclipped: max_r |u_r·(p − centre)| − w_r
      for (Index r = 0; r < poly.num_strips; ++r) {
        const auto q = static_cast<std::size_t>(r);
        margin = std::max(margin, std::abs(poly.normal[q].dot(p - poly.centre)) - poly.half_width[q]);
      }
      if (std::abs(margin) < 1e-12) continue;  // on the boundary, to rounding
      EXPECT_EQ(margin < 0.0, in_hull(p, a.position, b.position, half)) << "trial " << trial;
    }
    // Every corner of both feet is inside, and the far corners are on the boundary.
    for (const Foot& f : {a, b}) {
      for (const double sx : {-1.0, 1.0}) {
        for (const double sy : {-1.0, 1.0}) {
          EXPECT_LE(poly.violation(f.position + Vector2(sx * half.x(), sy * half.y())), 1e-15);
        }
      }
    }
  }
}

TEST(StopBlock, CapturePointRows) {
  Rig s;
  Random rng(11);
  for (Index phase = 0; phase < 8; ++phase) {
    s.problem.set(walking_state(Support::kRight, phase), {0.5, 0.0}, 18);
    const auto h = write_part(StopBlock{}, s.problem, 0);
    ASSERT_EQ(h.num_rows(), 2);
    const Vector X = random_x(s.problem, rng);
    const Trajectory t = simulate(s.problem, X);
    const Vector2 d = t.capture(18) - support_centre(s.problem, X, 18);
    const Vector ax = h.A * X;
    EXPECT_NEAR(ax[0] - 0.5 * (h.lower[0] + h.upper[0]), d.x(), 1e-12);
    EXPECT_NEAR(ax[1] - 0.5 * (h.lower[1] + h.upper[1]), d.y(), 1e-12);
    EXPECT_NEAR(h.upper[0] - h.lower[0], 0.24, 1e-12);
    EXPECT_NEAR(h.upper[1] - h.lower[1], 0.14, 1e-12);
  }
}

TEST(ObjectiveBlock, WeightedRows) {
  Rig s;
  s.controller.velocity_weight = 4.0;
  s.controller.cop_centering_weight = 0.25;
  s.controller.jerk_weight = 1e-4;
  s.problem.set(walking_state(Support::kLeft, 5), {0.4, -0.1}, 18);
  std::vector<RowKey> keys;
  const auto h = write_part(ObjectiveBlock{}, s.problem, 0, &keys);
  ASSERT_EQ(h.num_rows(), 6 * 18);
  Random rng(5);
  const Vector X = random_x(s.problem, rng);
  const Trajectory t = simulate(s.problem, X);
  const Vector ax = h.A * X;
  for (Index i = 1; i <= 18; ++i) {
    const Index r = 4 * (i - 1);
    const Vector2 centre = support_centre(s.problem, X, i);
    EXPECT_EQ(h.lower[r], h.upper[r]);
    EXPECT_NEAR(ax[r] - h.lower[r], 2.0 * (t.vel(i).x() - 0.4), 1e-12);
    EXPECT_NEAR(ax[r + 1] - h.lower[r + 1], 0.5 * (t.cop(i).x() - centre.x()), 1e-12);
    EXPECT_NEAR(ax[r + 2] - h.lower[r + 2], 2.0 * (t.vel(i).y() + 0.1), 1e-12);
    EXPECT_NEAR(ax[r + 3] - h.lower[r + 3], 0.5 * (t.cop(i).y() - centre.y()), 1e-12);
  }
  for (Index j = 0; j < 36; ++j) {
    const Index r = 72 + j;
    EXPECT_NEAR(ax[r], 0.01 * X[j], 1e-15);
    EXPECT_EQ(h.lower[r], 0.0);
  }
  // Keys are unique.
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
}

TEST(HalfPlaneBlock, HandMadeWall) {
  // A wall at x = 1.2 in front of the robot: −c_x ≥ −1.2, at samples 3 and 10 (two planes at 10).
  Rig s;
  s.problem.set(walking_state(Support::kLeft, 0), {0.5, 0.0}, 18);
  HalfPlaneBlock wall(18);
  wall.add(3, {-1.0, 0.0}, -1.2, 7);
  wall.add(10, {-1.0, 0.0}, -1.2, 7);
  wall.add(10, {0.0, 1.0}, -0.5, 9);  // c_y ≥ −0.5
  EXPECT_EQ(wall.num_parts(s.problem), 18);
  EXPECT_EQ(wall.num_rows(s.problem, 0), 0);
  EXPECT_EQ(wall.num_rows(s.problem, 2), 1);
  EXPECT_EQ(wall.num_rows(s.problem, 9), 2);
  Random rng(9);
  const Vector X = random_x(s.problem, rng);
  const Trajectory t = simulate(s.problem, X);
  const auto h3 = write_part(wall, s.problem, 2);
  EXPECT_NEAR((h3.A * X)[0] - h3.lower[0], -t.com(3).x() + 1.2, 1e-12);
  EXPECT_EQ(h3.upper[0], kInfinity);
  // By hand: the coefficient of u_0x in −c_3x is −T³(1 + 3·2 + 3·4)/6.
  EXPECT_NEAR(h3.A(0, 0), -0.001 * 19.0 / 6.0, 1e-16);
  const auto h10 = write_part(wall, s.problem, 9);
  EXPECT_NEAR((h10.A * X)[1] - h10.lower[1], t.com(10).y() + 0.5, 1e-12);
  // A point behind the wall satisfies the row, one beyond it does not.
  const Vector inside = reach(s.problem, 3, {1.1, 0.0});
  const Vector beyond = reach(s.problem, 3, {1.3, 0.0});
  EXPECT_GE((h3.A * inside)[0], h3.lower[0]);
  EXPECT_LT((h3.A * beyond)[0], h3.lower[0]);
  wall.clear();
  EXPECT_EQ(wall.num_rows(s.problem, 9), 0);
  EXPECT_THROW(wall.add(19, {1.0, 0.0}, 0.0, 1), InvalidInput);
  EXPECT_THROW(wall.add(1, {0.0, 0.0}, 0.0, 1), InvalidInput);
}

}  // namespace
}  // namespace crowdwalk::walking
