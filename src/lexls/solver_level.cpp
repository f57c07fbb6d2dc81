// The primal active-set solve of one level (doc/solver.md, "What is solved, level by level").
#include "solver_level.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "solver_factor.hpp"
#include "solver_hard_set.hpp"
#include "solver_polish.hpp"
#include "solver_products.hpp"

namespace crowdwalk::lexls::detail {

namespace {

// The step α_i ≥ 0 along dx (dy = A dx) at which row i reaches the bound it moves toward
// (upper_side: its upper one): the one rule of the ratio test and of the line search's
// breakpoints. None when it moves toward neither: a rate |dy_i| not above
// 10 rank_tolerance ‖a_i‖ ‖dx‖ (rounding of a direction along the row's null space), or toward an
// infinite bound. The workspace's arrays are read through pointers taken once a scan (the
// compiler reloads them from ws at every row, not knowing that the scan's stores leave them).
struct BoundSteps {
  const double* dy;
  const double* y;
  const double* lo;
  const double* up;
  const double* row_norm;
  double rate_scale;  // 10 rank_tolerance: the threshold is (10 rank_tolerance ‖a_i‖) ‖dx‖, so rounded
  double dx_norm;

  BoundSteps(const Workspace& ws, double norm)
      : dy(ws.dy.data()),
        y(ws.y.data()),
        lo(ws.lo.data()),
        up(ws.up.data()),
        row_norm(ws.row_norm.data()),
        rate_scale(10.0 * ws.settings->rank_tolerance),
        dx_norm(norm) {}

