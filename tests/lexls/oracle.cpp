#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace crowdwalk::lexls::oracle {
namespace {

double clamp_to(double value, double lo, double hi) { return std::min(std::max(value, lo), hi); }

double dist_sq(double value, double lo, double hi) {
  const double d = value - clamp_to(value, lo, hi);
  return d * d;
}

bool is_free(double lo, double hi) { return std::isinf(lo) && lo < 0 && std::isinf(hi) && hi > 0; }

/// The rounding scale of a·x compared with `bound`: max(1, Σ|a_c x_c|, |bound|).
template <class RowA, class VecX>
double dot_scale(const RowA& a, const VecX& x, double bound) {
  double s = std::isfinite(bound) ? std::abs(bound) : 0.0;
  return std::max({1.0, s, a.cwiseAbs().dot(x.cwiseAbs())});
}

/// lower − tol ≤ a·x ≤ upper + tol with tol = relative · dot_scale.
template <class RowA, class VecX>
bool within(const RowA& a, const VecX& x, double lower, double upper, double relative) {
  const double ax = a.dot(x);
  if (std::isfinite(lower) && ax < lower - relative * dot_scale(a, x, lower)) return false;
  if (std::isfinite(upper) && ax > upper + relative * dot_scale(a, x, upper)) return false;
  return true;
}

/// The interior-point iterations go on to this absolute duality gap (sᵀz) when they can.
constexpr double kFinalGap = 1e-22;

/// Feasibility tolerance of polished points in Oracle B, relative to dot_scale.
constexpr double kPolishFeasibility = 1e-10;

/// Oracle A's threshold for a violated row (relative, as kViolatedRelative).
constexpr double kExactViolatedRelative = 1e-12;

/// Feasibility tolerance of candidate points in Oracle A, relative to dot_scale.
constexpr double kCandidateFeasibility = 1e-10;
/// Rank threshold of Oracle A's decompositions, relative to the largest norm of the original rows.
constexpr double kEnumerationRank = 1e-10;

/// Number of singular values above `tau` (absolute).
Index rank_above(const Vector& singular_values, double tau) {
  Index r = 0;
  while (r < singular_values.size() && singular_values[r] > tau) ++r;
  return r;
}

/// Minimum-norm least-squares solution keeping the first `rank` singular triplets.
Vector truncated_solve(const Eigen::JacobiSVD<Matrix>& svd, const Vector& rhs, Index rank) {
  const Vector c = svd.matrixU().leftCols(rank).transpose() * rhs;
  return svd.matrixV().leftCols(rank) * c.cwiseQuotient(svd.singularValues().head(rank));
}

/// Minimum-norm least-squares solution of M y ≈ rhs, singular values ≤ tau (absolute) dropped.
Vector truncated_solve(const Matrix& M, const Vector& rhs, double tau) {
  if (M.cols() == 0) return Vector(0);
  Eigen::JacobiSVD<Matrix> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
  return truncated_solve(svd, rhs, rank_above(svd.singularValues(), tau));
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Vector row_violations(const Hierarchy& h, const Vector& x) {
  Vector v(h.num_rows());
  for (Index i = 0; i < h.num_rows(); ++i) {
    double ax = 0.0;
    for (Index c = 0; c < h.num_variables(); ++c) ax += h.A(i, c) * x[c];
    v[i] = ax - clamp_to(ax, h.lower[i], h.upper[i]);
  }
  return v;
}

Vector level_violations_sq(const Hierarchy& h, const Vector& x) {
  const Vector v = row_violations(h, x);
  Vector out(h.num_levels());
  for (Index j = 0; j < h.num_levels(); ++j) out[j] = v.segment(h.level_begin(j), h.level_size(j)).squaredNorm();
  return out;
}

double violated_threshold(const Eigen::Ref<const Vector>& a, double x_inf_norm, double relative) {
  return relative * std::max(1.0, a.norm() * std::max(1.0, x_inf_norm));
}

FrozenRow freeze_row(const Hierarchy& h, Index i, const Vector& x, double relative) {
  const Vector a = h.A.row(i).transpose();
  const double ax = a.dot(x);
  const double lo = h.lower[i], hi = h.upper[i];
  const double v = ax - clamp_to(ax, lo, hi);
  const double xn = x.size() > 0 ? x.lpNorm<Eigen::Infinity>() : 0.0;
  if (lo == hi || std::abs(v) > violated_threshold(a, xn, relative)) return {i, ax, ax};
  return {i, std::min(lo, ax), std::max(hi, ax)};
}

// ---------------------------------------------------------------------------------------------
// Oracle A.

namespace {

struct EnumerationLevel {
  EnumerationLevel(const Hierarchy& hierarchy, const std::vector<FrozenRow>& frozen_rows)
      : h(hierarchy), frozen(frozen_rows), n(hierarchy.num_variables()) {}

  const Hierarchy& h;
  const std::vector<FrozenRow>& frozen;
  std::vector<Index> level_rows;  // non-free rows of this level
  Index n;

  // Best candidate so far.
  double best_value = std::numeric_limits<double>::infinity();
  Vector best_x;
  long candidates = 0;

  // Frozen inequality rows and the DFS state.
  std::vector<Index> ineq;       // indices into frozen
  Matrix C0;                     // frozen equalities
  Vector d0;
  std::vector<Vector> basis;     // orthonormal basis of the chosen active rows (with C0)
  std::vector<std::pair<Index, double>> chosen;  // (row, bound) active frozen inequalities

  Vector row(Index i) const { return h.A.row(i).transpose(); }

  bool feasible(const Vector& x) const {
    for (const FrozenRow& f : frozen) {
      if (!within(row(f.row), x, f.lower, f.upper, kCandidateFeasibility)) return false;
    }
    return true;
  }

  double level_value(const Vector& x) const {
    double sum = 0.0;
    for (Index i : level_rows) sum += dist_sq(row(i).dot(x), h.lower[i], h.upper[i]);
    return sum;
  }

  // Leaf of the frozen-row DFS: the equality system C x = d is fixed; enumerate the states of
  // this level's rows.
  void enumerate_level_states() {
    const Index k = C0.rows() + static_cast<Index>(chosen.size());
    Matrix C(k, n);
    Vector d(k);
    if (C0.rows() > 0) {
      C.topRows(C0.rows()) = C0;
      d.head(C0.rows()) = d0;
    }
    for (std::size_t c = 0; c < chosen.size(); ++c) {
      const Index r = C0.rows() + static_cast<Index>(c);
      C.row(r) = h.A.row(chosen[c].first);
      d[r] = chosen[c].second;
    }
    Vector xp = Vector::Zero(n);
    Matrix Z = Matrix::Identity(n, n);
    if (k > 0) {
      Eigen::JacobiSVD<Matrix> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Index rank = rank_above(svd.singularValues(), kEnumerationRank * C.rowwise().norm().maxCoeff());
      xp = truncated_solve(svd, d, rank);
      const double scale = std::max(1.0, d.lpNorm<Eigen::Infinity>());
      if ((C * xp - d).lpNorm<Eigen::Infinity>() > 1e-9 * scale * std::max(1.0, C.norm())) return;  // inconsistent
      Z = svd.matrixV().rightCols(n - rank);
    }
    // Each level row: 0 inactive, 1 at lower, 2 at upper (an equality row: at its value).
    const std::size_t q = level_rows.size();
    std::vector<int> state(q, 0);
    std::function<void(std::size_t)> recurse = [&](std::size_t r) {
      if (r == q) {
        solve_candidate(xp, Z, state);
        return;
      }
      const Index i = level_rows[r];
      const double lo = h.lower[i], hi = h.upper[i];
      if (lo == hi) {
        state[r] = 1;
        recurse(r + 1);
        return;
      }
      state[r] = 0;
      recurse(r + 1);
      if (std::isfinite(lo)) {
        state[r] = 1;
        recurse(r + 1);
      }
      if (std::isfinite(hi)) {
        state[r] = 2;
        recurse(r + 1);
      }
    };
    recurse(0);
  }

  void solve_candidate(const Vector& xp, const Matrix& Z, const std::vector<int>& state) {
    ++candidates;
    Index active = 0;
    for (int s : state) active += (s != 0) ? 1 : 0;
    Vector x = xp;
    if (active > 0 && Z.cols() > 0) {
      Matrix Aw(active, n);
      Vector bw(active);
      Index r = 0;
      for (std::size_t c = 0; c < state.size(); ++c) {
        if (state[c] == 0) continue;
        const Index i = level_rows[c];
        Aw.row(r) = h.A.row(i);
        bw[r] = state[c] == 1 ? h.lower[i] : h.upper[i];
        ++r;
      }
      // Rank decided against the original rows' norms: a row parallel to the active ones has a
      // projection AZ of rounding size, which must count as zero.
      const Matrix AZ = Aw * Z;
      const Vector y = truncated_solve(AZ, bw - Aw * xp, kEnumerationRank * Aw.rowwise().norm().maxCoeff());
      x = xp + Z * y;
    }
    if (!feasible(x)) return;
    const double value = level_value(x);
    if (value < best_value ||
        (value <= best_value * (1.0 + 1e-14) + 1e-300 && best_x.size() == n && x.norm() < best_x.norm())) {
      best_value = std::min(value, best_value);
      best_x = x;
    }
  }

  void dfs(std::size_t r) {
    if (r == ineq.size()) {
      enumerate_level_states();
      return;
    }
    // Inactive.
    dfs(r + 1);
    // Active at one of its bounds, if it is independent of the rows already active: some optimal
    // vertex has an active set whose frozen part is a basis extension (doc/solver-testing.md).
    if (static_cast<Index>(basis.size()) >= n) return;
    const FrozenRow& f = frozen[static_cast<std::size_t>(ineq[r])];
    const Index i = f.row;
    Vector a = row(i);
    Vector residual = a;
    for (const Vector& q : basis) residual -= q.dot(residual) * q;
    if (residual.norm() <= kEnumerationRank * 10.0 * a.norm()) return;
    basis.push_back(residual / residual.norm());
    for (double bound : {f.lower, f.upper}) {
      if (!std::isfinite(bound)) continue;
      chosen.emplace_back(i, bound);
      dfs(r + 1);
      chosen.pop_back();
    }
    basis.pop_back();
  }

  void run() {
    Index k0 = 0;
    for (const FrozenRow& f : frozen) k0 += f.equality() ? 1 : 0;
    C0.resize(k0, n);
    d0.resize(k0);
    Index r = 0;
    for (std::size_t c = 0; c < frozen.size(); ++c) {
      const FrozenRow& f = frozen[c];
      if (f.equality()) {
        C0.row(r) = h.A.row(f.row);
        d0[r] = f.lower;
        ++r;
      } else if (!is_free(f.lower, f.upper)) {
        ineq.push_back(static_cast<Index>(c));
      }
    }
    // Orthonormal basis of the span of the frozen equalities.
    if (k0 > 0) {
      Eigen::JacobiSVD<Matrix> svd(C0, Eigen::ComputeFullV);
      const Index rank = rank_above(svd.singularValues(), kEnumerationRank * C0.rowwise().norm().maxCoeff());
      for (Index c = 0; c < rank; ++c) basis.push_back(svd.matrixV().col(c));
    }
    dfs(0);
  }
};

}  // namespace

EnumerationResult enumerate_active_sets(const Hierarchy& h) {
  const Index n = h.num_variables();
  EnumerationResult out;
  out.level_violation_sq = Vector::Zero(h.num_levels());
  out.x = Vector::Zero(n);
  std::vector<FrozenRow> frozen;
  for (Index j = 0; j < h.num_levels(); ++j) {
    EnumerationLevel level(h, frozen);
    for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
      if (!is_free(h.lower[i], h.upper[i])) level.level_rows.push_back(i);
    }
    if (level.level_rows.empty()) continue;
    level.run();
    out.candidates += level.candidates;
    if (level.best_x.size() != n) {
      out.complete = false;
      return out;
    }
    out.level_violation_sq[j] = level.best_value;
    out.x = level.best_x;
    // Freeze at the optimum's own violations. The enumeration is exact up to rounding, so a
    // far smaller threshold separates violated rows from satisfied ones.
    for (Index i : level.level_rows) frozen.push_back(freeze_row(h, i, out.x, kExactViolatedRelative));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Oracle B: interior-point method for one level.

namespace {

/// Bounds of one group of constraints (hard rows or the t variables): for every entry a lower
/// and/or an upper bound, each with a slack s > 0 and a multiplier z > 0.
struct BoundSet {
  std::vector<Index> lo_index, hi_index;
  Vector lo_value, hi_value;
  Vector s_lo, z_lo, s_hi, z_hi;

  void build(const Vector& lo, const Vector& hi) {
    lo_index.clear();
    hi_index.clear();
    for (Index i = 0; i < lo.size(); ++i) {
      if (std::isfinite(lo[i])) lo_index.push_back(i);
      if (std::isfinite(hi[i])) hi_index.push_back(i);
    }
    lo_value.resize(static_cast<Index>(lo_index.size()));
    hi_value.resize(static_cast<Index>(hi_index.size()));
    for (std::size_t k = 0; k < lo_index.size(); ++k) lo_value[static_cast<Index>(k)] = lo[lo_index[k]];
    for (std::size_t k = 0; k < hi_index.size(); ++k) hi_value[static_cast<Index>(k)] = hi[hi_index[k]];
  }
  [[nodiscard]] Index count() const { return static_cast<Index>(lo_index.size() + hi_index.size()); }
  // Primal residuals r = c(w) − s − d for values c = the constrained quantities.
  void residual(const Vector& values, Vector& r_lo, Vector& r_hi) const {
    r_lo.resize(lo_value.size());
    r_hi.resize(hi_value.size());
    for (Index k = 0; k < lo_value.size(); ++k) r_lo[k] = values[lo_index[static_cast<std::size_t>(k)]] - s_lo[k] - lo_value[k];
    for (Index k = 0; k < hi_value.size(); ++k) r_hi[k] = -values[hi_index[static_cast<std::size_t>(k)]] - s_hi[k] + hi_value[k];
  }
  // Scatter (lo − hi) into a full-length vector: Cᵀ applied to per-bound values.
  void scatter(const Vector& lo_part, const Vector& hi_part, Vector& full) const {
    for (Index k = 0; k < lo_part.size(); ++k) full[lo_index[static_cast<std::size_t>(k)]] += lo_part[k];
    for (Index k = 0; k < hi_part.size(); ++k) full[hi_index[static_cast<std::size_t>(k)]] -= hi_part[k];
  }
  // Full-length diagonal Σ z/s.
  void diagonal(Vector& full) const {
    for (Index k = 0; k < s_lo.size(); ++k) full[lo_index[static_cast<std::size_t>(k)]] += z_lo[k] / s_lo[k];
    for (Index k = 0; k < s_hi.size(); ++k) full[hi_index[static_cast<std::size_t>(k)]] += z_hi[k] / s_hi[k];
  }
  // Change of the bound quantities for a change `dvalues` of the constrained values:
  // Δs = C Δw + r_p.
  void slack_step(const Vector& dvalues, const Vector& r_lo, const Vector& r_hi, Vector& ds_lo, Vector& ds_hi) const {
    ds_lo.resize(s_lo.size());
    ds_hi.resize(s_hi.size());
    for (Index k = 0; k < s_lo.size(); ++k) ds_lo[k] = dvalues[lo_index[static_cast<std::size_t>(k)]] + r_lo[k];
    for (Index k = 0; k < s_hi.size(); ++k) ds_hi[k] = -dvalues[hi_index[static_cast<std::size_t>(k)]] + r_hi[k];
  }
  [[nodiscard]] double complementarity() const { return s_lo.dot(z_lo) + s_hi.dot(z_hi); }
};

double max_step(const Vector& value, const Vector& step) {
  double alpha = 1.0;
  for (Index k = 0; k < value.size(); ++k) {
    if (step[k] < 0.0) alpha = std::min(alpha, -value[k] / step[k]);
  }
  return alpha;
}

double inf_norm(const Vector& v) { return v.size() == 0 ? 0.0 : v.lpNorm<Eigen::Infinity>(); }

/// Largest finite |v_i| (0 when none).
double finite_inf_norm(const Vector& v) {
  double m = 0.0;
  for (Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) m = std::max(m, std::abs(v[i]));
  }
  return m;
}

/// Orthonormal basis (columns) of the row space of M; a direction counts when its pivot exceeds
/// `tau` (absolute).
Matrix row_space_basis(const Matrix& M, double tau) {
  if (M.rows() == 0) return Matrix(M.cols(), 0);
  Eigen::ColPivHouseholderQR<Matrix> qr(M.transpose());
  const Matrix& R = qr.matrixQR();
  Index rank = 0;
  while (rank < std::min(R.rows(), R.cols()) && std::abs(R(rank, rank)) > tau) ++rank;
  Matrix Q = qr.householderQ();
  return Q.leftCols(rank);
}

/// Rows of `reduced` (= original · Z) whose norm is rounding noise relative to the original
/// row are set to zero: they are constant on the feasible affine set.
void zero_noise_rows(const Matrix& original, Matrix& reduced) {
  // No column (no freedom left): nothing to zero, and a row of an empty matrix would be taken at
  // an offset from its null data (undefined behaviour, UBSan's "non-zero offset to null pointer").
  if (reduced.cols() == 0) return;
  for (Index i = 0; i < reduced.rows(); ++i) {
    if (reduced.row(i).norm() <= 1e-11 * original.row(i).norm()) reduced.row(i).setZero();
  }
}

double objective_at(const LevelQp& qp, const Vector& x) {
  double value = 0.0;
  if (qp.B.rows() > 0) value += (qp.B * x - qp.b).squaredNorm();
  for (Index i = 0; i < qp.F.rows(); ++i) value += dist_sq(qp.F.row(i).dot(x), qp.flo[i], qp.fhi[i]);
  return value;
}

double primal_residual_at(const LevelQp& qp, const Vector& x) {
  double r = 0.0;
  if (qp.E.rows() > 0) r = inf_norm(qp.E * x - qp.e);
  for (Index i = 0; i < qp.G.rows(); ++i) {
    const double gx = qp.G.row(i).dot(x);
    r = std::max({r, qp.glo[i] - gx, gx - qp.ghi[i]});
  }
  return r;
}

}  // namespace

/// Minimum-norm solution δ of min ‖A δ − r‖² s.t. C δ = c (rank decided against the original
/// rows' norms). Returns false when C δ = c is inconsistent.
bool constrained_least_squares(const Matrix& C, const Vector& c, const Matrix& A, const Vector& r, Vector& delta) {
  const Index n = C.cols();
  Vector dp = Vector::Zero(n);
  Matrix Z = Matrix::Identity(n, n);
  if (C.rows() > 0) {
    Eigen::BDCSVD<Matrix> svd(C, Eigen::ComputeFullV | Eigen::ComputeThinU);
    const Index rank = rank_above(svd.singularValues(), 1e-11 * C.rowwise().norm().maxCoeff());
    const Vector proj = svd.matrixU().leftCols(rank).transpose() * c;
    dp = svd.matrixV().leftCols(rank) * proj.cwiseQuotient(svd.singularValues().head(rank));
    const double scale = std::max(1.0, inf_norm(c)) * std::max(1.0, C.rowwise().norm().maxCoeff());
    if (inf_norm(C * dp - c) > 1e-9 * scale) return false;
    Z = svd.matrixV().rightCols(n - rank);
  }
  delta = dp;
  if (A.rows() > 0 && Z.cols() > 0) {
    Matrix AZ = A * Z;
    zero_noise_rows(A, AZ);
    Eigen::BDCSVD<Matrix> svd(AZ, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Index rank = rank_above(svd.singularValues(), 1e-11 * A.rowwise().norm().maxCoeff());
    const Vector proj = svd.matrixU().leftCols(rank).transpose() * (r - A * dp);
    delta += Z * (svd.matrixV().leftCols(rank) * proj.cwiseQuotient(svd.singularValues().head(rank)));
  }
  return true;
}

/// Active-set polishing of an approximate solution x: for several thresholds, rows within the
/// threshold of a bound are held at it, violated soft rows become least-squares terms at their
/// violated bound, and the equality-constrained least-squares problem is solved exactly. The
/// best feasible point (lowest exact objective) wins; x itself is a candidate.
/// The IPM alone stalls when the feasible set has an empty interior (a violated lower-level row
/// pushes x onto a face of the levels above: this is generic), its multipliers diverging.
void polish(const LevelQp& qp, Vector& x, double& objective, bool& improved) {
  const Index n = qp.n;
  auto feasible = [&](const Vector& y) {
    for (Index i = 0; i < qp.E.rows(); ++i) {
      if (!within(qp.E.row(i), y.transpose(), qp.e[i], qp.e[i], kPolishFeasibility)) return false;
    }
    for (Index i = 0; i < qp.G.rows(); ++i) {
      if (!within(qp.G.row(i), y.transpose(), qp.glo[i], qp.ghi[i], kPolishFeasibility)) return false;
    }
    return true;
  };
  improved = false;
  const Vector x_ipm = x;
  const double xs = std::max(1.0, inf_norm(x_ipm));
  std::vector<std::pair<double, Vector>> candidates;  // (exact objective, point), polished ones
  for (double tau : {1e-10, 1e-8, 1e-6, 1e-4}) {
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<std::pair<Vector, double>> cons, terms;
      for (Index i = 0; i < qp.E.rows(); ++i) cons.emplace_back(qp.E.row(i).transpose(), qp.e[i]);
      for (Index i = 0; i < qp.G.rows(); ++i) {
        const double gx = qp.G.row(i).dot(x_ipm);
        const double tol = tau * std::max(1.0, qp.G.row(i).norm() * xs);
        const double dl = gx - qp.glo[i], du = qp.ghi[i] - gx;
        if (dl <= tol && dl <= du) cons.emplace_back(qp.G.row(i).transpose(), qp.glo[i]);
        else if (du <= tol) cons.emplace_back(qp.G.row(i).transpose(), qp.ghi[i]);
      }
      for (Index i = 0; i < qp.B.rows(); ++i) terms.emplace_back(qp.B.row(i).transpose(), qp.b[i]);
      for (Index i = 0; i < qp.F.rows(); ++i) {
        const double fx = qp.F.row(i).dot(x_ipm);
        const double tol = tau * std::max(1.0, qp.F.row(i).norm() * xs);
        const double lo = qp.flo[i], hi = qp.fhi[i];
        if (fx < lo - tol) terms.emplace_back(qp.F.row(i).transpose(), lo);
        else if (fx > hi + tol) terms.emplace_back(qp.F.row(i).transpose(), hi);
        else if (variant == 1 && std::abs(fx - lo) <= tol) cons.emplace_back(qp.F.row(i).transpose(), lo);
        else if (variant == 1 && std::abs(fx - hi) <= tol) cons.emplace_back(qp.F.row(i).transpose(), hi);
      }
      Matrix C(static_cast<Index>(cons.size()), n), A(static_cast<Index>(terms.size()), n);
      Vector c(C.rows()), r(A.rows());
      for (Index k = 0; k < C.rows(); ++k) {
        C.row(k) = cons[static_cast<std::size_t>(k)].first.transpose();
        c[k] = cons[static_cast<std::size_t>(k)].second - C.row(k).dot(x_ipm);
      }
      for (Index k = 0; k < A.rows(); ++k) {
        A.row(k) = terms[static_cast<std::size_t>(k)].first.transpose();
        r[k] = terms[static_cast<std::size_t>(k)].second - A.row(k).dot(x_ipm);
      }
      Vector delta;
      if (!constrained_least_squares(C, c, A, r, delta)) continue;
      const Vector y = x_ipm + delta;
      if (!feasible(y)) continue;
      candidates.emplace_back(objective_at(qp, y), y);
    }
  }
  // A polished point comes from a backward-stable solve on the original rows (the IPM works on
  // normal equations, whose error in weakly determined directions the objective cannot see), so
  // it is preferred whenever it is feasible and no worse than the best point up to rounding.
  double best = feasible(x_ipm) ? objective : kInfinity;
  for (const auto& c : candidates) best = std::min(best, c.first);
  for (const auto& c : candidates) {
    if (c.first <= best + 1e-12 * std::max(1.0, best)) {
      x = c.second;
      objective = c.first;
      improved = true;
      return;
    }
  }
}

IpmResult solve_level_qp(const LevelQp& qp, const IpmSettings& settings) {
  const Index n = qp.n;
  IpmResult out;

  // 1. Eliminate the equalities: x = x0 + Z y, Z an orthonormal basis of null(E).
  Vector x0 = Vector::Zero(n);
  Matrix Z = Matrix::Identity(n, n);
  if (qp.E.rows() > 0) {
    Eigen::ColPivHouseholderQR<Matrix> qr(qp.E.transpose());
    qr.setThreshold(1e-11);
    const Index rank = qr.rank();
    const Matrix Q = qr.householderQ();
    const Matrix Q1 = Q.leftCols(rank);
    Z = Q.rightCols(n - rank);
    if (rank > 0) {
      const Matrix EQ1 = qp.E * Q1;
      const Vector w = EQ1.colPivHouseholderQr().solve(qp.e);
      x0 = Q1 * w;
    }
    const double scale = std::max(1.0, inf_norm(qp.e)) * std::max(1.0, qp.E.rowwise().norm().maxCoeff());
    out.equalities_consistent = inf_norm(qp.E * x0 - qp.e) <= 1e-9 * scale;
  }

  // 2. Reduce to the row space of the remaining data: y = W ŷ.
  const Index q = qp.F.rows();
  const Index p = qp.G.rows();
  const Index nb = qp.B.rows();
  Matrix Bz = qp.B * Z, Gz = qp.G * Z, Fz = qp.F * Z;
  zero_noise_rows(qp.B, Bz);
  zero_noise_rows(qp.G, Gz);
  zero_noise_rows(qp.F, Fz);
  Vector bz = qp.b - qp.B * x0;
  Vector glo = qp.glo - qp.G * x0, ghi = qp.ghi - qp.G * x0;
  Vector flo = qp.flo - qp.F * x0, fhi = qp.fhi - qp.F * x0;
  Matrix stacked(nb + p + q, Z.cols());
  stacked << Bz, Gz, Fz;
  double max_row = 0.0;
  for (const Matrix* M : {&qp.B, &qp.G, &qp.F}) {
    if (M->rows() > 0) max_row = std::max(max_row, M->rowwise().norm().maxCoeff());
  }
  const Matrix W = row_space_basis(stacked, 1e-12 * max_row);
  const Index r = W.cols();
  Matrix Bh = Bz * W, Gh = Gz * W, Fh = Fz * W;
  // Normalize hard rows (does not change their feasible set).
  for (Index i = 0; i < p; ++i) {
    const double norm = r > 0 ? Gh.row(i).norm() : 0.0;  // no row of an empty matrix (zero_noise_rows)
    if (norm > 0.0) {
      Gh.row(i) /= norm;
      glo[i] /= norm;
      ghi[i] /= norm;
    } else {
      // A constant row in the reduced space: it constrains nothing that can move.
      glo[i] = -kInfinity;
      ghi[i] = kInfinity;
    }
  }

  // Normalize soft rows too, keeping their weight: dist(f·y, [lo, hi])² = ‖f‖² dist(f̂·y, [lo, hi]/‖f‖)².
  Vector weight = Vector::Ones(q);
  for (Index i = 0; i < q; ++i) {
    const double norm = r > 0 ? Fh.row(i).norm() : 0.0;
    if (norm > 0.0) {
      weight[i] = norm * norm;
      Fh.row(i) /= norm;
      flo[i] /= norm;
      fhi[i] /= norm;
    }
  }

  // Scale the objective so that its largest row weight is 1 (rows weighted 1e-3..1e3 give
  // weights 1e-6..1e6; the multipliers scale with it and start at 1).
  double objective_scale = 1.0;
  if (q > 0) objective_scale = std::max(objective_scale, weight.maxCoeff());
  if (nb > 0) objective_scale = std::max(objective_scale, Bh.rowwise().squaredNorm().maxCoeff());
  weight /= objective_scale;
  Bh /= std::sqrt(objective_scale);
  bz /= std::sqrt(objective_scale);

  BoundSet hard, soft;
  hard.build(glo, ghi);
  soft.build(flo, fhi);
  const Index K = hard.count() + soft.count();

  // 3. Primal-dual interior point on (ŷ, t): min ½‖Bh ŷ − bz‖² + ½ Σ w_i (Fh_i ŷ − t_i)², bounds on Gh ŷ
  // and t.
  Vector yh = Vector::Zero(r);
  Vector t = Vector::Zero(q);
  // Initial point (the usual least-squares start, as in CVXOPT's coneqp): solve the KKT system
  // with S = Z = I, i.e. (H + CᵀC) w = −g + Cᵀd, then s̃ = Cw − d, z̃ = −s̃, both shifted to be
  // positive. A fixed start (s = z = 1) fails on objectives weighted 1e-6..1e6.
  {
    Vector n_hard = Vector::Zero(p), n_soft = Vector::Zero(q), d_hard = Vector::Zero(p), d_soft = Vector::Zero(q);
    for (Index i = 0; i < p; ++i) {
      if (std::isfinite(glo[i])) { n_hard[i] += 1.0; d_hard[i] += glo[i]; }
      if (std::isfinite(ghi[i])) { n_hard[i] += 1.0; d_hard[i] += ghi[i]; }
    }
    for (Index i = 0; i < q; ++i) {
      if (std::isfinite(flo[i])) { n_soft[i] += 1.0; d_soft[i] += flo[i]; }
      if (std::isfinite(fhi[i])) { n_soft[i] += 1.0; d_soft[i] += fhi[i]; }
    }
    const Vector inv = (weight.array() + n_soft.array()).inverse();
    Matrix M0 = Bh.transpose() * Bh;
    M0.noalias() += Gh.transpose() * n_hard.asDiagonal() * Gh;
    const Vector sw = weight.array() * n_soft.array() * inv.array();
    M0.noalias() += Fh.transpose() * sw.asDiagonal() * Fh;
    if (r > 0) M0.diagonal().array() += 1e-15 * (1.0 + M0.diagonal().cwiseAbs().maxCoeff());
    const Vector R_y = Bh.transpose() * bz + Gh.transpose() * d_hard;
    const Vector R_t = d_soft;
    if (r > 0) yh = Eigen::LDLT<Matrix>(M0).solve(R_y + Fh.transpose() * weight.cwiseProduct(inv.cwiseProduct(R_t)));
    t = inv.cwiseProduct(R_t + weight.cwiseProduct(Fh * yh));
  }
  auto init_slacks = [](BoundSet& set, const Vector& values) {
    Vector r_lo, r_hi;
    set.s_lo = Vector::Zero(set.lo_value.size());
    set.s_hi = Vector::Zero(set.hi_value.size());
    set.residual(values, r_lo, r_hi);  // with s = 0: c(w) − d
    set.s_lo = r_lo;
    set.s_hi = r_hi;
  };
  init_slacks(hard, Gh * yh);
  init_slacks(soft, t);
  {
    double min_s = kInfinity;
    for (const Vector* v : {&hard.s_lo, &hard.s_hi, &soft.s_lo, &soft.s_hi}) {
      if (v->size() > 0) min_s = std::min(min_s, v->minCoeff());
    }
    if (K > 0) {
      // z̃ = −s̃: shift both by the same rule.
      const double shift_s = min_s < 0.0 ? 1.0 - min_s : 0.0;
      double min_z = kInfinity;
      for (const Vector* v : {&hard.s_lo, &hard.s_hi, &soft.s_lo, &soft.s_hi}) {
        if (v->size() > 0) min_z = std::min(min_z, (-*v).minCoeff());
      }
      const double shift_z = min_z < 0.0 ? 1.0 - min_z : 0.0;
      for (auto [sv, zv] : {std::pair{&hard.s_lo, &hard.z_lo}, std::pair{&hard.s_hi, &hard.z_hi},
                            std::pair{&soft.s_lo, &soft.z_lo}, std::pair{&soft.s_hi, &soft.z_hi}}) {
        *zv = (-sv->array() + shift_z).matrix();
        *sv = (sv->array() + shift_s).matrix();
        // Keep both strictly positive.
        *sv = sv->cwiseMax(1e-8 * (1.0 + shift_s));
        *zv = zv->cwiseMax(1e-8 * (1.0 + shift_z));
      }
    }
  }

  const double data_scale =
      1.0 + std::max({inf_norm(bz), finite_inf_norm(glo), finite_inf_norm(ghi), finite_inf_norm(flo), finite_inf_norm(fhi)});
  Matrix base = Bh.transpose() * Bh;
  const double regularization =
      1e-15 * (1.0 + std::max((Bh.rowwise().squaredNorm().sum() + weight.sum()), 1.0));

  Vector r_hlo, r_hhi, r_slo, r_shi;
  Vector ds_hlo, ds_hhi, ds_slo, ds_shi, dz_hlo, dz_hhi, dz_slo, dz_shi;
  Vector dy(r), dt(q);
  double best_measure = kInfinity;  // for the stall test (halvings)
  double best_seen = kInfinity;     // the iterate returned
  Vector best_yh = yh;
  int stall = 0;
  for (int it = 0; it < settings.max_iterations; ++it) {
    out.iterations = it;
    const Vector Fy = Fh * yh;
    const Vector Gy = Gh * yh;
    const Vector By = Bh * yh;
    const Vector wres = weight.cwiseProduct(Fy - t);
    const Vector gy = Bh.transpose() * (By - bz) + Fh.transpose() * wres;
    const Vector gt = -wres;
    Vector cz_y = Vector::Zero(p), cz_t = Vector::Zero(q);
    hard.scatter(hard.z_lo, hard.z_hi, cz_y);
    soft.scatter(soft.z_lo, soft.z_hi, cz_t);
    const Vector rd_y = gy - Gh.transpose() * cz_y;
    const Vector rd_t = gt - cz_t;
    hard.residual(Gy, r_hlo, r_hhi);
    soft.residual(t, r_slo, r_shi);
    const double mu = K > 0 ? (hard.complementarity() + soft.complementarity()) / static_cast<double>(K) : 0.0;
    const double objective = 0.5 * ((By - bz).squaredNorm() + (Fy - t).dot(wres));
    const double res_p = std::max({inf_norm(r_hlo), inf_norm(r_hhi), inf_norm(r_slo), inf_norm(r_shi)}) / data_scale;
    const double res_d = std::max(inf_norm(rd_y), inf_norm(rd_t)) / (1.0 + std::max(inf_norm(gy), inf_norm(gt)));
    const double gap = (K > 0 ? mu * static_cast<double>(K) : 0.0) / (1.0 + objective);
    const double measure = std::max({res_p, res_d, gap});
    out.complementarity = mu;
    if (measure <= settings.tolerance) out.converged = true;
    if (measure <= best_seen) {
      best_seen = measure;
      best_yh = yh;
    }
    // The objective is a sum of squares: an error ε in it is an error √ε in the violations that
    // the levels below are held at. So go on well past the tolerance, to an absolute gap of
    // kFinalGap, or until the iterates stop improving (rounding).
    if (out.converged && std::max(res_p, res_d) <= settings.tolerance && gap * (1.0 + objective) <= kFinalGap) break;
    if (measure > 1e6 * best_seen) break;  // diverging (multipliers blow up on a flat face)
    if (measure < 0.5 * best_measure) {
      best_measure = measure;
      stall = 0;
    } else if (++stall > (measure < 1e-8 ? 5 : 40)) {
      break;
    }

    // Newton matrix M = BᵀB + Gᵀ D_G G + Fᵀ diag(D_t / (1 + D_t)) F (+ ρ I).
    Vector dg = Vector::Zero(p), dtt = Vector::Zero(q);
    hard.diagonal(dg);
    soft.diagonal(dtt);
    // With W = diag(w): Δt = (W + D_t)⁻¹ (R_t + W Fh Δy), and the Schur complement on ŷ has
    // Fhᵀ diag(w D_t / (w + D_t)) Fh.
    const Vector soft_weight = weight.array() * dtt.array() / (weight.array() + dtt.array());
    const Vector inv_w_plus_d = (weight.array() + dtt.array()).inverse();
    Matrix M = base;
    M.noalias() += Gh.transpose() * dg.asDiagonal() * Gh;
    M.noalias() += Fh.transpose() * soft_weight.asDiagonal() * Fh;
    M.diagonal().array() += regularization;
    Eigen::LDLT<Matrix> ldlt;
    if (r > 0) ldlt.compute(M);

    // Solves the Newton system for the complementarity right-hand sides rc (per bound).
    auto newton = [&](const Vector& rc_hlo, const Vector& rc_hhi, const Vector& rc_slo, const Vector& rc_shi) {
      // h = (rc − z r_p) / s per bound; RHS = −r_d + Cᵀ h.
      const Vector h_hlo = (rc_hlo.array() - hard.z_lo.array() * r_hlo.array()) / hard.s_lo.array();
      const Vector h_hhi = (rc_hhi.array() - hard.z_hi.array() * r_hhi.array()) / hard.s_hi.array();
      const Vector h_slo = (rc_slo.array() - soft.z_lo.array() * r_slo.array()) / soft.s_lo.array();
      const Vector h_shi = (rc_shi.array() - soft.z_hi.array() * r_shi.array()) / soft.s_hi.array();
      Vector ch_y = Vector::Zero(p), ch_t = Vector::Zero(q);
      hard.scatter(h_hlo, h_hhi, ch_y);
      soft.scatter(h_slo, h_shi, ch_t);
      const Vector R_y = -rd_y + Gh.transpose() * ch_y;
      const Vector R_t = -rd_t + ch_t;
      const Vector scaled_rt = weight.cwiseProduct(inv_w_plus_d.cwiseProduct(R_t));
      dy = r > 0 ? Vector(ldlt.solve(R_y + Fh.transpose() * scaled_rt)) : Vector(0);
      dt = inv_w_plus_d.cwiseProduct(R_t + weight.cwiseProduct(Fh * dy));
      hard.slack_step(Gh * dy, r_hlo, r_hhi, ds_hlo, ds_hhi);
      soft.slack_step(dt, r_slo, r_shi, ds_slo, ds_shi);
      dz_hlo = (rc_hlo.array() - hard.z_lo.array() * ds_hlo.array()) / hard.s_lo.array();
      dz_hhi = (rc_hhi.array() - hard.z_hi.array() * ds_hhi.array()) / hard.s_hi.array();
      dz_slo = (rc_slo.array() - soft.z_lo.array() * ds_slo.array()) / soft.s_lo.array();
      dz_shi = (rc_shi.array() - soft.z_hi.array() * ds_shi.array()) / soft.s_hi.array();
    };
    auto step_length = [&] {
      return std::min({max_step(hard.s_lo, ds_hlo), max_step(hard.s_hi, ds_hhi), max_step(soft.s_lo, ds_slo),
                       max_step(soft.s_hi, ds_shi), max_step(hard.z_lo, dz_hlo), max_step(hard.z_hi, dz_hhi),
                       max_step(soft.z_lo, dz_slo), max_step(soft.z_hi, dz_shi)});
    };

    if (K == 0) {
      // Unconstrained least squares: one Newton step is exact.
      newton(Vector(0), Vector(0), Vector(0), Vector(0));
      yh += dy;
      t += dt;
      continue;
    }
    // Predictor.
    newton(-hard.s_lo.cwiseProduct(hard.z_lo), -hard.s_hi.cwiseProduct(hard.z_hi), -soft.s_lo.cwiseProduct(soft.z_lo),
           -soft.s_hi.cwiseProduct(soft.z_hi));
    const double alpha_aff = step_length();
    const double mu_aff = ((hard.s_lo + alpha_aff * ds_hlo).dot(hard.z_lo + alpha_aff * dz_hlo) +
                           (hard.s_hi + alpha_aff * ds_hhi).dot(hard.z_hi + alpha_aff * dz_hhi) +
                           (soft.s_lo + alpha_aff * ds_slo).dot(soft.z_lo + alpha_aff * dz_slo) +
                           (soft.s_hi + alpha_aff * ds_shi).dot(soft.z_hi + alpha_aff * dz_shi)) /
                          static_cast<double>(K);
    const double sigma = std::pow(mu_aff / mu, 3.0);
    // Corrector.
    const Vector rc_hlo = (sigma * mu - hard.s_lo.array() * hard.z_lo.array() - ds_hlo.array() * dz_hlo.array()).matrix();
    const Vector rc_hhi = (sigma * mu - hard.s_hi.array() * hard.z_hi.array() - ds_hhi.array() * dz_hhi.array()).matrix();
    const Vector rc_slo = (sigma * mu - soft.s_lo.array() * soft.z_lo.array() - ds_slo.array() * dz_slo.array()).matrix();
    const Vector rc_shi = (sigma * mu - soft.s_hi.array() * soft.z_hi.array() - ds_shi.array() * dz_shi.array()).matrix();
    newton(rc_hlo, rc_hhi, rc_slo, rc_shi);
    const double alpha = std::min(1.0, 0.995 * step_length());
    yh += alpha * dy;
    t += alpha * dt;
    hard.s_lo += alpha * ds_hlo;
    hard.s_hi += alpha * ds_hhi;
    soft.s_lo += alpha * ds_slo;
    soft.s_hi += alpha * ds_shi;
    hard.z_lo += alpha * dz_hlo;
    hard.z_hi += alpha * dz_hhi;
    soft.z_lo += alpha * dz_slo;
    soft.z_hi += alpha * dz_shi;
  }
  if (K == 0) out.converged = true;

  if (K > 0) yh = best_yh;
  out.x = x0 + Z * (W * yh);
  out.objective = objective_at(qp, out.x);
  out.ipm_objective = out.objective;
  polish(qp, out.x, out.objective, out.polished);
  out.primal_residual = primal_residual_at(qp, out.x);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Certificate and cascade.

namespace {

/// Builds the QP of level j with the levels above held as `frozen`.
LevelQp build_level_qp(const Hierarchy& h, Index j, const std::vector<FrozenRow>& frozen) {
  const Index n = h.num_variables();
  LevelQp qp;
  qp.n = n;
  Index ne = 0, ng = 0;
  for (const FrozenRow& f : frozen) {
    if (f.equality()) ++ne;
    else if (!is_free(f.lower, f.upper)) ++ng;
  }
  qp.E.resize(ne, n);
  qp.e.resize(ne);
  qp.G.resize(ng, n);
  qp.glo.resize(ng);
  qp.ghi.resize(ng);
  Index ie = 0, ig = 0;
  for (const FrozenRow& f : frozen) {
    if (f.equality()) {
      qp.E.row(ie) = h.A.row(f.row);
      qp.e[ie++] = f.lower;
    } else if (!is_free(f.lower, f.upper)) {
      qp.G.row(ig) = h.A.row(f.row);
      qp.glo[ig] = f.lower;
      qp.ghi[ig++] = f.upper;
    }
  }
  Index nb = 0, nf = 0;
  for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
    if (h.lower[i] == h.upper[i]) ++nb;
    else if (!is_free(h.lower[i], h.upper[i])) ++nf;
  }
  qp.B.resize(nb, n);
  qp.b.resize(nb);
  qp.F.resize(nf, n);
  qp.flo.resize(nf);
  qp.fhi.resize(nf);
  Index ib = 0, iff = 0;
  for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
    if (h.lower[i] == h.upper[i]) {
      qp.B.row(ib) = h.A.row(i);
      qp.b[ib++] = h.lower[i];
    } else if (!is_free(h.lower[i], h.upper[i])) {
      qp.F.row(iff) = h.A.row(i);
      qp.flo[iff] = h.lower[i];
      qp.fhi[iff++] = h.upper[i];
    }
  }
  return qp;
}

/// Appends level j's rows to `frozen`, held at point x's own violations.
void freeze_level(const Hierarchy& h, Index j, const Vector& x, std::vector<FrozenRow>& frozen) {
  for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
    if (!is_free(h.lower[i], h.upper[i])) frozen.push_back(freeze_row(h, i, x));
  }
}

bool level_is_trivial(const Hierarchy& h, Index j) {
  for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
    if (!is_free(h.lower[i], h.upper[i])) return false;
  }
  return true;
}

}  // namespace

