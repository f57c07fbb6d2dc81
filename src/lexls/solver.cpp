// The lexicographic least-squares solver (paper eq. 1-3). The method is written out in
// doc/solver.md; the names below follow it:
//
//   x          the iterate (n)
//   y = A x    the rows' current values (m), kept up to date for the rows of levels <= j
//   Q = [Y Z]  orthogonal (n × n); the first k columns span the active hard rows, Z (n × r,
//              r = n − k) is a basis of the free space
//   T          (k × k) upper triangular, Yᵀ [a_active] = T: the factor of the active hard rows
//   R, d       (r × r) upper triangular and (r): the factor of the current level's objective
//              rows in the free space, [A_W Z; εI] = Q_W [R; 0], with d the rotated residual
//              (b_W − A_W x) so that the full least-squares step is z = R⁻¹ d, Δx = Z z
//
// Level j minimizes ‖v_j‖² over the affine set left by the levels above (their rows held at
// their optimal violations) with a primal active-set method: rows of level j that are
// violated are in the objective set W (as a·x − v = bound, v free), the others are inactive
// inequalities (v = 0); rows of levels above are hard (equalities where their optimal
// violation is nonzero, inequalities otherwise). A blocking row of level j enters W; a
// blocking row of a level above enters the hard set. Multipliers: a W row's is its own
// violation v_i, a hard row's comes from T. Factors are updated as rows enter and leave
// (Givens rotations, a LINPACK downdate, a semi-normal column append) and rebuilt only at a
// level's start, after many rows leave at once, or when an update would lose accuracy.

#include "crowdwalk/lexls/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include <Eigen/Cholesky>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::lexls {
namespace {

// Status of a row inside the solver (richer than the public RowState).
enum class Row : std::int8_t {
  kPending,        // level not reached yet
  kInactive,       // inequality with v = 0, checked by the ratio test
  kObjLower,       // in W, active at its lower bound (v ≤ 0 expected)
  kObjUpper,       // in W, active at its upper bound (v ≥ 0 expected)
  kObjEquality,    // in W, an equality row (any sign of v)
  kHardLower,      // hard, active at its (effective) lower bound; may be dropped
  kHardUpper,      // hard, active at its (effective) upper bound; may be dropped
  kHardEquality,   // hard equality (an equality row, or a row frozen at a nonzero violation)
  kImplicitEquality,  // like kHardEquality but linearly dependent on the active rows for now
};

bool is_objective(Row s) { return s == Row::kObjLower || s == Row::kObjUpper || s == Row::kObjEquality; }

// A Givens rotation [c s; −s c] that maps (a, b) to (r, 0).
struct Givens {
  double c = 1.0;
  double s = 0.0;
  static Givens zeroing(double a, double b, double* r) {
    Givens g;
    if (b == 0.0) {
      *r = a;
      return g;
    }
    // std::hypot is exact but slow; the plain formula is as accurate where nothing can
    // overflow or underflow.
    const double big = std::max(std::abs(a), std::abs(b));
    const double h = big > 1e-150 && big < 1e150 ? std::sqrt(a * a + b * b) : std::hypot(a, b);
    g.c = a / h;
    g.s = b / h;
    *r = h;
    return g;
  }
  void apply(double& a, double& b) const {
    const double t = c * a + s * b;
    b = -s * a + c * b;
    a = t;
  }
};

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
template <class Block>
bool cholesky_lower(Block& g, Index size, Index lead, Vector& scratch) {
  for (Index i = lead; i < size; ++i) {
    auto l = scratch.head(lead);
    l = g.row(i).head(lead).transpose();
    for (Index p = 0; p < lead; ++p) {
      l[p] /= g(p, p);
      if (l[p] != 0.0) l.segment(p + 1, lead - p - 1) -= l[p] * g.col(p).segment(p + 1, lead - p - 1);
    }
    g.row(i).head(lead) = l.transpose();
  }
  for (Index j = lead; j < size; ++j) {
    auto col = g.col(j).segment(j, size - j);
    for (Index p = 0; p < j; ++p) {
      const double ljp = g(j, p);
      if (ljp != 0.0) col -= ljp * g.col(p).segment(j, size - j);
    }
    const double pivot = col[0];
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double diag = std::sqrt(pivot);
    col[0] = diag;
    col.tail(size - j - 1) /= diag;
  }
  return true;
}

}  // namespace

struct Solver::Workspace {
  // ---- capacity
  Index cap_n = 0, cap_m = 0, cap_levels = 0;

  // ---- per-solve problem data (views of the hierarchy, plus derived per-row data)
  const Hierarchy* h = nullptr;
  Index n = 0, m = 0, levels = 0;
  Vector row_norm;                 // (m) ‖a_i‖
  std::vector<Index> simple_var;   // (m) the variable a single-variable row touches, or −1
  Vector simple_coef;              // (m) its coefficient
  Vector lo, up;                   // (m) effective bounds (shifted when a level is frozen)

  // ---- iterate
  Vector x, dx, y, dy;             // (n), (n), (m), (m)
  Vector x_levels;                 // (n) x at the end of the last level (before least norm)
  Vector level_sq;                 // (levels) ‖v_j‖² there
  std::vector<Row> status;         // (m)

  // ---- hard set factorization
  Matrix Q, T;                     // (n × n) each
  Index k = 0;                     // number of active hard rows
  bool q_identity = true;          // Q is exactly the identity (no hard row added yet): products
                                   // with it are skipped (a cold start's first levels)
  std::vector<Index> active_row;   // (n) row of each column of T
  std::vector<std::pair<double, Index>> breakpoints;  // (m) scratch of the line search
  Index updates_since_refactor = 0;

  // ---- level objective factorization
  Matrix R;                        // (n × n), rows 0..r−1 used; column c ↔ Q column k + c
  Vector d, z, w, g, mu;           // (n) each (w: Qᵀa; g: gradient; mu: hard multipliers)
  Vector dual_c, dual_lambda, dual_r;  // (n) each, the dual path's c = A_Pᵀ b_P, multipliers
                                       // (one per column of T) and dual step direction
  Vector dual_uc, dual_u;          // (n) each: ũ_c = L⁻¹ c, and a vector of u-space (dual_project)
  // The dual path's factors of G = A_Pᵀ A_P, kept from one solve to the next (dual_factor):
  Matrix chol_l;                   // (n × n) L (lower triangle)
  Matrix chol_j;                   // (n × n) J₀ = L⁻ᵀ (upper triangle; zero below, always)
  RowMatrix chol_a;                // (m × n) the last level's rows they were computed from
  Index chol_n = 0, chol_rows = 0; // their size; chol_n = 0: nothing kept
  bool y_at_x = false;             // y = A x at the final x (set by dual_refine; start clears it)
  bool r_valid = false;
  bool r_normal = false;           // R was last rebuilt from the normal equations (cholesky_r)
  bool skip_least_norm = false;
  RowMatrix gathered;              // (m × n) objective rows of a level, gathered for rebuild_r
  Matrix M;                        // ((m + n) × (n + 1)) scratch of rebuild_r
  Vector house;                    // (n + 1) scratch of householder_r
  std::vector<Index> pivot;        // (n) column order of exact_step's pivoted factorization
  Vector basic_z;                  // (n) exact_step's basic solution, in pivoted order
  bool d_stale = false;
  Index polish_rounds = 0;         // exact steps taken in this level (see iterate)
  bool exact_next = false;         // the next step is exact_step's, not the regularized one
  bool refine_next = false;        // the next step is a proximal refinement (see iterate)
  bool exact_landed = false;       // the last exact step went all the way: x is the optimum
  bool exact_full_rank = false;    // the last exact step's factor had full rank (see exact_step)
  bool level_unique = false;       // the level just solved has a unique optimum (see optimum_unique)
  bool warm_started = false;       // the solve has a working-set guess (see freeze_level, the hard drops in iterate)
  static constexpr Index kPolishRounds = 3;
  static constexpr double kFreezeEqualityFactor = 1e4;  // see freeze_level
  static constexpr double kDualScaleFloor = 1e-9;       // see iterate
  static constexpr double kDeadFactor = 2.0;            // see solve_step
  static constexpr double kStrictFactor = 1e4;          // see optimum_unique
  static constexpr double kUniqueMargin = 1e3;          // see optimum_unique
  static constexpr double kRefineFactor = 1e4;          // see iterate (proximal refinement)
  static constexpr double kNormalConditioning = 1e-4;   // see cholesky_r
  static constexpr double kBulkDropFraction = 0.5;      // see iterate (hard drops, warm)
  static constexpr Index kWarmBudgetPerRow = 2;         // see solve_impl (a warm start gives up)
  static constexpr double kReorthogonalize = 0.70710678118654752;  // 1/√2, see dual_project
  Index level_begin_ = 0, level_end_ = 0;  // rows of the level being solved
  double eps = 0.0;                // step regularization of the current level

  // ---- counters
  Info info;
  Index iteration_limit = 0;
  Index degenerate_run = 0;
  bool bland = false;

  const Settings* settings = nullptr;

  void reserve(Index cn, Index cm, Index cl) {
    // Leading dimensions are multiples of 8 doubles, so that every column (and row) of the
    // workspace starts on the same SIMD alignment whatever the capacity: Eigen's kernels then
    // round identically, and a solver that has grown gives the bitwise answer of a fresh one.
    const auto round8 = [](Index v) { return (std::max<Index>(v, 1) + 7) / 8 * 8; };
    cap_n = round8(cn);
    cap_m = round8(cm);
    cap_levels = std::max<Index>(cl, 1);
    row_norm.resize(cap_m);
    simple_var.resize(static_cast<std::size_t>(cap_m));
    simple_coef.resize(cap_m);
    lo.resize(cap_m);
    up.resize(cap_m);
    x.resize(cap_n);
    x_levels.resize(cap_n);
    level_sq.resize(cap_levels);
    dx.resize(cap_n);
    y.resize(cap_m);
    dy.resize(cap_m);
    status.resize(static_cast<std::size_t>(cap_m));
    Q.resize(cap_n, cap_n);
    T.resize(cap_n, cap_n);
    active_row.resize(static_cast<std::size_t>(cap_n));
    breakpoints.resize(static_cast<std::size_t>(cap_m));
    gathered.resize(cap_m, cap_n);
    M.resize(cap_m + cap_n, cap_n + 1);
    house.resize(cap_n + 1);
    pivot.resize(static_cast<std::size_t>(cap_n));
    basic_z.resize(cap_n);
    R.resize(cap_n, cap_n);
    d.resize(cap_n);
    z.resize(cap_n);
    w.resize(cap_n);
    g.resize(cap_n);
    mu.resize(cap_n);
    dual_c.resize(cap_n);
    dual_lambda.resize(cap_n);
    dual_r.resize(cap_n);
    dual_uc.resize(cap_n);
    dual_u.resize(cap_n);
    // The dual path's kept factors survive a change of capacity that still holds them (their
    // values are copied; the answer does not depend on where they are stored).
    if (chol_n > cap_n || chol_rows > cap_m) chol_n = chol_rows = 0;
    chol_l.conservativeResize(cap_n, cap_n);
    Matrix j = Matrix::Zero(cap_n, cap_n);
    const Index kept = std::min<Index>(chol_j.rows(), cap_n);
    j.topLeftCorner(kept, kept) = chol_j.topLeftCorner(kept, kept);
    chol_j.swap(j);
    chol_a.conservativeResize(cap_m, cap_n);
  }

  // The state every attempt at a solve starts from (the first, the level-by-level solve after
  // an abandoned dual path, and the cold one after a warm start gave up): x = x0 (or 0), warm
  // when `guess` is not empty, the hierarchy's own bounds, no active row, Q = I, every row
  // pending, no degenerate run.
  void start(const Eigen::Ref<const Vector>* x0, std::span<const RowState> guess) {
    warm_started = !guess.empty();
    degenerate_run = 0;
    bland = false;
    skip_least_norm = false;
    lo.head(m) = h->lower;
    up.head(m) = h->upper;
    k = 0;
    y_at_x = false;
    updates_since_refactor = 0;
    r_valid = false;
    Q.topLeftCorner(n, n).setIdentity();
    q_identity = true;
    std::fill(status.begin(), status.begin() + m, Row::kPending);
    if (x0 != nullptr) {
      x.head(n) = *x0;
    } else {
      x.head(n).setZero();
    }
  }

