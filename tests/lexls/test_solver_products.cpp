// src/lexls/solver_products: the products over a row's nonzero packets and over single-variable
// rows and blocks give Eigen's dense products bit for bit (the answers of the level-by-level
// method and of the dual path depend on it: doc/solver.md, "Products over a row's nonzero
// packets" and "Checks").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"
#include "solver_products.hpp"
#include "solver_simd.hpp"

namespace crowdwalk::lexls {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A value whose magnitude spans 2^-30 .. 2^30, so that the order of a sum shows in its last bits.
double spread(Random& rng) { return rng.normal() * std::ldexp(1.0, static_cast<int>(rng.uniform(-30.0, 30.0))); }

// m × n rows of the MPC's kind: runs of zeros (whole packets and single entries), some −0.
Hierarchy sparse_rows(Random& rng, Index n, Index m) {
  const std::vector<Index> sizes{m};
  Hierarchy h(n, sizes);
  for (Index i = 0; i < m; ++i) {
    const double density = rng.uniform();
    for (Index j = 0; j < n; ++j) {
      const double u = rng.uniform();
      h.A(i, j) = u < density ? spread(rng) : (u < density + 0.05 ? -0.0 : 0.0);
    }
  }
  return h;
}

struct Fixture {
  Hierarchy h;
  detail::Workspace ws;
  Fixture(Random& rng, Index n, Index m) : h(sparse_rows(rng, n, m)) {
    ws.reserve(n, m, 1);
    ws.h = &h;
    ws.n = n;
    ws.m = m;
    ws.packets_ready = false;
  }
};

// About 40 % of the rows made single-variable (their other entries ±0), flagged as prepare_rows
// would; returns how many.
Index make_single_variable_rows(Random& rng, Fixture& f) {
  const Index n = f.ws.n;
  Index single = 0;
  for (Index i = 0; i < f.ws.m; ++i) {
    f.ws.simple_var[static_cast<std::size_t>(i)] = -1;
    if (rng.uniform() < 0.4) {
      const auto j = std::min<Index>(n - 1, static_cast<Index>(rng.uniform() * static_cast<double>(n)));
      for (Index q = 0; q < n; ++q) f.h.A(i, q) = rng.uniform() < 0.1 ? -0.0 : 0.0;
      f.h.A(i, j) = spread(rng);
      f.ws.simple_var[static_cast<std::size_t>(i)] = j;
      f.ws.simple_coef[i] = f.h.A(i, j);
      ++single;
    }
  }
  return single;
}

constexpr Index kSizes[] = {1, 2, 3, 4, 5, 7, 8, 9, 13, 16, 17, 40, 41, 58, 131};  // 131: 65 packets, past one 64-bit word of index_packets' set

TEST(LexlsSolverProducts, RowsTimesIsEigensProductBitForBit) {
  Random rng(20261221);
  Index order_sensitive = 0;  // rows where a plain left-to-right sum differs: the test can fail
  for (const Index n : kSizes) {
    for (const Index m : kSizes) {
      Fixture f(rng, n, m);
      Vector v(f.ws.cap_n);
      for (Index j = 0; j < n; ++j) v[j] = spread(rng);
      Vector expected(m);
      Vector got(f.ws.cap_m);
      for (Index count = 0; count <= m; ++count) {
        expected.head(count).noalias() = f.h.A.topRows(count) * v.head(n);
        got.setConstant(std::nan(""));
        detail::rows_times(f.ws, count, v, got);
        for (Index i = 0; i < count; ++i) {
          ASSERT_TRUE(same_bits(expected[i], got[i]))
              << "n " << n << ", m " << m << ", count " << count << ", row " << i << ": " << expected[i] << " vs "
              << got[i];
          double plain = 0.0;
          for (Index j = 0; j < n; ++j) plain += f.h.A(i, j) * v[j];
          order_sensitive += same_bits(plain, expected[i]) ? 0 : 1;
        }
      }
    }
  }
  EXPECT_GT(order_sensitive, 1000);
}

// A block's packets go as runs of consecutive packets (index_packets): runs that cross the 64
// packets of a word of its bit set, that end at the last full packet, that are one packet long,
// and rows of one block with different runs (the controller's prefixes of the x and of the y
// columns), against Eigen's product.
TEST(LexlsSolverProducts, RowsTimesOverRunsOfPacketsIsEigensProductBitForBit) {
  Random rng(20261223);
  const Index n = 135;  // 67 full packets (two words), and one column past them
  const std::vector<std::pair<Index, Index>> spans{{120, 135}, {0, 2}, {2, 130}, {126, 134}, {60, 70},
                                                   {4, 6},     {8, 10}, {0, 135}, {64, 66}, {127, 129}};
  const auto m = static_cast<Index>(spans.size());
  Fixture f(rng, n, m);
  for (Index i = 0; i < m; ++i) {
    for (Index j = 0; j < n; ++j) f.h.A(i, j) = 0.0;
    for (Index j = spans[static_cast<std::size_t>(i)].first; j < spans[static_cast<std::size_t>(i)].second; ++j) {
      f.h.A(i, j) = spread(rng);
    }
  }
  Vector v(f.ws.cap_n);
  for (Index j = 0; j < n; ++j) v[j] = spread(rng);
  Vector expected(m), got(f.ws.cap_m);
  for (Index count = 0; count <= m; ++count) {
    expected.head(count).noalias() = f.h.A.topRows(count) * v.head(n);
    got.setConstant(std::nan(""));
    detail::rows_times(f.ws, count, v, got);
    for (Index i = 0; i < count; ++i) {
      ASSERT_TRUE(same_bits(expected[i], got[i])) << "count " << count << ", row " << i;
    }
  }
}

TEST(LexlsSolverProducts, RowsTimesWithANonFiniteVectorIsEigens) {
  Random rng(7);
  Fixture f(rng, 9, 6);
  Vector v = Vector::Zero(f.ws.cap_n);
  v[3] = std::numeric_limits<double>::infinity();
  Vector expected(6), got(f.ws.cap_m);
  expected.noalias() = f.h.A * v.head(9);
  detail::rows_times(f.ws, 6, v, got);
  for (Index i = 0; i < 6; ++i) EXPECT_EQ(std::isnan(expected[i]), std::isnan(got[i])) << "row " << i;
}

// Both kernels (SSE2; AVX, two columns a 256-bit value, where the CPU has it) against Eigen's
// product: n = 1 … 40 (every remainder of the AVX kernel's 16-column steps, with and without the
// odd column), 58 and 131; rows with zero packets and −0s.
TEST(LexlsSolverProducts, QTransposeTimesRowIsEigensProductBitForBit) {
  std::vector<Index> sizes{58, 131};
  for (Index n = 1; n <= 40; ++n) sizes.push_back(n);
  std::vector<bool> kernels{false};
  if (detail::cpu_has_avx()) kernels.push_back(true);
  for (const bool avx : kernels) {
    Random rng(20261222);
    Index order_sensitive = 0;  // columns where a plain left-to-right sum differs: the test can fail
    for (const Index n : sizes) {
      for (const Index m : {Index{1}, Index{6}}) {
        Fixture f(rng, n, m);
        for (Index r = 0; r < n; ++r) {
          for (Index c = 0; c < n; ++c) f.ws.Q(r, c) = spread(rng);
        }
        Vector expected(n), got(f.ws.cap_n);
        for (Index i = 0; i < m; ++i) {
          expected.noalias() = f.ws.Q.topLeftCorner(n, n).transpose() * f.h.A.row(i).transpose();
          got.setConstant(std::nan(""));
          detail::q_transpose_times_row(f.ws, i, got, avx);
          for (Index c = 0; c < n; ++c) {
            ASSERT_TRUE(same_bits(expected[c], got[c]))
                << (avx ? "AVX" : "SSE2") << ", n " << n << ", row " << i << ", column " << c;
            double plain = 0.0;
            for (Index j = 0; j < n; ++j) plain += f.ws.Q(j, c) * f.h.A(i, j);
            order_sensitive += same_bits(plain, expected[c]) ? 0 : 1;
          }
        }
      }
    }
    EXPECT_GT(order_sensitive, 500) << (avx ? "AVX" : "SSE2");
  }
}

// Yᵀ g over the first `count` columns of Q, with the entries a previous call kept: Eigen's product
// of each count bit for bit, the kept entries included.
TEST(LexlsSolverProducts, QColumnsTimesKeepsWhatEigenWouldRecompute) {
  Random rng(20261223);
  for (const Index n : kSizes) {
    Fixture f(rng, n, 1);
    for (Index r = 0; r < n; ++r) {
      for (Index c = 0; c < n; ++c) f.ws.Q(r, c) = spread(rng);
    }
    Vector v(f.ws.cap_n);
    for (Index j = 0; j < n; ++j) v[j] = spread(rng);
    for (Index count = 0; count <= n; ++count) {
      Vector out = Vector::Constant(f.ws.cap_n, std::nan(""));
      const Index kept = detail::q_columns_times(f.ws, 0, count, v, out);
      ASSERT_LE(kept, count);
      for (Index later = std::max(kept, Index{1}); later <= n; ++later) {
        Vector expected(later);
        expected.noalias() = f.ws.Q.leftCols(later).topRows(n).transpose() * v.head(n);
        Vector again = out;
        detail::q_columns_times(f.ws, kept, later, v, again);
        for (Index c = 0; c < later; ++c) {
          ASSERT_TRUE(same_bits(expected[c], again[c]))
              << "n " << n << ", kept " << kept << " of " << count << ", then " << later << ", column " << c;
        }
      }
    }
  }
}

// The packet index is of the hierarchy the workspace holds at the product: a new one (start())
// is indexed again.
TEST(LexlsSolverProducts, StartIndexesANewHierarchy) {
  Random rng(11);
  Fixture f(rng, 8, 8);
  Vector v(f.ws.cap_n);
  for (Index j = 0; j < 8; ++j) v[j] = spread(rng);
  Vector got(f.ws.cap_m), expected(8);
  detail::rows_times(f.ws, 8, v, got);
  Hierarchy other = sparse_rows(rng, 8, 8);
  f.ws.h = &other;
  f.ws.start(nullptr);
  detail::rows_times(f.ws, 8, v, got);
  expected.noalias() = other.A * v.head(8);
  for (Index i = 0; i < 8; ++i) EXPECT_TRUE(same_bits(expected[i], got[i])) << "row " << i;
}

// The dual path's products: single-variable rows (some of them with a −0 or a zero coefficient's
// neighbours) between runs of general rows of every length, split at every [begin, end), against
// Eigen's product of the whole rows.
TEST(LexlsSolverProducts, BlocksTimesIsEigensProductBitForBit) {
  if (!detail::kUnfusedMultiplyAdd) {
    GTEST_SKIP() << "a fused build (CROWDWALK_NATIVE on an FMA machine): Eigen's row-major product finishes its "
                    "last rows by half packets there, so a row's bits move with its block (solver_products.hpp)";
  }
  Random rng(20261222);
  Index single = 0;
  for (const Index n : kSizes) {
    for (const Index m : kSizes) {
      Fixture f(rng, n, m);
      single += make_single_variable_rows(rng, f);
      Vector v(f.ws.cap_n);
      for (Index j = 0; j < n; ++j) v[j] = spread(rng);
      Vector expected(m);
      expected.noalias() = f.h.A * v.head(n);
      std::vector<detail::RowBlock> blocks(static_cast<std::size_t>(m));
      for (Index begin = 0; begin < m; ++begin) {
        for (Index end = begin + 1; end <= m; end += 1 + end / 8) {
          const Index count = detail::index_row_blocks(f.ws, begin, end, blocks, 0);
          Vector got = Vector::Constant(m, std::nan(""));
          detail::blocks_times(f.ws, std::span<const detail::RowBlock>(blocks).first(static_cast<std::size_t>(count)), v,
                               got);
          for (Index i = begin; i < end; ++i) {
            ASSERT_TRUE(same_bits(expected[i], got[i]) || (end - begin == 1 && f.ws.simple_var[static_cast<std::size_t>(i)] < 0))
                << "n " << n << ", m " << m << ", rows [" << begin << ", " << end << "), row " << i << ": "
                << expected[i] << " vs " << got[i];
          }
        }
      }
    }
  }
  EXPECT_GT(single, 1000);
}

// Each row's nonzeros (columns increasing) as dual_gram gathers them, in rows of n entries; a
// fraction `dense` of the rows not gathered (nz = -1).
struct Gathered {
  std::vector<Index> cols;
  std::vector<double> vals;
  std::vector<Index> nz;
  Gathered(Random& rng, const Hierarchy& h, double dense) {
    const Index m = h.num_rows(), n = h.num_variables();
    cols.resize(static_cast<std::size_t>(m * n));
    vals.resize(static_cast<std::size_t>(m * n));
    nz.resize(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i) {
      Index& count = nz[static_cast<std::size_t>(i)];
      count = rng.uniform() < dense ? -1 : 0;
      for (Index j = 0; j < n && count >= 0; ++j) {
        if (h.A(i, j) == 0.0) continue;
        cols[static_cast<std::size_t>(i * n + count)] = j;
        vals[static_cast<std::size_t>(i * n + count)] = h.A(i, j);
        ++count;
      }
    }
  }
};

// The dual path's A_Pᵀ v from the rows' gathered nonzeros (the scatter), against Eigen's dense
// product of the same rows: every bit, with single-variable rows, −0 entries, rows left to their
// dense entries (nz < 0), and any first row and row count (from 128 rows on it is Eigen's own).
TEST(LexlsSolverProducts, TransposeTimesGatheredIsEigensProductBitForBit) {
  Random rng(20261223);
  Index order_sensitive = 0;  // entries where the rows summed last to first differ: the test can fail
  Index scattered = 0;
  for (const Index n : kSizes) {
    for (const Index m : kSizes) {
      Fixture f(rng, n, m);
      make_single_variable_rows(rng, f);
      const Gathered g(rng, f.h, 0.2);
      const auto& [cols, vals, nz] = g;
      Vector v(m);
      for (Index i = 0; i < m; ++i) v[i] = spread(rng);
      for (Index begin = 0; begin < m; begin += 1 + begin / 4) {
        for (Index count = 1; begin + count <= m; count += 1 + count / 8) {
          const auto at = static_cast<std::size_t>(begin);
          const detail::GatheredRows rows{cols.data() + at * static_cast<std::size_t>(n),
                                          vals.data() + at * static_cast<std::size_t>(n), n, nz.data() + at};
          const Vector expected = f.h.A.middleRows(begin, count).transpose() * v.segment(begin, count);
          Vector got = Vector::Constant(f.ws.cap_n, std::nan(""));
          detail::transpose_times_gathered(f.ws, begin, count, rows, v.data() + begin, got);
          for (Index j = 0; j < n; ++j) {
            ASSERT_TRUE(same_bits(expected[j], got[j]))
                << "n " << n << ", m " << m << ", rows [" << begin << ", " << begin + count << "), entry " << j
                << ": " << expected[j] << " vs " << got[j];
            double reversed = 0.0;
            for (Index r = count - 1; r >= 0; --r) reversed += f.h.A(begin + r, j) * v[begin + r];
            order_sensitive += same_bits(reversed, expected[j]) ? 0 : 1;
          }
          scattered += count < 128 && n >= 2 ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(order_sensitive, 1000);
  EXPECT_GT(scattered, 1000);
}

TEST(LexlsSolverProducts, TransposeTimesGatheredWithANonFiniteVectorIsEigens) {
  Random rng(8);
  Fixture f(rng, 9, 6);
  for (Index i = 0; i < 6; ++i) f.ws.simple_var[static_cast<std::size_t>(i)] = -1;
  for (Index j = 0; j < 9; ++j) f.h.A(2, j) = j == 4 ? 1.5 : 0.0;  // a single-variable row
  f.ws.simple_var[2] = 4;
  f.ws.simple_coef[2] = 1.5;
  Gathered g(rng, f.h, 0.0);
  Vector v = Vector::Zero(6);
  v[2] = std::numeric_limits<double>::infinity();  // 0 × ∞: NaN in every entry of Eigen's product
  const Vector expected = f.h.A.transpose() * v;
  Vector got(f.ws.cap_n);
  detail::transpose_times_gathered(f.ws, 0, 6, detail::GatheredRows{g.cols.data(), g.vals.data(), 9, g.nz.data()},
                                   v.data(), got);
  for (Index j = 0; j < 9; ++j) {
    EXPECT_EQ(std::isnan(expected[j]), j != 4) << "entry " << j;  // 1.5 × ∞ there
    EXPECT_TRUE(same_bits(expected[j], got[j]) || (std::isnan(expected[j]) && std::isnan(got[j]))) << "entry " << j;
  }
}

// row_norm (prepare_rows's ‖a_i‖) against Eigen's norm of the same row of a RowMatrix, for every
// n from 1 to 90 (odd n: rows at both SIMD alignments; n < 4: Eigen's own norm): rows of planted
// zero packets and −0s, magnitudes 2^-30..2^30 so that the order of the sum shows, squares that
// underflow (1e-170) or overflow (1e160), and non-finite entries.
TEST(LexlsSolverProducts, RowNormIsEigensNormBitForBit) {
  Random rng(20261222);
  Index order_sensitive = 0;  // rows where a plain left-to-right sum of the squares differs
  for (Index n = 1; n <= 90; ++n) {
    Hierarchy h = sparse_rows(rng, n, 24);
    for (Index i = 0; i < 24; ++i) {
      const auto packets = (n + 1) / 2;
      if (i % 3 == 0) {  // whole packets of zeros, as the controller's rows have
        for (Index p = 0; p < packets; ++p) {
          if (rng.uniform() < 0.5) {
            for (Index j = 2 * p; j < std::min(n, 2 * p + 2); ++j) h.A(i, j) = rng.uniform() < 0.2 ? -0.0 : 0.0;
          }
        }
      }
      const auto j = std::min<Index>(n - 1, static_cast<Index>(rng.uniform() * static_cast<double>(n)));
      if (i == 20) h.A(i, j) = 1e-170 * spread(rng);
      if (i == 21) h.A(i, j) = 1e160;
      if (i == 22) h.A(i, j) = std::numeric_limits<double>::infinity();
      if (i == 23) h.A(i, j) = std::nan("");
    }
    const detail::NormShape shape(n);
    for (Index i = 0; i < 24; ++i) {
      const double expected = h.A.row(i).norm();
      const double got = detail::row_norm(h.A.row(i).data(), shape);
      ASSERT_TRUE(same_bits(expected, got) || (std::isnan(expected) && std::isnan(got)))
          << "n " << n << ", row " << i << ": " << expected << " vs " << got;
      double plain = 0.0;
      for (Index q = 0; q < n; ++q) plain += h.A(i, q) * h.A(i, q);
      order_sensitive += same_bits(std::sqrt(plain), expected) ? 0 : 1;
    }
  }
  EXPECT_GT(order_sensitive, 200);
}

// colmajor_times against Eigen's own column-major product of the same block (the kernel of
// `out.noalias() = A * x`, `+=`, `-=` and `+= α (A x)`), bit for bit: every size from 1 to 130 rows
// (every remainder of the 16-, 4- and 2-row steps) and 0 to 130 columns (from 128 on, Eigen sums
// blocks of 16 columns apart), A a block of a larger matrix (a stride past its rows), planted
// zeros and −0s in A, x and out (a −0 where the sum is ±0 shows how the accumulators start and
// how c α is added), magnitudes 2^-30..2^30 so that any other order of the sums shows. `kernel`:
// the SSE2 instance, the AVX one, or colmajor_times's dispatch (which also takes one row: Eigen's
// dot product).
enum class Kernel { kSse2, kAvx, kDispatch };

double planted(Random& rng) {
  const double u = rng.uniform();
  return u < 0.12 ? 0.0 : (u < 0.24 ? -0.0 : spread(rng));
}

// Planted values drawn once: A is a block of `big` (its stride past the block's rows), x and
// out's start segments of `pool` at random offsets.
struct ColMajorPool {
  Matrix big;
  Vector pool;
  ColMajorPool(Random& rng, Index stride, Index cols) : big(stride, cols), pool(4096) {
    for (Index j = 0; j < cols; ++j)
      for (Index i = 0; i < stride; ++i) big(i, j) = planted(rng);
    for (Index i = 0; i < pool.size(); ++i) pool[i] = planted(rng);
  }
};

// Returns the entries whose sum over the columns in reverse order differs from Eigen's (the
// order is tested there), −1 at the first entry not bitwise Eigen's.
Index check_colmajor_times(Kernel kernel, Random& rng, const ColMajorPool& p, Index rows, Index cols, int mode) {
  const Index top = static_cast<Index>(rng.uniform(0.0, static_cast<double>(p.big.rows() - rows)));
  const auto a = p.big.block(top, 0, rows, cols);
  const auto segment = [&](Index size) {
    return p.pool.segment(static_cast<Index>(rng.uniform(0.0, static_cast<double>(p.pool.size() - size))), size);
  };
  const Vector x = segment(cols), start = segment(rows);
  constexpr double kAlpha = 0.75;
  Vector expected = start;
  if (mode == 0) expected.noalias() = a * x;
  if (mode == 1) expected.noalias() += a * x;
  if (mode == 2) expected.noalias() -= a * x;
  if (mode == 3) expected.noalias() += kAlpha * (a * x);
  const double alpha = mode == 2 ? -1.0 : (mode == 3 ? kAlpha : 1.0);
  const detail::ColMajorView view{a.data(), rows, cols, p.big.outerStride()};
  Vector got = start;
  if (mode == 0) {
    EXPECT_EQ(kernel, Kernel::kDispatch);
    detail::colmajor_times_assign(view, x.data(), got.data());
  } else if (kernel == Kernel::kSse2) {
    detail::colmajor_times_sse2(view, x.data(), alpha, got.data());
  } else if (kernel == Kernel::kAvx) {
    detail::colmajor_times_avx(view, x.data(), alpha, got.data());
  } else {
    detail::colmajor_times(view, x.data(), alpha, got.data());
  }
  Index order_sensitive = 0;
  for (Index i = 0; i < rows; ++i) {
    EXPECT_TRUE(same_bits(expected[i], got[i])) << rows << " × " << cols << " (stride " << p.big.outerStride()
                                                << "), mode " << mode << ", entry " << i << ": " << expected[i]
                                                << " vs " << got[i];
    if (!same_bits(expected[i], got[i])) return -1;
    if (mode != 1) continue;
    double reversed = 0.0;
    for (Index j = cols - 1; j >= 0; --j) reversed += a(i, j) * x[j];
    order_sensitive += same_bits(start[i] + reversed, expected[i]) ? 0 : 1;
  }
  return order_sensitive;
}

void check_colmajor_times_sizes(Kernel kernel) {
  Random rng(kernel == Kernel::kAvx ? 20261224 : 20261225);
  const ColMajorPool p(rng, 140, 130);
  Index order_sensitive = 0;
  for (Index rows = kernel == Kernel::kDispatch ? 1 : 2; rows <= 130; ++rows) {
    for (Index cols = 0; cols <= 130; ++cols) {
      const int mode = kernel == Kernel::kDispatch ? static_cast<int>((rows + cols) % 4) : 1 + static_cast<int>((rows + cols) % 3);
      const Index got = check_colmajor_times(kernel, rng, p, rows, cols, mode);
      ASSERT_GE(got, 0);
      order_sensitive += got;
    }
  }
  // A column stride of 4000 doubles or more: Eigen's blocks of 4 columns from 128 on.
  const ColMajorPool wide(rng, 4001, 200);
  for (const Index cols : {127, 128, 130, 200})
    for (const int mode : {1, 2}) ASSERT_GE(check_colmajor_times(kernel, rng, wide, 37, cols, mode), 0);
  EXPECT_GT(order_sensitive, 10000);
}

// The instances only where colmajor_times uses them: where products and sums may be fused
// (-march=native on an FMA machine) it is Eigen's own product, and the dispatch is checked alone.
TEST(LexlsSolverProducts, ColMajorTimesIsEigensProductBitForBit) {
  if (detail::kUnfusedMultiplyAdd) check_colmajor_times_sizes(Kernel::kSse2);
  check_colmajor_times_sizes(Kernel::kDispatch);
}

TEST(LexlsSolverProducts, AvxColMajorTimesIsEigensProductBitForBit) {
  if (!detail::cpu_has_avx()) GTEST_SKIP() << "this CPU has no AVX: colmajor_times uses SSE2 only";
  if (!detail::kUnfusedMultiplyAdd) GTEST_SKIP() << "a fused build: colmajor_times is Eigen's own product";
  check_colmajor_times_sizes(Kernel::kAvx);
}

// transpose_times_gathered where it takes the dense product (nothing gathered): Aᵀ of rows of the
// row-major A as colmajor_times's matrix, bitwise Eigen's `A.middleRows(begin, count).transpose() * v`.
TEST(LexlsSolverProducts, TransposeTimesDenseIsEigensProductBitForBit) {
  Random rng(20261226);
  for (const Index n : {1, 2, 3, 5, 16, 17, 40, 41}) {
    for (const Index m : {1, 2, 7, 40, 130}) {
      Fixture f(rng, n, m);
      for (Index i = 0; i < m; ++i) f.ws.simple_var[static_cast<std::size_t>(i)] = -1;
      Vector v(m);
      for (Index i = 0; i < m; ++i) v[i] = planted(rng);
      for (Index begin = 0; begin <= m; begin += 1 + begin / 2) {
        for (Index count = 0; begin + count <= m; count += 1 + count / 3) {
          const Vector expected = f.h.A.middleRows(begin, count).transpose() * v.segment(begin, count);
          Vector got = Vector::Constant(f.ws.cap_n, std::nan(""));
          detail::transpose_times_gathered(f.ws, begin, count, detail::GatheredRows{}, v.data() + begin, got);
          for (Index j = 0; j < n; ++j)
            ASSERT_TRUE(same_bits(expected[j], got[j])) << "n " << n << ", rows [" << begin << ", " << begin + count
                                                        << "), entry " << j << ": " << expected[j] << " vs " << got[j];
        }
      }
    }
  }
}

}  // namespace
}  // namespace crowdwalk::lexls