Certificate certify(const Hierarchy& h, const Vector& x, const IpmSettings& settings) {
  Certificate out;
  const Index P = h.num_levels();
  out.ours = level_violations_sq(h, x);
  out.oracle = Vector::Zero(P);
  out.qp.resize(static_cast<std::size_t>(P));
  std::vector<FrozenRow> frozen;
  for (Index j = 0; j < P; ++j) {
    if (!level_is_trivial(h, j)) {
      const IpmResult res = solve_level_qp(build_level_qp(h, j, frozen), settings);
      out.oracle[j] = res.objective;
      out.qp[static_cast<std::size_t>(j)] = res;
    } else {
      out.qp[static_cast<std::size_t>(j)].converged = true;
    }
    freeze_level(h, j, x, frozen);
  }
  return out;
}

CascadeResult cascade(const Hierarchy& h, const IpmSettings& settings) {
  CascadeResult out;
  const Index P = h.num_levels();
  out.level_violation_sq = Vector::Zero(P);
  out.x = Vector::Zero(h.num_variables());
  out.qp.resize(static_cast<std::size_t>(P));
  std::vector<FrozenRow> frozen;
  for (Index j = 0; j < P; ++j) {
    if (level_is_trivial(h, j)) {
      out.qp[static_cast<std::size_t>(j)].converged = true;
      continue;
    }
    const IpmResult res = solve_level_qp(build_level_qp(h, j, frozen), settings);
    out.level_violation_sq[j] = res.objective;
    out.qp[static_cast<std::size_t>(j)] = res;
    out.x = res.x;
    freeze_level(h, j, res.x, frozen);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------

LexComparison compare_lexicographic(const Vector& ours, const Vector& reference, double relative_tolerance) {
  LexComparison out;
  const Index P = std::min(ours.size(), reference.size());
  for (Index j = 0; j < P; ++j) {
    const double scale = std::max(1.0, std::abs(reference[j]));
    const double gap = ours[j] - reference[j];
    out.max_relative_gap = std::max(out.max_relative_gap, std::abs(gap) / scale);
    if (std::abs(gap) > relative_tolerance * scale) {
      out.first_difference = j;
      out.ours_worse = gap > 0.0;
      out.ours = ours[j];
      out.reference = reference[j];
      out.tolerance = relative_tolerance * scale;
      return out;
    }
  }
  return out;
}

std::string LexComparison::describe() const {
  char buffer[256];
  if (first_difference < 0) {
    std::snprintf(buffer, sizeof buffer, "all levels agree (max relative gap %.3g)", max_relative_gap);
  } else {
    std::snprintf(buffer, sizeof buffer, "level %ld: ours %.17g, reference %.17g, difference %.3g > tol %.3g (%s)",
                  static_cast<long>(first_difference), ours, reference, ours - reference, tolerance,
                  ours_worse ? "OURS IS WORSE" : "reference inexact, comparison stopped");
  }
  return buffer;
}

std::string describe_levels(const Vector& ours, const Vector& reference) {
  std::ostringstream out;
  for (Index j = 0; j < std::min(ours.size(), reference.size()); ++j) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, "  level %2ld: ours %.12e  ref %.12e  diff %+.3e\n", static_cast<long>(j),
                  ours[j], reference[j], ours[j] - reference[j]);
    out << buffer;
  }
  return out.str();
}

}  // namespace crowdwalk::lexls::oracle
