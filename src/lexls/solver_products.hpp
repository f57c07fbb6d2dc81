// Matrix-vector products with A that skip its known zeros and round exactly as Eigen's dense
// product does (doc/solver.md, "Products over a row's nonzero packets" and "Checks"). Two ways,
// each where its indexing pays:
// - by SIMD packets (index_packets, rows_times, q_transpose_times_row): the level-by-level
//   method's dy = A dx at every step and w = Qᵀ a of a row joining the hard set; its index (A's
//   nonzero packets, found once an attempt) is a pass over A, repaid by the many steps.
// - by single-variable rows (index_row_blocks, blocks_times): the dual path's few full products
//   A x a solve; its index is a pass over the rows' single-variable flags (prepare_rows').
//
// Eigen's row-major matrix-vector product (general_matrix_vector_product<RowMajor>) computes each
// row but the last of an odd row count as one SIMD accumulator over the packets of P consecutive
// columns from column 0 (P = Eigen's packet size for double), then the sum of its lanes (predux),
// then the columns past the last full packet one by one. A packet of zeros changes no lane: a lane
// starts at +0 and is never −0 (+0 + (±0) = +0, and an exact cancellation gives +0), so adding
// 0 · v_j = ±0 to it is exact, for finite v. Skipping those packets therefore gives Eigen's
// result bit for bit; the last row of an odd count (which Eigen finishes with half packets on
// wider SIMD) and a product of one row (Eigen's dot product) are left to Eigen itself.
//
// Also a row's norm in Eigen's order (row_norm, prepare_rows's), its loop bounds found once a solve.
#pragma once

#include <span>

#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

// Indexes the packets of A's rows [0, m) that hold a nonzero (Workspace::packet_index).
void index_packets(Workspace& ws);

// out[0, count) = A[0, count) v (v: n entries), bitwise Eigen's
// `out.head(count).noalias() = A.topRows(count) * v.head(n)`. v must be finite.
void rows_times(Workspace& ws, Index count, const Vector& v, Vector& out);

// out[0, n) = Q(0:n, 0:n)ᵀ a_i, bitwise Eigen's product of the transposed block with the row:
// with AVX where cpu_has_avx(), 16 columns of Q a step over a_i's nonzero packets, two columns a
// 256-bit value (each half one column's SSE2 accumulator, as Eigen sums it), else four columns a
// step with SSE2; the same bits (doc/solver.md, "Products over a row's nonzero packets").
void q_transpose_times_row(Workspace& ws, Index i, Vector& out);
// The same with the AVX kernel allowed where `avx` (taken where cpu_has_avx() too), the SSE2 one
// otherwise (for the tests and the kernels' A/B).
void q_transpose_times_row(Workspace& ws, Index i, Vector& out, bool avx);

// out[first, count) of Q(0:n, 0:count)ᵀ v (v: n entries, Q finite), bitwise what Eigen's
// `out.head(count).noalias() = Q.leftCols(count).topRows(n).transpose() * v.head(n)` puts there;
// out[0, first) is left as it is. Returns the entries of [0, count) that Eigen computes as it
// would for any larger count (all but the last of an odd count, none of a count of 1), i.e.
// those a later call with the same columns and v may keep as `first`.
Index q_columns_times(Workspace& ws, Index first, Index count, const Vector& v, Vector& out);

// A run of rows for blocks_times: a single-variable row `from` (stop = −1), or the rows
// [from, stop), none of them single-variable but possibly one neighbour (see index_row_blocks).
struct RowBlock {
  Index from = 0;
  Index stop = -1;
};

// Writes the rows [begin, end) as RowBlocks from blocks[at] on and returns the end: each
// single-variable row alone, each run of other rows as one block. A run of one row would be
// Eigen's dot product (another order of the sum than its matrix-vector product's), so it takes
// a single-variable neighbour along.
Index index_row_blocks(const Workspace& ws, Index begin, Index end, std::span<RowBlock> blocks, Index at);