  bool step(Index i, double* a_i, bool* upper_side) const {
    const double rate = dy[i];
    const double threshold = rate_scale * row_norm[i] * dx_norm;
    if (rate > threshold && up[i] < kInfinity) {
      *a_i = std::max(0.0, (up[i] - y[i]) / rate);
      *upper_side = true;
      return true;
    }
    if (rate < -threshold && lo[i] > -kInfinity) {
      *a_i = std::max(0.0, (lo[i] - y[i]) / rate);
      *upper_side = false;
      return true;
    }
    return false;
  }
};

}  // namespace

// ------------------------------------------------------------------ one level
// Minimizes ‖v‖² of the rows [begin, end) over the current affine set (see the file comment).
Status LevelSolver::solve_level(Index begin, Index end, std::span<const RowState> guess) {
  ws.r_valid = false;
  ws.r_near_singular = false;
  w_fell_below_r = false;
  polish_rounds = 0;
  vertex_optimal = vertex_stuck = false;
  exact_next = false;
  refine_next = false;
  exact_landed = false;
  exact_full_rank = false;
  level_unique = false;
  ws.level_begin_ = begin;
  ws.level_end_ = end;
  optimum_sq = std::numeric_limits<double>::infinity();
  optimum_x_norm = 0.0;
  stalled_optima = 0;
  slid_optima = 0;
  moved = 0.0;
  hard_dropped = false;
  dropped_rows.clear();
  // A level that every row satisfies at x (within the feasibility tolerance, equalities
  // included) is solved where it stands: its optimum is zero. Its equality rows still become
  // hard for the levels below (freeze_level); rows the warm-start guess marks active join the
  // hard set at once where x holds them at their bound (activate_guessed_rows), the others
  // are pinned by the next level's guided step. This is the usual case of a warm start's
  // first levels; they used to enter W and cost a factorization and a step each.
  bool any_violated = false;
  for (Index i = begin; i < end && !any_violated; ++i) {
    const double tol = ws.feas_tol(i);
    any_violated = ws.y[i] > ws.up[i] + tol || ws.y[i] < ws.lo[i] - tol;
  }
  if (!any_violated) {
    for (Index i = begin; i < end; ++i) {
      ws.status[static_cast<std::size_t>(i)] = ws.lo[i] == ws.up[i] ? Row::kObjEquality : Row::kInactive;
    }
    if (!guess.empty()) activate_guessed_rows(begin, end, guess);
    return Status::kSolved;
  }
  // The active inequalities of the level above stay; those this level does not want leave
  // through the multiplier test (a cheap update of R), which costs fewer iterations than
  // letting all go and finding them again.
  bool any_objective = false;
  double level_scale = 0.0;
  for (Index i = begin; i < end; ++i) {
    Row s = Row::kInactive;
    const double tol = ws.feas_tol(i);
    if (ws.lo[i] == ws.up[i]) {
      s = Row::kObjEquality;
    } else if (ws.y[i] > ws.up[i] + tol) {
      s = Row::kObjUpper;
    } else if (ws.y[i] < ws.lo[i] - tol) {
      s = Row::kObjLower;
    } else if (!guess.empty()) {
      const RowState gs = guess[static_cast<std::size_t>(i)];
      if (gs == RowState::kUpper && std::isfinite(ws.up[i])) s = Row::kObjUpper;
      if (gs == RowState::kLower && std::isfinite(ws.lo[i])) s = Row::kObjLower;
    }
    ws.status[static_cast<std::size_t>(i)] = s;
    any_objective = any_objective || is_objective(s);
    level_scale = std::max(level_scale, ws.row_norm[i]);
  }
  if (!any_objective) return Status::kSolved;  // satisfied where we stand
  ws.eps = ws.settings->step_regularization * std::max(level_scale, 1e-300);
  ws.r_valid = false;
  if (!guess.empty()) guided_step(begin, end, guess);
  return iterate(begin, end, /*least_norm=*/false);
}

// The spare freedom after the last level: min ½‖x‖² under every row held as a hard row.
Status LevelSolver::solve_least_norm() {
  ws.r_valid = false;
  ws.d_stale = false;
  return iterate(ws.m, ws.m, /*least_norm=*/true);
}

// The active-set loop of one level. Rows [begin, end) are the level's (empty for the
// least-norm level); rows [0, begin) are hard; the ratio test watches inactive rows of
// [0, max(end, checked_end)).
Status LevelSolver::iterate(Index begin, Index end, bool least_norm) {
  const Index checked_end = least_norm ? ws.m : end;
  ws.level_begin_ = begin;
  ws.level_end_ = end;
  for (;;) {
    if (ws.info.iterations >= ws.iteration_limit) return Status::kIterationLimit;
    if (ws.updates_since_refactor >= ws.settings->refactorization_period) refactor_hard(ws);
    const Index rr = ws.r();
    double dx_norm = 0.0;
    bool exact = (exact_next || refine_next) && rr > 0;
    if (rr > 0) {
      if (least_norm) {
        ws.z.head(rr).noalias() = ws.Q.block(0, ws.k, ws.n, rr).transpose() * ws.x.head(ws.n);
        ws.z.head(rr) *= -1.0;
      } else if (exact_next) {
        exact_step(begin, end);
      } else {
        if (ws.d_stale && ws.r_valid && !factor_well_conditioned(ws)) {
          ws.r_valid = false;
          ws.r_near_singular = true;  // the rebuild's normal equations are then most likely rejected
        }
        if (!ws.r_valid) rebuild_r(ws, begin, end);
        if (ws.d_stale) recompute_d(ws);
        solve_step(ws);
        if (!step_goes_down(rr)) {
          // The step left a direction the level does not see at zero in the middle of R (a
          // dead diagonal entry, solve_step), and the rows of R below it do not agree with
          // that: z does not go down on R's own model, and the level can go up. The exact
          // step instead (column-pivoted: the unseen directions are its last columns).
          exact_step(begin, end);
          exact = true;
        }
      }
      if (ws.q_identity) {
        ws.dx.head(ws.n) = ws.z.head(ws.n);
      } else {
        colmajor_times_assign(q_view(ws, ws.k, rr), ws.z.data(), ws.dx.data());  // Δx = Z z
      }
      dx_norm = ws.dx.head(ws.n).norm();
      if (!std::isfinite(dx_norm)) return Status::kNumericalFailure;
    }
    exact_next = false;
    refine_next = false;
    if (exact && dx_norm == 0.0) exact_landed = true;
    if (dx_norm > 0.0) {
      // Ratio test over the inactive rows of [0, checked_end).
      rows_times(ws, checked_end, ws.dx, ws.dy);
      // The hard rows first (the line search needs their bound), then the rest: the same
      // answer as one pass over [0, checked_end), ties going to the smallest index. The rest is
      // the level's rows (checked_end = end but for the least-norm level, which has none), which a
      // line search tests itself.
      const Index hard_end = std::min(begin, checked_end);
      double alpha = 1.0;
      Index blocking = -1;
      bool at_upper = false;
      ratio_test(0, hard_end, dx_norm, &alpha, &blocking, &at_upper);
      const bool searched = !least_norm && !bland;
      if (searched && line_search(begin, end, rr, dx_norm, alpha, blocking, at_upper)) {
        exact_landed = false;
        continue;
      }
      // A line search that found no breakpoint has tested the rest, the level's rows [begin, end),
      // as the ratio test would (each row's BoundSteps::step against the same alpha): none blocks.
      if (!searched) ratio_test(hard_end, checked_end, dx_norm, &alpha, &blocking, &at_upper);
      ws.x.head(ws.n) += alpha * ws.dx.head(ws.n);
      ws.y.head(checked_end) += alpha * ws.dy.head(checked_end);
      if (!least_norm) ws.d.head(rr) *= (1.0 - alpha);
      exact_landed = exact && blocking < 0;
      if (blocking >= 0) {
        note_step(alpha * dx_norm);
        ++ws.info.iterations;
        take_blocking(begin, end, blocking, at_upper, /*update_r=*/!least_norm);
        continue;
      }
      if (!negligible_step(dx_norm)) {
        bland = false;
        degenerate_run = 0;
        vertex_optimal = vertex_stuck = false;
      }
      moved += dx_norm;
    }
    // Full step taken: the level's optimum on the current active set. Check multipliers.
    // Objective rows whose violation has the wrong sign lie strictly inside their bounds (or
    // went through the whole interval, and switch side): they leave W all at once, or on the
    // first level the most negative alone where W would fall below r rows again
    // (exchange_objective_rows). Hard
    // inequalities sit exactly at their bounds: one leaves at a time, the most negative (or,
    // under Bland's rule, the smallest row index).
    ws.g.head(ws.n).setZero();
    Index objective_drops = 0;
    Index objective_rows = 0;
    Index first_objective_drop = -1;
    // Multipliers scale with the level's residual s = max |v_i|·‖a_i‖ over W: below s = 1
    // the test is relative to it (down to s = 1e-9), else absolute. An absolute test alone
    // accepts wrong-sign multipliers on levels whose optimum is small but not zero, and
    // stops above it. A level whose W rows are all within the feasibility tolerance is
    // satisfied: done (its multipliers are rounding).
    double dual_scale = 0.0;
    bool descended = true;  // this optimum's true ‖v‖² is below the previous optimum's (exchange_objective_rows)
    if (least_norm) {
      dual_scale = ws.x.head(ws.n).cwiseAbs().maxCoeff();
    } else {
      bool satisfied = true;
      double level_sq = 0.0;  // the level's true ‖v‖² here (the rows outside W are within their bounds)
      for (Index i = begin; i < end; ++i) {
        if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
        const double v = std::abs(ws.y[i] - ws.objective_bound(i));
        dual_scale = std::max(dual_scale, v * ws.row_norm[i]);
        satisfied = satisfied && v <= ws.feas_tol(i);
        const double true_v = ws.y[i] - std::clamp(ws.y[i], ws.lo[i], ws.up[i]);
        level_sq += true_v * true_v;
      }
      if (satisfied) {
        level_unique = false;  // the level holds x nowhere: its optimal set is the feasible set
        return Status::kSolved;
      }
      // Each optimum on an active set is, in exact arithmetic, below the previous one when x
      // moved to reach it (a row left with a multiplier of the wrong sign, and the step went
      // down from there). An optimum that x reached by moving (a path of length above
      // kStallFraction^(1/2) (1 + ‖x‖)) without going down (‖v‖² not below the previous one by
      // kStallFraction relative) is a stall when x came back to where the previous one was (‖x‖
      // the same to kStallFraction relative: a cycle), or when only rows of W left since (no
      // hard row) and one of them is back in W (a slide: a W row whose multiplier is of the
      // wrong sign at the level of rounding leaves, the step crosses it again, and x slides
      // along a direction the level does not see). A walk along a flat optimal face on which
      // other W rows leave, none returning, is progress, not a stall. A slide may end too, by
      // reaching another row: a random hierarchy of lexls_golden ("large 30 warm") slides by
      // ~0.1 a round (row 50 leaves and rejoins, ‖v‖² the same) for 9 rounds and more, and
      // then converges in 67 iterations; given up after 9 rounds it restarted cold, 660 in all.
      // So a slide is given up after kSlideFactor times as many rounds as a cycle. A
      // warm start that meets more than degenerate_steps_before_bland of them in a row is given
      // up at once, and the driver restarts cold as at the warm budget (at most once: the cold
      // attempt has no guess and never gives up so). Optima reached without moving, or after
      // hard rows left (the exchanges of rows at one degenerate vertex, whose steps between
      // exchanges are short but not zero), are left to Bland's rule and the vertex test
      // (note_step). Measured (doc/benchmarks.md §1.6): a deferrable stop's level 1 went between
      // the same two points (a step of length 0.50, a drop, a full step back) until its budget,
      // ~800 iterations, where a cold start takes ~150; a Hierarchy 3 collision level
      // (tests/data/tail/hierarchy3-slide.dat) dropped and crossed again one W row 3e-12 inside
      // its bound, x sliding by 9e-4 a round, until its budget (1 000 iterations, then 161 cold).
      const double x_norm = ws.x.head(ws.n).norm();
      const bool flat = moved > std::sqrt(kStallFraction) * (1.0 + x_norm) &&
                        level_sq >= optimum_sq * (1.0 - kStallFraction);
      const bool came_back = std::abs(x_norm - optimum_x_norm) <= kStallFraction * (1.0 + x_norm);
      // A slide: a W row that left since the last optimum is back in W here (it was crossed again).
      bool rejoined = false;
      for (const Index i : dropped_rows) {
        const Row s = ws.status[static_cast<std::size_t>(i)];
        rejoined = rejoined || s == Row::kObjUpper || s == Row::kObjLower;
      }
      const bool back = flat && came_back;
      const bool slide = flat && !came_back && !hard_dropped && rejoined;
      stalled_optima = back ? stalled_optima + 1 : 0;
      slid_optima = slide ? slid_optima + 1 : 0;
      const Index b = ws.settings->degenerate_steps_before_bland;
      if (warm_started && (stalled_optima > b || slid_optima > kSlideFactor * b)) return Status::kIterationLimit;
      descended = level_sq < optimum_sq * (1.0 - kStallFraction);
      optimum_sq = level_sq;
      optimum_x_norm = x_norm;
      hard_dropped = false;
      dropped_rows.clear();
      moved = 0.0;
    }
    const double dual_tol = ws.settings->dual_tolerance * std::clamp(dual_scale, kDualScaleFloor, 1.0);
    // Strict complementarity (every multiplier of an inequality, in W or hard, clearly of the
    // right sign), one of the conditions of optimum_unique.
    bool strict = true;
    if (least_norm) {
      ws.g.head(ws.n) = ws.x.head(ws.n);
    } else {
      for (Index i = begin; i < end; ++i) {
        const Row s = ws.status[static_cast<std::size_t>(i)];
        if (!is_objective(s)) continue;
        ++objective_rows;
        const double v = ws.y[i] - ws.objective_bound(i);
        const double signed_multiplier = s == Row::kObjUpper ? v : (s == Row::kObjLower ? -v : 0.0);
        if (signed_multiplier * ws.row_norm[i] < -dual_tol) {
          ++objective_drops;
          if (first_objective_drop < 0) first_objective_drop = i;
        }
        if (s != Row::kObjEquality && !(signed_multiplier * ws.row_norm[i] > kStrictFactor * dual_tol)) strict = false;
        const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
        if (sv >= 0) {
          ws.g[sv] += v * ws.simple_coef[i];
        } else {
          ws.g.head(ws.n) += v * ws.h->A.row(i).transpose();
        }
      }
    }
    if (objective_drops > 0) {
      exact_landed = false;
      ++ws.info.iterations;
      note_step(0.0);
      exchange_objective_rows(begin, end, rr, dual_tol, objective_drops, objective_rows, first_objective_drop,
                              descended);
      continue;
    }
    Index drop = -1;
    Index drop_position = -1;
    double worst_multiplier = 0.0;  // the most negative scaled hard multiplier
    if (ws.k > 0) {
      // T μ = −Yᵀ g.
      ws.mu.head(ws.k).noalias() = ws.Q.leftCols(ws.k).topRows(ws.n).transpose() * ws.g.head(ws.n);
      ws.mu.head(ws.k) *= -1.0;  // (a negated product inside noalias() would allocate a temporary)
      solve_t(ws, ws.k, ws.mu.data());
      double worst = -dual_tol;
      for (Index c = 0; c < ws.k; ++c) {
        const Index row = ws.active_row[static_cast<std::size_t>(c)];
        double scaled = 0.0;
        if (!hard_inequality_multiplier(c, &scaled)) continue;
        if (!(scaled > kStrictFactor * dual_tol)) strict = false;
        if (scaled >= -dual_tol) continue;
        if (bland ? (drop < 0 || row < drop) : scaled < worst) {
          worst = scaled;
          drop = row;
          drop_position = c;
        }
      }
      worst_multiplier = worst;
    }
    if (vertex_optimal) {
      // The vertex test found no direction of descent from x that the rows at their bounds
      // allow: the multipliers of the wrong sign there are the vertex's degeneracy, not a way
      // down (see vertex_test).
      drop = -1;
      strict = false;
    }
    if (drop >= 0) hard_dropped = true;  // a hard row leaves, by itself or in the vertex test
    if (drop >= 0 && bland && !vertex_stuck && !least_norm) {
      // More than degenerate_steps_before_bland steps of zero length in a row (rows leaving by
      // their multipliers and other rows through the same point blocking at once): a
      // degenerate vertex. Test it whole instead of exchanging its rows one at a time by
      // Bland's rule (Hierarchy 2's collision levels: up to 61 such pairs a level).
      vertex_test(begin, end, dual_tol);
      exact_landed = false;
      continue;
    }
    if (drop < 0) {
      // Optimal on this active set, up to the regularization of the steps (ε biases them, and
      // amplifies rounding in directions the level does not see). Polish: one exact step
      // (exact_step: pivoted, unregularized, rank by tolerance) from here; if it goes all
      // the way, x is the exact optimum of the active set; if a row blocks, the iterations
      // go on and the next optimum is polished again (at most kPolishRounds times a level).
      if (least_norm || rr == 0 || exact_landed || polish_rounds >= kPolishRounds) {
        level_unique = !least_norm && optimum_unique(strict);
        return Status::kSolved;
      }
      // A factor whose every direction is seen far above ε (|R_cc| > 1e6 ε) biases the step by
      // less than 1e-12 of its length: the regularized optimum is the exact one already.
      if (polish_rounds == 0 && !ws.d_stale && !ws.r_normal && objective_has_full_rank(ws)) {
        level_unique = optimum_unique(strict);
        return Status::kSolved;
      }
      ++polish_rounds;
      // A factor of clearly full rank (σ_min(R) > kRefineFactor ε, and conditioned well
      // enough for the semi-normal d): the regularized optimum x_ε is off the exact one by
      // (ε/σ)² relative at most. One regularized step from x_ε with d recomputed from the
      // true residual (a proximal-point iteration) takes that to (ε/σ)⁴, below rounding,
      // for the price of recompute_d, instead of exact_step's refactorization.
      if (ws.r_valid && !ws.d_stale && refinement_converges(ws)) {
        refine_next = true;
        ws.d_stale = true;
      } else {
        exact_next = true;
      }
      continue;
    }
    ++ws.info.iterations;
    note_step(0.0);
    if (warm_started && !bland) {
      // Warm-started, the hard inequalities are mostly the guess's (kept at a level's end or
      // pinned), and a wrong guess makes several of them wrong at once: every one whose
      // multiplier is at least half as negative as the worst leaves together with it (last
      // position first: positions shift). Optimality is still decided by the multiplier
      // test, which the solve must pass to end; a dropped row that was needed blocks again.
      // Measured (doc/solver.md): bench_lexls warm_sample iterations summed over the
      // sequence H1 505 → 399, H2 739 → 568, H3 726 → 560. Cold solves keep the single
      // drop: the same rule there cost the random family 3711 → 4730 iterations.
      const double cut = std::min(-dual_tol, kBulkDropFraction * worst_multiplier);
      for (Index c = ws.k - 1; c >= 0; --c) {
        const Index row = ws.active_row[static_cast<std::size_t>(c)];
        double scaled = 0.0;
        if (!hard_inequality_multiplier(c, &scaled)) continue;
        if (c != drop_position && !(scaled < cut)) continue;
        hard_remove(ws, c);
        ws.status[static_cast<std::size_t>(row)] = Row::kInactive;
      }
    } else {
      hard_remove(ws, drop_position);
      ws.status[static_cast<std::size_t>(drop)] = Row::kInactive;
    }
    exact_landed = false;
  }
}

// ------------------------------------------------------------------ the exchange in W
// What the multiplier test does with objective row i at the level's optimum on its active set:
// its multiplier is its violation, signed by the bound it is held at; of the wrong sign (below
// −dual_tol, scaled by the row's norm, into *scaled) the row either went through its whole
// interval (violated on the other side: it switches side and stays in W) or lies strictly inside
// its bounds (it leaves W).
LevelSolver::ObjectiveExit LevelSolver::objective_exit(Index i, double dual_tol, double* scaled) const {
  const Row s = ws.status[static_cast<std::size_t>(i)];
  if (s != Row::kObjUpper && s != Row::kObjLower) return ObjectiveExit::kStays;
  const double v = ws.y[i] - ws.objective_bound(i);
  *scaled = (s == Row::kObjUpper ? v : -v) * ws.row_norm[i];
  if (*scaled >= -dual_tol) return ObjectiveExit::kStays;
  const double tol = ws.feas_tol(i);
  const bool through = s == Row::kObjUpper ? ws.y[i] < ws.lo[i] - tol : ws.y[i] > ws.up[i] + tol;
  return through ? ObjectiveExit::kSwitches : ObjectiveExit::kLeaves;
}

// The multiplier test's exchange in W (iterate), given its counts over the level's rows: the
// objective rows (|W|, equalities included), those of the wrong sign, the first of them; and
// whether this optimum's true ‖v‖² is below the previous optimum's. Every row that went through
// its interval switches side. The rows strictly inside their bounds leave W all at once, as this
// method always did, but for one case: on the first level (begin = 0: no level above, so no hard
// row), when leaving would take W below r rows (r = the free dimension) for the second time in
// the level, only the one with the most negative multiplier leaves (ties to the smallest index),
// as a hard inequality does. The step of a W with fewer
// rows than free directions is the regularized minimum-norm one, which puts every row left in W
// at its bound, moves x far and crosses the inactive rows (the ones just dropped among them) at
// rates far above its own decrease, so that each line search after it stops after one to three
// rows; once is one refill of W, but a level that comes back to W ≥ r only to drop below it
// again goes round that refill (21 times in level 1 of a stop's restart: doc/solver.md, "The
// exchange in W"). The rows left in W inside their bounds still count in the model the next step goes down
// on, so a single drop is made only while the optima go down: one that did not (a row dropped
// alone and crossed again, round and round, as on a random conflicting hierarchy) drops them
// all, whose step goes down on the level's true ‖v‖². Only the first level: on the levels below
// (Hierarchies 2 and 3's collision levels) the same rule changed the closed loop's answers beyond
// rounding (doc/benchmarks.md §1.6). Under Bland's rule only the row `bland_row` is looked at, as
// before. Where no row is singled out the operations are the former ones, in the same order.
void LevelSolver::exchange_objective_rows(Index begin, Index end, Index rr, double dual_tol, Index wrong_sign,
                                          Index objective_rows, Index bland_row, bool descended) {
  Index inside = 0;
  Index leaving = -1;  // the most negative of the rows inside their bounds
  double worst = 0.0;
  for (Index i = begin; i < end && !bland; ++i) {
    double scaled = 0.0;
    if (objective_exit(i, dual_tol, &scaled) != ObjectiveExit::kLeaves) continue;
    ++inside;
    if (leaving < 0 || scaled < worst) {
      worst = scaled;
      leaving = i;
    }
  }
  const bool keeps_r = objective_rows - inside >= rr;
  const bool all_at_once = bland || !descended || keeps_r || !w_fell_below_r || begin > 0;
  if (all_at_once && !bland && !keeps_r) w_fell_below_r = true;
  // A downdate costs about 3 r² flops a row, a rebuild about (|W| + r) r² (Cholesky) to
  // 2 (|W| + r) r² (Householder): many drops at once (a cold start's first level drops
  // dozens of the rows violated at x = 0) are cheaper by one rebuild.
  if (all_at_once && ws.r_valid && !bland && 3 * wrong_sign > objective_rows - wrong_sign + rr) ws.r_valid = false;
  for (Index i = begin; i < end; ++i) {
    if (bland && i != bland_row) continue;
    double scaled = 0.0;
    const ObjectiveExit exit = objective_exit(i, dual_tol, &scaled);
    if (exit == ObjectiveExit::kStays) continue;
    Row& s = ws.status[static_cast<std::size_t>(i)];
    if (exit == ObjectiveExit::kSwitches) {
      s = s == Row::kObjUpper ? Row::kObjLower : Row::kObjUpper;  // violated on the other side
    } else if (all_at_once || i == leaving) {
      if (ws.r_valid && !r_remove_row(ws, i)) ws.r_valid = false;
      s = Row::kInactive;
      dropped_rows.push_back(i);
    }
  }
  ws.d_stale = true;
}

// ------------------------------------------------------------------ the vertex test
// At a degenerate vertex (doc/solver.md, "Degenerate vertices: the vertex tested whole") more
// rows of the levels above are at their bounds than there are directions, and dropping the
// most negative multiplier's row gives a step that another of them blocks at once. The test:
// with n_i the normal of row i signed toward its feasible side (a_i at a lower bound, −a_i at
// an upper one) over the rows at their bounds at x (the active ones and the inactive ones within
// their feasibility tolerance; equalities with either sign), the nonnegative least-squares
// problem min ‖g − Σ c_i n_i‖, c_i ≥ 0 for the inequalities, g the level's gradient. Its
// residual ρ is the projection of g on the polar of their cone: ρ = 0 proves x optimal for the
// level (no direction of descent that they allow); else d = −ρ is one that none of them blocks
// (n_iᵀ d = −n_iᵀ ρ ≥ 0) with gᵀd = −‖ρ‖² < 0. Solved by Lawson and Hanson's active-set method
// on the hard set itself: its passive set is the active set (Yᵀ [n_P] = T: the least-squares
// coefficients are the signed multipliers, and ρ = Z Zᵀ g), a column joins by hard_add, leaves
// by hard_remove. Then x moves along d by an exact line search of the level (or stays, when
// ρ is within the dual tolerance). One iteration in all.
void LevelSolver::vertex_test(Index begin, Index end, double dual_tol) {
  ++ws.info.iterations;
  note_step(0.0);
  ws.r_valid = false;  // Z changes: R is rebuilt at the next step
  const Index guard = 4 * (ws.n + 8);
  if (!vertex_passive_set(guard)) {
    vertex_stuck = true;
    return;
  }
  const double rho_norm = ws.dx.head(ws.n).norm();
  if (!(rho_norm > dual_tol)) {
    vertex_optimal = true;
    return;
  }
  const Index before = degenerate_run;
  if (!vertex_step(begin, end)) {
    vertex_stuck = true;
  } else if (degenerate_run > before) {
    // The step along −ρ was rounding of x (negligible_step): the vertex cannot be left by more,
    // so x is the level's optimum to rounding (a level at ‖v‖² = 5e-23 whose gradient, 7.5e-15,
    // was all rounding went on so until the iteration limit).
    vertex_optimal = true;
  }
}

// The active rows' least-squares coefficients of g, signed (≥ 0 is the right sign for an
// inequality), in position order, into mu: T μ = −Yᵀ g. Yᵀ g is kept in ws.y_g: its first *kept
// entries are those of columns of Y that no update changed since they were computed (g does not
// change during the vertex test; hard_add leaves Y's columns, hard_remove(p) those before p).
void LevelSolver::signed_multipliers(Index* kept) {
  if (ws.k == 0) return;
  *kept = q_columns_times(ws, std::min(*kept, ws.k), ws.k, ws.g, ws.y_g);
  ws.mu.head(ws.k) = -ws.y_g.head(ws.k);
  solve_t(ws, ws.k, ws.mu.data());
  for (Index c = 0; c < ws.k; ++c) {
    if (ws.status[static_cast<std::size_t>(ws.active_row[static_cast<std::size_t>(c)])] == Row::kHardLower) {
      ws.mu[c] = -ws.mu[c];
    }
  }
}

// Lawson-Hanson on the hard set (see vertex_test). The coefficients of the current passive set
// are kept in basic_z (position order), feasible (≥ 0 for inequalities). On return (true) the
// active set is the NNLS solution's passive set and dx holds ρ = Z Zᵀ g. False when the guard on
// its steps or on dependent rows is reached (the active set is then a valid one, x unchanged).
bool LevelSolver::vertex_passive_set(Index guard) {
  const double rank_tol = ws.settings->rank_tolerance;
  std::array<Index, kVertexExcluded> excluded{};
  Index excluded_count = 0;
  // The rows of the levels above at a bound at x, and at which: x does not move in the test, so
  // they are found once (the active inequalities among them, which can leave, included); each
  // outer step looks at those of them that are inactive then, in row order.
  Index at_bound = 0;
  for (Index i = 0; i < ws.level_begin_; ++i) {
    const Row s = ws.status[static_cast<std::size_t>(i)];
    if (s != Row::kInactive && s != Row::kHardLower && s != Row::kHardUpper) continue;
    const double tol = ws.feas_tol(i);
    const bool at_upper = ws.up[i] < kInfinity && std::abs(ws.y[i] - ws.up[i]) <= tol;
    const bool at_lower = !at_upper && ws.lo[i] > -kInfinity && std::abs(ws.y[i] - ws.lo[i]) <= tol;
    if (at_upper || at_lower) ws.vertex_rows[static_cast<std::size_t>(at_bound++)] = {i, at_upper};
  }
  // Start from the active set with its coefficients clamped at zero: the first interpolation
  // then removes every row of the wrong sign at once. mu holds the least-squares coefficients z
  // of the current passive set throughout: they are solved again only where it changes (a
  // removal pass, a row joined), so a dependent row's rejection or the first step solves none.
  Index kept = 0;  // the entries of ws.y_g still Yᵀ g (signed_multipliers)
  signed_multipliers(&kept);
  for (Index c = 0; c < ws.k; ++c) ws.basic_z[c] = ws.hard_inequality_at(c) ? std::max(ws.mu[c], 0.0) : ws.mu[c];
  for (Index steps = 0;; ++steps) {
    if (steps > guard) return false;
    // Inner loop: with the least-squares coefficients z (mu) on the passive set, if some
    // inequality's is not positive, move from basic_z toward z as far as every coefficient stays
    // ≥ 0 and remove the rows that reach zero (the objective ‖g − N c‖ decreases along the way).
    double alpha = 1.0;
    Index first = -1;
    for (Index c = 0; c < ws.k; ++c) {
      if (!ws.hard_inequality_at(c) || ws.mu[c] > 0.0) continue;
      const double gap = ws.basic_z[c] - ws.mu[c];
      const double a = gap > 0.0 ? ws.basic_z[c] / gap : 0.0;
      if (first < 0 || a < alpha) {
        alpha = a;
        first = c;
      }
    }
    if (first >= 0) {
      for (Index c = 0; c < ws.k; ++c) ws.basic_z[c] += alpha * (ws.mu[c] - ws.basic_z[c]);
      for (Index c = ws.k - 1; c >= 0; --c) {
        if (!ws.hard_inequality_at(c) || (c != first && ws.basic_z[c] > 0.0)) continue;
        ws.status[static_cast<std::size_t>(ws.active_row[static_cast<std::size_t>(c)])] = Row::kInactive;
        hard_remove(ws, c);
        kept = std::min(kept, c);
        for (Index t = c; t < ws.k; ++t) ws.basic_z[t] = ws.basic_z[t + 1];
      }
      signed_multipliers(&kept);
      continue;
    }
    for (Index c = 0; c < ws.k; ++c) ws.basic_z[c] = ws.mu[c];
    // ρ = Z Zᵀ g, the part of g that the passive set does not explain.
    const Index rr = ws.r();
    if (rr == 0) {
      ws.dx.head(ws.n).setZero();
      return true;
    }
    ws.z.head(rr).noalias() = ws.Q.block(0, ws.k, ws.n, rr).transpose() * ws.g.head(ws.n);
    colmajor_times_assign(q_view(ws, ws.k, rr), ws.z.data(), ws.dx.data());  // ρ = Z (Zᵀ g)
    const double rho_norm = ws.dx.head(ws.n).norm();
    if (!(rho_norm > 0.0)) return true;
    // Outer step: the row at its bound whose signed normal ρ leans on most (per unit norm),
    // above the ratio test's threshold (a row below it cannot block the step along −ρ).
    Index best = -1;
    bool best_upper = false;
    double best_w = 0.0;
    for (Index b = 0; b < at_bound; ++b) {
      const auto [i, at_upper] = ws.vertex_rows[static_cast<std::size_t>(b)];
      if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      if (std::find(excluded.begin(), excluded.begin() + excluded_count, i) != excluded.begin() + excluded_count) {
        continue;
      }
      const double w = (at_upper ? -1.0 : 1.0) * ws.row_dot(i, ws.dx);
      if (!(w > 10.0 * rank_tol * ws.row_norm[i] * rho_norm)) continue;
      const double lean = w / ws.row_norm[i];
      if (lean > best_w) {
        best_w = lean;
        best = i;
        best_upper = at_upper;
      }
    }
    if (best < 0) return true;
    ws.status[static_cast<std::size_t>(best)] = best_upper ? Row::kHardUpper : Row::kHardLower;
    if (!hard_add(ws, best, /*update_r=*/false)) {
      ws.status[static_cast<std::size_t>(best)] = Row::kInactive;
      if (excluded_count == kVertexExcluded) return false;
      excluded[static_cast<std::size_t>(excluded_count++)] = best;
      continue;  // hard_add changed nothing: mu is still z
    }
    ws.basic_z[ws.k - 1] = 0.0;
    signed_multipliers(&kept);
  }
}

// The step along d = −ρ (dx holds ρ, in the free space of the active set): the ratio test over
// the inactive rows of the levels above and an exact line search of the level along d (its
// objective rows' ‖v‖² is φ₀ + 2α gᵀd + α² ‖A_W d‖² along it, plus the rows it crosses). True
// when x moved.
bool LevelSolver::vertex_step(Index begin, Index end) {
  ws.dx.head(ws.n) *= -1.0;
  const double dx_norm = ws.dx.head(ws.n).norm();
  rows_times(ws, end, ws.dx, ws.dy);
  double alpha_hard = std::numeric_limits<double>::infinity();
  Index blocking = -1;
  bool at_upper = false;
  ratio_test(0, begin, dx_norm, &alpha_hard, &blocking, &at_upper);
  double slope = 0.0, curvature = 0.0;  // ½ φ_W′(0) and ½ φ_W″ along d
  for (Index i = begin; i < end; ++i) {
    if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
    slope += (ws.y[i] - ws.objective_bound(i)) * ws.dy[i];
    curvature += ws.dy[i] * ws.dy[i];
  }
  if (!(slope < 0.0)) return false;
  const Index count = level_breakpoints(begin, end, dx_norm, alpha_hard);
  Index crossed = 0;
  const double alpha = crossing_minimum(count, -slope, curvature, alpha_hard, &crossed);
  if (!(alpha > 0.0) || !std::isfinite(alpha)) return false;
  ws.x.head(ws.n) += alpha * ws.dx.head(ws.n);
  ws.y.head(end) += alpha * ws.dy.head(end);
  ws.d_stale = false;
  note_step(alpha * dx_norm);
  for (Index c = 0; c < crossed; ++c) {
    const Index i = ws.breakpoints[static_cast<std::size_t>(c)].second;
    ws.status[static_cast<std::size_t>(i)] = ws.dy[i] > 0.0 ? Row::kObjUpper : Row::kObjLower;
  }
  if (crossed == count && alpha == alpha_hard && blocking >= 0) {
    take_blocking(begin, end, blocking, at_upper, /*update_r=*/false);
  }
  return true;
}

// The multiplier of the active hard row in position c, from mu (T μ = −Yᵀ g), signed so that
// a negative value is the wrong sign and scaled by the row's norm; false (and *scaled
// untouched) for equalities, which have no sign to check.
bool LevelSolver::hard_inequality_multiplier(Index c, double* scaled) const {
  const Index row = ws.active_row[static_cast<std::size_t>(c)];
  const Row s = ws.status[static_cast<std::size_t>(row)];
  if (s == Row::kHardUpper) {
    *scaled = ws.mu[c] * ws.row_norm[row];
  } else if (s == Row::kHardLower) {
    *scaled = -ws.mu[c] * ws.row_norm[row];
  } else {
    return false;
  }
  return true;
}

// False when solve_step left a dead direction (a diagonal entry of R within kDeadFactor ε) at
// zero and z then does not go down on R's own model of the level: ‖R z − d‖ ≥ ‖d‖, the W rows'
// regularized ‖d − α R z‖² no lower at α = 1 than at 0. Zeroing z_c is right when row c of
// R z = d is rounding alone (then z is the minimum with that direction held); when it is not,
// the rows below c were solved without row c, and the line search, whose model D (1 − α)² assumes
// R z = d, can raise the level (found on a deferrable stop's scan candidate, whose level 1 went
// round three optima, each above the one before, until the iteration limit; doc/solver.md,
// "Dead directions"). A step whose decrease ‖d‖² is rounding of the W rows' ‖v‖² passes: the
// exact step there only exchanges rows at that level of rounding. Costs nothing without a dead
// entry.
bool LevelSolver::step_goes_down(Index rr) const {
  const double dead = kDeadFactor * ws.eps;
  bool any_dead = false;
  for (Index c = 0; c < rr && !any_dead; ++c) {
    const double rcc = ws.R(c, c);
    any_dead = !(rcc != 0.0 && std::abs(rcc) > dead);
  }
  if (!any_dead) return true;
  double miss_sq = 0.0;
  for (Index c = 0; c < rr; ++c) {
    double row = -ws.d[c];
    for (Index j = c; j < rr; ++j) row += ws.R(c, j) * ws.z[j];
    miss_sq += row * row;
  }
  const double reducible = ws.d.head(rr).squaredNorm();
  if (miss_sq <= kDeadStepResidual * kDeadStepResidual * reducible) return true;
  // A step whose whole decrease ‖d‖² is rounding of the level's ‖v‖² over W changes nothing
  // either way (and the exact step would only shuffle rows at that level of rounding).
  double level_sq = 0.0;
  for (Index i = ws.level_begin_; i < ws.level_end_; ++i) {
    if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
    const double v = ws.objective_bound(i) - ws.y[i];
    level_sq += v * v;
  }
  return reducible <= kDeadStepFloor * level_sq;
}

// The rows of the level [begin, end) that the step along dx (dy = A dx) takes to a bound before
// alpha_cap: ws.breakpoints[0, count), in no order (crossing_minimum orders what it reads).
Index LevelSolver::level_breakpoints(Index begin, Index end, double dx_norm, double alpha_cap) {
  const BoundSteps steps(ws, dx_norm);
  const Row* status = ws.status.data();
  std::pair<double, Index>* breakpoints = ws.breakpoints.data();
  Index count = 0;
  for (Index i = begin; i < end; ++i) {
    if (status[i] != Row::kInactive) continue;
    double a_i = 0.0;
    bool upper_side = false;
    if (!steps.step(i, &a_i, &upper_side)) continue;
    if (a_i < alpha_cap) breakpoints[count++] = {a_i, i};
  }
  return count;
}

// Puts into ws.breakpoints[c] the smallest of [c, count) by (where, row), given [0, c) ordered so
// already: (where, row) is a strict total order (rows are distinct, where is never NaN), so the
// breakpoints come out as std::sort of all of them would give, bit for bit, while the line search
// reads only the few it crosses (1.7 of 25 on average on the deferrable stop's scan cycle,
// doc/benchmarks.md §1.6): the first kSelectedBreakpoints by selection, the rest sorted at once.
void LevelSolver::order_breakpoint(Index c, Index count) {
  auto& bp = ws.breakpoints;
  if (c < kSelectedBreakpoints) {
    Index best = c;
    for (Index j = c + 1; j < count; ++j) {
      if (bp[static_cast<std::size_t>(j)] < bp[static_cast<std::size_t>(best)]) best = j;
    }
    std::swap(bp[static_cast<std::size_t>(c)], bp[static_cast<std::size_t>(best)]);
  } else if (c == kSelectedBreakpoints) {
    std::sort(bp.begin() + c, bp.begin() + count);
  }
}

// The minimum along the step of the level's ‖v‖², ½ φ′(α) = α (quad + S₂) − (lin + S₁) over the
// `count` breakpoints (S₂ = Σ dyᵢ², S₁ = Σ dyᵢ² αᵢ over the rows crossed so far; lin and quad
// the objective rows' own terms), at most alpha_cap. *crossed: the rows crossed before it.
double LevelSolver::crossing_minimum(Index count, double lin, double quad, double alpha_cap, Index* crossed) {
  double s1 = 0.0, s2 = 0.0;
  Index c = 0;
  double alpha = alpha_cap;
  for (; c < count; ++c) {
    order_breakpoint(c, count);
    const auto [a_b, i] = ws.breakpoints[static_cast<std::size_t>(c)];
    const double stationary = (lin + s1) / std::max(quad + s2, 1e-300);
    if (stationary <= a_b) {
      alpha = stationary;
      break;
    }
    s1 += ws.dy[i] * ws.dy[i] * a_b;
    s2 += ws.dy[i] * ws.dy[i];
  }
  if (c == count) alpha = std::min(alpha_cap, (lin + s1) / std::max(quad + s2, 1e-300));
  *crossed = c;
  return alpha;
}

// A step that passes through the bounds of this level's rows: along dx (dy = A dx), the
// level's true violation ‖v‖² is convex and piecewise quadratic in the step length α; rows of
// the level that cross a bound just add a term, so the step goes to the minimum of that
// function (or to the first row of a level above that blocks), and every row it crossed joins
// W at once. Returns false, having changed nothing, when no row of this level would block
// before the full step or the hard rows (no breakpoint): the step is then the hard rows' ratio
// test's, which no row of the level can block (iterate tests them no further).
// alpha_hard, blocking_hard, hard_upper: the ratio test's answer over the hard rows [0, begin).
bool LevelSolver::line_search(Index begin, Index end, Index rr, double dx_norm, double alpha_hard,
                              Index blocking_hard, bool hard_upper) {
  const Index count = level_breakpoints(begin, end, dx_norm, alpha_hard);
  if (count == 0) return false;
  // ½ φ′(α) = α (D + S₂) − (D + S₁) with D = ‖d‖² (the W rows: φ_W = D (1 − α)² + const)
  // and, over the rows crossed so far, S₂ = Σ dyᵢ², S₁ = Σ dyᵢ² αᵢ.
  const double big_d = ws.d.head(rr).squaredNorm();
  Index crossed = 0;
  const double alpha = crossing_minimum(count, big_d, big_d, alpha_hard, &crossed);
  ws.x.head(ws.n) += alpha * ws.dx.head(ws.n);
  ws.y.head(end) += alpha * ws.dy.head(end);
  if (ws.r_valid) ws.d.head(rr) *= (1.0 - alpha);
  ++ws.info.iterations;
  note_step(alpha * dx_norm);
  for (Index c = 0; c < crossed; ++c) {
    const Index i = ws.breakpoints[static_cast<std::size_t>(c)].second;
    ws.status[static_cast<std::size_t>(i)] = ws.dy[i] > 0.0 ? Row::kObjUpper : Row::kObjLower;
    if (ws.r_valid) r_add_row(ws, i);
  }
  if (crossed == count && alpha == alpha_hard && blocking_hard >= 0) {
    take_blocking(begin, end, blocking_hard, hard_upper, /*update_r=*/true);
  }
  return true;
}

// The ratio test over the inactive rows of [from, to) along dx (dy = A dx): the largest
// α ≤ *alpha keeping them within their bounds, and the first row to block (smallest index on
// ties, which is also Bland's rule).
void LevelSolver::ratio_test(Index from, Index to, double dx_norm, double* alpha, Index* blocking,
                             bool* at_upper) const {
  const BoundSteps steps(ws, dx_norm);
  for (Index i = from; i < to; ++i) {
    if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
    double a_i = 0.0;
    bool upper_side = false;
    if (!steps.step(i, &a_i, &upper_side)) continue;
    if (a_i < *alpha) {
      *alpha = a_i;
      *blocking = i;
      *at_upper = upper_side;
    }
  }
}

// A row reached a bound: a row of this level joins the objective set, a row of a level above
// the hard set.
void LevelSolver::take_blocking(Index begin, Index end, Index blocking, bool at_upper, bool update_r) {
  ws.y[blocking] = at_upper ? ws.up[blocking] : ws.lo[blocking];
  if (blocking >= begin && blocking < end) {
    ws.status[static_cast<std::size_t>(blocking)] = at_upper ? Row::kObjUpper : Row::kObjLower;
    if (update_r && ws.r_valid) {
      r_add_row(ws, blocking);
    } else {
      ws.r_valid = false;
    }
  } else {
    ws.status[static_cast<std::size_t>(blocking)] = at_upper ? Row::kHardUpper : Row::kHardLower;
    if (!hard_add(ws, blocking, update_r)) {
      // Cannot happen in exact arithmetic (the row moved along the free space); keep it
      // inactive at its bound.
      ws.status[static_cast<std::size_t>(blocking)] = Row::kInactive;
    }
  }
}

// A step whose length is rounding of x (at most kZeroStep (1 + ‖x‖)): for the anti-cycling rules
// it has length zero (a degenerate vertex's exchanges can move x by 1e-13 and so never brought
// Bland's rule or the vertex test on: a warm-started Hierarchy 2 went 800 iterations so).
bool LevelSolver::negligible_step(double length) const {
  return !(length > kZeroStep * (1.0 + ws.x.head(ws.n).norm()));
}

void LevelSolver::note_step(double length) {
  moved += length;
  if (!negligible_step(length)) {
    vertex_optimal = vertex_stuck = false;
    degenerate_run = 0;
    bland = false;
    return;
  }
  ++ws.info.degenerate_steps;
  if (++degenerate_run > ws.settings->degenerate_steps_before_bland && !bland) {
    bland = true;
    ws.info.cycling_detected = true;
  }
}

// Holds the level's rows at their optimum for the levels below (formulation §4): rows with a
// nonzero violation (and equality rows) become hard equalities at their current value; rows
// active at a bound with zero violation become inequalities held at that value (inactive on
// a cold start, active hard rows on a warm one, see below); the others stay inequalities.
void LevelSolver::freeze_level(Index begin, Index end) {
  ws.r_valid = false;
  for (Index i = begin; i < end; ++i) {
    Row& s = ws.status[static_cast<std::size_t>(i)];
    if (is_objective(s)) {
      const double v = ws.y[i] - ws.objective_bound(i);
      // Rows with a clear violation become equalities (permanent: cheap for the levels
      // below). A small violation may be a zero one that rounding left (on levels whose
      // optimum is large, x carries absolute errors above the feasibility tolerance): such a
      // row becomes an inequality with its bound moved to where it is, which is exact
      // either way (the level's optimal set is the set where no row's violation exceeds its
      // optimal one, the optimal violations being unique).
      if (s == Row::kObjEquality || std::abs(v) > kFreezeEqualityFactor * ws.feas_tol(i)) {
        ws.lo[i] = ws.up[i] = ws.y[i];
        s = Row::kHardEquality;
        if (!hard_add(ws, i, false) && !swap_in_equality(ws, i)) {
          s = Row::kImplicitEquality;
        }
      } else {
        // Satisfied, at its bound: an inequality for the levels below, held where it is.
        // Cold, it becomes inactive and the ratio test brings it back if a lower level
        // pushes on it: the rows a first level ends on are where its search happened to
        // stop (kept active, Hierarchy 1's objective level had to drop them one per
        // iteration: 42 -> 72 iterations). Warm-started, they are mostly the guessed active
        // rows, which the levels below need: they stay active (hard), and are dropped by the
        // multiplier test if a lower level does not want them (warm_sample iterations:
        // H1 5 -> 3, H2 9 -> 6, H3 13 -> 7; doc/solver.md).
        ws.lo[i] = std::min(ws.lo[i], ws.y[i]);
        ws.up[i] = std::max(ws.up[i], ws.y[i]);
        const Row held = s == Row::kObjUpper ? Row::kHardUpper : Row::kHardLower;
        s = Row::kInactive;
        if (warm_started && hard_add(ws, i, false)) s = held;
      }
    } else if (s == Row::kInactive) {
      ws.lo[i] = std::min(ws.lo[i], ws.y[i]);
      ws.up[i] = std::max(ws.up[i], ws.y[i]);
    }
  }
}

}  // namespace crowdwalk::lexls::detail