  [[nodiscard]] Index r() const { return n - k; }
  // True when the active row in position c (a column of T) is an inequality, which can leave;
  // false for the equalities.
  [[nodiscard]] bool hard_inequality_at(Index c) const {
    const Row s = status[static_cast<std::size_t>(active_row[static_cast<std::size_t>(c)])];
    return s == Row::kHardLower || s == Row::kHardUpper;
  }
  // True when x cannot move any more: no free direction, and no active inequality to drop.
  [[nodiscard]] bool no_freedom() const {
    if (r() > 0) return false;
    for (Index c = 0; c < k; ++c) {
      if (hard_inequality_at(c)) return false;
    }
    return true;
  }
  [[nodiscard]] double feas_tol(Index i) const {
    return settings->feasibility_tolerance * row_norm[i];
  }

  // a_i · v for an n-vector v (cheap for single-variable rows).
  [[nodiscard]] double row_dot(Index i, const Vector& v) const {
    const Index s = simple_var[static_cast<std::size_t>(i)];
    if (s >= 0) return simple_coef[i] * v[s];
    return h->A.row(i).dot(v.head(n));
  }

  // w = Qᵀ a_i (n).
  void project_row(Index i) {
    const Index s = simple_var[static_cast<std::size_t>(i)];
    if (q_identity) {
      w.head(n) = h->A.row(i).transpose();
    } else if (s >= 0) {
      w.head(n) = simple_coef[i] * Q.topLeftCorner(n, n).row(s).transpose();
    } else {
      w.head(n).noalias() = Q.topLeftCorner(n, n).transpose() * h->A.row(i).transpose();
    }
  }

  // The bound a row of the objective set is active at.
  [[nodiscard]] double objective_bound(Index i) const {
    return status[static_cast<std::size_t>(i)] == Row::kObjUpper ? up[i] : lo[i];
  }

  // ------------------------------------------------------------------ hard set updates
  // Columns (a, b) of Q (n entries each, contiguous) rotated by gv, as Givens::apply on each
  // row: a plain loop over two restrict pointers, which the compiler vectorizes.
  void rotate_q_columns(Index a, Index b, const Givens& gv) {
    double* __restrict qa = &Q(0, a);
    double* __restrict qb = &Q(0, b);
    const double c = gv.c, s = gv.s;
    for (Index row = 0; row < n; ++row) {
      const double u = qa[row], v = qb[row];
      qa[row] = c * u + s * v;
      qb[row] = -s * u + c * v;
    }
  }

  // Adds row i to the active hard set. Returns false (and changes nothing) when it is linearly
  // dependent on the rows already active. With update_r, R and d are carried along.
  bool hard_add(Index i, bool update_r) {
    project_row(i);
    const Index rr = r();
    if (rr == 0) return false;
    const double free_norm = w.segment(k, rr).norm();
    if (!(free_norm > settings->rank_tolerance * std::max(row_norm[i], 1e-300))) return false;
    q_identity = false;
    // Rotate the free part of w into its first entry (column k of Q), bottom up.
    for (Index c = n - 1; c > k; --c) {
      if (w[c] == 0.0) continue;
      double rho = 0.0;
      const Givens gv = Givens::zeroing(w[c - 1], w[c], &rho);
      w[c - 1] = rho;
      w[c] = 0.0;
      rotate_q_columns(c - 1, c, gv);
      if (update_r && r_valid) {
        // Columns (c−1, c) of Q are columns (c−1−k, c−k) of R: rotate them, then fix the fill
        // at R(c−k, c−1−k) with a row rotation.
        const Index cl = c - 1 - k, cr = c - k;
        R(cr, cl) = 0.0;  // below the diagonal: zero by the invariant, never stored
        for (Index row = 0; row <= cr; ++row) gv.apply(R(row, cl), R(row, cr));
        double rho2 = 0.0;
        const Givens gr = Givens::zeroing(R(cl, cl), R(cr, cl), &rho2);
        R(cl, cl) = rho2;
        R(cr, cl) = 0.0;
        for (Index col = cr; col < rr; ++col) gr.apply(R(cl, col), R(cr, col));
        gr.apply(d[cl], d[cr]);
        ++info.factorization_updates;
      }
    }
    ++info.factorization_updates;
    T.col(k).head(k + 1) = w.head(k + 1);
    active_row[static_cast<std::size_t>(k)] = i;
    if (update_r && r_valid) {
      // Drop R's first column (Q column k joins Y) and retriangularize the Hessenberg rest.
      for (Index c = 0; c + 1 < rr; ++c) {
        // R(c, c+1) and R(c+1, c+1) become the new diagonal / eliminated entries.
        double rho = 0.0;
        const Givens gv = Givens::zeroing(R(c, c + 1), R(c + 1, c + 1), &rho);
        R(c, c + 1) = rho;
        R(c + 1, c + 1) = 0.0;
        for (Index col = c + 2; col < rr; ++col) gv.apply(R(c, col), R(c + 1, col));
        gv.apply(d[c], d[c + 1]);
      }
      // Shift columns left by one so that R's column c again matches Q column k + c.
      for (Index c = 0; c + 1 < rr; ++c) R.col(c).head(c + 1) = R.col(c + 1).head(c + 1);
    } else {
      r_valid = false;
    }
    ++k;
    ++updates_since_refactor;
    return true;
  }

  // Removes the active hard row in position p (0 ≤ p < k). R becomes invalid.
  void hard_remove(Index p) {
    for (Index c = p; c + 1 < k; ++c) {
      T.col(c).head(c + 2) = T.col(c + 1).head(c + 2);
      active_row[static_cast<std::size_t>(c)] = active_row[static_cast<std::size_t>(c + 1)];
    }
    // T(:, p..k−2) is upper Hessenberg: rotate rows (c, c+1) and Q columns (c, c+1).
    for (Index c = p; c + 1 < k; ++c) {
      double rho = 0.0;
      const Givens gv = Givens::zeroing(T(c, c), T(c + 1, c), &rho);
      T(c, c) = rho;
      T(c + 1, c) = 0.0;
      for (Index col = c + 1; col + 1 < k; ++col) gv.apply(T(c, col), T(c + 1, col));
      rotate_q_columns(c, c + 1, gv);
      ++info.factorization_updates;
    }
    --k;
    ++updates_since_refactor;
    // Q column k is free now. Move it to the end of Z so that R gains a last column (a cheap
    // append) instead of a first one.
    if (r_valid) {
      const Index rr = r();
      // Column by column (contiguous), through a scratch copy of the moved one.
      house.head(n) = Q.col(k).head(n);
      for (Index c = k; c + 1 < n; ++c) Q.col(c).head(n) = Q.col(c + 1).head(n);
      Q.col(n - 1).head(n) = house.head(n);
      if (!r_append_last_column(rr)) r_valid = false;
    }
  }

  // R gains the column of the free direction q = Q(:, n−1) (R is (rr−1) × (rr−1) before):
  // with H = A_Wᵀ A_W + ε² I, the new column solves R₀ᵀ c = Z₀ᵀ H q and its diagonal is
  // ρ = √(qᵀ H q − ‖c‖²). Returns false when ρ is lost to cancellation (then R is rebuilt).
  bool r_append_last_column(Index rr) {
    const Index old_r = rr - 1;
    const auto q = Q.col(n - 1).head(n);
    // h = A_Wᵀ (A_W q): accumulate over the objective rows.
    g.head(n).setZero();
    double qhq = eps * eps;
    for (Index i = level_begin_; i < level_end_; ++i) {
      if (!is_objective(status[static_cast<std::size_t>(i)])) continue;
      const Index sv = simple_var[static_cast<std::size_t>(i)];
      if (sv >= 0) {
        const double aq = simple_coef[i] * q[sv];
        g[sv] += simple_coef[i] * aq;
        qhq += aq * aq;
      } else {
        const double aq = h->A.row(i).dot(q);
        g.head(n) += aq * h->A.row(i).transpose();
        qhq += aq * aq;
      }
    }
    // c = R₀⁻ᵀ (Z₀ᵀ h), with Z₀ = Q(:, k .. n−2).
    auto c = R.col(old_r).head(old_r);
    c.noalias() = Q.block(0, k, n, old_r).transpose() * g.head(n);
    R.topLeftCorner(old_r, old_r).transpose().triangularView<Eigen::Lower>().solveInPlace(c);
    const double rho_sq = qhq - c.squaredNorm();
    if (!(rho_sq > 1e-8 * qhq) || !(rho_sq > 0.0)) return false;
    R(old_r, old_r) = std::sqrt(rho_sq);
    R.row(old_r).head(old_r).setZero();
    ++info.factorization_updates;
    d_stale = true;
    return factor_well_conditioned();
  }

  // Removes objective row i from R (RᵀR −= u uᵀ with u = Zᵀ a_i), by the LINPACK downdate.
  // Returns false when the downdate would lose the factor (then R is rebuilt).
  bool r_remove_row(Index i) {
    const Index rr = r();
    project_row(i);
    auto u = w.segment(k, rr);
    // Rᵀ a = u, into z.
    z.head(rr) = u;
    R.topLeftCorner(rr, rr).transpose().triangularView<Eigen::Lower>().solveInPlace(z.head(rr));
    const double norm_sq = z.head(rr).squaredNorm();
    if (!(norm_sq < 1.0 - 1e-8)) return false;
    double alpha = std::sqrt(1.0 - norm_sq);
    // Rotations from the bottom; cosines in mu, sines in g.
    for (Index c = rr - 1; c >= 0; --c) {
      const double scale = alpha + std::abs(z[c]);
      const double a = alpha / scale, b = z[c] / scale;
      const double norm = std::sqrt(a * a + b * b);  // a, b in [0, 1] with a + |b| = 1: no overflow
      mu[c] = a / norm;
      g[c] = b / norm;
      alpha = scale * norm;
    }
    for (Index j = 0; j < rr; ++j) {
      double xx = 0.0;
      for (Index c = j; c >= 0; --c) {
        const double t = mu[c] * xx + g[c] * R(c, j);
        R(c, j) = mu[c] * R(c, j) - g[c] * xx;
        xx = t;
      }
    }
    ++info.factorization_updates;
    d_stale = true;
    return true;
  }

  // d from R and the current residual: Rᵀ d = Zᵀ A_Wᵀ (b_W − y_W) (the regularization is then
  // anchored at the current x).
  void recompute_d() {
    const Index rr = r();
    g.head(n).setZero();
    for (Index i = level_begin_; i < level_end_; ++i) {
      if (!is_objective(status[static_cast<std::size_t>(i)])) continue;
      const double res = objective_bound(i) - y[i];
      const Index sv = simple_var[static_cast<std::size_t>(i)];
      if (sv >= 0) {
        g[sv] += simple_coef[i] * res;
      } else {
        g.head(n) += res * h->A.row(i).transpose();
      }
    }
    if (q_identity) {
      d.head(rr) = g.head(n);
    } else {
      d.head(rr).noalias() = Q.block(0, k, n, rr).transpose() * g.head(n);
    }
    R.topLeftCorner(rr, rr).transpose().triangularView<Eigen::Lower>().solveInPlace(d.head(rr));
    d_stale = false;
  }

