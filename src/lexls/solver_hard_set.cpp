// The hard set (doc/solver.md, "Factorization updates"): rows joining and leaving Y, T.
#include "solver_hard_set.hpp"

#include "solver_factor.hpp"
#include "solver_products.hpp"

namespace crowdwalk::lexls::detail {

// w = Qᵀ a_i (n).
void project_row(Workspace& ws, Index i) {
  const Index s = ws.simple_var[static_cast<std::size_t>(i)];
  if (ws.q_identity) {
    ws.w.head(ws.n) = ws.h->A.row(i).transpose();
  } else if (s >= 0) {
    ws.w.head(ws.n) = ws.simple_coef[i] * ws.Q.topLeftCorner(ws.n, ws.n).row(s).transpose();
  } else {
    q_transpose_times_row(ws, i, ws.w);
  }
}

// ------------------------------------------------------------------ hard set updates
// Columns (a, b) of Q (n entries each, contiguous) rotated by gv, as Givens::apply on each
// row: a plain loop over two restrict pointers, which the compiler vectorizes.
void rotate_q_columns(Workspace& ws, Index a, Index b, const Givens& gv) {
  double* __restrict qa = &ws.Q(0, a);
  double* __restrict qb = &ws.Q(0, b);
  const double c = gv.c, s = gv.s;
  for (Index row = 0; row < ws.n; ++row) {
    const double u = qa[row], v = qb[row];
    qa[row] = c * u + s * v;
    qb[row] = -s * u + c * v;
  }
}

// Adds row i to the active hard set. Returns false (and changes nothing) when it is linearly
// dependent on the rows already active. With update_r, R and d are carried along.
bool hard_add(Workspace& ws, Index i, bool update_r) {
  project_row(ws, i);
  const Index rr = ws.r();
  if (rr == 0) return false;
  const double free_norm = ws.w.segment(ws.k, rr).norm();
  if (!(free_norm > ws.settings->rank_tolerance * std::max(ws.row_norm[i], 1e-300))) return false;
  ws.q_identity = false;
  // Rotate the free part of w into its first entry (column k of Q), bottom up.
  for (Index c = ws.n - 1; c > ws.k; --c) {
    if (ws.w[c] == 0.0) continue;
    double rho = 0.0;
    const Givens gv = Givens::zeroing(ws.w[c - 1], ws.w[c], &rho);
    ws.w[c - 1] = rho;
    ws.w[c] = 0.0;
    rotate_q_columns(ws, c - 1, c, gv);
    if (update_r && ws.r_valid) {
      // Columns (c−1, c) of Q are columns (c−1−k, c−k) of R: rotate them, then fix the fill
      // at R(c−k, c−1−k) with a row rotation.
      const Index cl = c - 1 - ws.k, cr = c - ws.k;
      ws.R(cr, cl) = 0.0;  // below the diagonal: zero by the invariant, never stored
      for (Index row = 0; row <= cr; ++row) gv.apply(ws.R(row, cl), ws.R(row, cr));
      double rho2 = 0.0;
      const Givens gr = Givens::zeroing(ws.R(cl, cl), ws.R(cr, cl), &rho2);
      ws.R(cl, cl) = rho2;
      ws.R(cr, cl) = 0.0;
      for (Index col = cr; col < rr; ++col) gr.apply(ws.R(cl, col), ws.R(cr, col));
      gr.apply(ws.d[cl], ws.d[cr]);
      ++ws.info.factorization_updates;
    }
  }
  ++ws.info.factorization_updates;
  ws.T.col(ws.k).head(ws.k + 1) = ws.w.head(ws.k + 1);
  ws.active_row[static_cast<std::size_t>(ws.k)] = i;
  if (update_r && ws.r_valid) {
    // Drop R's first column (Q column k joins Y) and retriangularize the Hessenberg rest.
    for (Index c = 0; c + 1 < rr; ++c) {
      // R(c, c+1) and R(c+1, c+1) become the new diagonal / eliminated entries.
      double rho = 0.0;
      const Givens gv = Givens::zeroing(ws.R(c, c + 1), ws.R(c + 1, c + 1), &rho);
      ws.R(c, c + 1) = rho;
      ws.R(c + 1, c + 1) = 0.0;
      for (Index col = c + 2; col < rr; ++col) gv.apply(ws.R(c, col), ws.R(c + 1, col));
      gv.apply(ws.d[c], ws.d[c + 1]);
    }
    // Shift columns left by one so that R's column c again matches Q column k + c.
    for (Index c = 0; c + 1 < rr; ++c) ws.R.col(c).head(c + 1) = ws.R.col(c + 1).head(c + 1);
  } else {
    ws.r_valid = false;
  }
  ++ws.k;
  ++ws.updates_since_refactor;
  return true;
}

// Removes the active hard row in position p (0 ≤ p < k). R becomes invalid.
void hard_remove(Workspace& ws, Index p) {
  for (Index c = p; c + 1 < ws.k; ++c) {
    ws.T.col(c).head(c + 2) = ws.T.col(c + 1).head(c + 2);
    ws.active_row[static_cast<std::size_t>(c)] = ws.active_row[static_cast<std::size_t>(c + 1)];
  }
  // T(:, p..k−2) is upper Hessenberg: rotate rows (c, c+1) and Q columns (c, c+1).
  for (Index c = p; c + 1 < ws.k; ++c) {
    double rho = 0.0;
    const Givens gv = Givens::zeroing(ws.T(c, c), ws.T(c + 1, c), &rho);
    ws.T(c, c) = rho;
    ws.T(c + 1, c) = 0.0;
    for (Index col = c + 1; col + 1 < ws.k; ++col) gv.apply(ws.T(c, col), ws.T(c + 1, col));
    rotate_q_columns(ws, c, c + 1, gv);
    ++ws.info.factorization_updates;
  }
  --ws.k;
  ++ws.updates_since_refactor;
  // Q column k is free now. Move it to the end of Z so that R gains a last column (a cheap
  // append) instead of a first one.
  if (ws.r_valid) {
    const Index rr = ws.r();
    // Column by column (contiguous), through a scratch copy of the moved one.
    ws.house.head(ws.n) = ws.Q.col(ws.k).head(ws.n);
    for (Index c = ws.k; c + 1 < ws.n; ++c) ws.Q.col(c).head(ws.n) = ws.Q.col(c + 1).head(ws.n);
    ws.Q.col(ws.n - 1).head(ws.n) = ws.house.head(ws.n);
    if (!r_append_last_column(ws, rr)) ws.r_valid = false;
  }
}

// Recomputes Q and T from the active rows (bounds rounding drift).
void refactor_hard(Workspace& ws) {
  const Index count = ws.k;
  ws.reset_q();
  ws.k = 0;
  // Re-add equalities first, then inequalities: an equality found dependent then depends on
  // equalities alone (redundant for good); a dependent inequality becomes inactive.
  for (Index c = 0; c < count; ++c) {
    ws.breakpoints[static_cast<std::size_t>(c)].second = ws.active_row[static_cast<std::size_t>(c)];
  }
  for (int pass = 0; pass < 2; ++pass) {
    for (Index c = 0; c < count; ++c) {
      const Index i = ws.breakpoints[static_cast<std::size_t>(c)].second;
      const bool equality = ws.status[static_cast<std::size_t>(i)] == Row::kHardEquality;
      if (equality != (pass == 0)) continue;
      if (hard_add(ws, i, false)) continue;
      if (equality) {
        ws.status[static_cast<std::size_t>(i)] = Row::kImplicitEquality;
      } else {
        ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
      }
    }
  }
  ++ws.info.refactorizations;
  ws.updates_since_refactor = 0;
  ws.r_valid = false;
}

// Row i (an equality being frozen) is dependent on the active rows (w = Qᵀ a_i holds its
// coordinates): if an active inequality takes part in it, the equality takes that
// inequality's place, so that equalities (permanent) rather than inequalities (droppable)
// hold x. Returns false when a_i depends on equalities alone: it is then redundant for good.
bool swap_in_equality(Workspace& ws, Index i) {
  bool any_inequality = false;
  for (Index c = 0; c < ws.k && !any_inequality; ++c) any_inequality = ws.hard_inequality_at(c);
  if (!any_inequality) return false;
  // T α = w[0:k]: a_i = Σ α_c a_active(c).
  ws.mu.head(ws.k) = ws.w.head(ws.k);
  ws.T.topLeftCorner(ws.k, ws.k).triangularView<Eigen::Upper>().solveInPlace(ws.mu.head(ws.k));
  const double scale = ws.k > 0 ? ws.mu.head(ws.k).cwiseAbs().maxCoeff() : 0.0;
  Index best = -1;
  double best_value = 1e-8 * scale;
  for (Index c = 0; c < ws.k; ++c) {
    if (ws.hard_inequality_at(c) && std::abs(ws.mu[c]) > best_value) {
      best_value = std::abs(ws.mu[c]);
      best = c;
    }
  }
  if (best < 0) return false;
  ws.status[static_cast<std::size_t>(ws.active_row[static_cast<std::size_t>(best)])] = Row::kInactive;
  hard_remove(ws, best);
  return hard_add(ws, i, false);
}

}  // namespace crowdwalk::lexls::detail
