// Independent oracles for the lexicographic least-squares solver (paper eq. 1-3, formulation §4):
// brute-force enumeration of active sets (Oracle A) and a from-scratch interior-point QP used as
// a level-by-level certificate and as a plain cascade (Oracle B). See doc/solver-testing.md.
//
// Nothing here uses the solver under test: only Hierarchy (the data) and Eigen's dense
// decompositions.
#pragma once

#include <string>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"

namespace crowdwalk::lexls::oracle {

// ---------------------------------------------------------------------------------------------
// Violations, recomputed from the definition.

/// v_i = a_i·x − clamp(a_i·x, lower_i, upper_i) for every row, (m).
[[nodiscard]] Vector row_violations(const Hierarchy& h, const Vector& x);
/// ‖v_j‖² for every level, (P).
[[nodiscard]] Vector level_violations_sq(const Hierarchy& h, const Vector& x);

/// A row counts as clearly "violated" (frozen as an equality for the levels below) when
/// |v_i| > kViolatedRelative · max(1, ‖a_i‖·max(1, ‖x‖∞)). See doc/solver-testing.md.
inline constexpr double kViolatedRelative = 1e-8;
[[nodiscard]] double violated_threshold(const Eigen::Ref<const Vector>& a, double x_inf_norm,
                                        double relative = kViolatedRelative);

// ---------------------------------------------------------------------------------------------
// Oracle A: exact enumeration of active sets, for small problems (n ≤ 6, ≤ 10 rows).

struct EnumerationResult {
  Vector level_violation_sq;  ///< (P) optimal ‖v_j‖², level 0 first
  Vector x;                   ///< (n) a lexicographically optimal point (minimum norm candidate)
  long candidates = 0;        ///< equality-constrained least-squares problems solved
  bool complete = true;       ///< false when some level had no feasible candidate (a bug: report)
};

/// Level by level, min Σ_{rows of level j} v_i² over (x, v) with the levels above held at their
/// optima, by enumerating every combination of row states (inactive / at lower / at upper) and
/// solving each equality-constrained least-squares problem for its minimum-norm x. Exact up to
/// rounding: some candidate is a vertex of the optimal face (see doc/solver-testing.md).
[[nodiscard]] EnumerationResult enumerate_active_sets(const Hierarchy& h);

// ---------------------------------------------------------------------------------------------
// Oracle B: a dense primal-dual interior-point method (Mehrotra predictor-corrector) for one
// level's QP.

/// min ‖B x − b‖² + Σ_i dist(F_i x, [flo_i, fhi_i])²  s.t.  E x = e,  glo ≤ G x ≤ ghi.
struct LevelQp {
  Index n = 0;
  Matrix E;  Vector e;                ///< equalities (rows of the levels above held exactly)
  Matrix G;  Vector glo, ghi;         ///< hard inequalities (levels above, satisfied rows)
  Matrix B;  Vector b;                ///< this level's equality rows (soft)
  Matrix F;  Vector flo, fhi;         ///< this level's inequality rows (soft)
};

struct IpmSettings {
  double tolerance = 1e-12;           ///< relative residuals and complementarity at exit
  int max_iterations = 200;
};

struct IpmResult {
  Vector x;                           ///< (n)
  double objective = 0.0;             ///< the objective recomputed exactly at x
  double ipm_objective = 0.0;         ///< the same at the interior-point iterate, before polishing
  bool polished = false;              ///< the active-set polishing found a better feasible point
  int iterations = 0;
  bool converged = false;             ///< reached the tolerance (else: the best iterate)
  bool equalities_consistent = true;  ///< E x = e was solvable (to 1e-9 relative)
  double primal_residual = 0.0;       ///< max violation of E x = e and glo ≤ G x ≤ ghi at x (absolute)
  double complementarity = 0.0;       ///< sᵀz / (number of bounds) at exit
};

[[nodiscard]] IpmResult solve_level_qp(const LevelQp& qp, const IpmSettings& settings = {});

/// How a row of a level above is held when a lower level is solved: lower ≤ a_i·x ≤ upper
/// (an equality when lower = upper).
struct FrozenRow {
  Index row = 0;
  double lower = 0.0, upper = 0.0;
  [[nodiscard]] bool equality() const { return lower == upper; }
};

/// Holds row i at point x's own violation (formulation §4): a clearly violated row
/// (|v_i| > violated_threshold · relative) and an equality row as the equality a_i·y = a_i·x; any
/// other row as its own inequality widened to include a_i·x: [min(l, a_i·x), max(u, a_i·x)], so
/// that x stays feasible. `relative` is kViolatedRelative for the interior-point oracles and far
/// smaller for the exact enumeration.
[[nodiscard]] FrozenRow freeze_row(const Hierarchy& h, Index i, const Vector& x, double relative = kViolatedRelative);

/// Per-level certificate of a given x (formulation §4): for level j, every level above is held
/// at x's own violations (violated rows as equalities at a_i·x, satisfied rows as the original
/// inequalities), and the QP of level j is solved by the interior-point method.
struct Certificate {
  Vector ours;        ///< (P) ‖v_j(x)‖²
  Vector oracle;      ///< (P) the best ‖v_j‖² that any point holding the levels above achieves
  std::vector<IpmResult> qp;  ///< per level
};
[[nodiscard]] Certificate certify(const Hierarchy& h, const Vector& x, const IpmSettings& settings = {});

/// Plain cascade: solve level 0, freeze its optimum (violated rows as equalities at the QP's
/// a_i·x, satisfied rows as inequalities), solve level 1, and so on.
struct CascadeResult {
  Vector level_violation_sq;  ///< (P)
  Vector x;                   ///< (n) the last level's point
  std::vector<IpmResult> qp;
};
[[nodiscard]] CascadeResult cascade(const Hierarchy& h, const IpmSettings& settings = {});

// ---------------------------------------------------------------------------------------------
// Lexicographic comparison with a documented tolerance.

/// Default tolerance on ‖v_j‖²: kLevelTolerance · max(1, reference). See doc/solver-testing.md.
inline constexpr double kLevelTolerance = 1e-7;

struct LexComparison {
  /// -1 when every level agrees; otherwise the first level where |ours − reference| > tol.
  Index first_difference = -1;
  /// At that level: true if ours is larger (a failure: ours is beaten there); false if ours is
  /// smaller (the reference was inexact; comparing stops there and it is not a failure).
  bool ours_worse = false;
  double ours = 0.0, reference = 0.0, tolerance = 0.0;
  double max_relative_gap = 0.0;  ///< max over compared levels of |ours − ref| / max(1, ref)

  [[nodiscard]] bool ok() const { return first_difference < 0 || !ours_worse; }
  [[nodiscard]] std::string describe() const;
};

[[nodiscard]] LexComparison compare_lexicographic(const Vector& ours, const Vector& reference,
                                                  double relative_tolerance = kLevelTolerance);

/// Prints every level: ours, reference, difference (for failure messages).
[[nodiscard]] std::string describe_levels(const Vector& ours, const Vector& reference);

}  // namespace crowdwalk::lexls::oracle
