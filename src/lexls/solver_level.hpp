// The level-by-level method of doc/solver.md: the primal active-set solve of one level in the
// null space of the hard set (solver_level.cpp), its guided warm start (solver_warm.cpp) and
// its exact step and uniqueness test (solver_polish.cpp). Its state is what only this method
// reads: the polish of the current level, the warm-start mode and the anti-cycling rule.
#pragma once

#include <cstdint>
#include <vector>

#include <span>

#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

// A warm start's optimum on an active set that is not below the best one so far by this fraction
// of it makes no progress (LevelSolver::iterate gives a warm start that stalls up).
inline constexpr double kStallFraction = 1e-12;
// A warm start's slides (iterate) are given up after this many times degenerate_steps_before_bland
// rounds in a row, cycles after degenerate_steps_before_bland.
inline constexpr Index kSlideFactor = 4;

// A step z that solve_step computed with a direction the level does not see left at zero is used
// only while ‖R z − d‖ < kDeadStepResidual ‖d‖, i.e. while it goes down on R's own model of the
// level, ‖d − α R z‖² (LevelSolver::step_goes_down), ...
inline constexpr double kDeadStepResidual = 1.0;
// ... or while its whole decrease ‖d‖² is below this fraction of the W rows' ‖v‖² (rounding).
inline constexpr double kDeadStepFloor = 1e-12;

// The vertex test (LevelSolver::vertex_test): at most this many rows found dependent on the
// active set while it runs (then it stops where it is).
inline constexpr Index kVertexExcluded = 16;

// A step no longer than this fraction of 1 + ‖x‖ counts as one of length zero (negligible_step).
inline constexpr double kZeroStep = 1e-12;
// Breakpoints of a line search ordered by selection before the rest are sorted at once
// (LevelSolver::order_breakpoint).
inline constexpr Index kSelectedBreakpoints = 8;

class LevelSolver {
 public:
  explicit LevelSolver(Workspace& workspace) : ws(workspace) {}

  // Before each attempt at a solve: warm-started when the solve has a working-set guess; no
  // degenerate run, Bland's rule off.
  void start(bool warm) {
    warm_started = warm;
    degenerate_run = 0;
    bland = false;
    vertex_optimal = vertex_stuck = false;
  }
  // Minimizes ‖v‖² of the rows [begin, end) over the set the levels above leave.
  Status solve_level(Index begin, Index end, std::span<const RowState> guess);
  // True when the level just solved has a unique optimum (x is then fixed for the levels below).
  [[nodiscard]] bool last_level_unique() const { return level_unique; }
  // Holds the level's rows at their optimum for the levels below (formulation §4).
  void freeze_level(Index begin, Index end);
  // The spare freedom after the last level: min ½‖x‖² under every row held.
  Status solve_least_norm();

 private:
  Status iterate(Index begin, Index end, bool least_norm);
  [[nodiscard]] bool hard_inequality_multiplier(Index c, double* scaled) const;
  [[nodiscard]] bool step_goes_down(Index rr) const;
  enum class ObjectiveExit : std::uint8_t { kStays, kSwitches, kLeaves };
  [[nodiscard]] ObjectiveExit objective_exit(Index i, double dual_tol, double* scaled) const;
  void exchange_objective_rows(Index begin, Index end, Index rr, double dual_tol, Index wrong_sign,
                               Index objective_rows, Index bland_row, bool descended);
  void vertex_test(Index begin, Index end, double dual_tol);
  void signed_multipliers(Index* kept);
  bool vertex_passive_set(Index guard);
  bool vertex_step(Index begin, Index end);
  Index level_breakpoints(Index begin, Index end, double dx_norm, double alpha_cap);
  void order_breakpoint(Index c, Index count);
  [[nodiscard]] double crossing_minimum(Index count, double lin, double quad, double alpha_cap, Index* crossed);
  bool line_search(Index begin, Index end, Index rr, double dx_norm, double alpha_hard, Index blocking_hard,
                   bool hard_upper);
  void ratio_test(Index from, Index to, double dx_norm, double* alpha, Index* blocking, bool* at_upper) const;
  void take_blocking(Index begin, Index end, Index blocking, bool at_upper, bool update_r);
  void note_step(double length);
  [[nodiscard]] bool negligible_step(double length) const;
  void activate_guessed_rows(Index begin, Index end, std::span<const RowState> guess);
  void guided_step(Index begin, Index end, std::span<const RowState> guess);
  [[nodiscard]] bool optimum_unique(bool strict);
  void exact_step(Index begin, Index end);

  Workspace& ws;
  Index polish_rounds = 0;         // exact steps taken in this level (see iterate)
  bool w_fell_below_r = false;     // a drop in this level left W with fewer rows than r (exchange_objective_rows)
  bool exact_next = false;         // the next step is exact_step's, not the regularized one
  bool refine_next = false;        // the next step is a proximal refinement (see iterate)
  bool exact_landed = false;       // the last exact step went all the way: x is the optimum
  bool exact_full_rank = false;    // the last exact step's factor had full rank (see exact_step)
  bool level_unique = false;       // the level just solved has a unique optimum (see optimum_unique)
  bool warm_started = false;       // the solve has a working-set guess (see freeze_level, the hard drops in iterate)
  Index degenerate_run = 0;        // consecutive steps of zero length (see note_step)
  bool bland = false;              // Bland's rule is on (see note_step)
  bool vertex_optimal = false;     // the vertex test found x optimal: no drop until x moves (see vertex_test)
  bool vertex_stuck = false;       // the vertex test could not move x: no vertex test until x moves
  double optimum_sq = 0.0;         // the level's ‖v‖² at its last optimum on an active set (see iterate)
  double optimum_x_norm = 0.0;     // ‖x‖ there
  Index stalled_optima = 0;        // consecutive optima on an active set that came back to the one before
  Index slid_optima = 0;           // consecutive optima reached by a slide (see iterate)
  double moved = 0.0;              // the length of x's path since the last optimum on an active set
  bool hard_dropped = false;       // hard rows left (or the vertex test ran) since the last optimum on an active set
  std::vector<Index> dropped_rows;  // the rows of W that left since then (a slide is one coming back)
};

}  // namespace crowdwalk::lexls::detail
