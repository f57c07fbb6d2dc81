// The hard set (doc/solver.md, "Factorization updates"): rows joining and leaving Y, T.
#include "solver_hard_set.hpp"

#include "solver_factor.hpp"
#include "solver_products.hpp"
#include "solver_simd.hpp"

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
// A hard-set update rotates adjacent columns of Q in a chain: hard_add bottom up, (c − 1, c) for
// c = n − 1 … k + 1 (those with w_c = 0 skipped), hard_remove top down, (c, c + 1) for c = p …
// k − 2. Its rotations are found first (they depend on w or T alone, never on Q), then applied
// by rotate_q_chain row block by row block: an entry of Q goes through the rotations of its
// columns in the chain's order, and each row of Q independently of the others, so every entry
// takes the same operations in the same order as when each rotation sweeps its two whole
// columns; the column a rotation shares with the next stays in registers (one load and one
// store an entry and rotation instead of two each). Q is the same bit for bit. The entries of a
// block go through the rotation as SIMD values (GCC/Clang vector extension: each lane is the
// scalar IEEE operation, rounded as the scalar code rounds), two rows a value with SSE2, four
// with AVX where the CPU has it (cpu_has_avx, solver_simd.hpp): AVX without FMA, so that nothing can be
// contracted and the lanes are the same multiplications and additions as SSE2's and the scalar
// Givens::apply's. The same bits either way (LexlsSolverHardSet, both kernels against the
// rotations one at a time).
namespace {

// Rows [row0, row0 + Vectors · lanes) of Q through the chain's rotations, in order, V a vector of
// `lanes` doubles (entries of one column of Q). Bottom up (hard_add), rotation t leaves column
// a_t + 1 final and a_t's new entries in `carry`, the next rotation's second column (unless
// rotations were skipped between them: then carry is stored and the next second column loaded);
// top down (hard_remove), it leaves a_t final and carries a_t + 1. Inlined into each kernel below,
// so that it is compiled for the kernel's instruction set.
template <typename V, Index Vectors, bool BottomUp>
[[gnu::always_inline]] inline void rotate_q_rows(double* q, Index ld, const QRotation* chain, Index count, Index row0) {
  constexpr Index kLanes = static_cast<Index>(sizeof(V) / sizeof(double));
  V carry[Vectors];
  Index carry_col = BottomUp ? chain[0].a + 1 : chain[0].a;
  for (Index r = 0; r < Vectors; ++r) load_vector(q + carry_col * ld + row0 + kLanes * r, carry[r]);
  for (Index t = 0; t < count; ++t) {
    const Index a = chain[t].a;
    V c, s, minus_s;  // the rotation's c, s and −s in every lane
    broadcast(chain[t].gv.c, c);
    broadcast(chain[t].gv.s, s);
    broadcast(-chain[t].gv.s, minus_s);
    double* qa = q + a * ld + row0;
    double* qb = qa + ld;
    if (BottomUp) {
      if (a + 1 != carry_col) {
        for (Index r = 0; r < Vectors; ++r) store_vector(q + carry_col * ld + row0 + kLanes * r, carry[r]);
        for (Index r = 0; r < Vectors; ++r) load_vector(qb + kLanes * r, carry[r]);
      }
      for (Index r = 0; r < Vectors; ++r) {
        V u;
        load_vector(qa + kLanes * r, u);
        const V v = carry[r];
        store_vector(qb + kLanes * r, minus_s * u + c * v);
        carry[r] = c * u + s * v;
      }
      carry_col = a;
    } else {
      for (Index r = 0; r < Vectors; ++r) {
        V v;
        load_vector(qb + kLanes * r, v);
        const V u = carry[r];
        store_vector(qa + kLanes * r, c * u + s * v);
        carry[r] = minus_s * u + c * v;
      }
      carry_col = a + 1;
    }
  }
  for (Index r = 0; r < Vectors; ++r) store_vector(q + carry_col * ld + row0 + kLanes * r, carry[r]);
}

// Quad (four rows, AVX): solver_simd.hpp; Pair (two rows, SSE2): solver_workspace.hpp.

// Rows [row, n) of Q by pairs: blocks of 8 rows, then of 2, then the last of an odd n as
// Givens::apply, rotation by rotation.
template <bool BottomUp>
void rotate_q_rows_sse2(double* q, Index ld, const QRotation* chain, Index count, Index row, Index n) {
  for (; row + 8 <= n; row += 8) rotate_q_rows<Pair, 4, BottomUp>(q, ld, chain, count, row);
  for (; row + 2 <= n; row += 2) rotate_q_rows<Pair, 1, BottomUp>(q, ld, chain, count, row);
  if (row == n) return;
  for (Index t = 0; t < count; ++t) chain[t].gv.apply(q[chain[t].a * ld + row], q[(chain[t].a + 1) * ld + row]);
}

#ifdef CROWDWALK_LEXLS_AVX
// Rows [0, n − n mod 4) of Q by quads (blocks of 16 rows, then of 4); returns the first row left.
template <bool BottomUp>
[[gnu::target("avx")]] Index rotate_q_rows_avx(double* q, Index ld, const QRotation* chain, Index count, Index n) {
  Index row = 0;
  for (; row + 16 <= n; row += 16) rotate_q_rows<Quad, 4, BottomUp>(q, ld, chain, count, row);
  for (; row + 4 <= n; row += 4) rotate_q_rows<Quad, 1, BottomUp>(q, ld, chain, count, row);
  return row;
}
#endif

// Q's columns rotated by ws.q_chain[0, count), in order: each (a, a + 1) as Givens::apply on each
// row (u, v) → (c u + s v, −s u + c v), bit for bit (see above).
template <bool BottomUp>
void rotate_q_chain(Workspace& ws, Index count) {
  if (count == 0) return;
  double* q = ws.Q.data();
  const Index ld = ws.Q.outerStride();
  const QRotation* chain = ws.q_chain.data();
  Index row = 0;
#ifdef CROWDWALK_LEXLS_AVX
  if (ws.q_chain_avx && cpu_has_avx()) row = rotate_q_rows_avx<BottomUp>(q, ld, chain, count, ws.n);
#endif
  rotate_q_rows_sse2<BottomUp>(q, ld, chain, count, row, ws.n);
}

}  // namespace

