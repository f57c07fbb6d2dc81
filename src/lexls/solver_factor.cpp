// The level factorization R, d (doc/solver.md, "Factorization updates").
#include "solver_factor.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "solver_hard_set.hpp"

namespace crowdwalk::lexls::detail {

// R gains the column of the free direction q = Q(:, n−1) (R is (rr−1) × (rr−1) before):
// with H = A_Wᵀ A_W + ε² I, the new column solves R₀ᵀ c = Z₀ᵀ H q and its diagonal is
// ρ = √(qᵀ H q − ‖c‖²). Returns false when ρ is lost to cancellation (then R is rebuilt).
bool r_append_last_column(Workspace& ws, Index rr) {
  const Index old_r = rr - 1;
  const auto q = ws.Q.col(ws.n - 1).head(ws.n);
  // h = A_Wᵀ (A_W q): accumulate over the objective rows.
  ws.g.head(ws.n).setZero();
  double qhq = ws.eps * ws.eps;
  for (Index i = ws.level_begin_; i < ws.level_end_; ++i) {
    if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
    const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
    if (sv >= 0) {
      const double aq = ws.simple_coef[i] * q[sv];
      ws.g[sv] += ws.simple_coef[i] * aq;
      qhq += aq * aq;
    } else {
      const double aq = ws.h->A.row(i).dot(q);
      ws.g.head(ws.n) += aq * ws.h->A.row(i).transpose();
      qhq += aq * aq;
    }
  }
  // c = R₀⁻ᵀ (Z₀ᵀ h), with Z₀ = Q(:, k .. n−2).
  auto c = ws.R.col(old_r).head(old_r);
  c.noalias() = ws.Q.block(0, ws.k, ws.n, old_r).transpose() * ws.g.head(ws.n);
  ws.R.topLeftCorner(old_r, old_r).transpose().triangularView<Eigen::Lower>().solveInPlace(c);
  const double rho_sq = qhq - c.squaredNorm();
  if (!(rho_sq > 1e-8 * qhq) || !(rho_sq > 0.0)) {
    ws.r_near_singular = true;
    return false;
  }
  ws.R(old_r, old_r) = std::sqrt(rho_sq);
  ws.R.row(old_r).head(old_r).setZero();
  ++ws.info.factorization_updates;
  ws.d_stale = true;
  if (factor_well_conditioned(ws)) return true;
  ws.r_near_singular = true;
  return false;
}

// Removes objective row i from R (RᵀR −= u uᵀ with u = Zᵀ a_i), by the LINPACK downdate.
// Returns false when the downdate would lose the factor (then R is rebuilt).
bool r_remove_row(Workspace& ws, Index i) {
  const Index rr = ws.r();
  project_row(ws, i);
  auto u = ws.w.segment(ws.k, rr);
  // Rᵀ a = u, into z.
  ws.z.head(rr) = u;
  ws.R.topLeftCorner(rr, rr).transpose().triangularView<Eigen::Lower>().solveInPlace(ws.z.head(rr));
  const double norm_sq = ws.z.head(rr).squaredNorm();
  if (!(norm_sq < 1.0 - 1e-8)) {
    ws.r_near_singular = true;  // 1 − ‖R⁻ᵀu‖² = det(R_new)² / det(R)²: W without row i leaves a direction to ε
    return false;
  }
  double alpha = std::sqrt(1.0 - norm_sq);
  // Rotations from the bottom; cosines in mu, sines in g.
  for (Index c = rr - 1; c >= 0; --c) {
    const double scale = alpha + std::abs(ws.z[c]);
    const double a = alpha / scale, b = ws.z[c] / scale;
    const double norm = std::sqrt(a * a + b * b);  // a, b in [0, 1] with a + |b| = 1: no overflow
    ws.mu[c] = a / norm;
    ws.g[c] = b / norm;
    alpha = scale * norm;
  }
  downdate_columns(ws.R.data(), ws.R.outerStride(), ws.mu.data(), ws.g.data(), rr);
  ++ws.info.factorization_updates;
  ws.d_stale = true;
  return true;
}

// d from R and the current residual: Rᵀ d = Zᵀ A_Wᵀ (b_W − y_W) (the regularization is then
// anchored at the current x).
void recompute_d(Workspace& ws) {
  const Index rr = ws.r();
  ws.g.head(ws.n).setZero();
  for (Index i = ws.level_begin_; i < ws.level_end_; ++i) {
    if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
    const double res = ws.objective_bound(i) - ws.y[i];
    const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
    if (sv >= 0) {
      ws.g[sv] += ws.simple_coef[i] * res;
    } else {
      ws.g.head(ws.n) += res * ws.h->A.row(i).transpose();
    }
  }
  if (ws.q_identity) {
    ws.d.head(rr) = ws.g.head(ws.n);
  } else {
    ws.d.head(rr).noalias() = ws.Q.block(0, ws.k, ws.n, rr).transpose() * ws.g.head(ws.n);
  }
  ws.R.topLeftCorner(rr, rr).transpose().triangularView<Eigen::Lower>().solveInPlace(ws.d.head(rr));
  ws.d_stale = false;
}

// ------------------------------------------------------------------ level objective factor
// R, d from scratch for the rows of W in [begin, end). The rows are gathered and projected
// by one matrix product, M = [A_W Z | b_W − y_W], then factored by the cheapest method that
// is safe for them:
// - the normal equations (cholesky_r, ≈ |W| r² + r³/3 flops), when |W| ≥ r and the factor
//   is well conditioned;
// - else, for |W| ≤ 2r, R = εI and the rows folded in by Givens rotations (≈ 3 r² flops a
//   row, less for rows with zeros: a cold start's rows of A itself are often sparse);
// - else Householder reflections of [M; εI | 0] (≈ 2 (|W| + r) r² flops).
// Measured on the MPC sequence (doc/benchmarks.md §1.4d): folding up to 2r rows instead of
// r/2 took cold Hierarchy 1 from 379 to 341 µs, Hierarchy 2 from 514 to 471 µs and
// Hierarchy 1's warm_sample from 100 to 87 µs.
void rebuild_r(Workspace& ws, Index begin, Index end) {
  const Index rr = ws.r();
  Index rows = 0;
  for (Index i = begin; i < end; ++i) rows += is_objective(ws.status[static_cast<std::size_t>(i)]) ? 1 : 0;
  const bool near_singular = ws.r_near_singular;
  ws.r_valid = true;
  ws.r_normal = false;
  ws.r_near_singular = false;
  ws.d_stale = false;
  ++ws.info.refactorizations;
  // Gather the objective rows, then M = [A_W | b − y] (Q_Z) in one product. Single-variable
  // rows (c e_j) need no product: their row of A_W Q_Z is c Q(j, Z); they go below the
  // others (the factor does not depend on the order of the rows).
  Index dense = 0;
  Index simple_row = rows;
  for (Index i = begin; i < end; ++i) {
    if (!is_objective(ws.status[static_cast<std::size_t>(i)])) continue;
    const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
    if (sv >= 0 && !ws.q_identity) {
      --simple_row;
      ws.M.row(simple_row).head(rr) = ws.simple_coef[i] * ws.Q.row(sv).segment(ws.k, rr);
      ws.M(simple_row, rr) = ws.objective_bound(i) - ws.y[i];
      continue;
    }
    ws.gathered.row(dense).head(ws.n) = ws.h->A.row(i);
    ws.M(dense, rr) = ws.objective_bound(i) - ws.y[i];
    ++dense;
  }
  if (ws.q_identity) {
    ws.M.topLeftCorner(dense, rr) = ws.gathered.topRows(dense).leftCols(ws.n);
  } else {
    ws.M.topLeftCorner(dense, rr).noalias() = ws.gathered.topRows(dense).leftCols(ws.n) * ws.Q.block(0, ws.k, ws.n, rr);
  }
  // With fewer rows than free directions, A_W Z is rank deficient: the Gram matrix is held
  // up by ε² alone and cholesky_r would fail its conditioning test.
  if (rows >= rr && cholesky_r(ws, rows, rr, near_singular)) return;
  if (rows <= 2 * rr) {
    fold_rows_into_r(ws, rows, rr);
    return;
  }
  ws.M.block(rows, 0, rr, rr + 1).setZero();
  ws.M.block(rows, 0, rr, rr).diagonal().setConstant(ws.eps);
  householder_r(ws, rows + rr, rr);
}

namespace {

// Folds the row [u(0 : size) | rhs] into the size × size triangle r and d by Givens rotations
// (zero entries of u cost nothing); u is overwritten. Entry (c, col) of the triangle is
// r[c · ld + col] when kRowMajor (a row of it contiguous: the rotation of the row with u is one
// vectorized loop), else r[c + col · ld]. The same operations on the same entries either way.
template <bool kRowMajor>
void fold_into(double* r, Index ld, double* u, Index size, double* d, double rhs) {
  for (Index c = 0; c < size; ++c) {
    if (u[c] == 0.0) continue;
    double& rcc = kRowMajor ? r[c * ld + c] : r[c + c * ld];
    double rho = 0.0;
    const Givens gv = Givens::zeroing(rcc, u[c], &rho);
    rcc = rho;
    u[c] = 0.0;
    if constexpr (kRowMajor) {
      double* __restrict row = r + c * ld;
      double* __restrict rest = u;
      for (Index col = c + 1; col < size; ++col) gv.apply(row[col], rest[col]);
    } else {
      for (Index col = c + 1; col < size; ++col) gv.apply(r[c + col * ld], u[col]);
    }
    gv.apply(d[c], rhs);
  }
}

}  // namespace

// The downdate's rotations (r_remove_row) applied to R's columns: column j, from 0 in the
// carried entry x, by the rotations c = j … 0 in that order, (x, R(c, j)) → (μ_c x + γ_c R(c, j),
// μ_c R(c, j) − γ_c x). Columns are independent of one another, and each is a chain through x: so
// the kernel takes kDowndateColumns columns at once, each first alone down to the group's first
// column j0 (its own triangle), then the group together, rotation c = j0 − 1 … 0 applied to the
// row of entries R(c, group) and the group's x held in registers (four independent chains
// instead of one: the latency of a rotation is spread over four columns). Every entry takes the
// same operations in the same order as column by column: the same bits (LexlsSolverFactor).
namespace {

constexpr Index kDowndatePairs = 2;                     // pairs of columns a group of downdate_columns holds
constexpr Index kDowndateColumns = 2 * kDowndatePairs;  // columns of R a group holds

// Column j of r (column-major, leading dimension ld) by the rotations c = j … stop, x carried.
double downdate_column(double* r, Index ld, const double* cosines, const double* sines, Index j, Index stop) {
  double x = 0.0;
  double* col = r + j * ld;
  for (Index c = j; c >= stop; --c) {
    const double t = cosines[c] * x + sines[c] * col[c];
    col[c] = cosines[c] * col[c] - sines[c] * x;
    x = t;
  }
  return x;
}

// Columns [j0, j0 + 2 Pairs) of r: each by its own triangle's rotations j … j0, then together by
// the rotations j0 − 1 … 0.
template <Index Pairs>
void downdate_group(double* r, Index ld, const double* cosines, const double* sines, Index j0) {
  Pair x[Pairs];
  for (Index p = 0; p < Pairs; ++p) {
    const double x0 = downdate_column(r, ld, cosines, sines, j0 + 2 * p, j0);
    const double x1 = downdate_column(r, ld, cosines, sines, j0 + 2 * p + 1, j0);
    x[p] = Pair{x0, x1};
  }
  for (Index c = j0 - 1; c >= 0; --c) {
    const Pair mu = {cosines[c], cosines[c]}, gamma = {sines[c], sines[c]};
    for (Index p = 0; p < Pairs; ++p) {
      double* e0 = r + c + (j0 + 2 * p) * ld;
      double* e1 = e0 + ld;
      const Pair e = {*e0, *e1};
      const Pair t = mu * x[p] + gamma * e;
      const Pair rotated = mu * e - gamma * x[p];
      *e0 = rotated[0];
      *e1 = rotated[1];
      x[p] = t;
    }
  }
}

}  // namespace

void downdate_columns(double* r, Index ld, const double* cosines, const double* sines, Index size) {
  Index j = 0;
  for (; j + kDowndateColumns <= size; j += kDowndateColumns) downdate_group<kDowndatePairs>(r, ld, cosines, sines, j);
  for (; j + 2 <= size; j += 2) downdate_group<1>(r, ld, cosines, sines, j);
  if (j < size) downdate_column(r, ld, cosines, sines, j, 0);
}

// R = εI, d = 0, then each row [M(j, 0:cols) | M(j, cols)] folded in by Givens rotations
// (zero entries cost nothing), on R's rows held contiguous in r_rows; then R = r_rows.
void fold_rows_into_r(Workspace& ws, Index rows, Index cols) {
  auto rows_of_r = ws.r_rows.topLeftCorner(cols, cols);
  rows_of_r.setZero();
  rows_of_r.diagonal().setConstant(ws.eps);
  ws.d.head(cols).setZero();
  for (Index j = 0; j < rows; ++j) {
    ws.w.head(cols) = ws.M.row(j).head(cols).transpose();
    fold_into<true>(ws.r_rows.data(), ws.r_rows.outerStride(), ws.w.data(), cols, ws.d.data(), ws.M(j, cols));
    ++ws.info.factorization_updates;
  }
  ws.R.topLeftCorner(cols, cols) = rows_of_r;
}

// Folds the row [w(offset : offset + size) | rhs] into R (size × size) and d by Givens
// rotations (zero entries cost nothing); w's segment is overwritten.
void fold_row(Workspace& ws, Index offset, Index size, double rhs) {
  fold_into<false>(ws.R.data(), ws.R.outerStride(), ws.w.data() + offset, size, ws.d.data(), rhs);
  ++ws.info.factorization_updates;
}

namespace {

// The conditioning test of the normal equations' factor (cholesky_r) watched pivot by pivot:
// the test is min_j L_jj > kNormalConditioning · max_j L_jj over all of L's diagonal, and once
// the pivots so far fail it, every longer prefix fails it too (its minimum can only fall, its
// maximum only rise), so the factorization can stop there with the same verdict. Pivots that
// are not finite end the watch (the full factorization and the final test then decide, as
// before).
struct PivotWatch {
  double conditioning;
  double min = std::numeric_limits<double>::infinity();
  double max = 0.0;
  bool watching = true;
  // False when the pivots so far already fail the test.
  bool admit(double pivot) {
    if (!watching) return true;
    if (!std::isfinite(pivot)) {
      watching = false;
      return true;
    }
    min = std::min(min, pivot);
    max = std::max(max, pivot);
    return min > conditioning * max;
  }
};

// Eigen 3.4's llt_inplace<double, Lower>::unblocked (Eigen/src/Cholesky/LLT.h), the same
// operations on the same blocks in the same order, with each pivot shown to the watch: returns
// -1 when factored, else the column of the first non-positive pivot or of the pivot after which
// the watch gave up.
template <typename MatrixType>
Index llt_unblocked_watched(MatrixType& mat, PivotWatch& watch) {
  const Index size = mat.rows();
  for (Index k = 0; k < size; ++k) {
    const Index rs = size - k - 1;
    Eigen::Block<MatrixType, Eigen::Dynamic, 1> a21(mat, k + 1, k, rs, 1);
    Eigen::Block<MatrixType, 1, Eigen::Dynamic> a10(mat, k, 0, 1, k);
    Eigen::Block<MatrixType, Eigen::Dynamic, Eigen::Dynamic> a20(mat, k + 1, 0, rs, k);
    double x = mat.coeff(k, k);
    if (k > 0) x -= a10.squaredNorm();
    if (x <= 0.0) return k;
    mat.coeffRef(k, k) = x = std::sqrt(x);
    if (!watch.admit(x)) return k;
    if (k > 0 && rs > 0) a21.noalias() -= a20 * a10.adjoint();
    if (rs > 0) a21 /= x;
  }
  return -1;
}

// The size of the diagonal blocks of Eigen 3.4's llt_inplace<double, Lower>::blocked for a
// size × size matrix (size ≥ kLltBlockedFrom; below it the factorization is unblocked).
constexpr Index kLltBlockedFrom = 32;
Index llt_block_size(Index size) { return std::min<Index>(std::max<Index>((size / 8 / 16) * 16, 8), 128); }

// The normal equations' Gram matrix G = MᵀM + ε²I of M(0:rows, 0:cols), lower triangle, into
// gram (cols × cols, R's top-left corner): Eigen's symmetric rank update.
void gram_lower(Workspace& ws, Index rows, Index cols) {
  auto gram = ws.R.topLeftCorner(cols, cols);
  gram.triangularView<Eigen::Lower>().setZero();
  gram.diagonal().setConstant(ws.eps * ws.eps);
  gram.selfadjointView<Eigen::Lower>().rankUpdate(ws.M.topLeftCorner(rows, cols).transpose());
}

// The block loop of Eigen 3.4's llt_inplace<double, Lower>::blocked over gram with diagonal
// blocks of block_size, each pivot shown to the watch: false as soon as a block's factorization
// stops (a pivot not positive, or the watch gave up).
bool llt_blocks_watched(Eigen::Ref<Matrix> gram, Index block_size, PivotWatch& watch) {
  const Index size = gram.rows();
  for (Index k = 0; k < size; k += block_size) {
    const Index bs = std::min(block_size, size - k);
    const Index rs = size - k - bs;
    Eigen::Block<Eigen::Ref<Matrix>, Eigen::Dynamic, Eigen::Dynamic> a11(gram, k, k, bs, bs);
    Eigen::Block<Eigen::Ref<Matrix>, Eigen::Dynamic, Eigen::Dynamic> a21(gram, k + bs, k, rs, bs);
    Eigen::Block<Eigen::Ref<Matrix>, Eigen::Dynamic, Eigen::Dynamic> a22(gram, k + bs, k + bs, rs, rs);
    if (llt_unblocked_watched(a11, watch) >= 0) return false;
    if (rs > 0) a11.adjoint().template triangularView<Eigen::Upper>().template solveInPlace<Eigen::OnTheRight>(a21);
    if (rs > 0) a22.template selfadjointView<Eigen::Lower>().rankUpdate(a21, -1.0);
  }
  return true;
}

}  // namespace

// Eigen 3.4's llt_inplace<double, Lower>::blocked (what Eigen::LLT<Ref<Matrix>, Lower> runs,
// without LLT::compute's L1 norm, which only rcond() reads): L in gram's lower triangle, bit for
// bit Eigen's, and true when L's diagonal ratio min/max is above `conditioning`. False as soon
// as a pivot is not positive or the pivots so far fail that ratio; gram is then partly factored.
bool llt_lower_conditioned(Eigen::Ref<Matrix> gram, double conditioning) {
  PivotWatch watch{conditioning};
  const Index size = gram.rows();
  if (size < kLltBlockedFrom) {
    if (llt_unblocked_watched(gram, watch) >= 0) return false;
  } else if (!llt_blocks_watched(gram, llt_block_size(size), watch)) {
    return false;
  }
  const auto diag = gram.diagonal().cwiseAbs();
  return diag.minCoeff() > conditioning * diag.maxCoeff();
}

// The leading blocks of the same factorization with diagonal blocks of block_size over gram,
// each pivot watched for `conditioning`: false as soon as the pivots so far fail it (or one is
// not positive); true when all of gram's blocks passed (no final test).
bool llt_leading_blocks_pass(Eigen::Ref<Matrix> gram, Index block_size, double conditioning) {
  PivotWatch watch{conditioning};
  return llt_blocks_watched(gram, block_size, watch);
}

// llt_lower_conditioned's verdict on its leading diagonal blocks, decided from the Gram matrix
// of M's leading columns alone. For cols ≥ kLltBlockedFrom the factorization is blocked (blocks
// of b = llt_block_size(cols): 8 below 128 columns), and its leading c × c part (c a multiple of
// b) comes out bit for bit the same from G(0:c, 0:c) alone: Eigen's rank update computes that
// block of G the same from M's first c columns as from all cols of them, and each block step's
// triangular solve and rank update compute the rows and columns below c independently of those
// above them (LexlsSolverFactor checks both over the sizes and depths a level has). So the
// c × c Gram matrix, factored by the same block loop on the same storage (R's top-left corner),
// rejects exactly when the whole attempt would reject within its first c pivots, for c²
// entries of G instead of cols² (each a dot product over the rows). Tried for c = b alone, and,
// when the rebuild follows an update that found R near singular (likely_rejected: a failed
// downdate or column append, or the conditioning test; after those the attempt was rejected 261
// times in 262 on the deferrable stop's scan cycle's replayed run, by pivot 8–48 on paper-fig4's
// dear cycles), for c = b, 2b, 4b, … below cols, each from scratch (the doubling costs an
// accepted attempt up to ~45 % more, which other rebuilds do not risk; stopping the doubling at
// 2/3 of cols instead cost the scan cycle 28.92 → 28.96 M instructions). True when rejected
// there (R's corner is then scratch); false when the whole attempt must decide. The answer
// never depends on likely_rejected, only the work. Below kLltBlockedFrom columns (unblocked) it
// is not tried: on the scan cycle the first 8 of 26–31 columns rejected too seldom to pay.
bool gram_leading_blocks_reject(Workspace& ws, Index rows, Index cols, bool likely_rejected) {
  if (cols < kLltBlockedFrom) return false;
  const Index b = llt_block_size(cols);
  const Index last = likely_rejected ? cols - 1 : b;
  for (Index c = b; c <= last && c < cols; c *= 2) {
    gram_lower(ws, rows, c);
    if (!llt_leading_blocks_pass(ws.R.topLeftCorner(c, c), b, kNormalConditioning)) return true;
  }
  return false;
}

// R, d from the normal equations of M(0:rows, 0:cols+1) = [A_W Z | b_W − y_W]:
// RᵀR = (A_W Z)ᵀ(A_W Z) + ε² I by a Cholesky factorization, Rᵀ d = (A_W Z)ᵀ (b_W − y_W).
// About rows·r² + r³/3 flops against Householder's 2 (rows + r) r², and a symmetric rank
// update that runs at matrix-product speed. Accepted only when L's diagonal ratio is above
// kNormalConditioning. That ratio bounds κ(R) from below only: it does not keep the squared
// condition number's cost to ~1e-8 relative (after failed updates it accepted factors with
// κ(R) 8.5e6–2.0e8 whose steps R⁻¹d were off by up to 3.3e-3, doc/benchmarks.md §1.6 "The
// normal equations' accuracy"); otherwise false, and the caller folds M's rows by Givens rotations
// or triangularizes it by Householder reflections. A factor from here is marked r_normal:
// the level's optimum is then refined once from the true residual before it is accepted
// (iterative refinement, see iterate). A rejection within the leading diagonal blocks is found
// from their Gram matrix alone (gram_leading_blocks_reject), with the same verdict.
bool cholesky_r(Workspace& ws, Index rows, Index cols, bool likely_rejected) {
  if (gram_leading_blocks_reject(ws, rows, cols, likely_rejected)) return false;
  gram_lower(ws, rows, cols);
  auto gram = ws.R.topLeftCorner(cols, cols);
  if (!llt_lower_conditioned(gram, kNormalConditioning)) return false;
  // R = Lᵀ: the strict upper triangle from the lower, then the lower cleared (R's invariant).
  gram.triangularView<Eigen::StrictlyUpper>() = gram.transpose();
  gram.triangularView<Eigen::StrictlyLower>().setZero();
  ws.d.head(cols).noalias() = ws.M.topLeftCorner(rows, cols).transpose() * ws.M.col(cols).head(rows);
  gram.transpose().triangularView<Eigen::Lower>().solveInPlace(ws.d.head(cols));
  ws.r_normal = true;
  return true;
}

// In-place Householder triangularization of M(0:rows, 0:cols+1); R, d from its top.
void householder_r(Workspace& ws, Index rows, Index cols) {
  for (Index c = 0; c < cols; ++c) {
    const double norm = ws.M.col(c).segment(c, rows - c).norm();
    if (norm != 0.0) reflect_column(ws, c, rows, cols, norm);
  }
  for (Index c = 0; c < cols; ++c) {
    ws.R.col(c).head(c + 1) = ws.M.col(c).head(c + 1);
    ws.R.col(c).segment(c + 1, cols - c - 1).setZero();
    ws.d[c] = ws.M(c, cols);
  }
}

// One Householder reflection of M(c:rows, c:cols+1) (the last column is the right-hand side)
// that zeroes column c below its diagonal; norm = ‖M(c:rows, c)‖ > 0.
void reflect_column(Workspace& ws, Index c, Index rows, Index cols, double norm) {
  const Index len = rows - c;
  auto col = ws.M.col(c).segment(c, len);
  const double alpha = col[0] > 0 ? -norm : norm;
  col[0] -= alpha;  // col is now the Householder vector v
  const double vnorm_sq = col.squaredNorm();
  if (vnorm_sq > 0.0) {
    auto rest = ws.M.block(c, c + 1, len, cols - c);
    // rest −= v (vᵀ rest) · 2 / ‖v‖²
    ws.house.head(cols - c).noalias() = rest.transpose() * col;
    rest.noalias() -= (2.0 / vnorm_sq) * col * ws.house.head(cols - c).transpose();
  }
  col[0] = alpha;
}

// max |R_cc| / min |R_cc|: a cheap estimate of the condition of the level's factor. The
// semi-normal updates (appending a column, recomputing d) square it, so they are used only
// while it is moderate; otherwise R and d are rebuilt by orthogonal transformations.
bool factor_well_conditioned(const Workspace& ws) {
  const Index rr = ws.r();
  if (rr == 0) return true;
  const auto diag = ws.R.diagonal().head(rr).cwiseAbs();
  return diag.minCoeff() > 1e-6 * diag.maxCoeff();
}

// An estimate (from above, converging down) of the smallest singular value of the upper
// triangle U = F(0:size, 0:size): three steps of inverse iteration on UᵀU from a fixed
// start vector with every component nonzero. An isolated small singular value, the case
// that matters, dominates after the first step. Scratch: g (free at a level's end).
double min_singular_value_estimate(Workspace& ws, const Matrix& f, Index size) {
  const auto u = f.topLeftCorner(size, size).triangularView<Eigen::Upper>();
  auto v = ws.g.head(size);
  for (Index c = 0; c < size; ++c) {
    v[c] = (c % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.6180339887 * static_cast<double>((c * 7) % 11));
  }
  v /= v.norm();
  double growth = 0.0;
  for (int step = 0; step < 3; ++step) {
    u.transpose().solveInPlace(v);
    u.solveInPlace(v);
    growth = v.norm();  // ‖(UᵀU)⁻¹ v‖ with ‖v‖ = 1: at most 1 / σ_min²
    if (!(growth > 0.0) || !std::isfinite(growth)) return 0.0;
    v /= growth;
  }
  return 1.0 / std::sqrt(growth);
}

// Adds objective row i of the current level to R, d (Givens), row = [a_i Z | bound − y_i].
void r_add_row(Workspace& ws, Index i) {
  project_row(ws, i);
  fold_row(ws, ws.k, ws.r(), ws.objective_bound(i) - ws.y[i]);
}

// z = R⁻¹ d (r).
// A diagonal entry within kDeadFactor·ε of ε is a direction the level does not see (its
// rows' part is rounding): its step is set to zero rather than rounding / ε², which with
// ε² near machine precision would send x along it by O(1) for nothing (the exact step at
// the end of the level handles directions that are merely weak).
void solve_step(Workspace& ws) {
  const Index rr = ws.r();
  const double dead = kDeadFactor * ws.eps;
  // Back substitution by columns (contiguous in R): z[c] settles, then leaves the rows above.
  ws.z.head(rr) = ws.d.head(rr);
  for (Index c = rr - 1; c >= 0; --c) {
    const double rcc = ws.R(c, c);
    const double zc = rcc != 0.0 && std::abs(rcc) > dead ? ws.z[c] / rcc : 0.0;
    ws.z[c] = zc;
    if (zc != 0.0) ws.z.head(c) -= zc * ws.R.col(c).head(c);
  }
}

}  // namespace crowdwalk::lexls::detail
