// src/lexls/solver_factor: llt_lower_conditioned (cholesky_r's factorization of the normal
// equations) must give Eigen::LLT's factor bit for bit where it accepts, and the verdict of
// Eigen::LLT followed by the conditioning test (L's diagonal ratio above kNormalConditioning)
// everywhere, though it stops at the first pivot that decides a rejection (doc/solver.md,
// "Factorization updates").
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>

#include "crowdwalk/core/random.hpp"
#include "solver_factor.hpp"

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

}  // namespace
}  // namespace crowdwalk::lexls
