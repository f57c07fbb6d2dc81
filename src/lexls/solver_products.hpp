// Matrix-vector products of the level-by-level method that skip A's zero SIMD packets and round
// exactly as Eigen's dense product does (doc/solver.md, "Products over a row's nonzero packets"):
// dy = A dx over the rows the ratio test watches, and w = Qᵀ a of a row joining the hard set.
//
// Eigen's row-major matrix-vector product (general_matrix_vector_product<RowMajor>) computes each
// row but the last of an odd row count as one SIMD accumulator over the packets of P consecutive
// columns from column 0 (P = Eigen's packet size for double), then the sum of its lanes (predux),
// then the columns past the last full packet one by one. A packet of zeros changes no lane: a lane
// starts at +0 and is never −0 (+0 + (±0) = +0, and an exact cancellation gives +0), so adding
// 0 · v_j = ±0 to it is exact, for finite v. Skipping those packets therefore gives Eigen's
// result bit for bit; the last row of an odd count (which Eigen finishes with half packets on
// wider SIMD) and a product of one row (Eigen's dot product) are left to Eigen itself.
#pragma once

#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

// Indexes the packets of A's rows [0, m) that hold a nonzero (Workspace::packet_index).
void index_packets(Workspace& ws);

// out[0, count) = A[0, count) v (v: n entries), bitwise Eigen's
// `out.head(count).noalias() = A.topRows(count) * v.head(n)`. v must be finite.
void rows_times(Workspace& ws, Index count, const Vector& v, Vector& out);

// out[0, n) = Q(0:n, 0:n)ᵀ a_i, bitwise Eigen's product of the transposed block with the row.
void q_transpose_times_row(Workspace& ws, Index i, Vector& out);

// out[first, count) of Q(0:n, 0:count)ᵀ v (v: n entries, Q finite), bitwise what Eigen's
// `out.head(count).noalias() = Q.leftCols(count).topRows(n).transpose() * v.head(n)` puts there;
// out[0, first) is left as it is. Returns the entries of [0, count) that Eigen computes as it
// would for any larger count (all but the last of an odd count, none of a count of 1), i.e.
// those a later call with the same columns and v may keep as `first`.
Index q_columns_times(Workspace& ws, Index first, Index count, const Vector& v, Vector& out);

}  // namespace crowdwalk::lexls::detail
