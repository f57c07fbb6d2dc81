// The dual path of doc/solver.md: when the last level is all equalities with a positive definite
// Gram matrix G = A_Pᵀ A_P and every level above is satisfiable, the lexicographic optimum is
// one QP (the last level's least squares under every row above), solved by Goldfarb and
// Idnani's dual active-set method. Its own state: the factors of G, kept from one solve to the
// next, and the multipliers. It shares the workspace's x, y, hard-set storage (Q, T, k) and
// scratch. Definitions: solver_dual.cpp.
#pragma once

#include <span>

#include "solver_products.hpp"
#include "solver_simd.hpp"
#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

using IndexRowMatrix = Eigen::Matrix<Index, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The dual path's element-wise loops (the axpys of ũ = J₀ᵀ n, of J₀'s and L's columns and of the
// refinement's r₁; the divisions of those columns and of Q̂₁'s new column): for i in [0, len)
//   kAdd:      y_i ← y_i + a x_i      (Eigen's `y += a * x`)
//   kSubtract: y_i ← y_i − a x_i      (Eigen's `y -= a * x`)
//   kDivide:   y_i ← x_i / a          (Eigen's `y = x / a`, x = y allowed)
// each entry by the scalar IEEE multiplication then addition or subtraction (or the one
// division), nothing fused: Eigen's SSE2 packets do the same operations, so any SIMD width gives
// the scalar loop's bits. Four entries a SIMD value with AVX where the CPU has it
// (cpu_has_avx(), solver_simd.hpp: elementwise_avx), else two (SSE2, the x86-64 baseline:
// elementwise_sse2); Eigen's own expression where products and sums may be fused
// (!kUnfusedMultiplyAdd). x and y do not overlap unless x = y.
enum class ElementwiseOp { kAdd, kSubtract, kDivide };
// The two instances (kUnfusedMultiplyAdd; the tests call both): the AVX one only where
// cpu_has_avx() (the target attribute on the declaration: GCC does not take it from a template's
// definition alone).
template <ElementwiseOp Op>
void elementwise_sse2(double a, const double* x, double* y, Index len);
template <ElementwiseOp Op>
#ifdef CROWDWALK_LEXLS_AVX
[[gnu::target("avx")]]
#endif
void elementwise_avx(double a, const double* x, double* y, Index len);
// Eigen's expression (!kUnfusedMultiplyAdd).
template <ElementwiseOp Op>
void elementwise_eigen(double a, const double* x, double* y, Index len);
template <ElementwiseOp Op>
inline void elementwise(double a, const double* x, double* y, Index len) {
  if constexpr (!kUnfusedMultiplyAdd) {
    elementwise_eigen<Op>(a, x, y, len);
  } else if (cpu_has_avx()) {
    elementwise_avx<Op>(a, x, y, len);
  } else {
    elementwise_sse2<Op>(a, x, y, len);
  }
}

class DualPath {
 public:
  explicit DualPath(Workspace& workspace) : ws(workspace) {}

  // Sizes the path's own buffers; the kept factors survive a change of capacity that still
  // holds them. Strong guarantee: when an allocation fails, nothing has changed.
  void reserve(Index cap_n, Index cap_m);
  // Forgets the kept factors (the next solve factors G whole, as a fresh Solver).
  void forget() {
    chol_n = chol_rows = 0;
    chol_reg = 0.0;
    gram_rows = 0;
    join_count = 0;
  }
  // The last level qualifies: all equality rows, at least n of them (the Gram matrix's rank).
  [[nodiscard]] bool dual_eligible() const;
  // How a run of the dual path ended: x is the QP's solution and passed the final checks (then
  // y = A x at that x); the path is abandoned (the caller restarts level by level); or it is
  // paused (dual_pause_after below), its state kept for dual_resume.
  enum class Outcome { kSolved, kAbandoned, kPaused };
  // The dual active-set method. With pause_after > 0, the run pauses at the first choice of a
  // violated row to join once it has spent pause_after iterations (Settings::dual_probe_after;
  // the caller probes the first level, doc/solver.md "Probing the first level").
  Outcome dual_solve(std::span<const RowState> guess, Index pause_after);
  // Goes on with a paused run exactly where it paused: x, the active set, Q̂₁, T, the
  // multipliers, the listed rows, the row chosen to join, the counters (ws.info) and the
  // iteration limit as they were, so that the rest of the run is bitwise that of a run never
  // paused. A caller that used the workspace meanwhile has called ws.start since (the
  // hierarchy's own bounds).
  Outcome dual_resume();

