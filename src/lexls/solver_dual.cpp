// The dual path (doc/solver.md, "The dual path"): Goldfarb-Idnani on the last level under every row above.
#include "solver_dual.hpp"

#include <algorithm>
#include <cstring>

#include "solver_hard_set.hpp"
#include "solver_products.hpp"

namespace crowdwalk::lexls::detail {
namespace {

// One entry of elementwise's loop, on doubles or on V's (each lane the same operation; by
// reference, so that no AVX value crosses a call's ABI).
template <ElementwiseOp Op, typename T>
[[gnu::always_inline]] inline void elementwise_entry(const T& a, const T& x, T& y) {
  if constexpr (Op == ElementwiseOp::kAdd) {
    y = y + a * x;
  } else if constexpr (Op == ElementwiseOp::kSubtract) {
    y = y - a * x;
  } else {
    y = x / a;
  }
}

// Entries [i, i + lanes of V) of elementwise's loop, va = a in every lane.
template <ElementwiseOp Op, typename V>
[[gnu::always_inline]] inline void elementwise_step(const V& va, const double* x, double* y, Index i) {
  V vx, vy;
  load_vector(x + i, vx);
  load_vector(y + i, vy);
  elementwise_entry<Op>(va, vx, vy);
  store_vector(y + i, vy);
}

// elementwise's loop by V's, then at most one pair (V a quad) and one entry. Inlined into each
// instance below, so that it is compiled for the instance's instruction set.
template <ElementwiseOp Op, typename V>
[[gnu::always_inline]] inline void elementwise_by(double a, const double* x, double* y, Index len) {
  constexpr Index kLanes = static_cast<Index>(sizeof(V) / sizeof(double));
  V va;
  broadcast(a, va);
  Index i = 0;
  for (; i + kLanes <= len; i += kLanes) elementwise_step<Op>(va, x, y, i);
  if constexpr (kLanes > 2) {
    if (i + 2 <= len) {
      Pair pa;
      broadcast(a, pa);
      elementwise_step<Op>(pa, x, y, i);
      i += 2;
    }
  }
  if (i < len) elementwise_entry<Op>(a, x[i], y[i]);
}

}  // namespace

template <ElementwiseOp Op>
void elementwise_sse2(double a, const double* x, double* y, Index len) {
  elementwise_by<Op, Pair>(a, x, y, len);
}

template <ElementwiseOp Op>
void elementwise_avx(double a, const double* x, double* y, Index len) {
#ifdef CROWDWALK_LEXLS_AVX
  elementwise_by<Op, Quad>(a, x, y, len);
#else
  elementwise_sse2<Op>(a, x, y, len);
#endif
}

template <ElementwiseOp Op>
void elementwise_eigen(double a, const double* x, double* y, Index len) {
  const Eigen::Map<const Vector> vx(x, len);
  Eigen::Map<Vector> vy(y, len);
  if constexpr (Op == ElementwiseOp::kAdd) {
    vy += a * vx;
  } else if constexpr (Op == ElementwiseOp::kSubtract) {
    vy -= a * vx;
  } else {
    vy = vx / a;
  }
}

template void elementwise_sse2<ElementwiseOp::kAdd>(double, const double*, double*, Index);
template void elementwise_sse2<ElementwiseOp::kSubtract>(double, const double*, double*, Index);
template void elementwise_sse2<ElementwiseOp::kDivide>(double, const double*, double*, Index);
template void elementwise_avx<ElementwiseOp::kAdd>(double, const double*, double*, Index);
template void elementwise_avx<ElementwiseOp::kSubtract>(double, const double*, double*, Index);
template void elementwise_avx<ElementwiseOp::kDivide>(double, const double*, double*, Index);
template void elementwise_eigen<ElementwiseOp::kAdd>(double, const double*, double*, Index);
template void elementwise_eigen<ElementwiseOp::kSubtract>(double, const double*, double*, Index);
template void elementwise_eigen<ElementwiseOp::kDivide>(double, const double*, double*, Index);

namespace {

// In-place Cholesky factorization G = L Lᵀ of the lower triangle of g (size × size), left
// looking by columns (contiguous axpys; zero entries of L skipped, which matters for the
// banded Gram matrices of a controller's tracking rows). Eigen's LLT runs its blocked variant
// from size 32 on, with blocks of 8 at size 40: measured 3× slower here. False when a pivot is
// not positive.
//
// With lead > 0, the leading lead × lead block already holds L₁₁ (of an identical G₁₁) and
// only rows [lead, size) are computed: L₂₁ row by row (L₁₁ ℓᵢ = gᵢ by forward substitution,
// axpys down the columns of L₁₁, in `scratch`), then L₂₂. Each entry of L goes through the
// same sequence of operations as in the full factorization (its updates in column order, then
// one division; skipping a zero product changes at most the sign of a zero), so the result is
// that of factoring from scratch, bit for bit (dual_factor's kept factors rely on it).
//
// The nonzeros of each row i ≥ lead of L before its diagonal are listed as they appear
// (nz.row(i), nz_count[i] of them, columns in increasing order): those before lead from L₂₁'s
// row, the others as each column j is finished (its entries below the diagonal, scanned eight
// at a time where zero). Column j's updates run over row j's list, in the order of the loop
// over every p < j that tested L_jp ≠ 0, so the operations are the same; where G is block
// diagonal (LexLS's 88-variable file: 517 nonzeros in L), the scan of a row's n entries by a
// stride of n is what it saves. dual_factor's J₀ loop reads the same lists.
template <class Block>
bool cholesky_lower(Block& g, Index size, Index lead, Vector& scratch, IndexRowMatrix& nz,
                    std::vector<Index>& nz_count) {
  for (Index i = lead; i < size; ++i) {
    auto l = scratch.head(lead);
    l = g.row(i).head(lead).transpose();
    for (Index p = 0; p < lead; ++p) {
      l[p] /= g(p, p);
      if (l[p] != 0.0) elementwise<ElementwiseOp::kSubtract>(l[p], &g(p + 1, p), l.data() + p + 1, lead - p - 1);
    }
    g.row(i).head(lead) = l.transpose();
    Index count = 0;
    const double* e = l.data();
    for (Index p = next_nonzero(e, 0, lead); p < lead; p = next_nonzero(e, p + 1, lead)) nz(i, count++) = p;
    nz_count[static_cast<std::size_t>(i)] = count;
  }
  for (Index j = lead; j < size; ++j) {
    auto col = g.col(j).segment(j, size - j);
    const Index count = nz_count[static_cast<std::size_t>(j)];
    for (Index t = 0; t < count; ++t) {
      const Index p = nz(j, t);
      elementwise<ElementwiseOp::kSubtract>(g(j, p), &g(j, p), col.data(), size - j);  // col −= L_jp L_{j:, p}
    }
    const double pivot = col[0];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double diag = std::sqrt(pivot);
    col[0] = diag;
    elementwise<ElementwiseOp::kDivide>(diag, col.data() + 1, col.data() + 1, size - j - 1);
    const double* e = col.data();
    const Index len = size - j;
    for (Index r = next_nonzero(e, 1, len); r < len; r = next_nonzero(e, r + 1, len)) {
      nz(j + r, nz_count[static_cast<std::size_t>(j + r)]++) = j;
    }
  }
  return true;
}

}  // namespace

void DualPath::reserve(Index cap_n, Index cap_m) {
  // New buffers first, taken only when all exist: a failed allocation changes nothing.
  Vector c(cap_n), lambda(cap_n), r(cap_n), uc(cap_n), u(cap_n);
  Matrix l(cap_n, cap_n), gram(cap_n, cap_n);
  Matrix j = Matrix::Zero(cap_n, cap_n);
  RowMatrix jr = RowMatrix::Zero(cap_n, cap_n);
  std::vector<Index> jfirst(static_cast<std::size_t>(cap_n)), jlast(static_cast<std::size_t>(cap_n));
  for (Index i = 0; i < cap_n; ++i) jfirst[static_cast<std::size_t>(i)] = i;  // j, jr: zero
  IndexRowMatrix lnz(cap_n, cap_n);
  std::vector<Index> lnz_count(static_cast<std::size_t>(cap_n));
  RowMatrix a(cap_m, cap_n);
  std::vector<Join> log(static_cast<std::size_t>(cap_m));
  std::vector<Index> listed(static_cast<std::size_t>(cap_m));
  std::vector<RowBlock> blocks(static_cast<std::size_t>(cap_m));
  RowMatrix log_rows(cap_m, cap_n);
  Matrix log_q(cap_n, cap_n), log_t(cap_n, cap_n);
  decltype(gram_cols) cols(cap_m, cap_n);
  RowMatrix vals(cap_m, cap_n);
  std::vector<Index> count(static_cast<std::size_t>(cap_m)), valid(static_cast<std::size_t>(cap_m)),
      nonzeros(static_cast<std::size_t>(cap_m));
  Paused pause;
  pause.q.resize(cap_n, cap_n);
  pause.t.resize(cap_n, cap_n);
  pause.x.resize(cap_n);
  pause.status.resize(static_cast<std::size_t>(cap_m));
  pause.active_row.resize(static_cast<std::size_t>(cap_n));
  // The kept factors survive a change of capacity that still holds them (their values are
  // copied; the answer does not depend on where they are stored).
  const bool keep = chol_n > 0 && chol_n <= cap_n && chol_rows <= cap_m;
  if (keep) {
    l.topLeftCorner(chol_n, chol_n) = chol_l.topLeftCorner(chol_n, chol_n);
    j.topLeftCorner(chol_n, chol_n) = chol_j.topLeftCorner(chol_n, chol_n);
    jr.topLeftCorner(chol_n, chol_n) = chol_jr.topLeftCorner(chol_n, chol_n);
    std::copy_n(chol_jfirst.begin(), chol_n, jfirst.begin());
    std::copy_n(chol_jlast.begin(), chol_n, jlast.begin());
    a.topLeftCorner(chol_rows, chol_n) = chol_a.topLeftCorner(chol_rows, chol_n);
  }
  dual_c.swap(c);
  dual_lambda.swap(lambda);
  dual_r.swap(r);
  dual_uc.swap(uc);
  dual_u.swap(u);
  chol_l.swap(l);
  chol_g.swap(gram);
  chol_j.swap(j);
  chol_jr.swap(jr);
  chol_jfirst.swap(jfirst);
  chol_jlast.swap(jlast);
  chol_lnz.swap(lnz);
  chol_lnz_count.swap(lnz_count);
  chol_a.swap(a);
  join_log.swap(log);
  dual_listed.swap(listed);
  row_blocks.swap(blocks);
  join_rows.swap(log_rows);
  join_q.swap(log_q);
  join_t.swap(log_t);
  gram_cols.swap(cols);
  gram_vals.swap(vals);
  gram_count.swap(count);
  gram_valid.swap(valid);
  gram_nz.swap(nonzeros);
  std::swap(paused, pause);
  join_count = 0;  // the joins are not kept across a change of capacity
  gram_rows = 0;   // nor the gathered nonzeros
  if (!keep) {
    chol_n = chol_rows = 0;
    chol_reg = 0.0;
  }
}

// ------------------------------------------------------------------ the dual path
// (doc/solver.md, "The dual path".) When the last level P is all equalities with a positive
// definite Gram matrix G = A_Pᵀ A_P (the controller's hierarchies end with tracking plus a
// regularization of every variable) and the levels above it are all satisfiable, the
// lexicographic optimum is the solution of one convex QP,
//   min ½‖A_P x − b_P‖²  s.t.  lower_i ≤ a_i·x ≤ upper_i for every row i above level P,
// since a satisfiable level's optimal set is its feasible set within the set above (its
// optimal violation is zero). The QP is solved by the dual active-set method of Goldfarb and
// Idnani (1983): from the unconstrained minimum, the most violated constraint joins at each
// step, active ones leave when their multipliers would turn negative. In the coordinates
// u = Lᵀ x (G = L Lᵀ) the objective is a distance, ½‖u − ũ_c‖², and a row's normal n becomes
// ũ = L⁻¹ n = J₀ᵀ n (J₀ = L⁻ᵀ, kept by dual_factor). The only factors are an orthonormal basis
// Q̂₁ of the active rows' ũ (the first k columns of Q) and T (Q̂₁ᵀ L⁻¹ N = T, N the signed
// normals of the active rows): a row joins by one Gram-Schmidt step against Q̂₁ (dual_project,
// dual_append), leaves by hard_remove's rotations as in the primal method, and x-space
// directions are J₀ times u-space ones. That is Goldfarb and Idnani's J = L⁻ᵀ Q̂ with only its
// active columns J₁ = J₀ Q̂₁ represented: J₂ J₂ᵀ = J₀ (I − Q̂₁ Q̂₁ᵀ) J₀ᵀ needs no basis of the
// free space, whose update (a reflection of n × (n − k) entries per row) cost more than the
// rest of a warm solve. No level factor R to carry. A constraint that cannot join (dependent
// on the active ones, none of which can give way) proves the rows above inconsistent: the
// path is abandoned and the hierarchy solved level by level. So is any run that ends without
// passing the final checks.

// The last level qualifies: all equality rows, at least n of them (the Gram matrix's rank).
bool DualPath::dual_eligible() const {
  if (ws.levels < 2 || ws.n == 0) return false;
  const Index begin = ws.h->level_begin(ws.levels - 1);
  if (ws.m - begin < ws.n) return false;
  for (Index i = begin; i < ws.m; ++i) {
    if (ws.lo[i] != ws.up[i]) return false;
  }
  return true;
}

// G = A_Pᵀ A_P = L Lᵀ (chol_l), J₀ = L⁻ᵀ (chol_j), dual_c = A_Pᵀ b_P and ũ_c = L⁻¹ c (the
// unconstrained minimum x = G⁻¹ c = J₀ ũ_c is left to dual_solve, which needs it only when no
// active set is formed first); the active basis starts empty (k = 0). False when G
// is not clearly positive definite (L's diagonal ratio at most kNormalConditioning, as for
// cholesky_r). That ratio bounds κ(L) from below only, so it does not cap what the squared
// condition number costs (doc/solver.md, "Factorization updates", measured for cholesky_r);
// dual_refine's steps on the true residual and the final checks decide the answer.
//
// L and J₀ are kept for the next solve. When the last level's rows agree bitwise with those
// they came from in their first `lead` columns (a controller's: the jerk columns, which the
// receding horizon leaves unchanged, while the footstep columns move), G₁₁, L₁₁ and J₀'s
// first lead columns are unchanged, and only G's, L's and J₀'s trailing rows or columns are
// computed: O((n − lead) n m_P) instead of O(n² m_P + n³). Every entry is computed by the
// same operations in the same order whether it is kept or recomputed (G entry by entry in
// row order, cholesky_lower, J₀ column by column), so the answer is bitwise that of a fresh
// Solver: the workspace's history changes the time, not the result.
bool DualPath::dual_factor(Index begin) {
  const Index rows = ws.m - begin;
  const Index kept_n = chol_n;
  factor_unchanged = false;
  Index lead = 0;
  if (chol_n > 0 && chol_rows == rows) {
    lead = std::min(chol_n, ws.n);
    for (Index r = 0; r < rows && lead > 0; ++r) {
      const double* a = ws.h->A.row(begin + r).data();  // row-major: contiguous
      const double* kept = chol_a.row(r).data();
      if (std::memcmp(a, kept, static_cast<std::size_t>(lead) * sizeof(double)) == 0) continue;
      Index c = 0;
      while (c < lead && std::memcmp(a + c, kept + c, sizeof(double)) == 0) ++c;
      lead = c;
    }
  }
  // A regularized factor (below) is kept only whole: the same rows give the same G, whose
  // unregularized factorization fails the same way, and the same δ².
  const bool kept_regularized = chol_reg > 0.0 && lead == ws.n && chol_n == ws.n;
  if (chol_reg > 0.0 && !kept_regularized) lead = 0;
  ws.info.dual_factor_kept = lead;
  auto l = chol_l.topLeftCorner(ws.n, ws.n);
  if (!kept_regularized) {
    dual_gram(begin, lead);
    chol_reg = 0.0;
    // A zero diagonal entry of G (a variable the last level does not touch: LexLS's 88-variable
    // file has 14 of them) fails the factorization at its column for certain (the pivot there is
    // 0 − Σ L_jp² ≤ 0), so the regularized factor below is computed at once, from G as it is:
    // the same factor the failed attempt would have led to, without the attempt.
    bool doomed = false;
    for (Index j = lead; j < ws.n && !doomed; ++j) doomed = !(l(j, j) > 0.0);
    bool factored = false;
    if (!doomed) {
      ++ws.info.refactorizations;
      // The lower triangle of G, for a second try when G is not clearly positive definite.
      if (lead == 0) {
        for (Index j = 0; j < ws.n; ++j) chol_g.col(j).segment(j, ws.n - j) = l.col(j).segment(j, ws.n - j);
      }
      factored = cholesky_lower(l, ws.n, lead, ws.d, chol_lnz, chol_lnz_count);
      if (factored) {
        const auto diag = l.diagonal().cwiseAbs();
        factored = diag.minCoeff() > kNormalConditioning * diag.maxCoeff();
      }
    }
    if (!factored) {
      // G is singular or too ill-conditioned for the normal equations (a last level that does
      // not determine every variable, as in LexLS's 88-variable file): factor G + δ²I instead,
      // δ² = kDualRegularization × G's largest diagonal entry. The dual method then solves the
      // regularized QP; dual_refine iterates to the unregularized optimum on its active set
      // (proximal-point steps), and abandons the path if that does not converge.
      if (lead > 0) {
        lead = 0;
        ws.info.dual_factor_kept = 0;
        dual_gram(begin, 0);
      } else if (!doomed) {  // the failed attempt overwrote G: back from its copy
        for (Index j = 0; j < ws.n; ++j) l.col(j).segment(j, ws.n - j) = chol_g.col(j).segment(j, ws.n - j);
      }
      chol_reg = kDualRegularization * l.diagonal().maxCoeff();
      if (!(chol_reg > 0.0) || !std::isfinite(chol_reg)) {
        chol_n = 0;
        chol_reg = 0.0;
        return false;
      }
      l.diagonal().array() += chol_reg;
      ++ws.info.refactorizations;
      if (!cholesky_lower(l, ws.n, 0, ws.d, chol_lnz, chol_lnz_count)) {
        chol_n = 0;
        chol_reg = 0.0;
        return false;
      }
    }
    // Keep what L was computed from (the columns that changed).
    for (Index r = 0; r < rows; ++r) {  // row-major, both: contiguous
      std::memcpy(chol_a.row(r).data() + lead, ws.h->A.row(begin + r).data() + lead,
                  static_cast<std::size_t>(ws.n - lead) * sizeof(double));
    }
    chol_n = ws.n;
    chol_rows = rows;
    // J₀ = L⁻ᵀ (upper triangular) column by column from column lead: row i of L L⁻¹ = I gives
    //   J_{:,i} = (e_i − Σ_{q<i} L_iq J_{:,q}) / L_ii,
    // axpys of J's earlier columns over the q of row i's nonzeros (cholesky_lower's lists, in
    // increasing order), each on the rows [chol_jfirst[q], q] where column q can be nonzero;
    // column i can then be nonzero from the least of those first rows (or i). The rows skipped
    // hold +0 in J_{:,q}, and an entry of column i is never −0 (a sum of +0 and products, or a
    // difference, is −0 only from −0 − (+0)), so subtracting L_iq × (+0) leaves it as it is:
    // the skipped products change no bit of J₀. Column i of chol_j and chol_jr is zero outside
    // rows [chol_jfirst[i], i] (the invariant reserve sets up), so only the rows from the least
    // of its old and new first rows are written. The columns before lead are kept: computed by
    // the same operations from the same L₁₁.
    auto j = chol_j.topLeftCorner(ws.n, ws.n);
    for (Index i = lead; i < ws.n; ++i) {
      const Index count = chol_lnz_count[static_cast<std::size_t>(i)];
      Index first = i;
      for (Index t = 0; t < count; ++t) first = std::min(first, chol_jfirst[static_cast<std::size_t>(chol_lnz(i, t))]);
      Index& kept_first = chol_jfirst[static_cast<std::size_t>(i)];
      const Index from_row = std::min(first, kept_first);
      auto col = j.col(i);
      col.segment(from_row, i + 1 - from_row).setZero();
      col[i] = 1.0;
      for (Index t = 0; t < count; ++t) {
        const Index q = chol_lnz(i, t);
        const Index from = chol_jfirst[static_cast<std::size_t>(q)];
        elementwise<ElementwiseOp::kSubtract>(l(i, q), &j(from, q), &j(from, i), q + 1 - from);
      }
      kept_first = first;
      elementwise<ElementwiseOp::kDivide>(l(i, i), &j(first, i), &j(first, i), i + 1 - first);
      // J₀ by rows: its column i
      chol_jr.col(i).segment(from_row, i + 1 - from_row) = col.segment(from_row, i + 1 - from_row);
    }
    // Row c of J₀ is zero after column max{i : chol_jfirst[i] ≤ c} (≥ c): a prefix maximum.
    for (Index c = 0; c < ws.n; ++c) chol_jlast[static_cast<std::size_t>(c)] = c;
    for (Index i = 0; i < ws.n; ++i) {
      Index& last = chol_jlast[static_cast<std::size_t>(chol_jfirst[static_cast<std::size_t>(i)])];
      last = std::max(last, i);
    }
    for (Index c = 1; c < ws.n; ++c) {
      chol_jlast[static_cast<std::size_t>(c)] =
          std::max(chol_jlast[static_cast<std::size_t>(c)], chol_jlast[static_cast<std::size_t>(c - 1)]);
    }
  }
  // L and J₀ are those of the previous solve, bit for bit, when every column was kept.
  factor_unchanged = kept_n == ws.n && ws.info.dual_factor_kept == ws.n;
  // The unconstrained minimum, in u = Lᵀx: c = A_Pᵀ b_P (from the rows' nonzeros dual_gram
  // gathered), ũ_c = L⁻¹ c = J₀ᵀ c; x = J₀ ũ_c only where no active set is formed before the
  // iterations (dual_solve: a first dual_point would overwrite it unread).
  last_level_transpose_times(begin, ws.lo.data() + begin, dual_c);
  to_u(dual_c.head(ws.n), dual_uc.head(ws.n));
  point_computed = false;
  ws.q_identity = false;  // Q holds the active basis Q̂₁ from here on
  ws.k = 0;
  return true;
}

// G's rows [lead, n) into chol_l's lower triangle (the leading lead × lead block is left as it
// is), entry by entry: G_ij += a_i a_j over the last level's rows with both nonzero, in row
// order. Rows with no nonzero in columns [lead, n) add nothing there. A row's nonzeros are
// gathered into gram_cols / gram_vals (row r of the level in row r), and kept: at the next
// solve, if its first lead columns agree bitwise with these (dual_factor's test), its entries
// before column lead are the same, and only columns [lead, n) are gathered again (a
// controller's footstep columns: 2–6 of 38–42). The products and their order are the same
// either way, so G is bitwise the one a fresh gather gives.
void DualPath::dual_gram(Index begin, Index lead) {
  auto l = chol_l.topLeftCorner(ws.n, ws.n);
  for (Index j = 0; j < ws.n; ++j) {
    const Index from = std::max(j, lead);
    l.col(j).segment(from, ws.n - from).setZero();
  }
  const Index kept_rows = lead > 0 ? gram_rows : 0;  // lead = 0: nothing agrees, gather whole
  gram_rows = ws.m - begin;
  Index entries = 0;  // the rows' nonzeros, or more
  constexpr Index kCountBeforeLead = -2;  // gram_nz: the kept entries before lead, to count
  // The nonzeros of a[from, to) appended at `count` to the row's entries: blocks of eight
  // zeros skipped, the rest branch-free.
  const auto gather = [&](const double* a, Index from, Index to, Index* cols, double* vals, Index count) {
    for (Index c = from; c < to;) {
      if (c + 8 <= to && zero8(a + c)) {
        c += 8;
        continue;
      }
      for (const Index stop = std::min(c + 8, to); c < stop; ++c) {
        cols[count] = c;
        vals[count] = a[c];
        count += a[c] != 0.0 ? 1 : 0;
      }
    }
    return count;
  };
  // The kept entries of row r before column lead (columns increasing).
  const auto kept_before_lead = [&](Index r, const Index* cols) {
    const Index kept = gram_count[static_cast<std::size_t>(r)];
    Index p = 0;
    while (p < kept && cols[p] < lead) ++p;
    return p;
  };
  for (Index i = begin; i < ws.m; ++i) {
    const Index r = i - begin;
    Index& valid = gram_valid[static_cast<std::size_t>(r)];
    if (r >= kept_rows) valid = 0;
    Index& nonzeros = gram_nz[static_cast<std::size_t>(r)];
    nonzeros = -1;
    const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
    if (sv >= 0) {
      valid = 0;
      ++entries;
      if (sv >= lead) l(sv, sv) += ws.simple_coef[i] * ws.simple_coef[i];
      continue;
    }
    const double* a = ws.h->A.row(i).data();  // row-major: contiguous
    Index* cols = gram_cols.row(r).data();
    if (next_nonzero(a, lead, ws.n) == ws.n) {  // nothing in the trailing columns
      valid = std::min(valid, lead);           // its kept entries beyond lead may be stale
      if (valid == lead) {  // those before lead are all of its nonzeros: counted below if needed
        nonzeros = kCountBeforeLead;
        entries += gram_count[static_cast<std::size_t>(r)];  // at least as many
      } else {
        entries += ws.n;
      }
      continue;
    }
    double* vals = gram_vals.row(r).data();
    Index first_trailing = 0;
    if (lead > 0 && valid >= lead) {
      first_trailing = kept_before_lead(r, cols);
    } else {
      first_trailing = gather(a, 0, lead, cols, vals, 0);
    }
    const Index count = gather(a, lead, ws.n, cols, vals, first_trailing);
    gram_count[static_cast<std::size_t>(r)] = count;
    valid = ws.n;
    nonzeros = count;
    entries += count;
    for (Index p = 0; p < count; ++p) {  // column cols[p], rows cols[q] ≥ lead below it
      const Index cp = cols[p];
      const double vp = vals[p];
      for (Index q = std::max(p, first_trailing); q < count; ++q) l(cols[q], cp) += vals[q] * vp;
    }
  }
  // A_Pᵀ v from these entries (last_level_transpose_times) where the scatter is cheaper than
  // Eigen's dense product: counted, ~10 instructions an entry and ~20 a row against ~2 an entry
  // of the dense n × m_P (a controller's last level, 108 rows, ~17 % of its entries nonzero: as
  // dear; LexLS's 88-variable file: cheaper).
  const Index rows = gram_rows;
  gram_sparse = kUnfusedMultiplyAdd && 5 * entries + 10 * rows < rows * ws.n;
  if (!gram_sparse) return;
  for (Index r = 0; r < rows; ++r) {
    Index& nonzeros = gram_nz[static_cast<std::size_t>(r)];
    if (nonzeros == kCountBeforeLead) nonzeros = kept_before_lead(r, gram_cols.row(r).data());
  }
}

void DualPath::last_level_transpose_times(Index begin, const double* v, Vector& out) const {
  const Index rows = ws.m - begin;
  GatheredRows gathered{gram_cols.data(), gram_vals.data(), gram_cols.cols(), nullptr};
  if (gram_rows == rows && gram_sparse) gathered.nz = gram_nz.data();  // dual_gram's, for these rows
  transpose_times_gathered(ws, begin, rows, gathered, v, out);
}

// The dual active-set method on the QP above: the factor, the equalities above P, the
// guess's rows, then the iterations (dual_iterate). kSolved when x is its solution and passed
// dual_refine's checks; kAbandoned when the path is abandoned (the caller restarts); kPaused
// after pause_after iterations (pause_after > 0), for dual_resume.
DualPath::Outcome DualPath::dual_solve(std::span<const RowState> guess, Index pause_after) {
  const Index top_end = ws.h->level_begin(ws.levels - 1);  // rows [0, top_end) are the constraints
  if (!dual_factor(top_end)) return Outcome::kAbandoned;
  blocks_top = index_row_blocks(ws, 0, top_end, row_blocks, 0);
  blocks_all = index_row_blocks(ws, top_end, ws.m, row_blocks, blocks_top);
  // The previous solve's joins can be reused while they match (dual_join): only on the same J₀.
  join_replay = join_count > 0 && factor_unchanged && join_n == ws.n &&
                join_rank_tolerance == ws.settings->rank_tolerance;
  // Recorded only by a solve whose J₀ was itself kept whole (the same last level solved again,
  // which is then likely to be solved again): along a controller's sequence the factor changes
  // at every cycle and the copies would be wasted work.
  if (!join_replay) join_count = 0;
  join_n = ws.n;
  join_rank_tolerance = ws.settings->rank_tolerance;
  join_pos = 0;
  for (Index i = 0; i < top_end; ++i) ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
  for (Index i = top_end; i < ws.m; ++i) ws.status[static_cast<std::size_t>(i)] = Row::kObjEquality;
  // Equality rows first, all together: with no inequality active, nothing gives way, so each
  // joins by its Gram-Schmidt step alone (no step of x, no iteration), and x then goes to the
  // minimum on their set at once (dual_point): the point that full steps one row at a time
  // reach, for one solve instead of one per row. A row dependent on the equalities before it is
  // implied by them where it holds (kImplicitEquality), else they are inconsistent.
  // The point is only computed here when an implied row is to be checked at it; else it is
  // pending, and the seeding, whose joins do not depend on x, computes the point of the larger
  // set instead (dual_point depends on the active set alone, not on the x before it).
  bool equalities = false, implied = false;
  for (Index i = 0; i < top_end; ++i) {
    if (ws.lo[i] != ws.up[i]) continue;
    equalities = true;
    const bool joined = dual_join(i, 1.0);
    implied = implied || !joined;
    ws.status[static_cast<std::size_t>(i)] = joined ? Row::kHardEquality : Row::kImplicitEquality;
  }
  bool point_pending = equalities;
  if (implied) {
    dual_point();
    point_pending = false;
    for (Index i = 0; i < top_end; ++i) {
      if (ws.status[static_cast<std::size_t>(i)] != Row::kImplicitEquality) continue;
      if (!(std::abs(ws.row_dot(i, ws.x) - ws.lo[i]) <= ws.feas_tol(i))) return Outcome::kAbandoned;
    }
  }
  if (!guess.empty()) {
    if (!dual_seed(top_end, guess, point_pending)) return Outcome::kAbandoned;
  } else if (point_pending) {
    dual_point();
  }
  if (!point_computed) to_x(dual_uc.head(ws.n), ws.x.head(ws.n));  // the unconstrained minimum
  listed_count = 0;
  paused.p = -1;
  return dual_iterate(pause_after);
}

// A paused run goes on (dual_solve's iterations): the state dual_iterate kept, back in the
// workspace, bit for bit. Q's columns beyond k and T outside its leading k × k block are not
// read by the path (dual_project, dual_append, hard_remove with R invalid, dual_point and
// dual_refine use Q̂₁ and T only), so they need not be kept; nor y (the next full pass and
// dual_refine compute it), nor the scratch vectors (written before they are read).
DualPath::Outcome DualPath::dual_resume() {
  pause_copy(/*to_paused=*/false);
  ws.q_identity = false;
  return dual_iterate(0);
}

// What the path reads on, between the workspace and the paused run's buffers: into them at the
// pause (to_paused), back at dual_resume. One list for both directions.
void DualPath::pause_copy(bool to_paused) {
  const auto copy = [to_paused](auto&& work, auto&& kept) {
    if (to_paused) {
      kept = work;
    } else {
      work = kept;
    }
  };
  copy(ws.k, paused.k);
  const Index n = ws.n, k = ws.k;
  copy(ws.Q.topLeftCorner(n, k), paused.q.topLeftCorner(n, k));
  copy(ws.T.topLeftCorner(k, k), paused.t.topLeftCorner(k, k));
  copy(ws.x.head(n), paused.x.head(n));
  for (Index i = 0; i < ws.m; ++i) copy(ws.status[static_cast<std::size_t>(i)], paused.status[static_cast<std::size_t>(i)]);
  for (Index c = 0; c < k; ++c) {
    copy(ws.active_row[static_cast<std::size_t>(c)], paused.active_row[static_cast<std::size_t>(c)]);
  }
  copy(ws.updates_since_refactor, paused.updates_since_refactor);
  copy(ws.iteration_limit, paused.iteration_limit);
  copy(ws.info, paused.info);
}

// The dual path's iterations (dual_solve), from the state the seeding left or a paused run's.
DualPath::Outcome DualPath::dual_iterate(Index pause_after) {
  const Index top_end = ws.h->level_begin(ws.levels - 1);
  // The iterations: a violated row joins (dual_add) until none is left. Partial pricing: a pass
  // over every row (a fresh A x) lists the rows violated there, and the next rows to join are
  // taken from that list, the most violated of them by distance (violation / ‖a_i‖) at the
  // current x, re-evaluated row by row; a new full pass is made only when none of the listed
  // rows is violated any more, and the method ends at a full pass that finds no violated row.
  // Goldfarb and Idnani's method converges whichever violated row joins (each full step raises
  // the dual objective), so the answer is the same QP solution; what the list saves is a pass
  // A x over all rows for every row that joins (they were the largest single cost of the
  // controller's warm starts, which add ~10 rows after the guess).
  for (;;) {
    if (ws.info.iterations >= ws.iteration_limit) return Outcome::kAbandoned;
    Index p = -1;
    bool upper = false;
    if (paused.p >= 0) {  // resumed: the row chosen before the pause
      p = paused.p;
      upper = paused.upper;
      paused.p = -1;
    } else {
      double worst = 0.0;
      const auto consider = [&](Index i, double yi) {
        const double below = ws.lo[i] - yi, above = yi - ws.up[i];
        const double v = std::max(below, above);
        if (!(v > ws.feas_tol(i))) return false;
        const double distance = v / ws.row_norm[i];
        if (distance > worst) {
          worst = distance;
          p = i;
          upper = above > below;
        }
        return true;
      };
      Index kept = 0;
      for (Index c = 0; c < listed_count; ++c) {  // the listed rows still inactive and violated stay listed
        const Index i = dual_listed[static_cast<std::size_t>(c)];
        if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
        if (consider(i, ws.row_dot(i, ws.x))) dual_listed[static_cast<std::size_t>(kept++)] = i;
      }
      listed_count = kept;
      if (p < 0) {  // a full pass, from a fresh A x
        listed_count = 0;
        blocks_times(ws, blocks(0, blocks_top), ws.x, ws.y);
        for (Index i = 0; i < top_end; ++i) {
          if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
          if (!consider(i, ws.y[i])) continue;
          if (!(ws.row_norm[i] > 0.0)) return Outcome::kAbandoned;  // a zero row whose bounds exclude 0
          dual_listed[static_cast<std::size_t>(listed_count++)] = i;
        }
        if (p < 0) break;
      }
      if (pause_after > 0 && ws.info.iterations >= pause_after) {
        // Paused with a violated row chosen to join (a run whose last pass finds none ends
        // without a pause): everything the rest of the run reads is kept for dual_resume, the
        // chosen row too; the listed rows and their count are the path's own, which the
        // caller's probe does not touch.
        paused.p = p;
        paused.upper = upper;
        pause_copy(/*to_paused=*/true);
        return Outcome::kPaused;
      }
    }
    const Index before = ws.info.iterations;
    if (!dual_add(p, upper ? -1.0 : 1.0, upper ? -ws.up[p] : ws.lo[p])) return Outcome::kAbandoned;
    if (ws.info.iterations - before > 1) listed_count = 0;  // an active row left on the way: a full pass
  }
  return dual_refine(top_end) ? Outcome::kSolved : Outcome::kAbandoned;
}

DualPath::Split DualPath::dual_project(Index p, double sign) {
  auto u = dual_u.head(ws.n);
  const Index sv = ws.simple_var[static_cast<std::size_t>(p)];
  u.setZero();
  Index lo = ws.n, hi = -1;  // ũ is zero outside columns [lo, hi]
  if (sv >= 0) {  // L⁻¹ e_sv = row sv of J₀ (zero before sv: J₀ is upper triangular)
    u.tail(ws.n - sv) = (sign * ws.simple_coef[p]) * chol_jr.row(sv).segment(sv, ws.n - sv).transpose();
    lo = sv;
    hi = chol_jlast[static_cast<std::size_t>(sv)];
  } else {
    // ũ = J₀ᵀ n = Σ_c n_c · (row c of J₀), over the row's nonzeros c (skipped eight at a time
    // where they are zero): row c of J₀ is zero before c and after chol_jlast[c], so each term
    // is an axpy on columns [c, chol_jlast[c]] of a contiguous row. The rows above the last
    // level are sparse (a controller's rows of early samples touch few jerks; LexLS's
    // 88-variable file has rows of 2 to 10 nonzeros), where the dense triangular product spent
    // n²/2 products on zeros; where G is block diagonal, so is J₀, and its rows are short. The
    // columns skipped would add n_c × (+0) to entries of u that are never −0 (sums from +0):
    // the same bits.
    const double* a = ws.h->A.row(p).data();  // row-major: contiguous
    for (Index c = next_nonzero(a, 0, ws.n); c < ws.n; c = next_nonzero(a, c + 1, ws.n)) {
      const Index len = chol_jlast[static_cast<std::size_t>(c)] + 1 - c;
      elementwise<ElementwiseOp::kAdd>(sign * a[c], chol_jr.row(c).data() + c, u.data() + c, len);
      lo = std::min(lo, c);
      hi = std::max(hi, c + len - 1);
    }
  }
  Split split;
  split.norm = u.norm();
  split.free_norm = split.norm;
  if (ws.k == 0) return split;
  const auto q1 = ws.Q.topLeftCorner(ws.n, ws.k);
  auto w1 = ws.w.head(ws.k);
  if (ws.k >= 2 && lo <= hi) {
    // Q̂₁ᵀũ on the columns where ũ can be nonzero, from an even column and over an even count
    // (or to n): Eigen's row-major product sums each entry over pairs of columns from column 0
    // (SSE2), then the odd last one, so the pairs kept are the whole product's and the ones
    // skipped would add ±0 to sums that are never −0: the same bits. (k = 1 is a dot product,
    // whose order depends on where the vector starts: the whole of it then.)
    const Index from = lo - lo % 2;
    Index to = hi + 1;
    if ((to - from) % 2 != 0 && to < ws.n) ++to;
    w1.noalias() = ws.Q.block(from, 0, to - from, ws.k).transpose() * u.segment(from, to - from);
  } else {
    w1.noalias() = q1.transpose() * u;
  }
  const ColMajorView q1_view = q_view(ws, 0, ws.k);
  colmajor_times(q1_view, w1.data(), -1.0, u.data());  // u −= Q̂₁ w₁
  split.free_norm = u.norm();
  if (split.free_norm < kReorthogonalize * split.norm) {
    auto again = ws.g.head(ws.k);
    again.noalias() = q1.transpose() * u;
    colmajor_times(q1_view, again.data(), -1.0, u.data());
    w1 += again;
    split.free_norm = u.norm();
  }
  return split;
}

// True when the split of a normal is dependent on the active rows (its free part at most
// rank_tolerance × ‖ũ‖), or no freedom is left.
bool DualPath::dual_dependent(const Split& split) const {
  return ws.k >= ws.n || !(split.free_norm > ws.settings->rank_tolerance * std::max(split.norm, 1e-300));
}

// Row i joins the active set with the split of its normal that dual_project left in w and
// dual_u: Q̂₁ gains the column dual_u / ‖dual_u‖ and T the column [w₁; ‖dual_u‖] (so that
// Q̂₁ᵀ L⁻¹ N = T still). False when the normal is dependent (dual_dependent).
bool DualPath::dual_append(Index i, const Split& split) {
  if (dual_dependent(split)) return false;
  const double rho = split.free_norm;
  elementwise<ElementwiseOp::kDivide>(rho, dual_u.data(), ws.Q.col(ws.k).data(), ws.n);  // ũ⊥ / ‖ũ⊥‖
  ws.T.col(ws.k).head(ws.k) = ws.w.head(ws.k);
  ws.T(ws.k, ws.k) = rho;
  ws.active_row[static_cast<std::size_t>(ws.k)] = i;
  ++ws.k;
  ++ws.updates_since_refactor;
  ++ws.info.factorization_updates;
  return true;
}

// One row of the seeding (the equalities above P, then the guessed rows) joins with the sign
// `sign`: dual_append(i, dual_project(i, sign)), or the same join taken from the previous
// solve's. The seeding makes no step of x, so its k-th attempt depends only on the rows attempted
// before it and on this one (their coefficients and signs, in order), on J₀ and on
// rank_tolerance: while all of them are bitwise those of the previous solve's first attempts
// (join_replay: J₀ kept whole by dual_factor), the outcome and the columns of Q̂₁ and T it
// produced are those recorded then, and are copied instead of recomputed (n + k entries
// instead of a triangular product and two to four products with Q̂₁). The first attempt that
// differs ends the reuse for this solve; it and every later one are computed and recorded.
// So the answer is bitwise that of a fresh Solver (every entry is the one the same operations
// gave), and Info::dual_joins_kept counts the attempts reused. Where it applies: a hierarchy
// solved again with its last level and the rows its guess marks unchanged (LexLS's
// 88-variable file warm-started from its own guess, a scan of candidates sharing their rows);
// not along a controller's sequence, whose factor changes in its footstep columns every cycle.
bool DualPath::dual_join(Index i, double sign) {
  const Index pos = join_pos++;
  const double* a = ws.h->A.row(i).data();  // row-major: contiguous
  const std::size_t bytes = static_cast<std::size_t>(ws.n) * sizeof(double);
  if (join_replay && pos < join_count) {
    const Join& kept = join_log[static_cast<std::size_t>(pos)];
    if (kept.row == i && kept.sign == sign && std::memcmp(a, join_rows.row(pos).data(), bytes) == 0) {
      ++ws.info.dual_joins_kept;
      if (!kept.joined) return false;
      const Index c = ws.k;  // the same column dual_append gave it
      ws.Q.col(c).head(ws.n) = join_q.col(c).head(ws.n);
      ws.T.col(c).head(c + 1) = join_t.col(c).head(c + 1);
      ws.active_row[static_cast<std::size_t>(c)] = i;
      ++ws.k;
      ++ws.updates_since_refactor;
      ++ws.info.factorization_updates;
      return true;
    }
  }
  join_replay = false;
  const bool joined = dual_append(i, dual_project(i, sign));
  if (!factor_unchanged) return joined;  // recorded only when J₀ was kept whole (see dual_solve)
  join_log[static_cast<std::size_t>(pos)] = Join{i, sign, joined};
  std::memcpy(join_rows.row(pos).data(), a, bytes);
  if (joined) {
    const Index c = ws.k - 1;
    join_q.col(c).head(ws.n) = ws.Q.col(c).head(ws.n);
    join_t.col(c).head(c + 1) = ws.T.col(c).head(c + 1);
  }
  join_count = pos + 1;
  return joined;
}

// Warm start: the rows above the last level that the guess marks active join the active
// set together (a factorization update each, no step), x goes to the minimum on that set
// (dual_point), and active inequalities whose multipliers come out of the wrong sign leave,
// the most negative first, x and the multipliers recomputed each time, until all are of the
// right sign. That is a valid start for the dual method (x the minimum on an active set whose
// multipliers are all ≥ 0); the iterations go on from there, adding what the guess missed.
// A right guess costs its rows' updates and one check of the rows. With point_pending, x is
// not yet the minimum on the rows active before the seeding (the equalities' point, deferred by
// dual_solve), and is made so when the guess adds no row.
bool DualPath::dual_seed(Index top_end, std::span<const RowState> guess, bool point_pending) {
  const Index k0 = ws.k;
  for (Index i = 0; i < top_end && ws.r() > 0; ++i) {
    if (ws.status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
    const RowState gs = guess[static_cast<std::size_t>(i)];
    const bool upper = gs == RowState::kUpper;
    if (!upper && gs != RowState::kLower) continue;
    if (!std::isfinite(upper ? ws.up[i] : ws.lo[i])) continue;
    if (dual_join(i, upper ? -1.0 : 1.0)) {
      ws.status[static_cast<std::size_t>(i)] = upper ? Row::kHardUpper : Row::kHardLower;
    }
  }
  if (ws.k == k0) {
    if (point_pending) dual_point();
    return true;
  }
  // Each round needs only the multipliers (dual_multipliers) to find a wrong sign; x is computed
  // once, at the round that drops nothing (dual_point_x: the point of the final set).
  for (;;) {
    dual_multipliers();
    double scale = 0.0;
    for (Index c = 0; c < ws.k; ++c) {
      scale = std::max(scale, std::abs(dual_lambda[c]) * ws.row_norm[ws.active_row[static_cast<std::size_t>(c)]]);
    }
    double worst = -ws.settings->dual_tolerance * std::clamp(scale, kDualScaleFloor, 1.0);
    Index drop = -1;
    for (Index c = 0; c < ws.k; ++c) {
      if (!ws.hard_inequality_at(c)) continue;
      const double scaled = dual_lambda[c] * ws.row_norm[ws.active_row[static_cast<std::size_t>(c)]];
      if (scaled < worst) {
        worst = scaled;
        drop = c;
      }
    }
    if (drop < 0) {
      dual_point_x();
      return true;
    }
    if (++ws.info.iterations >= ws.iteration_limit) return false;
    ws.status[static_cast<std::size_t>(ws.active_row[static_cast<std::size_t>(drop)])] = Row::kInactive;
    hard_remove(ws, drop);
  }
}

// x = the minimum of the last level's objective with the active rows held as equalities,
// and their multipliers: with b the active rows' signed bounds (n_c·x = b_c),
//   x = J₂ J₂ᵀ c + J₁ T⁻ᵀ b,   T λ = T⁻ᵀ b − J₁ᵀ c
// (in the coordinates u = Lᵀx: the point of the active set nearest the unconstrained minimum).
// Two halves, which share only d = T⁻ᵀ b − Q̂₁ᵀ ũ_c: dual_multipliers (d, kept in ws.mu, and
// T λ = d) and dual_point_x (u = ũ_c + Q̂₁ d, x = J₀ u), so that dual_seed, whose rounds before
// the last need only λ, computes x once.
void DualPath::dual_point() {
  dual_multipliers();
  dual_point_x();
}

void DualPath::dual_multipliers() {
  for (Index c = 0; c < ws.k; ++c) ws.mu[c] = dual_bound(c);
  ws.T.topLeftCorner(ws.k, ws.k).transpose().triangularView<Eigen::Lower>().solveInPlace(ws.mu.head(ws.k));
  const auto q1 = ws.Q.topLeftCorner(ws.n, ws.k);
  dual_lambda.head(ws.k).noalias() = q1.transpose() * dual_uc.head(ws.n);
  dual_lambda.head(ws.k) = ws.mu.head(ws.k) - dual_lambda.head(ws.k);
  ws.mu.head(ws.k) = dual_lambda.head(ws.k);  // d, for dual_point_x
  solve_t(ws, ws.k, dual_lambda.data());
}

// x = J₀ (ũ_c + Q̂₁ d) from the d that dual_multipliers left in ws.mu (ws.mu and the active set
// not changed since).
void DualPath::dual_point_x() {
  dual_u.head(ws.n) = dual_uc.head(ws.n);
  colmajor_times(q_view(ws, 0, ws.k), ws.mu.data(), 1.0, dual_u.data());  // ũ_c + Q̂₁ d
  to_x(dual_u.head(ws.n), ws.x.head(ws.n));
  point_computed = true;
}

// Row p joins the active set as the constraint n·x ≥ b (n = sign·a_p, b = sign × the
// violated bound), the Goldfarb-Idnani way: the primal step z = J₂ J₂ᵀ n raises n·x at the
// least cost in the objective, the dual direction r = T⁻¹ J₁ᵀ n says how the active
// multipliers pay for it; the step stops where the constraint is met (full step: p joins)
// or where an active inequality's multiplier reaches zero (partial step: that one leaves,
// and p is tried again). False when p cannot join: dependent on the active rows with none
// able to give way, which proves the constraints inconsistent (or the iteration limit).
// (Equality rows join before, all at once: dual_solve.)
bool DualPath::dual_add(Index p, double sign, double bound) {
  double lambda_p = 0.0;
  for (;;) {
    if (ws.info.iterations >= ws.iteration_limit) return false;
    const Split split = dual_project(p, sign);  // w₁ = Q̂₁ᵀ ũ, dual_u = the free part of ũ
    const double free_sq = split.free_norm * split.free_norm;
    const bool dependent = dual_dependent(split);
    const double slack = sign * ws.row_dot(p, ws.x) - bound;  // < 0: not met yet (an inequality)
    dual_r.head(ws.k) = ws.w.head(ws.k);
    solve_t(ws, ws.k, dual_r.data());
    double t_partial = kInfinity;
    Index drop = -1;
    for (Index c = 0; c < ws.k; ++c) {
      if (!ws.hard_inequality_at(c) || !(dual_r[c] > 0.0)) continue;
      const double t = std::max(dual_lambda[c], 0.0) / dual_r[c];
      if (t < t_partial) {
        t_partial = t;
        drop = c;
      }
    }
    const double t_full = dependent ? kInfinity : std::max(-slack, 0.0) / free_sq;
    const double t = std::min(t_partial, t_full);
    if (!std::isfinite(t)) return false;  // nothing gives way: inconsistent
    if (!dependent) {  // z = J₂ J₂ᵀ n = L⁻ᵀ (ũ − Q̂₁ Q̂₁ᵀ ũ) = J₀ dual_u
      to_x(dual_u.head(ws.n), ws.dx.head(ws.n));
      elementwise<ElementwiseOp::kAdd>(t, ws.dx.data(), ws.x.data(), ws.n);  // x += t z
    }
    elementwise<ElementwiseOp::kSubtract>(t, dual_r.data(), dual_lambda.data(), ws.k);  // λ −= t r
    lambda_p += t;
    ++ws.info.iterations;
    if (t_full <= t_partial) {
      if (!dual_append(p, split)) return false;
      ws.status[static_cast<std::size_t>(p)] = sign < 0.0 ? Row::kHardUpper : Row::kHardLower;
      dual_lambda[ws.k - 1] = lambda_p;
      return true;
    }
    const Index row = ws.active_row[static_cast<std::size_t>(drop)];
    hard_remove(ws, drop);
    for (Index c = drop; c < ws.k; ++c) dual_lambda[c] = dual_lambda[c + 1];
    ws.status[static_cast<std::size_t>(row)] = Row::kInactive;
  }
}

// The signed normal's sign of the active row in position c (+1 for lower bounds and
// equalities, −1 for upper bounds), and its signed bound b_c (n_c·x = b_c on the active set).
double DualPath::dual_sign(Index c) const {
  const Index row = ws.active_row[static_cast<std::size_t>(c)];
  return ws.status[static_cast<std::size_t>(row)] == Row::kHardUpper ? -1.0 : 1.0;
}

double DualPath::dual_bound(Index c) const {
  const Index row = ws.active_row[static_cast<std::size_t>(c)];
  return ws.status[static_cast<std::size_t>(row)] == Row::kHardUpper ? -ws.up[row] : ws.lo[row];
}

// One step of iterative refinement on the KKT system of the final active set (the factors
// come from the normal equations), then the checks that make the answer trusted: every row
// above the last level within its bounds (feasibility tolerance) at a fresh A x, and every
// active inequality's multiplier, recomputed from x, of the right sign (dual tolerance,
// scaled as in iterate). The step: with r₁ = A_Pᵀ(b − A_P x) + N λ and r₂ = b_N − Nᵀx,
// Δx = J₁ T⁻ᵀ r₂ + J₂ J₂ᵀ r₁ (the KKT solve in the coordinates u = Lᵀx).
//
// With a regularized factor (L Lᵀ = G + δ²I, G singular) the same step is one proximal-point
// step z ← (H + δ²I)⁻¹(g + δ² z) on the active set, which converges to the unregularized
// optimum there at the rate δ²/(μ + δ²) on a direction of curvature μ (and leaves directions
// of no curvature, where the optimum is not unique, where the regularized minimum put them:
// the least-norm choice). It is repeated, the multipliers taken from x each time
// (T λ = Q̂₁ᵀ J₀ᵀ A_Pᵀ v, so that ρ is the free part of −J₀ᵀ A_Pᵀ v), until the step is
// below kDualRefineConverged × max(1, ‖x‖), or until the steps still to come, bounded by the
// contraction rate of the last two, would add less than that, at most kDualRefineSteps times; a
// step that does not at least halve abandons the path (a curvature too small to refine against δ).
bool DualPath::dual_refine(Index top_end) {
  const Index count = ws.m - top_end;
  const auto q1 = ws.Q.topLeftCorner(ws.n, ws.k);
  const Index steps = chol_reg > 0.0 ? kDualRefineSteps : 1;
  double previous = kInfinity;
  bool converged = steps == 1;
  for (Index step = 0; step < steps; ++step) {
    blocks_times(ws, blocks(blocks_top, blocks_all), ws.x, ws.dy);
    ws.dy.segment(top_end, count) -= ws.lo.segment(top_end, count);  // v = A_P x − b
    last_level_transpose_times(top_end, ws.dy.data() + top_end, ws.g);
    ws.g.head(ws.n) *= -1.0;
    for (Index c = 0; c < ws.k; ++c) {
      const Index row = ws.active_row[static_cast<std::size_t>(c)];
      const double sgn = dual_sign(c);
      if (step == 0) elementwise<ElementwiseOp::kAdd>(sgn * dual_lambda[c], ws.h->A.row(row).data(), ws.g.data(), ws.n);
      ws.mu[c] = dual_bound(c) - sgn * ws.row_dot(row, ws.x);
    }
    ws.T.topLeftCorner(ws.k, ws.k).transpose().triangularView<Eigen::Lower>().solveInPlace(ws.mu.head(ws.k));
    // Δx = J₀ (ρ + Q̂₁ (T⁻ᵀ r₂ − Q̂₁ᵀ ρ)), ρ = J₀ᵀ r₁.
    to_u(ws.g.head(ws.n), dual_u.head(ws.n));
    ws.z.head(ws.k).noalias() = q1.transpose() * dual_u.head(ws.n);
    ws.mu.head(ws.k) -= ws.z.head(ws.k);
    colmajor_times(q_view(ws, 0, ws.k), ws.mu.data(), 1.0, dual_u.data());  // ρ + Q̂₁ (T⁻ᵀ r₂ − Q̂₁ᵀ ρ)
    to_x(dual_u.head(ws.n), ws.dx.head(ws.n));
    ws.x.head(ws.n) += ws.dx.head(ws.n);
    if (!ws.x.head(ws.n).allFinite()) return false;
    if (steps == 1) break;
    const double size = ws.dx.head(ws.n).norm();
    if (size <= kDualRefineConverged * std::max(1.0, ws.x.head(ws.n).norm())) {
      converged = true;
      break;
    }
    if (size > 0.5 * previous) break;
    // The steps contract at the rate ρ = size / previous (< 1/2 here): what the steps still to
    // come would add is at most size · ρ / (1 − ρ), so the refinement ends when that is below the
    // threshold (on the LexLS file, ρ ≈ 4e-4: three steps instead of four, x within 5e-13).
    if (std::isfinite(previous)) {
      const double rate = size / previous;
      if (size * rate / (1.0 - rate) <= kDualRefineConverged * std::max(1.0, ws.x.head(ws.n).norm())) {
        converged = true;
        break;
      }
    }
    previous = size;
  }
  if (!converged) return false;
  // Every row at the final x, in one product: the checks below, and the result (dual_solve's
  // caller reads y).
  blocks_times(ws, blocks(0, blocks_all), ws.x, ws.y);
  // Multipliers from x: T λ = J₁ᵀ (G x − c) = J₁ᵀ A_Pᵀ v.
  ws.dy.segment(top_end, count) = ws.y.segment(top_end, count) - ws.lo.segment(top_end, count);
  double dual_scale = 0.0;
  for (Index i = top_end; i < ws.m; ++i) dual_scale = std::max(dual_scale, std::abs(ws.dy[i]) * ws.row_norm[i]);
  last_level_transpose_times(top_end, ws.dy.data() + top_end, ws.g);
  to_u(ws.g.head(ws.n), dual_u.head(ws.n));
  dual_lambda.head(ws.k).noalias() = ws.Q.topLeftCorner(ws.n, ws.k).transpose() * dual_u.head(ws.n);
  solve_t(ws, ws.k, dual_lambda.data());
  const double dual_tol = ws.settings->dual_tolerance * std::clamp(dual_scale, kDualScaleFloor, 1.0);
  for (Index c = 0; c < ws.k; ++c) {
    const Index row = ws.active_row[static_cast<std::size_t>(c)];
    if (ws.hard_inequality_at(c) && dual_lambda[c] * ws.row_norm[row] < -dual_tol) {
      return false;
    }
  }
  for (Index i = 0; i < top_end; ++i) {
    const double tol = ws.feas_tol(i);
    if (ws.y[i] < ws.lo[i] - tol || ws.y[i] > ws.up[i] + tol) return false;
  }
  return true;
}

}  // namespace crowdwalk::lexls::detail
