// What the lexicographic solver returns: x, per-level violations, the working set and Info.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::lexls {

/// Outcome of a solve (never an exception: bad input throws before solving starts).
enum class Status : std::uint8_t {
  kSolved,            ///< every level is at its lexicographic optimum (to tolerance)
  kIterationLimit,    ///< stopped at the limit; x is the best iterate, levels above the current one are optimal
  kNumericalFailure,  ///< a factorization broke down and could not be recovered, or a level's ‖v‖² is not finite; x is the best iterate
};
[[nodiscard]] std::string_view to_string(Status status);

/// State of one row in the working set. The values are those of the LexLS file format.
enum class RowState : std::int8_t {
  kInactive = 0,  ///< strictly inside its bounds (v = 0), or not binding
  kLower = 1,     ///< active at its lower bound (a·x − v = lower)
  kUpper = 2,     ///< active at its upper bound (a·x − v = upper)
  kEquality = 3,  ///< an equality row (lower = upper), always active
};

struct Info {
  Status status = Status::kSolved;
  Index iterations = 0;              ///< active-set changes (rows added or dropped), all levels
  Index factorization_updates = 0;   ///< rank-one updates of the factors (Givens sweeps)
  Index refactorizations = 0;        ///< factors recomputed from scratch
  Index degenerate_steps = 0;        ///< steps of zero length
  bool cycling_detected = false;     ///< Bland's rule was switched on to break a cycle
  Index levels_with_freedom = 0;     ///< levels processed before no freedom was left
  Index free_dimension = 0;          ///< dimension of the freedom left after the last level
  Index least_norm_reverted = 0;     ///< 1 when the least-norm stage would have worsened a level (x is then the levels' x)
  bool dual_path = false;            ///< solved by the dual path: one QP for the last level under all the rows above (Settings::dual_path)
  bool dual_abandoned = false;       ///< the dual path was tried and given up (the rows above conflict, or a check failed); solved level by level
  bool warm_restarted = false;       ///< the warm start had not converged within 2 (m + n) iterations, or cycled, and the solve restarted cold (doc/solver.md, "Warm start")
  bool dual_probed = false;          ///< the dual path was paused after Settings::dual_probe_after iterations and the first level solved level by level (doc/solver.md, "Probing the first level"); without dual_resumed that solve is the answer (its first level beyond the dual path's checks; dual_abandoned too)
  bool dual_resumed = false;         ///< after the probe the dual path resumed where it paused (the first level was not beyond its checks)
  bool dual_skipped = false;         ///< the dual path was not tried: WarmStart::expect_conflict, and the level-by-level answer has levels_conflict or a first level whose ‖v‖² is above 10² × its rows' Σ (feasibility tolerance × ‖a_i‖)² (either way the dual path could not have passed its checks)
  bool levels_conflict = false;      ///< some level above the last is clearly unsatisfiable at the answer (‖v_j‖² above (1e4)² Σ (feasibility tolerance × ‖a_i‖)² over its rows): the rows above the last conflict, and the dual path cannot solve this hierarchy
  Index stopped_at_level = -1;       ///< WarmStart::stop_at_conflict: the level the solve stopped after (it conflicts; the levels below it are evaluated at x, not solved); -1: not stopped
  Index dual_factor_kept = 0;        ///< leading columns of the dual path's factor of G = A_Pᵀ A_P kept from the previous solve (its rows agreed bitwise there); 0: computed whole
  Index dual_joins_kept = 0;         ///< rows of the dual path's seeding (the equalities above the last level, then the guessed rows) whose join was taken from the previous solve's (the same rows in the same order on the same factor, bitwise); 0: all computed
  double solve_time_us = 0.0;        ///< wall time of solve(), for reporting only
};

struct Result {
  Vector x;                          ///< (n) solution
  Vector violation;                  ///< (m) v_i = a_i·x − clamp(a_i·x, lower_i, upper_i)
  Vector level_violation_sq;         ///< (P) ‖v_j‖² per level, level 0 first
  std::vector<RowState> working_set; ///< (m) state of each row at the solution
  Info info;

  [[nodiscard]] bool is_success() const { return info.status == Status::kSolved; }
};

}  // namespace crowdwalk::lexls
