// The solver's workspace: the data every stage of doc/solver.md's algorithm reads and writes,
// and nothing else (the stages are the functions of solver_hard_set, solver_factor, solver_products,
// solver_level, solver_warm, solver_polish; the dual path keeps its own state, solver_dual).
// Private to src/lexls. The names follow doc/solver.md:
//
//   x          the iterate (n)
//   y = A x    the rows' current values (m), kept up to date for the rows of levels <= j
//   Q = [Y Z]  orthogonal (n × n); the first k columns span the active hard rows, Z (n × r,
//              r = n − k) is a basis of the free space
//   T          (k × k) upper triangular, Yᵀ [a_active] = T: the factor of the active hard rows
//   R, d       (r × r) upper triangular and (r): the factor of the current level's objective
//              rows in the free space, [A_W Z; εI] = Q_W [R; 0], with d the rotated residual
//              (b_W − A_W x) so that the full least-squares step is z = R⁻¹ d, Δx = Z z
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <utility>
#include <vector>

#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/lexls/result.hpp"
#include "crowdwalk/lexls/settings.hpp"

namespace crowdwalk::lexls::detail {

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

inline bool is_objective(Row s) { return s == Row::kObjLower || s == Row::kObjUpper || s == Row::kObjEquality; }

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

// Two doubles as one SIMD value (GCC/Clang vector extension: each lane is the scalar IEEE
// operation, so the lanes round as the scalar code does), for the rotations applied a block of
// entries at a time (rotate_q_chain in solver_hard_set, downdate_columns in solver_factor).
using Pair = double __attribute__((vector_size(16)));
inline Pair load_pair(const double* p) {
  Pair v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store_pair(double* p, Pair v) { std::memcpy(p, &v, sizeof v); }

// One rotation of a hard-set update: Q's columns (a, a + 1) by gv (solver_hard_set's rotate_q_chain).
struct QRotation {
  Index a = 0;
  Givens gv;
};

// True when the 8 entries from e are all zero (+0 or −0): their bits, the sign bit shifted out,
// OR'ed (entry != 0.0 exactly when these bits are not all 0, NaN included): one test for 8
// entries in the scans for nonzeros of a row (prepare_rows, the dual path's Gram matrix).
inline bool zero8(const double* e) {
  std::uint64_t bits = 0;
  for (int q = 0; q < 8; ++q) {
    std::uint64_t b = 0;
    std::memcpy(&b, e + q, sizeof b);
    bits |= b << 1;
  }
  return bits == 0;
}

// The first entry of e[c, n) that is not zero (e[i] != 0.0), or n: the next four one by one (a
// dense row's next nonzero is there), then blocks of eight.
inline Index next_nonzero(const double* e, Index c, Index n) {
  for (const Index stop = std::min(c + 4, n); c < stop; ++c) {
    if (e[c] != 0.0) return c;
  }
  while (c + 8 <= n && zero8(e + c)) c += 8;
  while (c < n && e[c] == 0.0) ++c;
  return c;
}

// Constants of the method (each explained where it is used).
inline constexpr Index kPolishRounds = 3;                // see LevelSolver::iterate
inline constexpr double kFreezeEqualityFactor = 1e4;     // see LevelSolver::freeze_level
inline constexpr double kDualScaleFloor = 1e-9;          // see LevelSolver::iterate
inline constexpr double kDeadFactor = 2.0;               // see solve_step
inline constexpr double kStrictFactor = 1e4;             // see LevelSolver::optimum_unique
inline constexpr double kUniqueMargin = 1e3;             // see LevelSolver::optimum_unique
inline constexpr double kRefineFactor = 1e4;             // see LevelSolver::iterate (proximal refinement)
inline constexpr double kNormalConditioning = 1e-4;      // see cholesky_r
inline constexpr double kBulkDropFraction = 0.5;         // see LevelSolver::iterate (hard drops, warm)
inline constexpr double kConflictFactor = 1e4;           // see levels_conflict in solver.cpp (the dual path skipped)
inline constexpr double kDualCheckFactor = 10.0;         // see first_level_beyond_checks in solver.cpp
inline constexpr Index kWarmBudgetPerRow = 2;            // see Solver::solve_impl (a warm start gives up)
inline constexpr double kDualRegularization = 1e-10;      // see DualPath::dual_factor (G singular)
inline constexpr Index kDualRefineSteps = 12;            // see DualPath::dual_refine (G regularized)
inline constexpr double kDualRefineConverged = 1e-12;    // see DualPath::dual_refine (G regularized)
inline constexpr Index kPacketDoubles = Eigen::internal::packet_traits<double>::size;  // Eigen's SIMD packet
inline constexpr Index kBlockRows = 4;                  // see index_packets (rows sharing a packet list)
inline constexpr double kReorthogonalize = 0.70710678118654752;  // 1/√2, see DualPath::project

struct Workspace {
  // ---- capacity
  Index cap_n = 0, cap_m = 0, cap_levels = 0;

  // ---- per-solve problem data (views of the hierarchy, plus derived per-row data)
  const Hierarchy* h = nullptr;
  const Settings* settings = nullptr;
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

  // ---- hard set factorization (solver_hard_set)
  Matrix Q, T;                     // (n × n) each
  Index k = 0;                     // number of active hard rows
  bool q_identity = true;          // Q is exactly the identity (no hard row added yet): products
                                   // with it are skipped (a cold start's first levels)
  std::vector<Index> active_row;   // (n) row of each column of T
  Index updates_since_refactor = 0;

  // ---- level objective factorization (solver_factor)
  Matrix R;                        // (n × n), rows 0..r−1 used; column c ↔ Q column k + c
  RowMatrix r_rows;                // (n × n) R row by row while fold_rows_into_r builds it
  Vector d, z;                     // (n) each
  bool r_valid = false;
  bool r_normal = false;           // R was last rebuilt from the normal equations (cholesky_r)
  bool r_near_singular = false;    // R was discarded by an update that found it near singular (a
                                   // work hint for the next rebuild, rebuild_r; never an answer's)
  bool d_stale = false;
  Index level_begin_ = 0, level_end_ = 0;  // rows of the level being solved (W's rows)
  double eps = 0.0;                // step regularization of the current level

  // ---- scratch
  Vector w, g, mu;                 // (n) each (w: Qᵀa; g: gradient; mu: hard multipliers)
  Vector y_g;                      // (n) Yᵀ g in the vertex test (LevelSolver::signed_multipliers)
  std::vector<std::pair<double, Index>> breakpoints;  // (m) scratch of the line search
  RowMatrix gathered;              // (m × n) objective rows of a level, gathered for rebuild_r
  Matrix M;                        // ((m + n) × (n + 1)) scratch of rebuild_r
  Vector house;                    // (n + 1) scratch of householder_r
  std::vector<Index> pivot;        // (n) column order of exact_step's pivoted factorization
  Vector basic_z;                  // (n) exact_step's basic solution, in pivoted order
  std::vector<std::pair<Index, bool>> vertex_rows;  // (m) the vertex test's rows at a bound (row, at its upper one)
  std::vector<QRotation> q_chain;  // (n) the rotations of Q of one hard_add or hard_remove (rotate_q_chain)
  bool q_chain_avx = true;         // rotate_q_chain uses AVX where the CPU has it (the same bits as
                                   // its SSE2 kernel; tests set false to check that one)

  // ---- A's nonzero packets (solver_products): the SIMD packets of Eigen's products (P consecutive
  // columns from column 0) that hold a nonzero of row i are packet_index[packet_begin[i],
  // packet_begin[i + 1]), those of any row of rows [4b, 4b + 4) as runs of consecutive packets,
  // (first, past the last) each, in block_index[block_begin[b], block_begin[b + 1]); found at the
  // first product that asks after start() (index_packets)
  std::vector<std::int32_t> packet_index;  // (m ⌊n/P⌋) at most; P = kPacketDoubles
  std::vector<std::int32_t> packet_begin;  // (m + 1)
  std::vector<std::int32_t> block_index;   // (⌈m/4⌉ (⌊n/P⌋ + 1)) at most: ⌈⌊n/P⌋/2⌉ runs a block
  std::vector<std::int32_t> block_begin;   // (⌈m/4⌉ + 1)
  std::vector<std::uint64_t> packet_seen;  // (⌈⌊n/P⌋/64⌉) scratch of index_packets: a block's packets, a bit each
  bool packets_ready = false;

  // ---- counters
  Info info;
  Index iteration_limit = 0;

  // Sizes every buffer for up to (cn, cm, cl); see solver_workspace.cpp for the guarantee when
  // an allocation fails.
  void reserve(Index cn, Index cm, Index cl);
  // The capacity reserve() gives for a requested size: a multiple of 8 (see reserve).
  [[nodiscard]] static Index capacity(Index size) { return (std::max<Index>(size, 1) + 7) / 8 * 8; }
  // The state every attempt at a solve starts from: x = x0 (or 0), the hierarchy's own bounds,
  // no active row, Q = I, every row pending. With identity_q false, Q is left as it is (for the
  // dual path, which writes the columns of Q it reads: the caller sets Q = I before any other use).
  void start(const Eigen::Ref<const Vector>* x0, bool identity_q = true);
  // Q = I (n × n), q_identity set: zeros, then the diagonal (Eigen's setIdentity tests every
  // entry's position: measured in doc/benchmarks.md §1.7).
  void reset_q() {
    Q.topLeftCorner(n, n).setZero();
    Q.topLeftCorner(n, n).diagonal().setOnes();
    q_identity = true;
  }

  // ---- queries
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
  [[nodiscard]] double feas_tol(Index i) const { return settings->feasibility_tolerance * row_norm[i]; }
  // a_i · v for an n-vector v (cheap for single-variable rows).
  [[nodiscard]] double row_dot(Index i, const Vector& v) const {
    const Index s = simple_var[static_cast<std::size_t>(i)];
    if (s >= 0) return simple_coef[i] * v[s];
    return h->A.row(i).dot(v.head(n));
  }
  // The bound a row of the objective set is active at.
  [[nodiscard]] double objective_bound(Index i) const {
    return status[static_cast<std::size_t>(i)] == Row::kObjUpper ? up[i] : lo[i];
  }
};

}  // namespace crowdwalk::lexls::detail
