// Seeded random lexicographic least-squares problems for the solver's tests: general hierarchies
// (with every structural difficulty the solver must handle) and planted problems whose optimum
// is known in closed form. Every draw comes from crowdwalk::Random, so a seed replays a problem.
#pragma once

#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/core/types.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"

namespace crowdwalk::lexls::testing {

/// Shape of a random hierarchy. Probabilities are per row or per level, as named.
struct RandomHierarchySpec {
  Index min_variables = 1, max_variables = 5;
  Index min_levels = 1, max_levels = 4;
  Index min_rows_per_level = 0, max_rows_per_level = 4;
  Index max_total_rows = 9;  ///< rows are cut once this many are drawn (0: no cap)

  // Bound types of a fresh row (relative weights).
  double weight_equality = 0.25, weight_lower = 0.2, weight_upper = 0.2, weight_two_sided = 0.3, weight_free = 0.05;

  double p_simple_bound = 0.15;   ///< per row: the row touches a single variable
  double p_duplicate = 0.08;      ///< per row: an exact copy of an earlier row (same or shifted bounds)
  double p_parallel = 0.08;       ///< per row: a scaled copy c·a of an earlier row
  double p_bad_scaling = 0.15;    ///< per row: row and bounds multiplied by 10^U(−3, 3)
  double p_rank_deficient_level = 0.2;  ///< per level: rows are combinations of k < n directions
  double p_empty_level = 0.1;           ///< per level: no rows
  double p_overdetermined_level = 0.15; ///< per level (first two levels only): > n equality rows
  double p_conflicting_level = 0.6;     ///< per level: bounds drawn away from the reference point
};

/// Small problems for the enumeration oracle: n ≤ 5, ≤ 9 rows, ≤ 4 levels.
[[nodiscard]] RandomHierarchySpec small_spec();
/// Larger problems for the certificate: n = 20–40, 5–20 levels, up to 300 rows.
[[nodiscard]] RandomHierarchySpec large_spec();

[[nodiscard]] Hierarchy random_hierarchy(Random& rng, const RandomHierarchySpec& spec);

/// Every row is satisfied at x_star, several of them exactly at a bound (active) or as
/// equalities, so the optimum is ‖v_j‖² = 0 at every level.
struct PlantedFeasible {
  Hierarchy hierarchy;
  Vector x_star;
};
[[nodiscard]] PlantedFeasible planted_feasible(Random& rng, const RandomHierarchySpec& spec);

/// `prefix` with one more level appended: `rows` (≥ n for a positive definite Gram matrix)
/// equality rows, Gaussian or, with probability p_simple each, single-variable, with right-hand
/// sides scattered around a random point: the shape of a controller's last level (tracking plus
/// a regularization of the variables), which the solver's dual path takes.
[[nodiscard]] Hierarchy append_equality_level(Random& rng, const Hierarchy& prefix, Index rows,
                                              double p_simple = 0.3);

/// Shape of a planted conflicting problem.
struct PlantedConflictSpec {
  Index min_variables = 1, max_variables = 6;
  Index min_levels = 1, max_levels = 6;
  Index max_groups_per_level = 3;   ///< directions touched per level
  Index max_rows_per_group = 4;     ///< rows per (level, direction)
  double p_identity_direction = 0.3;  ///< a direction is a coordinate axis (simple-bound rows)
  double p_bad_scaling = 0.15;
  double p_empty_level = 0.1;
};

/// Rows are multiples of orthonormal directions q_d (columns of Q), so the problem decouples
/// into one-dimensional problems solved exactly: the optimum of each level is known, and the
/// lexicographic optimal set is {x : z_lo ≤ Qᵀx ≤ z_hi}.
struct PlantedConflict {
  Hierarchy hierarchy;
  Vector level_violation_sq;  ///< (P) the optimum of each level
  Matrix Q;                   ///< (n × n) orthonormal directions
  Vector z_lo, z_hi;          ///< (n) the optimal set in the coordinates z = Qᵀx
  Vector x_least_norm;        ///< (n) the minimum-norm point of the optimal set
};
[[nodiscard]] PlantedConflict planted_conflict(Random& rng, const PlantedConflictSpec& spec);

/// One scalar term w·dist(z, [lo, hi])² of a one-dimensional problem.
struct ScalarTerm {
  double weight, lo, hi;
};
struct ScalarOptimum {
  double value;   ///< min Σ w·dist(z, [lo, hi])² over the domain
  double lo, hi;  ///< the set of minimizers (an interval; a point when value > 0)
};
/// Exact minimization of a convex one-dimensional piecewise quadratic over [domain_lo, domain_hi].
[[nodiscard]] ScalarOptimum minimize_scalar(const std::vector<ScalarTerm>& terms, double domain_lo, double domain_hi);

/// "n=.. levels=[..] rows=.." for messages.
[[nodiscard]] std::string describe(const Hierarchy& h);
/// Every row with %.17g numbers, to replay a failure outside the test.
[[nodiscard]] std::string dump(const Hierarchy& h);

}  // namespace crowdwalk::lexls::testing
