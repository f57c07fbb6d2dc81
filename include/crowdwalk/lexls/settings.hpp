// Settings of the lexicographic least-squares solver: an aggregate with in-class defaults,
// its fields listed once in visit().
#pragma once

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::lexls {

struct Settings {
  /// A row counts as satisfied when its violation |v_i| ≤ feasibility_tolerance · ‖a_i‖ (a
  /// distance in x: rows of small norm are not satisfied far away).
  /// Also the tolerance of every ratio test.
  double feasibility_tolerance = 1e-9;
  /// A multiplier (scaled by its row's norm) is of the wrong sign when below −dual_tolerance ×
  /// max(1e-4, the level's largest |v_i|·‖a_i‖): relative to the level's residual, so that
  /// levels whose optimum is near zero are still solved exactly.
  double dual_tolerance = 1e-10;
  /// A row is linearly dependent on the active ones when its component in the remaining free
  /// space is below rank_tolerance · ‖a_i‖.
  double rank_tolerance = 1e-10;
  /// Tikhonov term ε²‖Δz‖² on each least-squares step in the free space, ε relative to the
  /// largest row norm of the level: keeps the steps defined on rank-deficient levels while the
  /// active set is searched. It does not bias the answer: each level ends with an exact step
  /// (column-pivoted, unregularized, rank by rank_tolerance). Smaller values amplify rounding
  /// in directions a level does not see (as δ/ε² for rounding δ); 1e-8 measured best
  /// (doc/solver.md). 0 disables it.
  double step_regularization = 1e-8;
  /// After the last level, spend the freedom that remains on min ‖x‖² (an implicit final
  /// least-norm level that respects every inequality), so that x is unique.
  bool least_norm = true;
  /// Iteration limit: iteration_limit_per_row × (rows + variables) active-set changes.
  Index iteration_limit_per_row = 20;
  /// After this many consecutive steps of zero length, ties are broken by Bland's rule
  /// (smallest row index) so that the active-set method cannot cycle.
  Index degenerate_steps_before_bland = 8;
  /// Every this many factorization updates, the factors are recomputed from scratch to bound
  /// rounding drift.
  Index refactorization_period = 200;
  /// Warm start with a working-set guess: at most this many guided steps per level, each aimed
  /// at the least-squares point of the guessed active set; a row that blocks one joins the
  /// active set and the next is aimed again (doc/solver.md, "Warm start"). 1 = one try, the guess
  /// is dropped at the first blocking row.
  Index warm_start_rounds = 8;
  /// When the last level is all equalities with a positive definite Gram matrix (at least as
  /// many rows as variables, conditioned well enough for the normal equations), first try to
  /// solve the whole hierarchy as one QP: the last level's least squares under every row above
  /// as a constraint, by a dual active-set method (doc/solver.md, "The dual path"). That is the
  /// lexicographic optimum whenever the levels above are all satisfiable; when they are not,
  /// the method proves it, and the hierarchy is solved level by level as without this setting
  /// (Info::dual_path, Info::dual_abandoned say which happened).
  bool dual_path = true;
  /// The dual path's probe of the first level, where it is the only level above the last
  /// (doc/solver.md, "Probing the first level"): after this many iterations of the dual path
  /// without an answer, it is paused and the first level solved level by level from the same
  /// start, as the fallback after an abandoned path would solve it. If that level's optimum is
  /// beyond the dual path's final checks, that solve goes on and is the answer (the one the
  /// abandoned dual path falls back to, bit for bit); else the dual path resumes exactly where
  /// it paused. The answer never depends on it, only the work does. 0: never paused.
  Index dual_probe_after = 40;

  /// Calls f(name, field) for every field, in declaration order (drives files, CLI, printing).
  template <class F>
  void visit(F&& f) {
    f("feasibility_tolerance", feasibility_tolerance);
    f("dual_tolerance", dual_tolerance);
    f("rank_tolerance", rank_tolerance);
    f("step_regularization", step_regularization);
    f("least_norm", least_norm);
    f("iteration_limit_per_row", iteration_limit_per_row);
    f("degenerate_steps_before_bland", degenerate_steps_before_bland);
    f("refactorization_period", refactorization_period);
    f("warm_start_rounds", warm_start_rounds);
    f("dual_path", dual_path);
    f("dual_probe_after", dual_probe_after);
  }

  /// Throws crowdwalk::InvalidInput naming the field when a value is out of its range.
  void validate() const;
};

}  // namespace crowdwalk::lexls
