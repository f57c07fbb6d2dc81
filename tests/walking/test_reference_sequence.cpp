// Our hierarchies against tests/data/mpc-sequence, written by an independent model of the
// same formulation while walking through a crowd: for each of the 40 cycles, the rows of F, S_N
// and O must match (the crowd's C rows, which sit between F and S_N in level 1, are skipped).
// The matrix A does not depend on the state; the bounds do, so the state of each cycle (CoM per
// axis and the support foot) is fitted to the reference bounds by least squares, and the fit must
// be exact to the file's 12 significant digits.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"
#include "test_data.hpp"

namespace crowdwalk::walking {
namespace {

// The gait of cycle k of the reference (start from rest in double support, right foot first).
GaitState reference_gait(Index k) {
  GaitState g;
  g.feet[0].position = {0.0, 0.1};
  g.feet[1].position = {0.0, -0.1};
  g.phase = k % 8;
  if (k < 8) {
    g.support = Support::kDouble;
  } else {
    g.support = ((k - 8) / 8) % 2 == 0 ? Support::kRight : Support::kLeft;
  }
  return g;
}

// The rows of ours that the reference shares: (our row, reference row) pairs.
struct RowMap {
  std::vector<std::pair<Index, Index>> pairs;
};

RowMap map_rows(const WalkingMpc& mpc, const lexls::Hierarchy& ref) {
  const lexls::Hierarchy& ours = mpc.hierarchy();
  RowMap map;
  // Level 0: ours = [F | S_N]; reference = [F | C | S_N].
  const Index f_rows = mpc.part_rows(0, 0).back() - mpc.part_rows(0, 0).front();
  const Index s_rows = ours.level_size(0) - f_rows;
  for (Index r = 0; r < f_rows; ++r) map.pairs.emplace_back(r, r);
  for (Index r = 0; r < s_rows; ++r) {
    map.pairs.emplace_back(f_rows + r, ref.level_end(0) - s_rows + r);
  }
  // Level 1: O, row for row.
  for (Index r = 0; r < ours.level_size(1); ++r)
    map.pairs.emplace_back(ours.level_begin(1) + r, ref.level_begin(1) + r);
  return map;
}

// All finite bounds of the mapped rows, ours (in map order) — a function of the state.
Vector mapped_bounds(const lexls::Hierarchy& h, const RowMap& map, bool ours) {
  Vector b(2 * static_cast<Index>(map.pairs.size()));
  Index k = 0;
  for (const auto& [o, r] : map.pairs) {
    const Index row = ours ? o : r;
    b[k++] = h.lower[row];
    b[k++] = h.upper[row];
  }
  return b;
}

TEST(ReferenceSequence, RowsOfFStopAndObjectivesMatch) {
  const auto dir = ::crowdwalk::testing::repository_path("tests/data/mpc-sequence");
  const RobotSettings robot;
  const ControllerSettings controller;
  WalkingMpc mpc(robot, controller);
  const Vector2 reference(0.5, 0.0);
  int compared = 0;
  for (Index k = 0; k < 40; ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "emergency-stop-%03d.dat", static_cast<int>(k));
    const lexls::LexlsProblem file = lexls::read_lexls(dir / name);
    const lexls::Hierarchy& ref = file.hierarchy;
    ASSERT_EQ(ref.num_levels(), 2);

    // θ = (c, ċ, c̈)_x, (c, ċ, c̈)_y and, in single support, the support foot (x, y).
    const GaitState gait = reference_gait(k);
    const bool single = gait.support != Support::kDouble;
    const Index dims = single ? 8 : 6;
    const auto state_of = [&](const Vector& theta) {
      RobotState s;
      s.sample = k;
      s.gait = gait;
      for (Index a = 0; a < 2; ++a) s.com.col(a) = theta.segment<3>(3 * a);
      if (single) {
        const Side side = gait.support == Support::kLeft ? Side::kLeft : Side::kRight;
        s.gait.foot(side).position = theta.segment<2>(6);
      }
      return s;
    };

    mpc.build(state_of(Vector::Zero(dims)), reference);
    const lexls::Hierarchy& ours = mpc.hierarchy();
    ASSERT_EQ(ours.num_variables(), ref.num_variables()) << "cycle " << k;
    ASSERT_EQ(ours.level_size(1), ref.level_size(1)) << "cycle " << k;
    ASSERT_LE(ours.level_size(0), ref.level_size(0)) << "cycle " << k;
    const RowMap map = map_rows(mpc, ref);

    // A, row by row (the reference writes 12 significant digits).
    for (const auto& [o, r] : map.pairs) {
      for (Index c = 0; c < ours.num_variables(); ++c) {
        ASSERT_NEAR(ours.A(o, c), ref.A(r, c), 1e-11 * std::max(1.0, std::abs(ref.A(r, c))))
            << "cycle " << k << ", our row " << o << ", reference row " << r << ", column " << c;
      }
    }

    // Bounds: affine in θ; fit θ, then compare.
    const Vector b0 = mapped_bounds(ours, map, true);
    const Vector b_ref = mapped_bounds(ref, map, false);
    Matrix J(b0.size(), dims);
    for (Index d = 0; d < dims; ++d) {
      mpc.build(state_of(Vector::Unit(dims, d)), reference);
      J.col(d) = mapped_bounds(mpc.hierarchy(), map, true) - b0;
    }
    std::vector<Index> finite;
    for (Index i = 0; i < b0.size(); ++i) {
      ASSERT_EQ(std::isinf(b0[i]), std::isinf(b_ref[i])) << "cycle " << k << ", bound " << i;
      if (!std::isinf(b0[i])) finite.push_back(i);
    }
    Matrix Jf(static_cast<Index>(finite.size()), dims);
    Vector rf(static_cast<Index>(finite.size()));
    for (std::size_t i = 0; i < finite.size(); ++i) {
      Jf.row(static_cast<Index>(i)) = J.row(finite[i]);
      rf[static_cast<Index>(i)] = b_ref[finite[i]] - b0[finite[i]];
    }
    const Vector theta = Jf.colPivHouseholderQr().solve(rf);
    if (k == 0) {
      EXPECT_LT(theta.norm(), 1e-10) << "cycle 0 starts from rest at the origin";
    }
    mpc.build(state_of(theta), reference);
    const Vector b = mapped_bounds(mpc.hierarchy(), map, true);
    for (const Index i : finite) {
      EXPECT_NEAR(b[i], b_ref[i], 1e-10 * std::max(1.0, std::abs(b_ref[i])))
          << "cycle " << k << ", bound " << i << " of the mapped rows";
    }
    ++compared;
  }
  EXPECT_EQ(compared, 40);
}

// Hierarchy 3 of the same sequence puts F_i in level i: our per-sample parts must be those rows.
TEST(ReferenceSequence, PerSampleFeasibilityPartsMatchHierarchyThree) {
  const auto dir = ::crowdwalk::testing::repository_path("tests/data/mpc-sequence");
  const RobotSettings robot;
  const ControllerSettings controller;
  WalkingMpc mpc(robot, controller);
  for (const Index k : {0, 7, 14, 23}) {
    char name[64];
    std::snprintf(name, sizeof name, "relaxed-all-%03d.dat", static_cast<int>(k));
    const lexls::LexlsProblem file = lexls::read_lexls(dir / name);
    const lexls::Hierarchy& ref = file.hierarchy;
    ASSERT_EQ(ref.num_levels(), 20);
    RobotState s;
    s.sample = k;
    s.gait = reference_gait(k);
    mpc.build(s, {0.5, 0.0});
    const auto& parts = mpc.part_rows(0, 0);
    ASSERT_EQ(parts.size(), 19u);
    for (Index i = 0; i < 18; ++i) {
      const Index begin = parts[static_cast<std::size_t>(i)];
      const Index rows = parts[static_cast<std::size_t>(i) + 1] - begin;
      ASSERT_LE(rows, ref.level_size(i)) << "cycle " << k << ", sample " << i + 1;
      for (Index r = 0; r < rows; ++r) {
        for (Index c = 0; c < ref.num_variables(); ++c) {
          ASSERT_NEAR(mpc.hierarchy().A(begin + r, c), ref.A(ref.level_begin(i) + r, c), 1e-11)
              << "cycle " << k << ", sample " << i + 1 << ", row " << r;
        }
      }
    }
  }
}

}  // namespace
}  // namespace crowdwalk::walking