// out = A v on the rows of `blocks` (v: n entries, finite): a single-variable row i as its one
// product, out_i = 0 + c_i v_sv, the bits the dense row gives (its other products add ±0 to sums
// that start from +0, so the sum is c_i v_sv, or +0 where that is ±0), and each block of other
// rows by one Eigen matrix-vector product. Eigen's row-major product computes a row the same way
// in whichever block of rows it falls (SSE2: full packets, then the odd column), so those rows
// keep their bits too. (With -march=native its last rows take half packets: there a row's bits
// may move with the blocks.) On LexLS's 88-variable file 136 of the 209 rows are single-variable
// (74 of the 112 above the last level, 62 of its 97); on a controller's, 45 of 294.
void blocks_times(const Workspace& ws, std::span<const RowBlock> blocks, const Vector& v, Vector& out);

// The nonzeros of rows [begin, begin + count) of A as a caller gathered them (the dual path's
// dual_gram): row r's entries are cols[r * stride + p], vals[r * stride + p] for p < nz[r],
// columns increasing, and they are all of the row's nonzeros; nz[r] < 0: not gathered (the
// row's dense entries are read instead). A single-variable row is taken from ws.simple_var and
// ws.simple_coef whatever nz says.
struct GatheredRows {
  const Index* cols = nullptr;
  const double* vals = nullptr;
  Index stride = 0;
  const Index* nz = nullptr;
};

// True where a product then a sum is rounded twice, as written (no fused multiply-add, in Eigen's
// packets or by the compiler), as in the default x86-64 build: where transpose_times_gathered
// and row_norm can give Eigen's bits by their own code for Eigen's operations.
#if defined(EIGEN_HAS_SINGLE_INSTRUCTION_MADD) || defined(__FP_FAST_FMA)
inline constexpr bool kUnfusedMultiplyAdd = false;
#else
inline constexpr bool kUnfusedMultiplyAdd = true;
#endif

// The ends of the packets in Eigen's sum of a row's n squares (row_norm): of its whole pairs of
// packets (Eigen's alignedEnd2) and of its whole packets (alignedEnd). The same for every row of
// a solve: found once, where Eigen finds them at each row.
struct NormShape {
  Index n = 0, pairs_end = 0, packets_end = 0;
  explicit NormShape(Index size)
      : n(size), pairs_end(size / (2 * kPacketDoubles) * 2 * kPacketDoubles),
        packets_end(size / kPacketDoubles * kPacketDoubles) {}
};

// ‖e‖ of a row of A (its n = shape.n entries from e), bitwise Eigen's `RowMatrix::row(i).norm()`,
// the square root of squaredNorm, a redux of the squares (redux_impl, LinearVectorizedTraversal;
// the squares are an expression without direct access, so its packets are the P consecutive
// entries from entry 0 whatever the row's address): two packet accumulators, the first two
// packets' squares, then packets 2q and 2q + 1 added to one each up to the last whole pair; their
// sum; the square of the packet past the pairs, if whole, added; its lanes summed (predux); then
// the entries past the last whole packet one by one, each square added. Eigen's own norm where
// that is not its order (fewer than 2P entries: one accumulator, or none) or the compiler may
// fuse its products and sums (!kUnfusedMultiplyAdd).
inline double row_norm(const double* e, const NormShape& shape) {
  using Packet = Eigen::internal::packet_traits<double>::type;
  constexpr Index kPacket = kPacketDoubles;
  if (!kUnfusedMultiplyAdd || shape.pairs_end == 0) return Eigen::Map<const Eigen::RowVectorXd>(e, shape.n).norm();
  const auto square = [e](Index j) {
    const Packet p = Eigen::internal::ploadu<Packet>(e + j);
    return Eigen::internal::pmul(p, p);
  };
  Packet even = square(0), odd = square(kPacket);
  const auto add_pair = [&](Index j) {
    even = Eigen::internal::padd(even, square(j));
    odd = Eigen::internal::padd(odd, square(j + kPacket));
  };
  Index j = 2 * kPacket;
  for (; j + 2 * kPacket < shape.pairs_end; j += 4 * kPacket) {  // two pairs a step: the same sums in the same order
    add_pair(j);
    add_pair(j + 2 * kPacket);
  }
  if (j < shape.pairs_end) add_pair(j);
  even = Eigen::internal::padd(even, odd);
  if (shape.packets_end > shape.pairs_end) even = Eigen::internal::padd(even, square(shape.pairs_end));
  double sum = Eigen::internal::predux(even);
  for (Index q = shape.packets_end; q < shape.n; ++q) sum += e[q] * e[q];
  return std::sqrt(sum);
}