 private:
  bool dual_factor(Index begin);
  void dual_gram(Index begin, Index lead);
  // out[0, n) = A_Pᵀ v (v: one entry per row of the last level, from row begin), from the
  // nonzeros dual_gram gathered (transpose_times_gathered): bitwise Eigen's product.
  void last_level_transpose_times(Index begin, const double* v, Vector& out) const;

  // Between the dual path's coordinates u = Lᵀx and x: ũ = L⁻¹ v = J₀ᵀ v maps a normal or a
  // gradient v to u-space, x = L⁻ᵀ u = J₀ u a point or direction back (J₀ = L⁻ᵀ, upper).
  template <class In, class Out>
  void to_u(const In& v, Out&& out) const {
    out.noalias() = chol_j.topLeftCorner(ws.n, ws.n).transpose().triangularView<Eigen::Lower>() * v;
  }
  template <class In, class Out>
  void to_x(const In& u, Out&& out) const {
    out.noalias() = chol_j.topLeftCorner(ws.n, ws.n).triangularView<Eigen::Upper>() * u;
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
  Split dual_project(Index p, double sign);
  [[nodiscard]] bool dual_dependent(const Split& split) const;
  bool dual_append(Index i, const Split& split);
  bool dual_join(Index i, double sign);
  bool dual_seed(Index top_end, std::span<const RowState> guess, bool point_pending);
  void dual_point();
  void dual_multipliers();
  void dual_point_x();
  bool dual_add(Index p, double sign, double bound);
  [[nodiscard]] double dual_sign(Index c) const;
  [[nodiscard]] double dual_bound(Index c) const;
  bool dual_refine(Index top_end);
  Outcome dual_iterate(Index pause_after);
  void pause_copy(bool to_paused);

  // A paused run's state (dual_iterate, dual_resume): what of the workspace the dual path reads
  // on, which the probe's level-by-level solve overwrites. Sized by reserve (no allocation in a
  // solve).
  struct Paused {
    Matrix q, t;                    // (n × n) each: Q̂₁ (the first k columns of ws.Q) and T
    Vector x;                       // (n)
    std::vector<Row> status;        // (m)
    std::vector<Index> active_row;  // (n)
    Index p = -1;                   // the row chosen to join next (-1: none pending)
    bool upper = false;             // at its upper bound
    Index k = 0, updates_since_refactor = 0, iteration_limit = 0;
    Info info;                      // the run's counters so far
  };
  Paused paused;
  Index listed_count = 0;          // rows of dual_listed valid (dual_iterate's partial pricing)
  bool point_computed = false;     // x is a dual_point's, this solve (dual_solve)

  Workspace& ws;
  Vector dual_c, dual_lambda, dual_r;  // (n) each: c = A_Pᵀ b_P, multipliers (one per column
                                       // of T) and dual step direction
  std::vector<Index> dual_listed;  // (m) the rows found violated at the last full pass (dual_solve)
  // The rows as the blocks of the products A x (index_row_blocks, blocks_times): this solve's,
  // the rows above the last level in [0, blocks_top), the last level's in [blocks_top, blocks_all).
  std::vector<RowBlock> row_blocks;  // (m)
  [[nodiscard]] std::span<const RowBlock> blocks(Index first, Index last) const {
    return std::span<const RowBlock>(row_blocks).subspan(static_cast<std::size_t>(first),
                                                         static_cast<std::size_t>(last - first));
  }
  Index blocks_top = 0, blocks_all = 0;
  Vector dual_uc, dual_u;          // (n) each: ũ_c = L⁻¹ c, and a vector of u-space (dual_project)
  // The factors of G = A_Pᵀ A_P, kept from one solve to the next (dual_factor):
  Matrix chol_l;                   // (n × n) L (lower triangle)
  Matrix chol_j;                   // (n × n) J₀ = L⁻ᵀ (upper triangle; zero below, always)
  RowMatrix chol_jr;               // (n × n) the same J₀ stored by rows (its rows contiguous:
                                   // ũ of a sparse row, dual_project)
  // J₀'s sparsity, kept with it: column i of J₀ is zero above row chol_jfirst[i] (the first
  // nonzero of e_i − Σ L_iq J₀[:, q] over the q with L_iq ≠ 0), so row c is zero after column
  // chol_jlast[c] = max{i : chol_jfirst[i] ≤ c}. Both are bounds of the support, not of the
  // values: where G is block diagonal (LexLS's 88-variable file: 554 nonzeros in J₀'s 3 916),
  // J₀'s columns and a row's ũ are computed on the rows and columns that can be nonzero.
  std::vector<Index> chol_jfirst;  // (n)
  std::vector<Index> chol_jlast;   // (n)
  // The nonzeros of L's rows before the diagonal (row i: chol_lnz_count[i] columns, increasing),
  // listed by cholesky_lower for the rows it computed, read by J₀'s loop (dual_factor).
  IndexRowMatrix chol_lnz;         // (n × n)
  std::vector<Index> chol_lnz_count;  // (n)
  Matrix chol_g;                   // (n × n) scratch: G's lower triangle, for a regularized retry
  double chol_reg = 0.0;           // δ² when L is the factor of G + δ²I (G singular), else 0
  RowMatrix chol_a;                // (m × n) the last level's rows they were computed from
  Index chol_n = 0, chol_rows = 0; // their size; chol_n = 0: nothing kept
  // The nonzeros of the last level's rows as dual_gram gathered them (row r of the level: its
  // first gram_count[r] entries, columns in order, and their values), kept with chol_a: while
  // a row's first lead columns agree bitwise with chol_a's, its entries in columns below
  // gram_valid[r] are this solve's too, and only its trailing columns are gathered again.
  IndexRowMatrix gram_cols;        // (m × n)
  RowMatrix gram_vals;             // (m × n)
  std::vector<Index> gram_count;   // (m)
  std::vector<Index> gram_valid;   // (m) the entries are those of the row's columns [0, gram_valid)
  std::vector<Index> gram_nz;      // (m) the first gram_nz[r] entries are all of the row's nonzeros
                                   // now (-1: not known, or a single-variable row)
  bool gram_sparse = false;        // and A_Pᵀ v is computed from them (dual_gram's choice)
  Index gram_rows = 0;             // rows whose entries are kept (0: none)
  // The seeding's joins (the equalities above P, then the guessed rows: dual_join), kept from
  // one solve to the next with what they were computed from, and reused while the next solve
  // attempts the same rows, bitwise the same, in the same order, on the same J₀:
  struct Join {
    Index row = 0;
    double sign = 1.0;
    bool joined = false;           // false: found dependent (dual_dependent)
  };
  std::vector<Join> join_log;      // (m) the attempts, in order
  RowMatrix join_rows;             // (m × n) the row of each attempt, as it was
  Matrix join_q, join_t;           // (n × n) each: the columns of Q̂₁ and T the joined rows got
  Index join_count = 0;            // valid entries of join_log (0: nothing kept)
  Index join_n = 0;                // n, J₀ and rank_tolerance they were computed with: J₀ is
  double join_rank_tolerance = 0;  // the kept factor, unchanged while dual_factor keeps it whole
  bool factor_unchanged = false;   // dual_factor kept L and J₀ whole (this solve's)
  Index join_pos = 0;              // this solve's attempts so far
  bool join_replay = false;        // and every one of them matched the log
};

}  // namespace crowdwalk::lexls::detail
