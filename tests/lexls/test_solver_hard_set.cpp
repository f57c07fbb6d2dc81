// src/lexls/solver_hard_set: hard_add and hard_remove rotate Q by chains of Givens rotations applied
// row block by row block (rotate_q_chain, SSE2 or AVX); Q and T must be bit for bit those of the rotations
// applied one at a time over Q's two whole columns, Givens::apply on each row (the arithmetic
// before the chains, and what every answer of the level-by-level method depends on: doc/solver.md,
// "Factorization updates"). solve_t must be Eigen's triangular solve bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/lexls/settings.hpp"
#include "solver_hard_set.hpp"

namespace crowdwalk::lexls {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// m × n rows with zero runs (whole packets and single entries, some −0), so that some entries of
// w = Qᵀ a are exactly zero and hard_add skips their rotations.
Hierarchy rows_with_zeros(Random& rng, Index n, Index m) {
  const std::vector<Index> sizes{m};
  Hierarchy h(n, sizes);
  for (Index i = 0; i < m; ++i) {
    const double density = rng.uniform(0.2, 1.0);
    for (Index j = 0; j < n; ++j) {
      const double u = rng.uniform();
      h.A(i, j) = u < density ? rng.normal() : (u < density + 0.05 ? -0.0 : 0.0);
    }
  }
  return h;
}

struct HardSet {
  Hierarchy h;
  Settings settings;
  detail::Workspace ws;
  HardSet(Random& rng, Index n, Index m) : h(rows_with_zeros(rng, n, m)) {
    ws.reserve(n, m, 1);
    ws.h = &h;
    ws.settings = &settings;
    ws.n = n;
    ws.m = m;
    ws.levels = 1;
    for (Index i = 0; i < m; ++i) {
      ws.row_norm[i] = h.A.row(i).norm();
      ws.simple_var[static_cast<std::size_t>(i)] = -1;
      ws.simple_coef[i] = 0.0;
    }
    ws.k = 0;
    ws.r_valid = false;
    ws.packets_ready = false;
    ws.reset_q();
  }
};

// hard_add's arithmetic, each rotation over Q's two whole columns (w: Qᵀ a_i, rotated in place).
void reference_add(Matrix& q, Vector& w, Index n, Index k) {
  for (Index c = n - 1; c > k; --c) {
    if (w[c] == 0.0) continue;
    double rho = 0.0;
    const detail::Givens gv = detail::Givens::zeroing(w[c - 1], w[c], &rho);
    w[c - 1] = rho;
    w[c] = 0.0;
    for (Index row = 0; row < n; ++row) gv.apply(q(row, c - 1), q(row, c));
  }
}

// hard_remove's arithmetic on T (k × k, column p leaving) and Q, one rotation at a time.
void reference_remove(Matrix& q, Matrix& t, Index n, Index k, Index p) {
  for (Index c = p; c + 1 < k; ++c) t.col(c).head(c + 2) = t.col(c + 1).head(c + 2);
  for (Index c = p; c + 1 < k; ++c) {
    double rho = 0.0;
    const detail::Givens gv = detail::Givens::zeroing(t(c, c), t(c + 1, c), &rho);
    t(c, c) = rho;
    t(c + 1, c) = 0.0;
    for (Index col = c + 1; col + 1 < k; ++col) gv.apply(t(c, col), t(c + 1, col));
    for (Index row = 0; row < n; ++row) gv.apply(q(row, c), q(row, c + 1));
  }
}

::testing::AssertionResult same_factor(const detail::Workspace& ws, const Matrix& q, const Matrix& t, Index step) {
  for (Index col = 0; col < ws.n; ++col) {
    for (Index row = 0; row < ws.n; ++row) {
      if (!same_bits(ws.Q(row, col), q(row, col))) {
        return ::testing::AssertionFailure() << "step " << step << ": Q(" << row << ", " << col << ") " << ws.Q(row, col)
                                             << " vs " << q(row, col);
      }
    }
  }
  for (Index col = 0; col < ws.k; ++col) {
    for (Index row = 0; row <= col; ++row) {
      if (!same_bits(ws.T(row, col), t(row, col))) {
        return ::testing::AssertionFailure() << "step " << step << ": T(" << row << ", " << col << ") " << ws.T(row, col)
                                             << " vs " << t(row, col);
      }
    }
  }
  return ::testing::AssertionSuccess();
}

// Random joins and leaves on n = 1 … 58 (every block size of both kernels and their remainders),
// with the SSE2 kernel or, where the CPU has it, the AVX one.
void check_updates_against_one_rotation_at_a_time(bool avx) {
  Random rng(20261221);
  Index skipped = 0;   // rotations hard_add skipped (w_c = 0): the chain's gaps were exercised
  Index rotated = 0;   // rotations checked
  for (const Index n : {1, 2, 3, 4, 5, 7, 8, 9, 10, 15, 16, 17, 23, 41, 42, 58}) {
    HardSet f(rng, n, 2 * n + 3);
    detail::Workspace& ws = f.ws;
    ws.q_chain_avx = avx;
    Matrix q = ws.Q;
    Matrix t = ws.T;
    std::vector<Index> inactive;
    for (Index i = 0; i < ws.m; ++i) inactive.push_back(i);
    for (Index step = 0; step < 6 * n; ++step) {
      const bool add = ws.k == 0 || (ws.k < n && rng.uniform() < 0.6);
      if (add) {
        const auto pick = static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(inactive.size())));
        const Index i = inactive[std::min(pick, inactive.size() - 1)];
        detail::project_row(ws, i);  // w = Qᵀ a_i, as hard_add computes it
        Vector w = ws.w;
        for (Index c = ws.k + 1; c < n; ++c) skipped += w[c] == 0.0 ? 1 : 0;
        rotated += std::max<Index>(n - 1 - ws.k, 0);
        const Index k = ws.k;
        if (!detail::hard_add(ws, i, /*update_r=*/false)) continue;  // dependent: nothing changed
        reference_add(q, w, n, k);
        t.col(k).head(k + 1) = w.head(k + 1);
        inactive.erase(std::find(inactive.begin(), inactive.end(), i));
      } else {
        const auto p = std::min(static_cast<Index>(rng.uniform(0.0, static_cast<double>(ws.k))), ws.k - 1);
        inactive.push_back(ws.active_row[static_cast<std::size_t>(p)]);
        reference_remove(q, t, n, ws.k, p);
        rotated += ws.k - 1 - p;
        detail::hard_remove(ws, p);
      }
      ASSERT_TRUE(same_factor(ws, q, t, step)) << "n " << n << (add ? ", after hard_add" : ", after hard_remove");
    }
  }
  EXPECT_GT(skipped, 20);
  EXPECT_GT(rotated, 5000);
}

