// src/lexls/solver_factor: llt_lower_conditioned (cholesky_r's factorization of the normal
// equations) must give Eigen::LLT's factor bit for bit where it accepts, and the verdict of
// Eigen::LLT followed by the conditioning test (L's diagonal ratio above kNormalConditioning)
// everywhere, though it stops at the first pivot that decides a rejection (doc/solver.md,
// "Factorization updates"). gram_leading_blocks_reject (cholesky_r's rejection from the leading
// diagonal blocks' Gram matrix alone) must see those blocks bit for bit as the whole rank update
// and the whole factorization compute them, and so reject only where the whole attempt rejects.
// downdate_columns (r_remove_row's rotations, four columns at once) must give R bit for bit as the
// rotations applied column by column.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/settings.hpp"
#include "solver_factor.hpp"
#include "solver_products.hpp"

namespace crowdwalk::lexls {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// G = Mᵀ M + ε² I of `rows` × `size` rows M of spread magnitudes (cholesky_r's Gram matrix),
// column `weak` (if ≥ 0) made nearly a combination of the columns before it, so that the pivot
// that fails the conditioning test can come at any position, early or late.
Matrix gram_of_rows(Random& rng, Index rows, Index size, Index weak, double closeness) {
  Matrix m(rows, size);
  for (Index i = 0; i < rows; ++i) {
    for (Index j = 0; j < size; ++j) m(i, j) = rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-8.0, 8.0)));
  }
  if (weak > 0) {
    m.col(weak) = closeness * m.col(weak);
    for (Index j = 0; j < weak; ++j) m.col(weak) += rng.normal() * m.col(j);
  }
  Matrix g = Matrix::Zero(size, size);
  g.diagonal().setConstant(1e-6);
  g.selfadjointView<Eigen::Lower>().rankUpdate(m.transpose());
  return g;
}

TEST(LexlsSolverFactor, NormalEquationsFactorIsEigensLltWithItsVerdict) {
  constexpr double kConditioning = 1e-4;  // detail::kNormalConditioning
  Random rng(20261223);
  Index accepted = 0, rejected = 0;
  for (Index size = 1; size <= 72; ++size) {
    for (int trial = 0; trial < 12; ++trial) {
      // Fewer rows than columns (rank deficient: held up by ε² alone), as many, and more; a weak
      // column anywhere, or none.
      const Index rows = std::max<Index>(1, size + static_cast<Index>(rng.uniform(-3.0, 6.0)));
      const Index weak = trial % 3 == 0 ? -1 : static_cast<Index>(rng.uniform(0.0, static_cast<double>(size)));
      const double closeness = std::ldexp(1.0, -static_cast<int>(rng.uniform(0.0, 30.0)));
      const Matrix g = gram_of_rows(rng, rows, size, weak, closeness);

      Matrix expected = g;
      Eigen::LLT<Eigen::Ref<Matrix>, Eigen::Lower> llt(expected);
      const auto diag = expected.diagonal().cwiseAbs();
      const bool expected_ok =
          llt.info() == Eigen::Success && diag.minCoeff() > kConditioning * diag.maxCoeff();

      Matrix actual = g;
      const bool ok = detail::llt_lower_conditioned(actual, kConditioning);
      ASSERT_EQ(ok, expected_ok) << "size " << size << " trial " << trial;
      (ok ? accepted : rejected) += 1;
      if (!ok) continue;
      for (Index j = 0; j < size; ++j) {
        for (Index i = j; i < size; ++i) {
          ASSERT_TRUE(same_bits(actual(i, j), expected(i, j))) << "size " << size << " L(" << i << ", " << j << ")";
        }
      }
    }
  }
  // Both verdicts are exercised, on both of Eigen's paths (unblocked below 32, blocked above).
  EXPECT_GT(accepted, 200);
  EXPECT_GT(rejected, 200);
}

// M(0:rows, 0:cols) of spread magnitudes with zero runs (a level's [A_W Z] before the rank
// update), some columns nearly combinations of the ones before them (so that some first blocks
// reject and some do not).
void fill_level_rows(Random& rng, Matrix& m, Index rows, Index cols) {
  for (Index j = 0; j < cols; ++j) {
    const double density = rng.uniform(0.3, 1.0);
    for (Index i = 0; i < rows; ++i) {
      m(i, j) = rng.uniform() < density ? rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-6.0, 6.0))) : 0.0;
    }
  }
  const Index weak = std::min<Index>(cols - 1, static_cast<Index>(rng.uniform(1.0, 12.0)));
  const double closeness = std::ldexp(1.0, -static_cast<int>(rng.uniform(0.0, 40.0)));
  m.col(weak).head(rows) *= closeness;
  for (Index j = 0; j < weak; ++j) m.col(weak).head(rows) += rng.normal() * m.col(j).head(rows);
}