  // Recomputes Q and T from the active rows (bounds rounding drift).
  void refactor_hard() {
    const Index count = k;
    Q.topLeftCorner(n, n).setIdentity();
    q_identity = true;
    k = 0;
    // Re-add equalities first, then inequalities: an equality found dependent then depends on
    // equalities alone (redundant for good); a dependent inequality becomes inactive.
    for (Index c = 0; c < count; ++c) breakpoints[static_cast<std::size_t>(c)].second = active_row[static_cast<std::size_t>(c)];
    for (int pass = 0; pass < 2; ++pass) {
      for (Index c = 0; c < count; ++c) {
        const Index i = breakpoints[static_cast<std::size_t>(c)].second;
        const bool equality = status[static_cast<std::size_t>(i)] == Row::kHardEquality;
        if (equality != (pass == 0)) continue;
        if (hard_add(i, false)) continue;
        if (equality) {
          status[static_cast<std::size_t>(i)] = Row::kImplicitEquality;
        } else {
          status[static_cast<std::size_t>(i)] = Row::kInactive;
        }
      }
    }
    ++info.refactorizations;
    updates_since_refactor = 0;
    r_valid = false;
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
  void rebuild_r(Index begin, Index end) {
    const Index rr = r();
    Index rows = 0;
    for (Index i = begin; i < end; ++i) rows += is_objective(status[static_cast<std::size_t>(i)]) ? 1 : 0;
    r_valid = true;
    r_normal = false;
    d_stale = false;
    ++info.refactorizations;
    // Gather the objective rows, then M = [A_W | b − y] (Q_Z) in one product. Single-variable
    // rows (c e_j) need no product: their row of A_W Q_Z is c Q(j, Z); they go below the
    // others (the factor does not depend on the order of the rows).
    Index dense = 0;
    Index simple_row = rows;
    for (Index i = begin; i < end; ++i) {
      if (!is_objective(status[static_cast<std::size_t>(i)])) continue;
      const Index sv = simple_var[static_cast<std::size_t>(i)];
      if (sv >= 0 && !q_identity) {
        --simple_row;
        M.row(simple_row).head(rr) = simple_coef[i] * Q.row(sv).segment(k, rr);
        M(simple_row, rr) = objective_bound(i) - y[i];
        continue;
      }
      gathered.row(dense).head(n) = h->A.row(i);
      M(dense, rr) = objective_bound(i) - y[i];
      ++dense;
    }
    if (q_identity) {
      M.topLeftCorner(dense, rr) = gathered.topRows(dense).leftCols(n);
    } else {
      M.topLeftCorner(dense, rr).noalias() = gathered.topRows(dense).leftCols(n) * Q.block(0, k, n, rr);
    }
    // With fewer rows than free directions, A_W Z is rank deficient: the Gram matrix is held
    // up by ε² alone and cholesky_r would fail its conditioning test.
    if (rows >= rr && cholesky_r(rows, rr)) return;
    if (rows <= 2 * rr) {
      fold_rows_into_r(rows, rr);
      return;
    }
    M.block(rows, 0, rr, rr + 1).setZero();
    M.block(rows, 0, rr, rr).diagonal().setConstant(eps);
    householder_r(rows + rr, rr);
  }

  // R = εI, d = 0, then each row [M(j, 0:cols) | M(j, cols)] folded in by Givens rotations
  // (zero entries cost nothing).
  void fold_rows_into_r(Index rows, Index cols) {
    R.topLeftCorner(cols, cols).setZero();
    R.diagonal().head(cols).setConstant(eps);
    d.head(cols).setZero();
    for (Index j = 0; j < rows; ++j) {
      w.head(cols) = M.row(j).head(cols).transpose();
      fold_row(0, cols, M(j, cols));
    }
  }

  // Folds the row [w(offset : offset + size) | rhs] into R (size × size) and d by Givens
  // rotations (zero entries cost nothing); w's segment is overwritten.
  void fold_row(Index offset, Index size, double rhs) {
    auto u = w.segment(offset, size);
    for (Index c = 0; c < size; ++c) {
      if (u[c] == 0.0) continue;
      double rho = 0.0;
      const Givens gv = Givens::zeroing(R(c, c), u[c], &rho);
      R(c, c) = rho;
      u[c] = 0.0;
      for (Index col = c + 1; col < size; ++col) gv.apply(R(c, col), u[col]);
      gv.apply(d[c], rhs);
    }
    ++info.factorization_updates;
  }

  // R, d from the normal equations of M(0:rows, 0:cols+1) = [A_W Z | b_W − y_W]:
  // RᵀR = (A_W Z)ᵀ(A_W Z) + ε² I by a Cholesky factorization, Rᵀ d = (A_W Z)ᵀ (b_W − y_W).
  // About rows·r² + r³/3 flops against Householder's 2 (rows + r) r², and a symmetric rank
  // update that runs at matrix-product speed. Accepted only when R is well conditioned
  // (diagonal ratio above kNormalConditioning, so that the squared condition number costs at
  // most ~1e-8 relative); otherwise false, and the caller folds M's rows by Givens rotations
  // or triangularizes it by Householder reflections. A factor from here is marked r_normal:
  // the level's optimum is then refined once from the true residual before it is accepted
  // (iterative refinement, see iterate).
  bool cholesky_r(Index rows, Index cols) {
    auto gram = R.topLeftCorner(cols, cols);
    gram.triangularView<Eigen::Lower>().setZero();
    gram.diagonal().setConstant(eps * eps);
    gram.selfadjointView<Eigen::Lower>().rankUpdate(M.topLeftCorner(rows, cols).transpose());
    Eigen::LLT<Eigen::Ref<Matrix>, Eigen::Lower> llt(gram);
    if (llt.info() != Eigen::Success) return false;
    const auto diag = gram.diagonal().cwiseAbs();
    if (!(diag.minCoeff() > kNormalConditioning * diag.maxCoeff())) return false;
    // R = Lᵀ: the strict upper triangle from the lower, then the lower cleared (R's invariant).
    gram.triangularView<Eigen::StrictlyUpper>() = gram.transpose();
    gram.triangularView<Eigen::StrictlyLower>().setZero();
    d.head(cols).noalias() = M.topLeftCorner(rows, cols).transpose() * M.col(cols).head(rows);
    gram.transpose().triangularView<Eigen::Lower>().solveInPlace(d.head(cols));
    r_normal = true;
    return true;
  }

  // In-place Householder triangularization of M(0:rows, 0:cols+1); R, d from its top.
  void householder_r(Index rows, Index cols) {
    for (Index c = 0; c < cols; ++c) {
      const double norm = M.col(c).segment(c, rows - c).norm();
      if (norm != 0.0) reflect_column(c, rows, cols, norm);
    }
    for (Index c = 0; c < cols; ++c) {
      R.col(c).head(c + 1) = M.col(c).head(c + 1);
      R.col(c).segment(c + 1, cols - c - 1).setZero();
      d[c] = M(c, cols);
    }
  }

  // One Householder reflection of M(c:rows, c:cols+1) (the last column is the right-hand side)
  // that zeroes column c below its diagonal; norm = ‖M(c:rows, c)‖ > 0.
  void reflect_column(Index c, Index rows, Index cols, double norm) {
    const Index len = rows - c;
    auto col = M.col(c).segment(c, len);
    const double alpha = col[0] > 0 ? -norm : norm;
    col[0] -= alpha;  // col is now the Householder vector v
    const double vnorm_sq = col.squaredNorm();
    if (vnorm_sq > 0.0) {
      auto rest = M.block(c, c + 1, len, cols - c);
      // rest −= v (vᵀ rest) · 2 / ‖v‖²
      house.head(cols - c).noalias() = rest.transpose() * col;
      rest.noalias() -= (2.0 / vnorm_sq) * col * house.head(cols - c).transpose();
    }
    col[0] = alpha;
  }

  // max |R_cc| / min |R_cc|: a cheap estimate of the condition of the level's factor. The
  // semi-normal updates (appending a column, recomputing d) square it, so they are used only
  // while it is moderate; otherwise R and d are rebuilt by orthogonal transformations.
  [[nodiscard]] bool factor_well_conditioned() const {
    const Index rr = r();
    if (rr == 0) return true;
    const auto diag = R.diagonal().head(rr).cwiseAbs();
    return diag.minCoeff() > 1e-6 * diag.maxCoeff();
  }

  // True when the level's least-squares optimum on the current free space is unique (no
  // direction is held by the regularization alone).
  [[nodiscard]] bool objective_has_full_rank() const {
    if (!r_valid) return false;
    const Index rr = r();
    // At a vertex, x is unique only if no active inequality could be dropped (one with a zero
    // multiplier leaves an edge of optimal points).
    if (rr == 0) return no_freedom();
    for (Index c = 0; c < rr; ++c) {
      if (!(std::abs(R(c, c)) > 1e6 * eps)) return false;
    }
    return true;
  }

  // True when the level's optimum x is unique, so that the levels below cannot move it (they
  // are then only evaluated, and the least-norm stage has nothing to choose). Called at the
  // level's optimum with `strict` from its last multiplier test: every inequality multiplier
  // clearly of the right sign (> kStrictFactor × the dual tolerance), in W (|v_i|, a W row at
  // v = 0 holds x on one side only) and in the hard set (a zero multiplier leaves an edge of
  // optimal points once dropped); and the level's factor of full rank on the free space of the
  // active rows, from R or, after an exact step that went all the way on the
  // same active set, from that step's pivoted factor (its smallest singular value estimated,
  // not read off the diagonal). Argument in doc/solver.md ("Uniqueness").
  [[nodiscard]] bool optimum_unique(bool strict) {
    if (!strict) return false;
    const Index rr = r();
    if (rr == 0) return true;
    // The smallest singular value of A_W Z, clearly above what the solver's rank decisions
    // treat as rounding (rank_tolerance × ‖A_W‖_F, as in exact_step and hard_add) and above
    // the step regularization ε (R's own floor).
    const double floor =
        kUniqueMargin * std::max(settings->rank_tolerance * objective_frobenius_norm(level_begin_, level_end_), eps);
    if (r_valid) return min_singular_value_estimate(R, rr) > floor;
    if (exact_landed && exact_full_rank) return min_singular_value_estimate(M, rr) > floor;
    return false;
  }

  // ‖A_W‖_F of the objective rows among [begin, end), from the rows' norms: the scale of the
  // level's rank decisions (exact_step, optimum_unique).
  [[nodiscard]] double objective_frobenius_norm(Index begin, Index end) const {
    double sum = 0.0;
    for (Index i = begin; i < end; ++i) {
      if (is_objective(status[static_cast<std::size_t>(i)])) sum += row_norm[i] * row_norm[i];
    }
    return std::sqrt(sum);
  }

  // True when one proximal refinement step makes the regularized optimum exact (see iterate).
  [[nodiscard]] bool refinement_converges() {
    const Index rr = r();
    if (!factor_well_conditioned()) return false;
    return min_singular_value_estimate(R, rr) > kRefineFactor * eps;
  }

  // An estimate (from above, converging down) of the smallest singular value of the upper
  // triangle U = F(0:size, 0:size): three steps of inverse iteration on UᵀU from a fixed
  // start vector with every component nonzero. An isolated small singular value, the case
  // that matters, dominates after the first step. Scratch: g (free at a level's end).
  [[nodiscard]] double min_singular_value_estimate(const Matrix& f, Index size) {
    const auto u = f.topLeftCorner(size, size).triangularView<Eigen::Upper>();
    auto v = g.head(size);
    for (Index c = 0; c < size; ++c) v[c] = (c % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.6180339887 * static_cast<double>((c * 7) % 11));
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
  void r_add_row(Index i) {
    project_row(i);
    fold_row(k, r(), objective_bound(i) - y[i]);
  }

  // ------------------------------------------------------------------ one level
  // Minimizes ‖v‖² of the rows [begin, end) over the current affine set (see the file comment).
  Status solve_level(Index begin, Index end, std::span<const RowState> guess) {
    r_valid = false;
    polish_rounds = 0;
    exact_next = false;
    refine_next = false;
    exact_landed = false;
    exact_full_rank = false;
    level_unique = false;
    level_begin_ = begin;
    level_end_ = end;
    // A level that every row satisfies at x (within the feasibility tolerance, equalities
    // included) is solved where it stands: its optimum is zero. Its equality rows still become
    // hard for the levels below (freeze_level); rows the warm-start guess marks active join the
    // hard set at once where x holds them at their bound (activate_guessed_rows), the others
    // are pinned by the next level's guided step. This is the usual case of a warm start's
    // first levels; they used to enter W and cost a factorization and a step each.
    bool any_violated = false;
    for (Index i = begin; i < end && !any_violated; ++i) {
      const double tol = feas_tol(i);
      any_violated = y[i] > up[i] + tol || y[i] < lo[i] - tol;
    }
    if (!any_violated) {
      for (Index i = begin; i < end; ++i) {
        status[static_cast<std::size_t>(i)] = lo[i] == up[i] ? Row::kObjEquality : Row::kInactive;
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
      const double tol = feas_tol(i);
      if (lo[i] == up[i]) {
        s = Row::kObjEquality;
      } else if (y[i] > up[i] + tol) {
        s = Row::kObjUpper;
      } else if (y[i] < lo[i] - tol) {
        s = Row::kObjLower;
      } else if (!guess.empty()) {
        const RowState gs = guess[static_cast<std::size_t>(i)];
        if (gs == RowState::kUpper && std::isfinite(up[i])) s = Row::kObjUpper;
        if (gs == RowState::kLower && std::isfinite(lo[i])) s = Row::kObjLower;
      }
      status[static_cast<std::size_t>(i)] = s;
      any_objective = any_objective || is_objective(s);
      level_scale = std::max(level_scale, row_norm[i]);
    }
    if (!any_objective) return Status::kSolved;  // satisfied where we stand
    eps = settings->step_regularization * std::max(level_scale, 1e-300);
    r_valid = false;
    if (!guess.empty()) guided_step(begin, end, guess);
    return iterate(begin, end, /*least_norm=*/false);
  }

  // Rows of [begin, end) that the warm-start guess marks active and that x already holds at
  // that bound (within the feasibility tolerance) join the hard set as active inequalities:
  // they are where the guess says, so there is nothing to aim at (guided_step would pin them
  // with a zero residual) and the levels below start on the guessed active set.
  void activate_guessed_rows(Index begin, Index end, std::span<const RowState> guess) {
    for (Index i = begin; i < end; ++i) {
      if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      const RowState gs = guess[static_cast<std::size_t>(i)];
      const double tol = feas_tol(i);
      Row s = Row::kInactive;
      if (gs == RowState::kUpper && std::isfinite(up[i]) && y[i] >= up[i] - tol) s = Row::kHardUpper;
      if (gs == RowState::kLower && std::isfinite(lo[i]) && y[i] <= lo[i] + tol) s = Row::kHardLower;
      if (s != Row::kInactive && hard_add(i, false)) status[static_cast<std::size_t>(i)] = s;
    }
  }

  // The spare freedom after the last level: min ½‖x‖² under every row held as a hard row.
  Status solve_least_norm() {
    r_valid = false;
    d_stale = false;
    return iterate(m, m, /*least_norm=*/true);
  }

  // The active-set loop of one level. Rows [begin, end) are the level's (empty for the
  // least-norm level); rows [0, begin) are hard; the ratio test watches inactive rows of
  // [0, max(end, checked_end)).
  Status iterate(Index begin, Index end, bool least_norm) {
    const Index checked_end = least_norm ? m : end;
    level_begin_ = begin;
    level_end_ = end;
    for (;;) {
      if (info.iterations >= iteration_limit) return Status::kIterationLimit;
      if (updates_since_refactor >= settings->refactorization_period) refactor_hard();
      const Index rr = r();
      double dx_norm = 0.0;
      const bool exact = (exact_next || refine_next) && rr > 0;
      if (rr > 0) {
        if (least_norm) {
          z.head(rr).noalias() = Q.block(0, k, n, rr).transpose() * x.head(n);
          z.head(rr) *= -1.0;
        } else if (exact_next) {
          exact_step(begin, end);
        } else {
          if (d_stale && !factor_well_conditioned()) r_valid = false;
          if (!r_valid) rebuild_r(begin, end);
          if (d_stale) recompute_d();
          solve_step();
        }
        if (q_identity) {
          dx.head(n) = z.head(n);
        } else {
          dx.head(n).noalias() = Q.block(0, k, n, rr) * z.head(rr);
        }
        dx_norm = dx.head(n).norm();
        if (!std::isfinite(dx_norm)) return Status::kNumericalFailure;
      }
      exact_next = false;
      refine_next = false;
      if (exact && dx_norm == 0.0) exact_landed = true;
      if (dx_norm > 0.0) {
        // Ratio test over the inactive rows of [0, checked_end).
        dy.head(checked_end).noalias() = h->A.topRows(checked_end) * dx.head(n);
        // The hard rows first (the line search needs their bound), then the rest: the same
        // answer as one pass over [0, checked_end), ties going to the smallest index.
        const Index hard_end = std::min(begin, checked_end);
        double alpha = 1.0;
        Index blocking = -1;
        bool at_upper = false;
        ratio_test(0, hard_end, dx_norm, &alpha, &blocking, &at_upper);
        if (!least_norm && !bland && line_search(begin, end, rr, dx_norm, alpha, blocking, at_upper)) {
          exact_landed = false;
          continue;
        }
        ratio_test(hard_end, checked_end, dx_norm, &alpha, &blocking, &at_upper);
        x.head(n) += alpha * dx.head(n);
        y.head(checked_end) += alpha * dy.head(checked_end);
        if (!least_norm) d.head(rr) *= (1.0 - alpha);
        exact_landed = exact && blocking < 0;
        if (blocking >= 0) {
          note_step(alpha * dx_norm);
          ++info.iterations;
          take_blocking(begin, end, blocking, at_upper, /*update_r=*/!least_norm);
          continue;
        }
        bland = false;
        degenerate_run = 0;
      }
      // Full step taken: the level's optimum on the current active set. Check multipliers.
      // Objective rows whose violation has the wrong sign lie strictly inside their bounds:
      // all of them leave W at once (the relaxed problem's optimum is then no worse than with
      // any single drop). Hard inequalities sit exactly at their bounds: one leaves at a time,
      // the most negative (or, under Bland's rule, the smallest row index).
      g.head(n).setZero();
      Index objective_drops = 0;
      Index objective_rows = 0;
      Index first_objective_drop = -1;
      // Multipliers scale with the level's residual s = max |v_i|·‖a_i‖ over W: below s = 1
      // the test is relative to it (down to s = 1e-9), else absolute. An absolute test alone
      // accepts wrong-sign multipliers on levels whose optimum is small but not zero, and
      // stops above it. A level whose W rows are all within the feasibility tolerance is
      // satisfied: done (its multipliers are rounding).
      double dual_scale = 0.0;
      if (least_norm) {
        dual_scale = x.head(n).cwiseAbs().maxCoeff();
      } else {
        bool satisfied = true;
        for (Index i = begin; i < end; ++i) {
          if (!is_objective(status[static_cast<std::size_t>(i)])) continue;
          const double v = std::abs(y[i] - objective_bound(i));
          dual_scale = std::max(dual_scale, v * row_norm[i]);
          satisfied = satisfied && v <= feas_tol(i);
        }
        if (satisfied) {
          level_unique = false;  // the level holds x nowhere: its optimal set is the feasible set
          return Status::kSolved;
        }
      }
      const double dual_tol = settings->dual_tolerance * std::clamp(dual_scale, kDualScaleFloor, 1.0);
      // Strict complementarity (every multiplier of an inequality, in W or hard, clearly of the
      // right sign), one of the conditions of optimum_unique.
      bool strict = true;
      if (least_norm) {
        g.head(n) = x.head(n);
      } else {
        for (Index i = begin; i < end; ++i) {
          const Row s = status[static_cast<std::size_t>(i)];
          if (!is_objective(s)) continue;
          ++objective_rows;
          const double v = y[i] - objective_bound(i);
          const double signed_multiplier = s == Row::kObjUpper ? v : (s == Row::kObjLower ? -v : 0.0);
          if (signed_multiplier * row_norm[i] < -dual_tol) {
            ++objective_drops;
            if (first_objective_drop < 0) first_objective_drop = i;
          }
          if (s != Row::kObjEquality && !(signed_multiplier * row_norm[i] > kStrictFactor * dual_tol)) strict = false;
          const Index sv = simple_var[static_cast<std::size_t>(i)];
          if (sv >= 0) {
            g[sv] += v * simple_coef[i];
          } else {
            g.head(n) += v * h->A.row(i).transpose();
          }
        }
      }
      if (objective_drops > 0) {
        exact_landed = false;
        ++info.iterations;
        note_step(0.0);
        // A downdate costs about 3 r² flops a row, a rebuild about (|W| + r) r² (Cholesky) to
        // 2 (|W| + r) r² (Householder): many drops at once (a cold start's first level drops
        // dozens of the rows violated at x = 0) are cheaper by one rebuild.
        if (r_valid && !bland && 3 * objective_drops > objective_rows - objective_drops + rr) r_valid = false;
        for (Index i = begin; i < end; ++i) {
          Row& s = status[static_cast<std::size_t>(i)];
          if (s != Row::kObjUpper && s != Row::kObjLower) continue;
          if (bland && i != first_objective_drop) continue;
          const double v = y[i] - objective_bound(i);
          const double signed_multiplier = s == Row::kObjUpper ? v : -v;
          if (signed_multiplier * row_norm[i] >= -dual_tol) continue;
          const double tol = feas_tol(i);
          if (s == Row::kObjUpper && y[i] < lo[i] - tol) {
            s = Row::kObjLower;  // went through the whole interval: violated on the other side
          } else if (s == Row::kObjLower && y[i] > up[i] + tol) {
            s = Row::kObjUpper;
          } else {
            if (r_valid && !r_remove_row(i)) r_valid = false;
            s = Row::kInactive;
          }
        }
        d_stale = true;
        continue;
      }
      Index drop = -1;
      Index drop_position = -1;
      double worst_multiplier = 0.0;  // the most negative scaled hard multiplier
      if (k > 0) {
        // T μ = −Yᵀ g.
        mu.head(k).noalias() = Q.leftCols(k).topRows(n).transpose() * g.head(n);
        mu.head(k) *= -1.0;  // (a negated product inside noalias() would allocate a temporary)
        T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(mu.head(k));
        double worst = -dual_tol;
        for (Index c = 0; c < k; ++c) {
          const Index row = active_row[static_cast<std::size_t>(c)];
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
        if (polish_rounds == 0 && !d_stale && !r_normal && objective_has_full_rank()) {
          level_unique = optimum_unique(strict);
          return Status::kSolved;
        }
        ++polish_rounds;
        // A factor of clearly full rank (σ_min(R) > kRefineFactor ε, and conditioned well
        // enough for the semi-normal d): the regularized optimum x_ε is off the exact one by
        // (ε/σ)² relative at most. One regularized step from x_ε with d recomputed from the
        // true residual (a proximal-point iteration) takes that to (ε/σ)⁴, below rounding,
        // for the price of recompute_d, instead of exact_step's refactorization.
        if (r_valid && !d_stale && refinement_converges()) {
          refine_next = true;
          d_stale = true;
        } else {
          exact_next = true;
        }
        continue;
      }
      ++info.iterations;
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
        for (Index c = k - 1; c >= 0; --c) {
          const Index row = active_row[static_cast<std::size_t>(c)];
          double scaled = 0.0;
          if (!hard_inequality_multiplier(c, &scaled)) continue;
          if (c != drop_position && !(scaled < cut)) continue;
          hard_remove(c);
          status[static_cast<std::size_t>(row)] = Row::kInactive;
        }
      } else {
        hard_remove(drop_position);
        status[static_cast<std::size_t>(drop)] = Row::kInactive;
      }
      exact_landed = false;
    }
  }

  // The multiplier of the active hard row in position c, from mu (T μ = −Yᵀ g), signed so that
  // a negative value is the wrong sign and scaled by the row's norm; false (and *scaled
  // untouched) for equalities, which have no sign to check.
  [[nodiscard]] bool hard_inequality_multiplier(Index c, double* scaled) const {
    const Index row = active_row[static_cast<std::size_t>(c)];
    const Row s = status[static_cast<std::size_t>(row)];
    if (s == Row::kHardUpper) {
      *scaled = mu[c] * row_norm[row];
    } else if (s == Row::kHardLower) {
      *scaled = -mu[c] * row_norm[row];
    } else {
      return false;
    }
    return true;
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
  void guided_step(Index begin, Index end, std::span<const RowState> guess) {
    const Index k0 = k;
    for (Index i = 0; i < begin; ++i) {
      if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      const RowState gs = guess[static_cast<std::size_t>(i)];
      const bool upper = gs == RowState::kUpper;
      if (!upper && gs != RowState::kLower) continue;
      const double bound = upper ? up[i] : lo[i];
      if (!std::isfinite(bound)) continue;
      if (hard_add(i, false)) status[static_cast<std::size_t>(i)] = upper ? Row::kHardUpper : Row::kHardLower;
    }
    const Index pinned_end = k;  // the pinned rows are T's columns [k0, pinned_end)
    if (pinned_end == k0) return;
    // A round costs about an iteration and saves at most one per pinned row: a guess of p rows
    // gets p / 2 rounds (at least one, at most warm_start_rounds). Measured against p / 4, p / 8
    // and a flat 8 on the controller's cycle and a Table IV-V sweep (doc/solver.md).
    const Index rounds = std::clamp<Index>((pinned_end - k0) / 2, 1, settings->warm_start_rounds);
    r_valid = false;
    for (Index round = 0;; ++round) {
      // Range-space part: Tᵀ u = residuals of the pinned rows (zero for the other active rows).
      for (Index c = 0; c < k; ++c) {
        double res = 0.0;
        if (c >= k0 && c < pinned_end) {
          const Index row = active_row[static_cast<std::size_t>(c)];
          res = (status[static_cast<std::size_t>(row)] == Row::kHardUpper ? up[row] : lo[row]) - y[row];
        }
        mu[c] = res;
      }
      T.topLeftCorner(k, k).transpose().triangularView<Eigen::Lower>().solveInPlace(mu.head(k));
      dx.head(n).noalias() = Q.leftCols(k).topRows(n) * mu.head(k);  // Δx_Y
      const Index rr = r();
      if (rr > 0) {
        // The level's least-squares step in the free space, seen from x + Δx_Y.
        for (Index i = begin; i < end; ++i) {
          if (is_objective(status[static_cast<std::size_t>(i)])) {
            dy[i] = row_dot(i, dx);
            y[i] += dy[i];
          }
        }
        if (r_valid && !factor_well_conditioned()) r_valid = false;
        if (r_valid) {
          recompute_d();
        } else {
          rebuild_r(begin, end);
        }
        solve_step();
        for (Index i = begin; i < end; ++i) {
          if (is_objective(status[static_cast<std::size_t>(i)])) y[i] -= dy[i];
        }
        dx.head(n).noalias() += Q.block(0, k, n, rr) * z.head(rr);
      }
      const double dx_norm = dx.head(n).norm();
      double alpha = 1.0;
      Index blocking = -1;
      bool at_upper = false;
      const bool finite = std::isfinite(dx_norm);
      if (finite && dx_norm > 0.0) {
        dy.head(end).noalias() = h->A.topRows(end) * dx.head(n);
        ratio_test(0, end, dx_norm, &alpha, &blocking, &at_upper);
        x.head(n) += alpha * dx.head(n);
        y.head(end) += alpha * dy.head(end);
      } else if (!finite) {
        alpha = 0.0;
      }
      ++info.iterations;
      note_step(finite ? alpha * dx_norm : 0.0);
      if (blocking < 0 && alpha == 1.0) {
        for (Index c = k0; c < pinned_end; ++c) {
          const Index row = active_row[static_cast<std::size_t>(c)];
          y[row] = status[static_cast<std::size_t>(row)] == Row::kHardUpper ? up[row] : lo[row];
        }
        // At the least-squares point of the active set: the residual seen from here is zero.
        if (rr > 0) d.head(rr).setZero();
        d_stale = false;
        return;
      }
      d_stale = true;
      if (blocking >= 0) take_blocking(begin, end, blocking, at_upper, /*update_r=*/true);
      if (blocking < 0 || round + 1 >= rounds) {
        // Give up: release the rows still pinned (off their bounds, they are not active). R is
        // rebuilt once by the iterations rather than updated for every release.
        r_valid = false;
        for (Index c = pinned_end - 1; c >= k0; --c) {
          status[static_cast<std::size_t>(active_row[static_cast<std::size_t>(c)])] = Row::kInactive;
          hard_remove(c);
        }
        return;
      }
    }
  }

  // A step that passes through the bounds of this level's rows: along dx (dy = A dx), the
  // level's true violation ‖v‖² is convex and piecewise quadratic in the step length α; rows of
  // the level that cross a bound just add a term, so the step goes to the minimum of that
  // function (or to the first row of a level above that blocks), and every row it crossed joins
  // W at once. Returns false, having changed nothing, when no row of this level would block
  // before the full step or the hard rows; the plain ratio test then takes over.
  // alpha_hard, blocking_hard, hard_upper: the ratio test's answer over the hard rows [0, begin).
  bool line_search(Index begin, Index end, Index rr, double dx_norm, double alpha_hard, Index blocking_hard,
                   bool hard_upper) {
    Index count = 0;
    for (Index i = begin; i < end; ++i) {
      if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      const double rate = dy[i];
      const double threshold = 10.0 * settings->rank_tolerance * row_norm[i] * dx_norm;
      double a_i = 0.0;
      if (rate > threshold && up[i] < kInfinity) {
        a_i = std::max(0.0, (up[i] - y[i]) / rate);
      } else if (rate < -threshold && lo[i] > -kInfinity) {
        a_i = std::max(0.0, (lo[i] - y[i]) / rate);
      } else {
        continue;
      }
      if (a_i < alpha_hard) breakpoints[static_cast<std::size_t>(count++)] = {a_i, i};
    }
    if (count == 0) return false;
    std::sort(breakpoints.begin(), breakpoints.begin() + count);
    // ½ φ′(α) = α (D + S₂) − (D + S₁) with D = ‖d‖² (the W rows: φ_W = D (1 − α)² + const)
    // and, over the rows crossed so far, S₂ = Σ dyᵢ², S₁ = Σ dyᵢ² αᵢ.
    const double big_d = d.head(rr).squaredNorm();
    double s1 = 0.0, s2 = 0.0;
    Index crossed = 0;
    double alpha = alpha_hard;
    for (; crossed < count; ++crossed) {
      const auto [a_b, i] = breakpoints[static_cast<std::size_t>(crossed)];
      const double stationary = (big_d + s1) / std::max(big_d + s2, 1e-300);
      if (stationary <= a_b) {
        alpha = stationary;
        break;
      }
      s1 += dy[i] * dy[i] * a_b;
      s2 += dy[i] * dy[i];
    }
    if (crossed == count) alpha = std::min(alpha_hard, (big_d + s1) / std::max(big_d + s2, 1e-300));
    x.head(n) += alpha * dx.head(n);
    y.head(end) += alpha * dy.head(end);
    if (r_valid) d.head(rr) *= (1.0 - alpha);
    ++info.iterations;
    note_step(alpha * dx_norm);
    for (Index c = 0; c < crossed; ++c) {
      const Index i = breakpoints[static_cast<std::size_t>(c)].second;
      status[static_cast<std::size_t>(i)] = dy[i] > 0.0 ? Row::kObjUpper : Row::kObjLower;
      if (r_valid) r_add_row(i);
    }
    if (crossed == count && alpha == alpha_hard && blocking_hard >= 0) {
      take_blocking(begin, end, blocking_hard, hard_upper, /*update_r=*/true);
    }
    return true;
  }

  // The ratio test over the inactive rows of [from, to) along dx (dy = A dx): the largest
  // α ≤ *alpha keeping them within their bounds, and the first row to block (smallest index on
  // ties, which is also Bland's rule).
  void ratio_test(Index from, Index to, double dx_norm, double* alpha, Index* blocking, bool* at_upper) const {
    for (Index i = from; i < to; ++i) {
      if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      const double rate = dy[i];
      const double threshold = 10.0 * settings->rank_tolerance * row_norm[i] * dx_norm;
      double a_i = 0.0;
      bool upper_side = false;
      if (rate > threshold && up[i] < kInfinity) {
        a_i = std::max(0.0, (up[i] - y[i]) / rate);
        upper_side = true;
      } else if (rate < -threshold && lo[i] > -kInfinity) {
        a_i = std::max(0.0, (lo[i] - y[i]) / rate);
      } else {
        continue;
      }
      if (a_i < *alpha) {
        *alpha = a_i;
        *blocking = i;
        *at_upper = upper_side;
      }
    }
  }

  // A row reached a bound: a row of this level joins the objective set, a row of a level above
  // the hard set.
  void take_blocking(Index begin, Index end, Index blocking, bool at_upper, bool update_r) {
    y[blocking] = at_upper ? up[blocking] : lo[blocking];
    if (blocking >= begin && blocking < end) {
      status[static_cast<std::size_t>(blocking)] = at_upper ? Row::kObjUpper : Row::kObjLower;
      if (update_r && r_valid) {
        r_add_row(blocking);
      } else {
        r_valid = false;
      }
    } else {
      status[static_cast<std::size_t>(blocking)] = at_upper ? Row::kHardUpper : Row::kHardLower;
      if (!hard_add(blocking, update_r)) {
        // Cannot happen in exact arithmetic (the row moved along the free space); keep it
        // inactive at its bound.
        status[static_cast<std::size_t>(blocking)] = Row::kInactive;
      }
    }
  }

  // Row i (an equality being frozen) is dependent on the active rows (w = Qᵀ a_i holds its
  // coordinates): if an active inequality takes part in it, the equality takes that
  // inequality's place, so that equalities (permanent) rather than inequalities (droppable)
  // hold x. Returns false when a_i depends on equalities alone: it is then redundant for good.
  bool swap_in_equality(Index i) {
    bool any_inequality = false;
    for (Index c = 0; c < k && !any_inequality; ++c) any_inequality = hard_inequality_at(c);
    if (!any_inequality) return false;
    // T α = w[0:k]: a_i = Σ α_c a_active(c).
    mu.head(k) = w.head(k);
    T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(mu.head(k));
    const double scale = k > 0 ? mu.head(k).cwiseAbs().maxCoeff() : 0.0;
    Index best = -1;
    double best_value = 1e-8 * scale;
    for (Index c = 0; c < k; ++c) {
      if (hard_inequality_at(c) && std::abs(mu[c]) > best_value) {
        best_value = std::abs(mu[c]);
        best = c;
      }
    }
    if (best < 0) return false;
    status[static_cast<std::size_t>(active_row[static_cast<std::size_t>(best)])] = Row::kInactive;
    hard_remove(best);
    return hard_add(i, false);
  }

  void note_step(double length) {
    if (length > 0.0) {
      degenerate_run = 0;
      bland = false;
      return;
    }
    ++info.degenerate_steps;
    if (++degenerate_run > settings->degenerate_steps_before_bland && !bland) {
      bland = true;
      info.cycling_detected = true;
    }
  }

  // Holds the level's rows at their optimum for the levels below (formulation §4): rows with a
  // nonzero violation (and equality rows) become hard equalities at their current value; rows
  // active at a bound with zero violation become inequalities held at that value (inactive on
  // a cold start, active hard rows on a warm one, see below); the others stay inequalities.
  void freeze_level(Index begin, Index end) {
    r_valid = false;
    for (Index i = begin; i < end; ++i) {
      Row& s = status[static_cast<std::size_t>(i)];
      if (is_objective(s)) {
        const double v = y[i] - objective_bound(i);
        // Rows with a clear violation become equalities (permanent: cheap for the levels
        // below). A small violation may be a zero one that rounding left (on levels whose
        // optimum is large, x carries absolute errors above the feasibility tolerance): such a
        // row becomes an inequality with its bound moved to where it is, which is exact
        // either way (the level's optimal set is the set where no row's violation exceeds its
        // optimal one, the optimal violations being unique).
        if (s == Row::kObjEquality || std::abs(v) > kFreezeEqualityFactor * feas_tol(i)) {
          lo[i] = up[i] = y[i];
          s = Row::kHardEquality;
          if (!hard_add(i, false) && !swap_in_equality(i)) {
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
          lo[i] = std::min(lo[i], y[i]);
          up[i] = std::max(up[i], y[i]);
          const Row held = s == Row::kObjUpper ? Row::kHardUpper : Row::kHardLower;
          s = Row::kInactive;
          if (warm_started && hard_add(i, false)) s = held;
        }
      } else if (s == Row::kInactive) {
        lo[i] = std::min(lo[i], y[i]);
        up[i] = std::max(up[i], y[i]);
      }
    }
  }

  // The exact least-squares step of the level on the current active set, without the
  // regularization: z minimizes ‖A_W Z z − (b_W − y_W)‖ over the directions the level sees,
  // found by a column-pivoted Householder factorization of [A_W Z | b_W − y_W]; columns whose
  // remaining norm falls below rank_tolerance × ‖A_W‖_F are numerically
  // dependent and get z = 0 (the basic solution: directions the level does not see are left to
  // the levels below). On exit d holds the reducible residual (‖d‖² = ‖A_W Z z‖², what the
  // line search needs) and R is invalid.
  void exact_step(Index begin, Index end) {
    const Index rr = r();
    Index rows = 0;
    for (Index i = begin; i < end; ++i) {
      if (!is_objective(status[static_cast<std::size_t>(i)])) continue;
      gathered.row(rows).head(n) = h->A.row(i);
      M(rows, rr) = objective_bound(i) - y[i];
      ++rows;
    }
    r_valid = false;
    d_stale = false;
    exact_full_rank = false;
    z.head(rr).setZero();
    d.head(rr).setZero();
    if (rows == 0 || rr == 0) return;
    if (q_identity) {
      M.topLeftCorner(rows, rr) = gathered.topRows(rows).leftCols(n);
    } else {
      M.topLeftCorner(rows, rr).noalias() = gathered.topRows(rows).leftCols(n) * Q.block(0, k, n, rr);
    }
    ++info.refactorizations;
    // The scale is ‖A_W‖_F (computed from the rows, not from A_W Z, which may be all rounding):
    // it bounds every column norm of A_W Z.
    for (Index c = 0; c < rr; ++c) pivot[static_cast<std::size_t>(c)] = c;
    const double threshold = settings->rank_tolerance * objective_frobenius_norm(begin, end);
    const Index steps = std::min(rows, rr);
    Index rank = 0;
    for (; rank < steps; ++rank) {
      const Index c = rank;
      // Pivot: the column with the largest norm below row c (computed afresh: no downdating).
      Index best = c;
      double best_norm = -1.0;
      for (Index j = c; j < rr; ++j) {
        const double nj = M.col(j).segment(c, rows - c).norm();
        if (nj > best_norm) {
          best_norm = nj;
          best = j;
        }
      }
      if (!(best_norm > threshold)) break;
      if (best != c) {
        M.col(c).head(rows).swap(M.col(best).head(rows));
        std::swap(pivot[static_cast<std::size_t>(c)], pivot[static_cast<std::size_t>(best)]);
      }
      reflect_column(c, rows, rr, best_norm);
    }
    // For optimum_unique: M's top-left rank × rank triangle is the factor of A_W Z (pivoted).
    exact_full_rank = rank == rr;
    // Basic solution on the first `rank` pivoted columns.
    basic_z.head(rank) = M.col(rr).head(rank);
    M.topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solveInPlace(basic_z.head(rank));
    for (Index c = 0; c < rank; ++c) {
      z[pivot[static_cast<std::size_t>(c)]] = basic_z[c];
      d[c] = M(c, rr);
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
  [[nodiscard]] bool dual_eligible() const {
    if (levels < 2 || n == 0) return false;
    const Index begin = h->level_begin(levels - 1);
    if (m - begin < n) return false;
    for (Index i = begin; i < m; ++i) {
      if (lo[i] != up[i]) return false;
    }
    return true;
  }

  // G = A_Pᵀ A_P = L Lᵀ (chol_l), J₀ = L⁻ᵀ (chol_j), dual_c = A_Pᵀ b_P, ũ_c = L⁻¹ c and
  // x = G⁻¹ c (the unconstrained minimum); the active basis starts empty (k = 0). False when G
  // is not clearly positive definite (L's diagonal ratio at most kNormalConditioning, as for
  // cholesky_r: the squared condition number then costs at most ~1e-8 relative, which
  // dual_refine removes).
  //
  // L and J₀ are kept for the next solve. When the last level's rows agree bitwise with those
  // they came from in their first `lead` columns (a controller's: the jerk columns, which the
  // receding horizon leaves unchanged, while the footstep columns move), G₁₁, L₁₁ and J₀'s
  // first lead columns are unchanged, and only G's, L's and J₀'s trailing rows or columns are
  // computed: O((n − lead) n m_P) instead of O(n² m_P + n³). Every entry is computed by the
  // same operations in the same order whether it is kept or recomputed (G entry by entry in
  // row order, cholesky_lower, J₀ column by column), so the answer is bitwise that of a fresh
  // Solver: the workspace's history changes the time, not the result.
  bool dual_factor(Index begin) {
    const Index rows = m - begin;
    Index lead = 0;
    if (chol_n > 0 && chol_rows == rows) {
      lead = std::min(chol_n, n);
      for (Index r = 0; r < rows && lead > 0; ++r) {
        const double* a = h->A.row(begin + r).data();  // row-major: contiguous
        const double* kept = chol_a.row(r).data();
        if (std::memcmp(a, kept, static_cast<std::size_t>(lead) * sizeof(double)) == 0) continue;
        Index c = 0;
        while (c < lead && std::memcmp(a + c, kept + c, sizeof(double)) == 0) ++c;
        lead = c;
      }
    }
    info.dual_factor_kept = lead;
    auto l = chol_l.topLeftCorner(n, n);
    for (Index j = 0; j < n; ++j) {
      const Index from = std::max(j, lead);
      l.col(j).segment(from, n - from).setZero();
    }
    // G's rows [lead, n), entry by entry: G_ij += a_i a_j over the rows with both nonzero, in
    // row order. Rows with no nonzero in columns [lead, n) add nothing there. A row's nonzeros
    // go to pivot (indices) and basic_z (values), scratch here.
    for (Index i = begin; i < m; ++i) {
      const Index sv = simple_var[static_cast<std::size_t>(i)];
      if (sv >= 0) {
        if (sv >= lead) l(sv, sv) += simple_coef[i] * simple_coef[i];
        continue;
      }
      const double* a = h->A.row(i).data();  // row-major: contiguous
      bool trailing = false;
      for (Index c = lead; c < n; ++c) trailing = trailing || a[c] != 0.0;
      if (!trailing) continue;
      Index count = 0, first_trailing = -1;
      for (Index c = 0; c < n; ++c) {  // branch-free gather of the nonzeros
        if (c == lead) first_trailing = count;
        pivot[static_cast<std::size_t>(count)] = c;
        basic_z[count] = a[c];
        count += a[c] != 0.0 ? 1 : 0;
      }
      for (Index p = 0; p < count; ++p) {  // column pivot[p], rows pivot[q] ≥ lead below it
        const Index cp = pivot[static_cast<std::size_t>(p)];
        const double vp = basic_z[p];
        for (Index q = std::max(p, first_trailing); q < count; ++q) {
          l(pivot[static_cast<std::size_t>(q)], cp) += basic_z[q] * vp;
        }
      }
    }
    dual_c.head(n).noalias() = h->A.middleRows(begin, rows).transpose() * lo.segment(begin, rows);
    ++info.refactorizations;
    const bool factored = cholesky_lower(l, n, lead, d);
    // Keep what L was computed from (the columns that changed), or nothing.
    if (factored) {
      for (Index r = 0; r < rows; ++r) {
        chol_a.row(r).segment(lead, n - lead) = h->A.row(begin + r).segment(lead, n - lead);
      }
      chol_n = n;
      chol_rows = rows;
    } else {
      chol_n = 0;
      return false;
    }
    const auto diag = l.diagonal().cwiseAbs();
    if (!(diag.minCoeff() > kNormalConditioning * diag.maxCoeff())) return false;
    // J₀ = L⁻ᵀ (upper triangular) column by column from column lead: row i of L L⁻¹ = I gives
    //   J_{:,i} = (e_i − Σ_{q<i} L_iq J_{:,q}) / L_ii,
    // axpys of J's earlier columns (contiguous, of length q + 1). The columns before lead are
    // kept: computed by the same operations from the same L₁₁.
    auto j = chol_j.topLeftCorner(n, n);
    for (Index i = lead; i < n; ++i) {
      auto col = j.col(i);
      col.setZero();
      col[i] = 1.0;
      for (Index q = 0; q < i; ++q) {
        const double liq = l(i, q);
        if (liq != 0.0) col.head(q + 1) -= liq * j.col(q).head(q + 1);
      }
      col.head(i + 1) /= l(i, i);
    }
    // The unconstrained minimum, in u = Lᵀx: ũ_c = L⁻¹ c = J₀ᵀ c, x = J₀ ũ_c.
    to_u(dual_c.head(n), dual_uc.head(n));
    to_x(dual_uc.head(n), x.head(n));
    q_identity = false;  // Q holds the active basis Q̂₁ from here on
    k = 0;
    return true;
  }

  // The dual active-set method on the QP above. True when x is its solution and passed
  // dual_refine's checks; false when the path is abandoned (the caller restarts).
  bool dual_solve(std::span<const RowState> guess) {
    const Index top_end = h->level_begin(levels - 1);  // rows [0, top_end) are the constraints
    if (!dual_factor(top_end)) return false;
    for (Index i = 0; i < top_end; ++i) status[static_cast<std::size_t>(i)] = Row::kInactive;
    for (Index i = top_end; i < m; ++i) status[static_cast<std::size_t>(i)] = Row::kObjEquality;
    // Equality rows first: with no inequality active yet, they join by full steps (nothing
    // gives way).
    for (Index i = 0; i < top_end; ++i) {
      if (lo[i] != up[i]) continue;
      if (!dual_add(i, 1.0, lo[i], /*equality=*/true)) return false;
    }
    if (!guess.empty() && !dual_seed(top_end, guess)) return false;
    for (;;) {
      if (info.iterations >= iteration_limit) return false;
      // The most violated inactive row, by distance (violation / ‖a_i‖), from a fresh A x.
      y.head(top_end).noalias() = h->A.topRows(top_end) * x.head(n);
      Index p = -1;
      bool upper = false;
      double worst = 0.0;
      for (Index i = 0; i < top_end; ++i) {
        if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
        const double below = lo[i] - y[i], above = y[i] - up[i];
        const double v = std::max(below, above);
        if (!(v > feas_tol(i))) continue;
        if (!(row_norm[i] > 0.0)) return false;  // a zero row whose bounds exclude 0
        const double distance = v / row_norm[i];
        if (distance > worst) {
          worst = distance;
          p = i;
          upper = above > below;
        }
      }
      if (p < 0) break;
      if (!dual_add(p, upper ? -1.0 : 1.0, upper ? -up[p] : lo[p])) return false;
    }
    return dual_refine(top_end);
  }

  // Between the dual path's coordinates u = Lᵀx and x: ũ = L⁻¹ v = J₀ᵀ v maps a normal or a
  // gradient v to u-space, x = L⁻ᵀ u = J₀ u a point or direction back (J₀ = L⁻ᵀ, upper).
  template <class In, class Out>
  void to_u(const In& v, Out&& out) const {
    out.noalias() = chol_j.topLeftCorner(n, n).transpose().triangularView<Eigen::Lower>() * v;
  }
  template <class In, class Out>
  void to_x(const In& u, Out&& out) const {
    out.noalias() = chol_j.topLeftCorner(n, n).triangularView<Eigen::Upper>() * u;
  }

  // ũ = L⁻¹ n for row p's signed normal n = sign · a_p, split along the active basis:
  // w.head(k) = Q̂₁ᵀ ũ and dual_u = ũ − Q̂₁ Q̂₁ᵀ ũ (its part outside the active span), by
  // classical Gram-Schmidt with a second pass when the first cancels more than 1 − 1/√2 of ũ
  // (the criterion of Daniel, Gragg, Kaufman and Stewart, 1976: twice is enough). Returns ‖ũ‖
  // and ‖dual_u‖.
  struct Split {
    double norm = 0.0;       // ‖ũ‖
    double free_norm = 0.0;  // ‖ũ − Q̂₁ Q̂₁ᵀ ũ‖
  };
  Split dual_project(Index p, double sign) {
    auto u = dual_u.head(n);
    const Index sv = simple_var[static_cast<std::size_t>(p)];
    if (sv >= 0) {
      u = (sign * simple_coef[p]) * chol_j.row(sv).head(n).transpose();  // L⁻¹ e_sv = row sv of J₀
    } else {
      to_u(h->A.row(p).transpose(), u);
      if (sign < 0.0) u = -u;
    }
    Split split;
    split.norm = u.norm();
    split.free_norm = split.norm;
    if (k == 0) return split;
    const auto q1 = Q.topLeftCorner(n, k);
    auto w1 = w.head(k);
    w1.noalias() = q1.transpose() * u;
    u.noalias() -= q1 * w1;
    split.free_norm = u.norm();
    if (split.free_norm < kReorthogonalize * split.norm) {
      auto again = g.head(k);
      again.noalias() = q1.transpose() * u;
      u.noalias() -= q1 * again;
      w1 += again;
      split.free_norm = u.norm();
    }
    return split;
  }

  // True when the split of a normal is dependent on the active rows (its free part at most
  // rank_tolerance × ‖ũ‖), or no freedom is left.
  [[nodiscard]] bool dual_dependent(const Split& split) const {
    return k >= n || !(split.free_norm > settings->rank_tolerance * std::max(split.norm, 1e-300));
  }

  // Row i joins the active set with the split of its normal that dual_project left in w and
  // dual_u: Q̂₁ gains the column dual_u / ‖dual_u‖ and T the column [w₁; ‖dual_u‖] (so that
  // Q̂₁ᵀ L⁻¹ N = T still). False when the normal is dependent (dual_dependent).
  bool dual_append(Index i, const Split& split) {
    if (dual_dependent(split)) return false;
    const double rho = split.free_norm;
    Q.col(k).head(n) = dual_u.head(n) / rho;
    T.col(k).head(k) = w.head(k);
    T(k, k) = rho;
    active_row[static_cast<std::size_t>(k)] = i;
    ++k;
    ++updates_since_refactor;
    ++info.factorization_updates;
    r_valid = false;
    return true;
  }

  // Warm start: the rows above the last level that the guess marks active join the active
  // set together (a factorization update each, no step), x goes to the minimum on that set
  // (dual_point), and active inequalities whose multipliers come out of the wrong sign leave,
  // the most negative first, x and the multipliers recomputed each time, until all are of the
  // right sign. That is a valid start for the dual method (x the minimum on an active set whose
  // multipliers are all ≥ 0); the iterations go on from there, adding what the guess missed.
  // A right guess costs its rows' updates and one check of the rows.
  bool dual_seed(Index top_end, std::span<const RowState> guess) {
    const Index k0 = k;
    for (Index i = 0; i < top_end && r() > 0; ++i) {
      if (status[static_cast<std::size_t>(i)] != Row::kInactive) continue;
      const RowState gs = guess[static_cast<std::size_t>(i)];
      const bool upper = gs == RowState::kUpper;
      if (!upper && gs != RowState::kLower) continue;
      if (!std::isfinite(upper ? up[i] : lo[i])) continue;
      if (dual_append(i, dual_project(i, upper ? -1.0 : 1.0))) {
        status[static_cast<std::size_t>(i)] = upper ? Row::kHardUpper : Row::kHardLower;
      }
    }
    if (k == k0) return true;
    for (;;) {
      dual_point();
      double scale = 0.0;
      for (Index c = 0; c < k; ++c) {
        scale = std::max(scale, std::abs(dual_lambda[c]) * row_norm[active_row[static_cast<std::size_t>(c)]]);
      }
      double worst = -settings->dual_tolerance * std::clamp(scale, kDualScaleFloor, 1.0);
      Index drop = -1;
      for (Index c = 0; c < k; ++c) {
        if (!hard_inequality_at(c)) continue;
        const double scaled = dual_lambda[c] * row_norm[active_row[static_cast<std::size_t>(c)]];
        if (scaled < worst) {
          worst = scaled;
          drop = c;
        }
      }
      if (drop < 0) return true;
      if (++info.iterations >= iteration_limit) return false;
      status[static_cast<std::size_t>(active_row[static_cast<std::size_t>(drop)])] = Row::kInactive;
      hard_remove(drop);
    }
  }

  // x = the minimum of the last level's objective with the active rows held as equalities,
  // and their multipliers: with b the active rows' signed bounds (n_c·x = b_c),
  //   x = J₂ J₂ᵀ c + J₁ T⁻ᵀ b,   T λ = T⁻ᵀ b − J₁ᵀ c
  // (in the coordinates u = Lᵀx: the point of the active set nearest the unconstrained minimum).
  void dual_point() {
    for (Index c = 0; c < k; ++c) mu[c] = dual_bound(c);
    T.topLeftCorner(k, k).transpose().triangularView<Eigen::Lower>().solveInPlace(mu.head(k));
    const auto q1 = Q.topLeftCorner(n, k);
    dual_lambda.head(k).noalias() = q1.transpose() * dual_uc.head(n);
    dual_lambda.head(k) = mu.head(k) - dual_lambda.head(k);
    dual_u.head(n) = dual_uc.head(n);
    dual_u.head(n).noalias() += q1 * dual_lambda.head(k);  // u = ũ_c + Q̂₁ (T⁻ᵀ b − Q̂₁ᵀ ũ_c)
    to_x(dual_u.head(n), x.head(n));
    T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(dual_lambda.head(k));
  }

  // Row p joins the active set as the constraint n·x ≥ b (n = sign·a_p, b = sign × the
  // violated bound), the Goldfarb-Idnani way: the primal step z = J₂ J₂ᵀ n raises n·x at the
  // least cost in the objective, the dual direction r = T⁻¹ J₁ᵀ n says how the active
  // multipliers pay for it; the step stops where the constraint is met (full step: p joins)
  // or where an active inequality's multiplier reaches zero (partial step: that one leaves,
  // and p is tried again). False when p cannot join: dependent on the active rows with none
  // able to give way, which proves the constraints inconsistent (or the iteration limit).
  // An equality row (sign = 1, b its value; they join before any inequality, so nothing gives
  // way) takes one full step of either sign to n·x = b; if it is dependent on the active rows
  // it is implied by them when it holds at x (kImplicitEquality), else inconsistent.
  bool dual_add(Index p, double sign, double bound, bool equality = false) {
    double lambda_p = 0.0;
    for (;;) {
      if (info.iterations >= iteration_limit) return false;
      const Split split = dual_project(p, sign);  // w₁ = Q̂₁ᵀ ũ, dual_u = the free part of ũ
      const double free_sq = split.free_norm * split.free_norm;
      const bool dependent = dual_dependent(split);
      const double slack = sign * row_dot(p, x) - bound;  // < 0: not met yet (an inequality)
      if (dependent && equality) {
        if (!(std::abs(slack) <= feas_tol(p))) return false;
        status[static_cast<std::size_t>(p)] = Row::kImplicitEquality;
        return true;
      }
      dual_r.head(k) = w.head(k);
      T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(dual_r.head(k));
      double t_partial = kInfinity;
      Index drop = -1;
      for (Index c = 0; c < k; ++c) {
        if (!hard_inequality_at(c) || !(dual_r[c] > 0.0)) continue;
        const double t = std::max(dual_lambda[c], 0.0) / dual_r[c];
        if (t < t_partial) {
          t_partial = t;
          drop = c;
        }
      }
      const double t_full = dependent ? kInfinity : (equality ? -slack : std::max(-slack, 0.0)) / free_sq;
      const double t = std::min(t_partial, t_full);
      if (!std::isfinite(t)) return false;  // nothing gives way: inconsistent
      if (!dependent) {  // z = J₂ J₂ᵀ n = L⁻ᵀ (ũ − Q̂₁ Q̂₁ᵀ ũ) = J₀ dual_u
        to_x(dual_u.head(n), dx.head(n));
        x.head(n) += t * dx.head(n);
      }
      dual_lambda.head(k) -= t * dual_r.head(k);
      lambda_p += t;
      ++info.iterations;
      if (t_full <= t_partial) {
        if (!dual_append(p, split)) return false;
        status[static_cast<std::size_t>(p)] =
            equality ? Row::kHardEquality : (sign < 0.0 ? Row::kHardUpper : Row::kHardLower);
        dual_lambda[k - 1] = lambda_p;
        return true;
      }
      const Index row = active_row[static_cast<std::size_t>(drop)];
      hard_remove(drop);
      for (Index c = drop; c < k; ++c) dual_lambda[c] = dual_lambda[c + 1];
      status[static_cast<std::size_t>(row)] = Row::kInactive;
    }
  }

  // The signed normal's sign of the active row in position c (+1 for lower bounds and
  // equalities, −1 for upper bounds), and its signed bound b_c (n_c·x = b_c on the active set).
  [[nodiscard]] double dual_sign(Index c) const {
    return status[static_cast<std::size_t>(active_row[static_cast<std::size_t>(c)])] == Row::kHardUpper ? -1.0 : 1.0;
  }
  [[nodiscard]] double dual_bound(Index c) const {
    const Index row = active_row[static_cast<std::size_t>(c)];
    return status[static_cast<std::size_t>(row)] == Row::kHardUpper ? -up[row] : lo[row];
  }

  // One step of iterative refinement on the KKT system of the final active set (the factors
  // come from the normal equations), then the checks that make the answer trusted: every row
  // above the last level within its bounds (feasibility tolerance) at a fresh A x, and every
  // active inequality's multiplier, recomputed from x, of the right sign (dual tolerance,
  // scaled as in iterate). The step: with r₁ = A_Pᵀ(b − A_P x) + N λ and r₂ = b_N − Nᵀx,
  // Δx = J₁ T⁻ᵀ r₂ + J₂ J₂ᵀ r₁ (the KKT solve in the coordinates u = Lᵀx).
  bool dual_refine(Index top_end) {
    const Index count = m - top_end;
    const auto a_last = h->A.middleRows(top_end, count);
    dy.segment(top_end, count).noalias() = a_last * x.head(n);
    dy.segment(top_end, count) -= lo.segment(top_end, count);  // v = A_P x − b
    g.head(n).noalias() = a_last.transpose() * dy.segment(top_end, count);
    g.head(n) *= -1.0;
    for (Index c = 0; c < k; ++c) {
      const Index row = active_row[static_cast<std::size_t>(c)];
      const double sgn = dual_sign(c);
      g.head(n) += (sgn * dual_lambda[c]) * h->A.row(row).transpose();
      mu[c] = dual_bound(c) - sgn * row_dot(row, x);
    }
    T.topLeftCorner(k, k).transpose().triangularView<Eigen::Lower>().solveInPlace(mu.head(k));
    // Δx = J₀ (ρ + Q̂₁ (T⁻ᵀ r₂ − Q̂₁ᵀ ρ)), ρ = J₀ᵀ r₁.
    const auto q1 = Q.topLeftCorner(n, k);
    to_u(g.head(n), dual_u.head(n));
    z.head(k).noalias() = q1.transpose() * dual_u.head(n);
    mu.head(k) -= z.head(k);
    dual_u.head(n).noalias() += q1 * mu.head(k);
    to_x(dual_u.head(n), dx.head(n));
    x.head(n) += dx.head(n);
    if (!x.head(n).allFinite()) return false;
    // Every row at the final x, in one product: the checks below, and the result (y_at_x).
    y.head(m).noalias() = h->A * x.head(n);
    // Multipliers from x: T λ = J₁ᵀ (G x − c) = J₁ᵀ A_Pᵀ v.
    dy.segment(top_end, count) = y.segment(top_end, count) - lo.segment(top_end, count);
    double dual_scale = 0.0;
    for (Index i = top_end; i < m; ++i) dual_scale = std::max(dual_scale, std::abs(dy[i]) * row_norm[i]);
    g.head(n).noalias() = a_last.transpose() * dy.segment(top_end, count);
    to_u(g.head(n), dual_u.head(n));
    dual_lambda.head(k).noalias() = Q.topLeftCorner(n, k).transpose() * dual_u.head(n);
    T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(dual_lambda.head(k));
    const double dual_tol = settings->dual_tolerance * std::clamp(dual_scale, kDualScaleFloor, 1.0);
    for (Index c = 0; c < k; ++c) {
      if (hard_inequality_at(c) && dual_lambda[c] * row_norm[active_row[static_cast<std::size_t>(c)]] < -dual_tol) {
        return false;
      }
    }
    for (Index i = 0; i < top_end; ++i) {
      const double tol = feas_tol(i);
      if (y[i] < lo[i] - tol || y[i] > up[i] + tol) return false;
    }
    y_at_x = true;
    return true;
  }

  // ‖v_j‖² of every level at x, from a fresh A x (out: levels entries).
  void level_violations(Vector& out) const {
    for (Index j = 0; j < levels; ++j) {
      double sum = 0.0;
      for (Index i = h->level_begin(j); i < h->level_end(j); ++i) {
        const double yi = row_dot(i, x);
        const double v = yi - std::clamp(yi, h->lower[i], h->upper[i]);
        sum += v * v;
      }
      out[j] = sum;
    }
  }

  // True when no level's ‖v_j‖² at x exceeds `before` by more than rounding.
  [[nodiscard]] bool no_worse_than(const Vector& before) const {
    for (Index j = 0; j < levels; ++j) {
      double sum = 0.0;
      double scale = 0.0;
      for (Index i = h->level_begin(j); i < h->level_end(j); ++i) {
        const double yi = row_dot(i, x);
        const double v = yi - std::clamp(yi, h->lower[i], h->upper[i]);
        sum += v * v;
        scale = std::max(scale, feas_tol(i));
      }
      if (sum > before[j] * (1.0 + 1e-10) + scale * scale) return false;
    }
    return true;
  }

  // z = R⁻¹ d (r).
  // A diagonal entry within kDeadFactor·ε of ε is a direction the level does not see (its
  // rows' part is rounding): its step is set to zero rather than rounding / ε², which with
  // ε² near machine precision would send x along it by O(1) for nothing (the exact step at
  // the end of the level handles directions that are merely weak).
  void solve_step() {
    const Index rr = r();
    const double dead = kDeadFactor * eps;
    // Back substitution by columns (contiguous in R): z[c] settles, then leaves the rows above.
    z.head(rr) = d.head(rr);
    for (Index c = rr - 1; c >= 0; --c) {
      const double rcc = R(c, c);
      const double zc = rcc != 0.0 && std::abs(rcc) > dead ? z[c] / rcc : 0.0;
      z[c] = zc;
      if (zc != 0.0) z.head(c) -= zc * R.col(c).head(c);
    }
  }
};

// ==================================================================== Solver

Solver::Solver(Settings settings) : settings_(settings), work_(std::make_unique<Workspace>()) {
  settings_.validate();
  work_->reserve(1, 1, 1);
}

Solver::Solver(Index max_variables, Index max_rows, Index max_levels, Settings settings)
    : settings_(settings), work_(std::make_unique<Workspace>()) {
  settings_.validate();
  resize(max_variables, max_rows, max_levels);
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

void Solver::resize(Index max_variables, Index max_rows, Index max_levels) {
  require(max_variables >= 0 && max_rows >= 0 && max_levels >= 0,
          "lexls::Solver::resize: expected sizes >= 0, got " + std::to_string(max_variables) + ", " +
              std::to_string(max_rows) + ", " + std::to_string(max_levels));
  work_->reserve(max_variables, max_rows, max_levels);
  result_.x.resize(max_variables);
  result_.violation.resize(max_rows);
  result_.level_violation_sq.resize(max_levels);
  result_.working_set.reserve(static_cast<std::size_t>(std::max<Index>(max_rows, 1)));
}

void Solver::set_settings(const Settings& settings) {
  settings.validate();
  settings_ = settings;
}

void Solver::reset() {
  if (work_) work_->chol_n = 0;  // the dual path's kept factors: a fresh Solver's timing too
  result_.x.setZero();
  result_.violation.setZero();
  result_.level_violation_sq.setZero();
  std::fill(result_.working_set.begin(), result_.working_set.end(), RowState::kInactive);
  result_.info = Info{};
}

const Result& Solver::solve(const Hierarchy& hierarchy) {
  hierarchy.validate_bounds();  // A's entries: in solve_impl's pass over the rows
  return solve_impl(hierarchy, nullptr, {});
}

const Result& Solver::solve(const Hierarchy& hierarchy, const WarmStart& warm) {
  hierarchy.validate_bounds();  // A's entries: in solve_impl's pass over the rows
  require_size("lexls::Solver::solve: warm start x", warm.x.size(), hierarchy.num_variables());
  require_all_finite("lexls::Solver::solve: warm start x", warm.x);
  if (!warm.working_set.empty()) {
    require_size("lexls::Solver::solve: warm start working set", static_cast<Index>(warm.working_set.size()),
                 hierarchy.num_rows());
  }
  return solve_impl(hierarchy, &warm.x, warm.working_set);
}

const Result& Solver::solve_impl(const Hierarchy& hierarchy, const Eigen::Ref<const Vector>* x0,
                                 std::span<const RowState> guess) {
  const auto start_time = std::chrono::steady_clock::now();
  Workspace& ws = *work_;
  const Index n = hierarchy.num_variables();
  const Index m = hierarchy.num_rows();
  const Index levels = hierarchy.num_levels();
  if (n > ws.cap_n || m > ws.cap_m || levels > ws.cap_levels) {
    resize(std::max(n, ws.cap_n), std::max(m, ws.cap_m), std::max(levels, ws.cap_levels));
  }
  ws.settings = &settings_;
  ws.h = &hierarchy;
  ws.n = n;
  ws.m = m;
  ws.levels = levels;
  ws.info = Info{};
  ws.iteration_limit = settings_.iteration_limit_per_row * (m + n) + 10;

  // Per-row data: norms (vectorized), single-variable rows (a scan that stops at a row's second
  // nonzero, which dense rows reach within a few entries), effective bounds. A non-finite
  // entry makes its row's norm NaN or ∞; validate() then names it (and throws), or finds that a
  // finite row overflowed.
  bool norms_finite = true;
  for (Index i = 0; i < m; ++i) {
    const auto row = hierarchy.A.row(i);
    ws.row_norm[i] = row.norm();
    norms_finite = norms_finite && std::isfinite(ws.row_norm[i]);
    const double* entries = row.data();
    Index var = -1;
    for (Index c = 0; c < n; ++c) {
      if (entries[c] == 0.0) continue;
      if (var >= 0) {
        var = -1;  // a second nonzero: not a single-variable row
        break;
      }
      var = c;
    }
    ws.simple_var[static_cast<std::size_t>(i)] = var;
    ws.simple_coef[i] = var >= 0 ? hierarchy.A(i, var) : 0.0;
  }
  if (!norms_finite) hierarchy.validate();
  ws.start(x0, guess);

  // A warm start that has not converged within kWarmBudgetPerRow × (m + n) iterations is given
  // up and the solve restarts cold with the full limit (the iterations spent are counted but not
  // charged): a wrong guess can stall the level-by-level method far longer than a cold start
  // takes (doc/solver.md, "Warm start").
  const Index full_limit = ws.iteration_limit;
  if (x0 != nullptr) ws.iteration_limit = std::min(full_limit, Workspace::kWarmBudgetPerRow * (m + n) + 10);

  Status status = Status::kSolved;
  Index level = 0;
  if (settings_.dual_path && ws.dual_eligible()) {
    if (ws.dual_solve(guess)) {
      // x is the optimum of every level at once, unique (G is positive definite).
      ws.info.dual_path = true;
      ws.info.levels_with_freedom = levels;
      ws.skip_least_norm = true;
      level = levels;
    } else {
      // Abandoned: back to the start, level by level, with the iterations spent counted but
      // not charged to the limit.
      ws.info.dual_abandoned = true;
      ws.iteration_limit += ws.info.iterations;
      ws.start(x0, guess);
    }
  }
  for (;;) {  // twice at most: warm, then cold when the warm start gave up
    for (; level < levels && status == Status::kSolved; ++level) {
      const Index begin = hierarchy.level_begin(level), end = hierarchy.level_end(level);
      // Values of this level's rows at the current x.
      ws.y.segment(begin, end - begin).noalias() = hierarchy.A.middleRows(begin, end - begin) * ws.x.head(n);
      if (ws.no_freedom()) {
        // No freedom left: the remaining levels are only evaluated.
        for (Index i = begin; i < end; ++i) ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
        continue;
      }
      ++ws.info.levels_with_freedom;
      status = ws.solve_level(begin, end, guess);
      // A level whose optimum is unique fixes x: the levels below are only evaluated, and there
      // is nothing for the least-norm stage to choose. The last level needs freezing only for
      // the least-norm stage.
      if (ws.level_unique || (level + 1 == levels && !settings_.least_norm)) {
        ws.skip_least_norm = true;
        ++level;
        break;
      }
      ws.freeze_level(begin, end);
    }
    if (status != Status::kIterationLimit || x0 == nullptr || ws.info.warm_restarted) break;
    // The warm start gave up: from the beginning, cold (the dual path, if it was tried, was
    // abandoned and is not tried again).
    ws.info.warm_restarted = true;
    ws.info.levels_with_freedom = 0;
    ws.iteration_limit = ws.info.iterations + full_limit;
    x0 = nullptr;
    guess = {};
    ws.start(x0, guess);
    status = Status::kSolved;
    level = 0;
  }
  for (; level < levels; ++level) {
    for (Index i = hierarchy.level_begin(level); i < hierarchy.level_end(level); ++i) {
      ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
    }
  }
  if (status == Status::kSolved && settings_.least_norm && !ws.skip_least_norm && !ws.no_freedom()) {
    // The least-norm stage holds the rows of the hard set; rows found dependent on it
    // (implicit equalities) are held only as far as their dependence is exact, and a long
    // least-norm step along a direction they barely see (components ~1e-11 ‖a‖) can move
    // them. x is unique only as a tie-breaker: if any level got worse, keep x of the levels.
    ws.x_levels.head(n) = ws.x.head(n);
    ws.level_violations(ws.level_sq);
    status = ws.solve_least_norm();
    if (status == Status::kSolved && !ws.no_worse_than(ws.level_sq)) {
      ws.x.head(n) = ws.x_levels.head(n);
      ++ws.info.least_norm_reverted;
    }
  }
  ws.info.free_dimension = ws.skip_least_norm ? 0 : ws.r();

  // Result: x, violations from a fresh A x (computed here, or by the dual path's final checks at this x), working set.
  result_.x.resize(n);
  result_.x = ws.x.head(n);
  result_.violation.resize(m);
  result_.level_violation_sq.resize(levels);
  result_.working_set.resize(static_cast<std::size_t>(m));
  if (!ws.y_at_x) ws.y.head(m).noalias() = hierarchy.A * ws.x.head(n);
  for (Index j = 0; j < levels; ++j) {
    double sum = 0.0;
    for (Index i = hierarchy.level_begin(j); i < hierarchy.level_end(j); ++i) {
      const double yi = ws.y[i];
      const double v = yi - std::clamp(yi, hierarchy.lower[i], hierarchy.upper[i]);
      result_.violation[i] = v;
      sum += v * v;
      // The working set reported: rows at (or beyond) a bound at x, which is what a warm
      // start of a nearby problem needs.
      RowState state = RowState::kInactive;
      const double tol = ws.feas_tol(i);
      if (hierarchy.lower[i] == hierarchy.upper[i]) {
        state = RowState::kEquality;
      } else if (yi >= hierarchy.upper[i] - tol) {
        state = RowState::kUpper;
      } else if (yi <= hierarchy.lower[i] + tol) {
        state = RowState::kLower;
      }
      result_.working_set[static_cast<std::size_t>(i)] = state;
    }
    result_.level_violation_sq[j] = sum;
  }
  ws.info.status = status;
  ws.info.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_time).count();
  result_.info = ws.info;
  return result_;
}

}  // namespace crowdwalk::lexls