TEST(LexlsSolverHardSet, UpdatesRotateQAsOneRotationAtATimeBitForBit) { check_updates_against_one_rotation_at_a_time(false); }

TEST(LexlsSolverHardSet, AvxUpdatesRotateQAsOneRotationAtATimeBitForBit) {
  if (!detail::q_chain_avx_available()) GTEST_SKIP() << "this CPU has no AVX: hard_add and hard_remove use SSE2 only";
  check_updates_against_one_rotation_at_a_time(true);
}

// solve_t (T x = rhs in place, T the hard set's upper triangle) is Eigen's triangular solve step
// for step: its bits for every size around the panel width of 8, with right-hand sides that hold
// exact zeros (skipped by both) and entries spread over 2^±30 (so that an order shows).
TEST(LexlsSolverHardSet, SolveTIsEigensTriangularSolveBitForBit) {
  Random rng(20261222);
  Index order_sensitive = 0;  // entries where a plain back substitution differs: the test can fail
  for (Index k = 1; k <= 58; ++k) {
    detail::Workspace ws;
    ws.reserve(k, 1, 1);
    ws.T.setZero();
    for (Index col = 0; col < k; ++col) {
      for (Index row = 0; row < col; ++row) ws.T(row, col) = rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-30.0, 30.0)));
      ws.T(col, col) = (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(0.5, 2.0);
    }
    for (int trial = 0; trial < 4; ++trial) {
      Vector rhs(ws.cap_n);
      for (Index i = 0; i < k; ++i) rhs[i] = rng.uniform() < 0.15 ? 0.0 : rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-30.0, 30.0)));
      Vector expected = rhs;
      ws.T.topLeftCorner(k, k).triangularView<Eigen::Upper>().solveInPlace(expected.head(k));
      Vector plain = rhs;
      for (Index i = k - 1; i >= 0; --i) {
        for (Index j = i + 1; j < k; ++j) plain[i] -= ws.T(i, j) * plain[j];
        plain[i] /= ws.T(i, i);
      }
      detail::solve_t(ws, k, rhs.data());
      for (Index i = 0; i < k; ++i) {
        ASSERT_TRUE(same_bits(expected[i], rhs[i])) << "k " << k << ", entry " << i << ": " << expected[i] << " vs " << rhs[i];
        order_sensitive += same_bits(plain[i], expected[i]) ? 0 : 1;
      }
    }
  }
  EXPECT_GT(order_sensitive, 500);
}

}  // namespace
}  // namespace crowdwalk::lexls
