// Tests of the test oracles themselves (tests/lexls/oracle.hpp): hand-solved problems, planted
// problems with known optima, and the two oracles against each other. None of this uses the
// solver under test, so a solver failure elsewhere can be trusted to be the solver's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "oracle.hpp"
#include "random_hierarchy.hpp"

namespace crowdwalk::lexls {
namespace {

using oracle::cascade;
using oracle::certify;
using oracle::compare_lexicographic;
using oracle::enumerate_active_sets;

/// A small hierarchy written by hand: rows as {level, a, lower, upper}.
struct HandRow {
  Index level;
  std::vector<double> a;
  double lower, upper;
};

Hierarchy make(Index n, Index levels, const std::vector<HandRow>& rows) {
  std::vector<Index> sizes(static_cast<std::size_t>(levels), 0);
  for (const HandRow& r : rows) ++sizes[static_cast<std::size_t>(r.level)];
  Hierarchy h(n, sizes);
  std::vector<Index> next(static_cast<std::size_t>(levels));
  for (Index j = 0; j < levels; ++j) next[static_cast<std::size_t>(j)] = h.level_begin(j);
  for (const HandRow& r : rows) {
    Vector a = Eigen::Map<const Vector>(r.a.data(), n);
    h.set_row(next[static_cast<std::size_t>(r.level)]++, a, r.lower, r.upper);
  }
  return h;
}

constexpr double inf = kInfinity;

struct HandCase {
  const char* name;
  Hierarchy h;
  std::vector<double> expected;  // per-level optimum, solved on paper
};

std::vector<HandCase> hand_cases() {
  std::vector<HandCase> cases;
  // a·x = 1 and a·x = 3 in one level: x = 2, v = ∓1, ‖v‖² = 2.
  cases.push_back({"two equalities on one direction", make(1, 1, {{0, {1}, 1, 1}, {0, {1}, 3, 3}}), {2.0}});
  // Weighted: (2x − 2)² + (x − 3)² is least at x = 1.4: 0.64 + 2.56.
  cases.push_back({"weighted conflict", make(1, 1, {{0, {2}, 2, 2}, {0, {1}, 3, 3}}), {3.2}});
  // A box, then an equality outside it: x = (1, 1), v = 1.
  cases.push_back({"box then conflicting equality",
                   make(2, 2, {{0, {1, 0}, 0, 1}, {0, {0, 1}, 0, 1}, {1, {1, 1}, 3, 3}}), {0.0, 1.0}});
  // An upper bound and an equality in the same level: (x−1)²₊ + (x−3)² least at x = 2.
  cases.push_back({"bound and equality in one level", make(2, 2, {{0, {1, 0}, -inf, 1}, {0, {1, 0}, 3, 3}, {1, {0, 1}, 5, 5}}),
                   {2.0, 0.0}});
  // Two conflicting inequalities: x1+x2 = 3, both violated by 1; then x1−x2 = 1 is free; then
  // x1 = 0 is beaten by the two rows above: x = (2, 1), v = 2.
  cases.push_back({"violated inequalities become equalities",
                   make(2, 3, {{0, {1, 1}, 4, inf}, {0, {1, 1}, -inf, 2}, {1, {1, -1}, 1, 1}, {2, {1, 0}, 0, 0}}),
                   {2.0, 0.0, 4.0}});
  // x ≥ 1, then x = 0 (violated, v = 1, so x = 1 from now on), then x = 5: v = 4.
  cases.push_back({"violated row is held", make(1, 3, {{0, {1}, 1, inf}, {1, {1}, 0, 0}, {2, {1}, 5, 5}}), {0.0, 1.0, 16.0}});
  // x ≥ 1, then x ≥ 2 (satisfied: stays an inequality), then x = 5: satisfied.
  cases.push_back({"satisfied inequality stays an inequality",
                   make(1, 3, {{0, {1}, 1, inf}, {1, {1}, 2, inf}, {2, {1}, 5, 5}}), {0.0, 0.0, 0.0}});
  // x ≥ 1, then x = 3 (satisfied, an equality: x = 3 from now on), then x = 5: v = 2.
  cases.push_back({"satisfied equality is held", make(1, 3, {{0, {1}, 1, inf}, {1, {1}, 3, 3}, {2, {1}, 5, 5}}),
                   {0.0, 0.0, 4.0}});
  // Triangle x1 + x2 ≤ 1, x ≥ 0; then x = (2, 2): projection (0.5, 0.5), ‖v‖² = 2·1.5².
  cases.push_back({"projection on a triangle",
                   make(2, 2, {{0, {1, 1}, -inf, 1}, {0, {1, 0}, 0, inf}, {0, {0, 1}, 0, inf}, {1, {1, 0}, 2, 2}, {1, {0, 1}, 2, 2}}),
                   {0.0, 4.5}});
  // An empty level and a free row.
  cases.push_back({"empty level and free row", make(2, 3, {{0, {1, 2}, -inf, inf}, {2, {0, 1}, 1, 1}}), {0.0, 0.0, 0.0}});
  // More equalities than variables at level 0 (consistent), then anything is beaten.
  cases.push_back({"overdetermined consistent level",
                   make(2, 2, {{0, {1, 0}, 1, 1}, {0, {0, 1}, 2, 2}, {0, {1, 1}, 3, 3}, {1, {1, -1}, 0, 0}}), {0.0, 1.0}});
  // The same but inconsistent: x1 = 1, x2 = 2, x1 + x2 = 0: least squares of [1 0; 0 1; 1 1] x = (1, 2, 0):
  // x = (0, 1), residuals (−1, −1, 1), ‖v‖² = 3; then x1 − x2 = 0 is beaten: v = −1.
  cases.push_back({"overdetermined inconsistent level",
                   make(2, 2, {{0, {1, 0}, 1, 1}, {0, {0, 1}, 2, 2}, {0, {1, 1}, 0, 0}, {1, {1, -1}, 0, 0}}), {3.0, 1.0}});
  return cases;
}

TEST(LexlsOracle, HandSolvedExamples) {
  for (const HandCase& c : hand_cases()) {
    SCOPED_TRACE(c.name);
    const Vector expected = Eigen::Map<const Vector>(c.expected.data(), static_cast<Index>(c.expected.size()));
    const auto a = enumerate_active_sets(c.h);
    ASSERT_TRUE(a.complete);
    const auto b = cascade(c.h);
    for (Index j = 0; j < expected.size(); ++j) {
      EXPECT_NEAR(a.level_violation_sq[j], expected[j], 1e-12 * std::max(1.0, expected[j])) << "Oracle A, level " << j;
      EXPECT_NEAR(b.level_violation_sq[j], expected[j], 1e-9 * std::max(1.0, expected[j])) << "Oracle B, level " << j;
    }
    // Oracle A's point is lexicographically optimal: the certificate agrees with it.
    const auto cert = certify(c.h, a.x);
    for (Index j = 0; j < expected.size(); ++j) {
      EXPECT_NEAR(cert.ours[j], expected[j], 1e-12 * std::max(1.0, expected[j]));
      EXPECT_NEAR(cert.oracle[j], expected[j], 1e-9 * std::max(1.0, expected[j]));
    }
  }
}

TEST(LexlsOracle, CertificateCatchesASuboptimalPoint) {
  // Level 0: x1 = 1; level 1: x2 = 2. The point (1, 0) is optimal at level 0 and beaten at 1;
  // the point (0, 2) is beaten at level 0.
  const Hierarchy h = make(2, 2, {{0, {1, 0}, 1, 1}, {1, {0, 1}, 2, 2}});
  const auto c1 = certify(h, Vector2(1.0, 0.0));
  const auto cmp1 = compare_lexicographic(c1.ours, c1.oracle);
  EXPECT_EQ(cmp1.first_difference, 1);
  EXPECT_TRUE(cmp1.ours_worse);
  EXPECT_FALSE(cmp1.ok());
  const auto c2 = certify(h, Vector2(0.0, 2.0));
  const auto cmp2 = compare_lexicographic(c2.ours, c2.oracle);
  EXPECT_EQ(cmp2.first_difference, 0);
  EXPECT_TRUE(cmp2.ours_worse);
}

TEST(LexlsOracle, ScalarMinimizerIsExact) {
  using testing::minimize_scalar;
  // z = 1 and z = 3 → z = 2, value 2.
  auto r = minimize_scalar({{1.0, 1.0, 1.0}, {1.0, 3.0, 3.0}}, -inf, inf);
  EXPECT_DOUBLE_EQ(r.value, 2.0);
  EXPECT_DOUBLE_EQ(r.lo, 2.0);
  // z ≥ 1 and z ≤ 3: value 0, set [1, 3], then restricted to [2, 5]: [2, 3].
  r = minimize_scalar({{1.0, 1.0, inf}, {4.0, -inf, 3.0}}, 2.0, 5.0);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_EQ(r.lo, 2.0);
  EXPECT_EQ(r.hi, 3.0);
  // Domain fixed at z = 0: value = 4·1 + 1·9.
  r = minimize_scalar({{4.0, 1.0, 2.0}, {1.0, -inf, -3.0}}, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(r.value, 13.0);
}

// Every planted problem checked by both oracles: a known optimum, to the oracles' precision.
TEST(LexlsOracle, PlantedConflictsMatchBothOracles) {
  testing::PlantedConflictSpec spec;
  spec.max_variables = 4;
  spec.max_levels = 4;
  spec.max_groups_per_level = 2;
  spec.max_rows_per_group = 2;
  int enumerated = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Random rng(derive_seed(1001, seed));
    const auto p = testing::planted_conflict(rng, spec);
    SCOPED_TRACE("planted conflict seed " + std::to_string(seed) + " " + testing::describe(p.hierarchy));
    if (p.hierarchy.num_rows() <= 9) {
      const auto a = enumerate_active_sets(p.hierarchy);
      ASSERT_TRUE(a.complete);
      const auto cmp = compare_lexicographic(a.level_violation_sq, p.level_violation_sq, 1e-10);
      EXPECT_EQ(cmp.first_difference, -1) << cmp.describe() << "\n"
                                          << oracle::describe_levels(a.level_violation_sq, p.level_violation_sq);
      ++enumerated;
    }
    const auto b = cascade(p.hierarchy);
    const auto cmp = compare_lexicographic(b.level_violation_sq, p.level_violation_sq, 1e-8);
    EXPECT_EQ(cmp.first_difference, -1) << cmp.describe() << "\n"
                                        << oracle::describe_levels(b.level_violation_sq, p.level_violation_sq);
  }
  EXPECT_GT(enumerated, 100);
}

TEST(LexlsOracle, PlantedFeasibleIsZeroForBothOracles) {
  auto spec = testing::small_spec();
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    Random rng(derive_seed(1002, seed));
    const auto p = testing::planted_feasible(rng, spec);
    SCOPED_TRACE("planted feasible seed " + std::to_string(seed) + " " + testing::describe(p.hierarchy));
    const Vector at_star = oracle::level_violations_sq(p.hierarchy, p.x_star);
    EXPECT_LT(at_star.lpNorm<Eigen::Infinity>(), 1e-18) << "x* does not satisfy its rows";
    const auto a = enumerate_active_sets(p.hierarchy);
    ASSERT_TRUE(a.complete);
    EXPECT_LT(a.level_violation_sq.lpNorm<Eigen::Infinity>(), 1e-16);
    const auto b = cascade(p.hierarchy);
    EXPECT_LT(b.level_violation_sq.lpNorm<Eigen::Infinity>(), 1e-12) << oracle::describe_levels(b.level_violation_sq, a.level_violation_sq);
  }
}

// The two oracles on the same small random problems: the enumeration (exact) against the
// interior-point cascade, and the certificate of the enumeration's point.
TEST(LexlsOracle, EnumerationAgreesWithInteriorPoint) {
  const auto spec = testing::small_spec();
  double worst_cascade = 0.0, worst_certificate = 0.0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Random rng(derive_seed(1003, seed));
    const Hierarchy h = testing::random_hierarchy(rng, spec);
    SCOPED_TRACE("random seed " + std::to_string(seed) + " " + testing::describe(h));
    const auto a = enumerate_active_sets(h);
    ASSERT_TRUE(a.complete) << testing::dump(h);
    const auto b = cascade(h);
    const auto cmp = compare_lexicographic(b.level_violation_sq, a.level_violation_sq);
    EXPECT_TRUE(cmp.first_difference < 0) << cmp.describe() << "\n"
                                         << oracle::describe_levels(b.level_violation_sq, a.level_violation_sq)
                                         << testing::dump(h);
    worst_cascade = std::max(worst_cascade, cmp.max_relative_gap);
    const auto cert = certify(h, a.x);
    // The enumeration's point against the certificate: it must not be beaten at any level.
    const auto cc = compare_lexicographic(cert.ours, cert.oracle);
    EXPECT_TRUE(cc.first_difference < 0) << cc.describe() << "\n"
                                        << oracle::describe_levels(cert.ours, cert.oracle) << testing::dump(h);
    worst_certificate = std::max(worst_certificate, cc.max_relative_gap);
  }
  std::printf("[oracles] max relative gap: cascade vs enumeration %.3g, certificate of the enumeration %.3g\n",
              worst_cascade, worst_certificate);
}

}  // namespace
}  // namespace crowdwalk::lexls
