// The guided warm start (doc/solver.md, "Warm start").
#include "solver_factor.hpp"
#include "solver_hard_set.hpp"
#include "solver_level.hpp"
#include "solver_products.hpp"

namespace crowdwalk::lexls::detail {

// Rows of [begin, end) that the warm-start guess marks active and that x already holds at
// that bound (within the feasibility tolerance) join the hard set as active inequalities:
// they are where the guess says, so there is nothing to aim at (guided_step would pin them
// with a zero residual) and the levels below start on the guessed active set.
void LevelSolver::activate_guessed_rows(Index begin, Index end, std::span<const RowState> guess) {
  for (Index i = begin; i < end; ++i) {
    if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
    const RowState gs = guess[static_cast<std::size_t>(i)];
    const double tol = ws.feas_tol(i);
    Row s = Row::kInactive;
    if (gs == RowState::kUpper && std::isfinite(ws.up[i]) && ws.y[i] >= ws.up[i] - tol) s = Row::kHardUpper;
    if (gs == RowState::kLower && std::isfinite(ws.lo[i]) && ws.y[i] <= ws.lo[i] + tol) s = Row::kHardLower;
    if (s != Row::kInactive && hard_add(ws, i, false)) ws.status[static_cast<std::size_t>(i)] = s;
  }
}

// Warm start: steps toward the optimum of the level on the guessed working set. Rows of the
// levels above that the guess marks active join the hard set at their bounds although x is
// not on them yet ("pinned": held where they are, aimed at their bounds); each round steps
// to the least-squares point of the active set with the pinned rows on their bounds
// (range-space part from Tᵀ u = their residuals, null-space part the level's step), as far
// as the rows outside the active set allow. When it arrives, the pinned rows are active for
// real and the level goes on from there. When a row blocks, x stops where it is (feasible:
// between x and points on the guessed bounds), the blocking row joins the active set, and
// the next round aims again, the pinned rows staying where the last step left them: a guess
// right but for a few rows costs a few rounds, where dropping the guess at the first block
// cost one iteration per active row. R is rebuilt once, on the free space the guess leaves,
// and updated after that. After min(p / 2, Settings::warm_start_rounds) rounds (p pinned rows,
// at least one round) the rows still pinned are released and the ordinary iterations go on.
void LevelSolver::guided_step(Index begin, Index end, std::span<const RowState> guess) {
  const Index k0 = ws.k;
  for (Index i = 0; i < begin; ++i) {
    if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
    const RowState gs = guess[static_cast<std::size_t>(i)];
    const bool upper = gs == RowState::kUpper;
    if (!upper && gs != RowState::kLower) continue;
    const double bound = upper ? ws.up[i] : ws.lo[i];
    if (!std::isfinite(bound)) continue;
    if (hard_add(ws, i, false)) ws.status[static_cast<std::size_t>(i)] = upper ? Row::kHardUpper : Row::kHardLower;
  }
  const Index pinned_end = ws.k;  // the pinned rows are T's columns [k0, pinned_end)
  if (pinned_end == k0) return;
  // A round costs about an iteration and saves at most one per pinned row: a guess of p rows
  // gets p / 2 rounds (at least one, at most warm_start_rounds). Measured against p / 4, p / 8
  // and a flat 8 on the controller's cycle and a Table IV-V sweep (doc/solver.md).
  const Index rounds = std::clamp<Index>((pinned_end - k0) / 2, 1, ws.settings->warm_start_rounds);
  ws.r_valid = false;
  for (Index round = 0;; ++round) {
    // Range-space part: Tᵀ u = residuals of the pinned rows (zero for the other active rows).
    for (Index c = 0; c < ws.k; ++c) {
      double res = 0.0;
      if (c >= k0 && c < pinned_end) {
        const Index row = ws.active_row[static_cast<std::size_t>(c)];
        res = (ws.status[static_cast<std::size_t>(row)] == Row::kHardUpper ? ws.up[row] : ws.lo[row]) - ws.y[row];
      }
      ws.mu[c] = res;
    }
    ws.T.topLeftCorner(ws.k, ws.k).transpose().triangularView<Eigen::Lower>().solveInPlace(ws.mu.head(ws.k));
    ws.dx.head(ws.n).noalias() = ws.Q.leftCols(ws.k).topRows(ws.n) * ws.mu.head(ws.k);  // Δx_Y
    const Index rr = ws.r();
    if (rr > 0) {
      // The level's least-squares step in the free space, seen from x + Δx_Y.
      for (Index i = begin; i < end; ++i) {
        if (is_objective(ws.status[static_cast<std::size_t>(i)])) {
          ws.dy[i] = ws.row_dot(i, ws.dx);
          ws.y[i] += ws.dy[i];
        }
      }
      if (ws.r_valid && !factor_well_conditioned(ws)) ws.r_valid = false;
      if (ws.r_valid) {
        recompute_d(ws);
      } else {
        rebuild_r(ws, begin, end);
      }
      solve_step(ws);
      for (Index i = begin; i < end; ++i) {
        if (is_objective(ws.status[static_cast<std::size_t>(i)])) ws.y[i] -= ws.dy[i];
      }
      ws.dx.head(ws.n).noalias() += ws.Q.block(0, ws.k, ws.n, rr) * ws.z.head(rr);
    }
    const double dx_norm = ws.dx.head(ws.n).norm();
    double alpha = 1.0;
    Index blocking = -1;
    bool at_upper = false;
    const bool finite = std::isfinite(dx_norm);
    if (finite && dx_norm > 0.0) {
      rows_times(ws, end, ws.dx, ws.dy);
      ratio_test(0, end, dx_norm, &alpha, &blocking, &at_upper);
      ws.x.head(ws.n) += alpha * ws.dx.head(ws.n);
      ws.y.head(end) += alpha * ws.dy.head(end);
    } else if (!finite) {
      alpha = 0.0;
    }
    ++ws.info.iterations;
    note_step(finite ? alpha * dx_norm : 0.0);
    if (blocking < 0 && alpha == 1.0) {
      for (Index c = k0; c < pinned_end; ++c) {
        const Index row = ws.active_row[static_cast<std::size_t>(c)];
        ws.y[row] = ws.status[static_cast<std::size_t>(row)] == Row::kHardUpper ? ws.up[row] : ws.lo[row];
      }
      // At the least-squares point of the active set: the residual seen from here is zero.
      if (rr > 0) ws.d.head(rr).setZero();
      ws.d_stale = false;
      return;
    }
    ws.d_stale = true;
    if (blocking >= 0) take_blocking(begin, end, blocking, at_upper, /*update_r=*/true);
    if (blocking < 0 || round + 1 >= rounds) {
      // Give up: release the rows still pinned (off their bounds, they are not active). R is
      // rebuilt once by the iterations rather than updated for every release.
      ws.r_valid = false;
      for (Index c = pinned_end - 1; c >= k0; --c) {
        ws.status[static_cast<std::size_t>(ws.active_row[static_cast<std::size_t>(c)])] = Row::kInactive;
        hard_remove(ws, c);
      }
      return;
    }
  }
}

}  // namespace crowdwalk::lexls::detail