TEST(LexlsSolverFactor, LeadingGramBlocksAreTheWholeRankUpdatesBitForBit) {
  if (!detail::kUnfusedMultiplyAdd) {
    GTEST_SKIP() << "a fused build (CROWDWALK_NATIVE on an FMA machine): Eigen's rank update rounds its blocks "
                    "by their place there, and gram_leading_blocks_reject's verdict is its leading blocks' own";
  }
  constexpr double kEps = 1e-8;
  Random rng(20261222);
  Index checked = 0;
  // The sizes a level has (r up to n = 88 in the shipped problems, above: 160 has 16-column
  // blocks) and depths across Eigen's blockings (below 48, to the 400-odd of its depth blocking
  // and beyond).
  for (Index cols = 32; cols <= 160; cols += (cols < 96 ? 1 : 16)) {
    for (const Index rows : {Index{1}, Index{7}, cols / 2, cols - 1, cols, cols + 5, 2 * cols, Index{47}, Index{48},
                             Index{399}, Index{401}, Index{650}}) {
      Matrix m(rows, cols);
      fill_level_rows(rng, m, rows, cols);
      Matrix whole = Matrix::Zero(cols, cols);
      whole.diagonal().setConstant(kEps * kEps);
      whole.selfadjointView<Eigen::Lower>().rankUpdate(m.transpose());
      const Index b = std::min<Index>(std::max<Index>((cols / 8 / 16) * 16, 8), 128);  // Eigen's first block
      for (Index c = b; c < cols; c *= 2) {  // the leading parts gram_leading_blocks_reject forms
        Matrix head = Matrix::Zero(c, c);
        head.diagonal().setConstant(kEps * kEps);
        head.selfadjointView<Eigen::Lower>().rankUpdate(m.leftCols(c).transpose());
        for (Index j = 0; j < c; ++j) {
          for (Index i = j; i < c; ++i) {
            ASSERT_TRUE(same_bits(head(i, j), whole(i, j))) << "cols " << cols << " rows " << rows << " c " << c << " G(" << i << ", " << j << ")";
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 2000);
}

// The blocked factorization's leading c × c part (c a multiple of the block) from G(0:c, 0:c)
// alone is the whole factorization's, bit for bit.
TEST(LexlsSolverFactor, LeadingBlocksOfTheBlockedLltAreTheSameFromTheirOwnGram) {
  if (!detail::kUnfusedMultiplyAdd) {
    GTEST_SKIP() << "a fused build (CROWDWALK_NATIVE on an FMA machine): Eigen's blocked LLT rounds its blocks "
                    "by their place there, and gram_leading_blocks_reject's verdict is its leading blocks' own";
  }
  Random rng(20261226);
  Index checked = 0;
  for (Index size = 32; size <= 160; size += (size < 96 ? 1 : 16)) {
    for (int trial = 0; trial < 3; ++trial) {
      const Index rows = size + static_cast<Index>(rng.uniform(0.0, 2.0 * static_cast<double>(size)));
      const Matrix g = gram_of_rows(rng, rows, size, -1, 1.0);  // positive definite: no block stops
      const Index b = std::min<Index>(std::max<Index>((size / 8 / 16) * 16, 8), 128);
      Matrix whole = g;
      ASSERT_TRUE(detail::llt_leading_blocks_pass(whole, b, 0.0)) << "size " << size;
      for (Index c = b; c < size; c *= 2) {
        Matrix head = g.topLeftCorner(c, c);
        ASSERT_TRUE(detail::llt_leading_blocks_pass(head, b, 0.0));
        for (Index j = 0; j < c; ++j) {
          for (Index i = j; i < c; ++i) {
            ASSERT_TRUE(same_bits(head(i, j), whole(i, j))) << "size " << size << " c " << c << " L(" << i << ", " << j << ")";
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(LexlsSolverFactor, LeadingBlocksRejectOnlyWhereTheWholeAttemptRejects) {
  Random rng(20261224);
  Settings settings;
  Index early = 0, passed_on = 0;
  for (Index cols = 24; cols <= 72; ++cols) {
    for (int trial = 0; trial < 10; ++trial) {
      const Index rows = cols + static_cast<Index>(rng.uniform(0.0, static_cast<double>(cols)));
      detail::Workspace ws;
      ws.reserve(cols, rows, 1);
      ws.settings = &settings;
      ws.n = cols;
      ws.m = rows;
      ws.eps = 1e-8;
      fill_level_rows(rng, ws.M, rows, cols);
      const bool likely = trial % 2 == 0;  // the prefixes doubled, or the first block alone
      const bool rejects_early = detail::gram_leading_blocks_reject(ws, rows, cols, likely);
      Matrix whole = Matrix::Zero(cols, cols);
      whole.diagonal().setConstant(ws.eps * ws.eps);
      whole.selfadjointView<Eigen::Lower>().rankUpdate(ws.M.topLeftCorner(rows, cols).transpose());
      const bool whole_accepts = detail::llt_lower_conditioned(whole, detail::kNormalConditioning);
      if (cols < 32) {
        ASSERT_FALSE(rejects_early) << "unblocked sizes are left to the whole attempt";
        continue;
      }
      if (rejects_early) {
        ASSERT_FALSE(whole_accepts) << "cols " << cols << " trial " << trial;
        ++early;
      } else {
        ++passed_on;
      }
    }
  }
  // Both outcomes of the early test are exercised.
  EXPECT_GT(early, 50);
  EXPECT_GT(passed_on, 50);
}

// Magnitudes spread over 2^±12, so that a change of the order of operations shows in the bits.
double spread(Random& rng) { return rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-12.0, 12.0))); }

// An upper triangle with some zeros above the diagonal (+0 and −0), below it and beyond it
// garbage the kernel must not touch.
void random_triangle(Random& rng, Matrix& r, Index size) {
  for (Index col = 0; col < r.cols(); ++col) {
    for (Index row = 0; row < r.rows(); ++row) r(row, col) = spread(rng);
  }
  for (Index c = 0; c < size; ++c) {
    r(c, c) = std::abs(r(c, c)) + 1e-3;
    for (Index col = c + 1; col < size; ++col) {
      if (rng.uniform() < 0.15) r(c, col) = rng.uniform() < 0.5 ? 0.0 : -0.0;
    }
  }
}

// r_remove_row's rotations (cosines μ, sines γ), column by column: column j from 0 in the carried
// entry by rotations j … 0 (the arithmetic downdate_columns must keep).
void downdate_one_column_at_a_time(Matrix& r, const Vector& mu, const Vector& gamma, Index size) {
  for (Index j = 0; j < size; ++j) {
    double x = 0.0;
    for (Index c = j; c >= 0; --c) {
      const double t = mu[c] * x + gamma[c] * r(c, j);
      r(c, j) = mu[c] * r(c, j) - gamma[c] * x;
      x = t;
    }
  }
}

TEST(LexlsSolverFactor, DowndateIsTheColumnByColumnRotationsBitForBit) {
  Random rng(20261224);
  for (Index size = 1; size <= 70; ++size) {
    for (int trial = 0; trial < 4; ++trial) {
      const Index ld = size + 5;
      Matrix r(ld, ld);
      random_triangle(rng, r, size);
      Vector mu(size), gamma(size);
      for (Index c = 0; c < size; ++c) {
        const double angle = rng.uniform(-3.14159, 3.14159);
        mu[c] = std::abs(std::cos(angle));
        gamma[c] = rng.uniform() < 0.1 ? 0.0 : std::sin(angle);  // γ = 0: a rotation that changes nothing
      }
      Matrix expected = r;
      downdate_one_column_at_a_time(expected, mu, gamma, size);
      detail::downdate_columns(r.data(), ld, mu.data(), gamma.data(), size);
      for (Index col = 0; col < ld; ++col) {
        for (Index c = 0; c < ld; ++c) {
          ASSERT_TRUE(same_bits(r(c, col), expected(c, col)))
              << "size " << size << ": R(" << c << ", " << col << ") " << r(c, col) << " vs " << expected(c, col);
        }
      }
    }
  }
}

}  // namespace
}  // namespace crowdwalk::lexls