// T x = rhs for x in place (rhs: k entries), T's k × k upper triangle: Eigen's
// `T.topLeftCorner(k, k).triangularView<Upper>().solveInPlace(rhs)` step for step
// (triangular_solve_vector, column-major, on the left): from the bottom, panels of
// EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH columns, each solved by substitution (an entry that is exactly
// zero skipped, as Eigen does) and then taken off the rows above by Eigen's own matrix-vector
// kernel, so every entry takes the same operations in the same order. The substitution's short
// updates (1–7 entries) are plain loops here instead of Eigen's vectorized segment expressions,
// whose set-up cost more than they do (the vertex test solves this once a Lawson–Hanson step).
void solve_t(const Workspace& ws, Index k, double* rhs) {
  using LhsMapper = Eigen::internal::const_blas_data_mapper<double, Index, Eigen::ColMajor>;
  using RhsMapper = Eigen::internal::const_blas_data_mapper<double, Index, Eigen::ColMajor>;
  constexpr Index kPanel = EIGEN_TUNE_TRIANGULAR_PANEL_WIDTH;
  const double* t = ws.T.data();
  const Index ld = ws.T.outerStride();
  for (Index pi = k; pi > 0; pi -= kPanel) {
    const Index width = std::min(pi, kPanel);
    const Index start = pi - width;
    for (Index q = 0; q < width; ++q) {
      const Index i = pi - q - 1;
      if (rhs[i] == 0.0) continue;
      rhs[i] /= t[i + i * ld];
      const double xi = rhs[i];
      const double* col = t + i * ld;
      for (Index j = start; j < i; ++j) rhs[j] -= xi * col[j];
    }
    if (start > 0) {
      Eigen::internal::general_matrix_vector_product<Index, double, LhsMapper, Eigen::ColMajor, false, double, RhsMapper,
                                                     false>::run(start, width, LhsMapper(t + start * ld, ld),
                                                                 RhsMapper(rhs + start, 1), rhs, 1, -1.0);
    }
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
  // Rotate the free part of w into its first entry (column k of Q), bottom up; Q's columns at
  // the end, by the chain of these rotations.
  Index chain = 0;
  for (Index c = ws.n - 1; c > ws.k; --c) {
    if (ws.w[c] == 0.0) continue;
    double rho = 0.0;
    const Givens gv = Givens::zeroing(ws.w[c - 1], ws.w[c], &rho);
    ws.w[c - 1] = rho;
    ws.w[c] = 0.0;
    ws.q_chain[static_cast<std::size_t>(chain++)] = QRotation{c - 1, gv};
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
  rotate_q_chain</*BottomUp=*/true>(ws, chain);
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
  // T(:, p..k−2) is upper Hessenberg: rotate rows (c, c+1) of T, then Q's columns (c, c+1) by
  // the chain of these rotations.
  Index chain = 0;
  for (Index c = p; c + 1 < ws.k; ++c) {
    double rho = 0.0;
    const Givens gv = Givens::zeroing(ws.T(c, c), ws.T(c + 1, c), &rho);
    ws.T(c, c) = rho;
    ws.T(c + 1, c) = 0.0;
    for (Index col = c + 1; col + 1 < ws.k; ++col) gv.apply(ws.T(c, col), ws.T(c + 1, col));
    ws.q_chain[static_cast<std::size_t>(chain++)] = QRotation{c, gv};
    ++ws.info.factorization_updates;
  }
  rotate_q_chain</*BottomUp=*/false>(ws, chain);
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

bool q_chain_avx_available() { return cpu_has_avx(); }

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
  solve_t(ws, ws.k, ws.mu.data());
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