// A column-major matrix for colmajor_times: rows × cols, entry (i, j) at data[i + j · stride]
// (Q̂₁ = Q's top-left n × k block; Aᵀ of rows of the row-major A: its columns are A's rows).
struct ColMajorView {
  const double* data = nullptr;
  Index rows = 0, cols = 0, stride = 0;
};

// Columns [first, first + count) of Q's top n rows (the dual path's Q̂₁ = q_view(ws, 0, k),
// the level method's Z = q_view(ws, k, r)).
inline ColMajorView q_view(const Workspace& ws, Index first, Index count) {
  return ColMajorView{ws.Q.data() + first * ws.Q.outerStride(), ws.n, count, ws.Q.outerStride()};
}

// out[0, a.rows) += α A x (x: a.cols entries), bitwise Eigen's column-major matrix-vector
// product (general_matrix_vector_product<ColMajor>::run, the kernel of `out.noalias() += A * x`
// with α = 1 and of `-=` with α = −1): over each block of columns (all of them below 128, else
// blocks of 16, or of 4 for a column stride of 4000 doubles or more), entry i is one accumulator
// c_i from +0, c_i = a_ij x_j + c_i for j in order, then out_i = c_i α + out_i; nothing when
// a.cols = 0. Eigen's SSE2 kernel takes 16 rows a step in 8 packets, then 8, 6, 4, 2, then the
// odd row by scalars; every entry gets the same operations whatever the step, so the rows here go
// four a SIMD value (AVX, where cpu_has_avx(): colmajor_times_avx), else two (SSE2:
// colmajor_times_sse2), each lane the scalar multiplication then addition (nothing fused). Eigen's
// own product where its order is not this one: a.rows = 1 (a dot product) or where products and
// sums may be fused (!kUnfusedMultiplyAdd). The matrix and x finite or not, the same bits.
void colmajor_times(const ColMajorView& a, const double* x, double alpha, double* out);
// out[0, a.rows) = A x: bitwise `out.noalias() = A * x` (Eigen zeroes out, then adds 1 × A x).
void colmajor_times_assign(const ColMajorView& a, const double* x, double* out);
// The two instances of colmajor_times's kernel (a.rows ≥ 2, kUnfusedMultiplyAdd), for the tests:
// the AVX one only where cpu_has_avx().
void colmajor_times_sse2(const ColMajorView& a, const double* x, double alpha, double* out);
void colmajor_times_avx(const ColMajorView& a, const double* x, double alpha, double* out);

// out[0, n) = A[begin, begin + count)ᵀ v (v: count entries), bitwise Eigen's
// `out.head(n).noalias() = A.middleRows(begin, count).transpose() * Map(v, count)`, from the rows'
// gathered nonzeros: a scatter, row by row, of each nonzero's product into its column's entry.
// Eigen's column-major kernel computes entry j as one accumulator from +0 over the columns of Aᵀ
// (the rows of A) in order, each term a product then a sum (then 1 × it added to the zeroed
// output), in packets or one by one alike; the scatter adds the same products in the same order,
// skipping only the products with a zero entry of A, which add ±0 to a sum that is never −0
// (v finite), so they leave it as it is. Eigen's own product where that order is not the one
// above or cannot be reproduced: !kUnfusedMultiplyAdd, n < 2 (a dot product), 128 rows or more
// (Eigen then sums blocks of 16 rows separately), a non-finite v (0 × ∞ is NaN), rows.nz null
// (nothing gathered).
void transpose_times_gathered(const Workspace& ws, Index begin, Index count, const GatheredRows& rows,
                              const double* v, Vector& out);

}  // namespace crowdwalk::lexls::detail
