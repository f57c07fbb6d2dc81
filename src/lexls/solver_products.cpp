// Products over a row's nonzero packets, rounded as Eigen's dense ones (see solver_products.hpp).
#include "solver_products.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "solver_simd.hpp"

namespace crowdwalk::lexls::detail {

namespace {

using Packet = Eigen::internal::packet_traits<double>::type;
constexpr Index kPacket = kPacketDoubles;
static_assert(kBlockRows == 4, "packet_dot4 takes the rows of a block");

// Σ_j u_j v_j as Eigen's row-major product computes a row of an even row count: one accumulator
// over the full packets (here only those of [first, last): the others are zeros of u or v), its
// lanes summed, then the columns past the last full packet one by one, added to a zero.
double packet_dot(const double* u, const double* v, const std::int32_t* first, const std::int32_t* last, Index n) {
  Packet c = Eigen::internal::pset1<Packet>(0.0);
  for (const std::int32_t* p = first; p != last; ++p) {
    const Index j = static_cast<Index>(*p) * kPacket;
    c = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u + j), Eigen::internal::ploadu<Packet>(v + j), c);
  }
  double cc = Eigen::internal::predux(c);
  for (Index j = n / kPacket * kPacket; j < n; ++j) cc += u[j] * v[j];
  return 0.0 + cc;
}

// packet_dot over every full packet (a dense row).
double packet_dot(const double* u, const double* v, Index n) {
  Packet c = Eigen::internal::pset1<Packet>(0.0);
  const Index full = n / kPacket * kPacket;
  for (Index j = 0; j < full; j += kPacket) {
    c = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u + j), Eigen::internal::ploadu<Packet>(v + j), c);
  }
  double cc = Eigen::internal::predux(c);
  for (Index j = full; j < n; ++j) cc += u[j] * v[j];
  return 0.0 + cc;
}

// packet_dot of four rows u[0..3] with the same v over the same packets (each packet of v loaded
// once, as Eigen's kernel does for its blocks of rows): the accumulators, one packet's step ...
struct Packets4 {
  Packet c0 = Eigen::internal::pset1<Packet>(0.0), c1 = c0, c2 = c0, c3 = c0;
};
inline void madd4(Packets4& c, const std::array<const double*, 4>& u, const double* v, Index j) {
  const Packet b = Eigen::internal::ploadu<Packet>(v + j);
  c.c0 = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u[0] + j), b, c.c0);
  c.c1 = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u[1] + j), b, c.c1);
  c.c2 = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u[2] + j), b, c.c2);
  c.c3 = Eigen::internal::pmadd(Eigen::internal::ploadu<Packet>(u[3] + j), b, c.c3);
}

// ... and its end: each accumulator's lanes summed, then the columns past the last full packet
// one by one, added to a zero: out[0..3].
inline void finish4(const Packets4& c, const std::array<const double*, 4>& u, const double* v, Index n, double* out) {
  double cc0 = Eigen::internal::predux(c.c0), cc1 = Eigen::internal::predux(c.c1);
  double cc2 = Eigen::internal::predux(c.c2), cc3 = Eigen::internal::predux(c.c3);
  for (Index j = n / kPacket * kPacket; j < n; ++j) {
    const double b = v[j];
    cc0 += u[0][j] * b;
    cc1 += u[1][j] * b;
    cc2 += u[2][j] * b;
    cc3 += u[3][j] * b;
  }
  out[0] = 0.0 + cc0;
  out[1] = 0.0 + cc1;
  out[2] = 0.0 + cc2;
  out[3] = 0.0 + cc3;
}

// packet_dot of four rows over the packets listed in [first, last).
void packet_dot4(const std::array<const double*, 4>& u, const double* v, const std::int32_t* first,
                 const std::int32_t* last, Index n, double* out) {
  Packets4 c;
  for (const std::int32_t* p = first; p != last; ++p) madd4(c, u, v, static_cast<Index>(*p) * kPacket);
  finish4(c, u, v, n, out);
}

// packet_dot of four rows over runs of packets, [first, last) holding each run's first packet and
// the packet past its end: the same packets in the same order as their list, without an index
// load a packet (the MPC's blocks are one to three runs).
void run_dot4(const std::array<const double*, 4>& u, const double* v, const std::int32_t* first,
              const std::int32_t* last, Index n, double* out) {
  Packets4 c;
  for (const std::int32_t* r = first; r != last; r += 2) {
    const Index stop = static_cast<Index>(r[1]) * kPacket;
    for (Index j = static_cast<Index>(r[0]) * kPacket; j < stop; j += kPacket) madd4(c, u, v, j);
  }
  finish4(c, u, v, n, out);
}

// Eigen's own product for a single row (its kernel with one row: the loop that finishes the last
// row of an odd count), all n columns.
double eigen_row(const double* u, const double* v, Index n) {
  using LhsMapper = Eigen::internal::const_blas_data_mapper<double, Index, Eigen::RowMajor>;
  using RhsMapper = Eigen::internal::const_blas_data_mapper<double, Index, Eigen::ColMajor>;
  double out = 0.0;
  Eigen::internal::general_matrix_vector_product<Index, double, LhsMapper, Eigen::RowMajor, false, double, RhsMapper,
                                                 false>::run(1, n, LhsMapper(u, n), RhsMapper(v, 1), &out, 1, 1.0);
  return out;
}

}  // namespace

void index_packets(Workspace& ws) {
  // Branch-free where it can be (a test per packet mispredicts often on rows of scattered
  // nonzeros): each row's nonzero packets as bit masks, 64 packets a word, built without a branch;
  // its packets' indices read out of them (a branch per nonzero packet, and the loop's end); a
  // block's union of packets is the OR of its rows' masks, read out in column order.
  const Index full = ws.n / kPacket;
  const Index words = (full + 63) / 64;
  std::uint64_t* seen = ws.packet_seen.data();
  std::int32_t* index = ws.packet_index.data();
  std::int32_t next = 0, next_block = 0;
  for (Index top = 0; top < ws.m; top += kBlockRows) {
    std::fill(seen, seen + words, std::uint64_t{0});
    for (Index i = top; i < std::min(top + kBlockRows, ws.m); ++i) {
      ws.packet_begin[static_cast<std::size_t>(i)] = next;
      const double* row = ws.h->A.row(i).data();
      for (Index w = 0; w < words; ++w) {
        const Index first = w * 64;
        std::uint64_t mask = 0;  // the row's packets [first, first + 64) that hold a nonzero, a bit each
        for (Index p = first; p < std::min(full, first + 64); ++p) {
          std::uint64_t bits = 0;  // the packet's entries' bits but their signs: 0 iff all are ±0
          for (Index q = 0; q < kPacket; ++q) bits |= std::bit_cast<std::uint64_t>(row[p * kPacket + q]) << 1;
          mask |= std::uint64_t{bits != 0} << (p - first);
        }
        seen[w] |= mask;
        for (; mask != 0; mask &= mask - 1) index[next++] = static_cast<std::int32_t>(first + std::countr_zero(mask));
      }
    }
    // The block's packets as runs of consecutive ones: (first, past the last) each; an empty run
    // (run_end == run_first) is none.
    ws.block_begin[static_cast<std::size_t>(top / kBlockRows)] = next_block;
    std::int32_t run_first = 0, run_end = 0;
    const auto close_run = [&] {
      if (run_end == run_first) return;
      ws.block_index[static_cast<std::size_t>(next_block++)] = run_first;
      ws.block_index[static_cast<std::size_t>(next_block++)] = run_end;
    };
    for (Index w = 0; w < words; ++w) {
      for (std::uint64_t bits = seen[w]; bits != 0; bits &= bits - 1) {
        const auto p = static_cast<std::int32_t>(w * 64 + std::countr_zero(bits));
        if (p == run_end && run_end > run_first) {
          ++run_end;
          continue;
        }
        close_run();
        run_first = p;
        run_end = p + 1;
      }
    }
    close_run();
  }
  ws.packet_begin[static_cast<std::size_t>(ws.m)] = next;
  ws.block_begin[static_cast<std::size_t>((ws.m + kBlockRows - 1) / kBlockRows)] = next_block;
  ws.packets_ready = true;
}

void rows_times(Workspace& ws, Index count, const Vector& v, Vector& out) {
  const Index n = ws.n;
  // One row is Eigen's dot product, another order; a non-finite v turns 0 · v_j into NaN.
  if (count < 2 || !v.head(n).allFinite()) {
    out.head(count).noalias() = ws.h->A.topRows(count) * v.head(n);
    return;
  }
  if (!ws.packets_ready) index_packets(ws);
  const std::int32_t* runs = ws.block_index.data();
  const auto& begin = ws.block_begin;
  const std::int32_t* packets = ws.packet_index.data();
  const Index paired = count - count % 2;  // the rows Eigen takes in blocks of 8, 4 and 2
  // Each row over its block's packets (a row's result does not depend on which of its zero
  // packets are skipped).
  Index i = 0;
  for (; i + kBlockRows <= paired; i += kBlockRows) {
    const auto b = static_cast<std::size_t>(i / kBlockRows);
    const std::array<const double*, 4> rows{ws.h->A.row(i).data(), ws.h->A.row(i + 1).data(),
                                            ws.h->A.row(i + 2).data(), ws.h->A.row(i + 3).data()};
    run_dot4(rows, v.data(), runs + begin[b], runs + begin[b + 1], n, &out[i]);
  }
  for (; i < paired; ++i) {
    const auto r = static_cast<std::size_t>(i);
    out[i] = packet_dot(ws.h->A.row(i).data(), v.data(), packets + ws.packet_begin[r], packets + ws.packet_begin[r + 1], n);
  }
  if (paired < count) out[paired] = eigen_row(ws.h->A.row(paired).data(), v.data(), n);
}

namespace {

#ifdef CROWDWALK_LEXLS_AVX
// The Quad (lo, hi): lo in lanes 0 and 1, hi in lanes 2 and 3.
[[gnu::target("avx"), gnu::always_inline]] inline Quad halves(Pair lo, Pair hi) {
  return __builtin_shufflevector(lo, hi, 0, 1, 2, 3);
}

// packet_dot of 4 · Groups columns of Q (and 2 more where Two), from column c, each n entries
// from q + column · ld, with a over a's packets [first, last), two columns a Quad: its low half
// holds one column's SSE2 accumulator, its high half another's ((c, c + 2) and (c + 1, c + 3) of
// each 4; the 2 more as one Quad), each lane the scalar IEEE product of Q's entry and a's, then
// its sum with the lane (Eigen's SSE2 pmadd, unfused); then each half's lanes summed, lane 0 +
// lane 1, as predux (a horizontal add of the (c, c + 2) and (c + 1, c + 3) Quads gives columns
// c … c + 3 in order), the column past the last packet, if any, added, and the 0 + of
// packet_dot. AVX has no FMA: packet_dot's bits.
template <Index Groups, bool Two>
[[gnu::target("avx"), gnu::always_inline]] inline void q_columns_dot_avx(const double* q, Index ld, const double* a,
                                                                       const std::int32_t* first,
                                                                       const std::int32_t* last, Index n, Index c,
                                                                       double* out) {
  constexpr Index kSize = Groups > 0 ? Groups : 1;
  const Index c2 = c + 4 * Groups;  // the first of the 2 more columns
  Quad even[kSize], odd[kSize];     // columns (c + 4g, c + 4g + 2), (c + 4g + 1, c + 4g + 3)
  Quad two{};                       // columns (c2, c2 + 1); +0 in every lane, as the others
  for (Index g = 0; g < Groups; ++g) even[g] = odd[g] = Quad{};
  for (const std::int32_t* p = first; p != last; ++p) {
    const Index j = static_cast<Index>(*p) * kPacket;
    const Pair ap = load_pair(a + j);
    const Quad b = halves(ap, ap);  // a's packet in both halves
    for (Index g = 0; g < Groups; ++g) {
      const double* col = q + (c + 4 * g) * ld + j;
      even[g] = halves(load_pair(col), load_pair(col + 2 * ld)) * b + even[g];
      odd[g] = halves(load_pair(col + ld), load_pair(col + 3 * ld)) * b + odd[g];
    }
    if constexpr (Two) {
      const double* col = q + c2 * ld + j;
      two = halves(load_pair(col), load_pair(col + ld)) * b + two;
    }
  }
  Quad sum[kSize];  // columns c + 4g … c + 4g + 3
  for (Index g = 0; g < Groups; ++g) {
    sum[g] = __builtin_shufflevector(even[g], odd[g], 0, 4, 2, 6) + __builtin_shufflevector(even[g], odd[g], 1, 5, 3, 7);
  }
  Pair sum2 = __builtin_shufflevector(two, two, 0, 2) + __builtin_shufflevector(two, two, 1, 3);  // c2, c2 + 1
  if (n % kPacket != 0) {  // the one column past the last packet (kPacket = 2)
    const Index j = n - 1;
    const Quad aj{a[j], a[j], a[j], a[j]};
    for (Index g = 0; g < Groups; ++g) {
      const double* e = q + (c + 4 * g) * ld + j;
      sum[g] += Quad{e[0], e[ld], e[2 * ld], e[3 * ld]} * aj;
    }
    if constexpr (Two) sum2 += Pair{q[c2 * ld + j], q[(c2 + 1) * ld + j]} * Pair{a[j], a[j]};
  }
  for (Index g = 0; g < Groups; ++g) {
    const Quad w = Quad{} + sum[g];
    std::memcpy(out + c + 4 * g, &w, sizeof w);
  }
  if constexpr (Two) store_pair(out + c2, Pair{} + sum2);
}

// Columns [0, paired) of q_transpose_times_row (paired even) by q_columns_dot_avx: 16 columns a
// step, then the 2 to 14 left in one step.
[[gnu::target("avx")]] void q_transpose_times_row_avx(const double* q, Index ld, const double* a,
                                                     const std::int32_t* first, const std::int32_t* last, Index n,
                                                     Index paired, double* out) {
  Index c = 0;
  for (; c + 16 <= paired; c += 16) q_columns_dot_avx<4, false>(q, ld, a, first, last, n, c, out);
  switch ((paired - c) / 2) {
    case 7: q_columns_dot_avx<3, true>(q, ld, a, first, last, n, c, out); break;
    case 6: q_columns_dot_avx<3, false>(q, ld, a, first, last, n, c, out); break;
    case 5: q_columns_dot_avx<2, true>(q, ld, a, first, last, n, c, out); break;
    case 4: q_columns_dot_avx<2, false>(q, ld, a, first, last, n, c, out); break;
    case 3: q_columns_dot_avx<1, true>(q, ld, a, first, last, n, c, out); break;
    case 2: q_columns_dot_avx<1, false>(q, ld, a, first, last, n, c, out); break;
    case 1: q_columns_dot_avx<0, true>(q, ld, a, first, last, n, c, out); break;
    default: break;
  }
}
#endif

}  // namespace

void q_transpose_times_row(Workspace& ws, Index i, Vector& out) { q_transpose_times_row(ws, i, out, true); }

void q_transpose_times_row(Workspace& ws, Index i, Vector& out, bool avx) {
  const Index n = ws.n;
  if (n < 2) {
    out.head(n).noalias() = ws.Q.topLeftCorner(n, n).transpose() * ws.h->A.row(i).transpose();
    return;
  }
  if (!ws.packets_ready) index_packets(ws);
  const double* a = ws.h->A.row(i).data();
  const std::int32_t* first = ws.packet_index.data() + ws.packet_begin[static_cast<std::size_t>(i)];
  const std::int32_t* last = ws.packet_index.data() + ws.packet_begin[static_cast<std::size_t>(i) + 1];
  // Row c of Qᵀ is column c of Q (contiguous); a's zero packets are skipped in every one.
  const Index paired = n - n % 2;
  Index c = 0;
#ifdef CROWDWALK_LEXLS_AVX
  // Eigen's packets two doubles (SSE2) and unfused: the AVX kernel's order; where its packets
  // are four (-march=native with AVX), packet_dot4 is already four lanes wide.
  if (avx && kPacket == 2 && kUnfusedMultiplyAdd && cpu_has_avx()) {
    q_transpose_times_row_avx(ws.Q.data(), ws.Q.outerStride(), a, first, last, n, paired, out.data());
    c = paired;
  }
#else
  (void)avx;
#endif
  for (; c + kBlockRows <= paired; c += kBlockRows) {
    const std::array<const double*, 4> columns{&ws.Q(0, c), &ws.Q(0, c + 1), &ws.Q(0, c + 2), &ws.Q(0, c + 3)};
    packet_dot4(columns, a, first, last, n, &out[c]);
  }
  for (; c < paired; ++c) out[c] = packet_dot(&ws.Q(0, c), a, first, last, n);
  if (paired < n) out[paired] = eigen_row(&ws.Q(0, paired), a, n);
}

Index q_columns_times(Workspace& ws, Index first, Index count, const Vector& v, Vector& out) {
  const Index n = ws.n;
  if (count < 2 || n < 2) {
    out.head(count).noalias() = ws.Q.leftCols(count).topRows(n).transpose() * v.head(n);
    return 0;
  }
  const Index paired = count - count % 2;
  for (Index c = first; c < paired; ++c) out[c] = packet_dot(&ws.Q(0, c), v.data(), n);
  if (paired < count) out[paired] = eigen_row(&ws.Q(0, paired), v.data(), n);
  return paired;
}

Index index_row_blocks(const Workspace& ws, Index begin, Index end, std::span<RowBlock> blocks, Index at) {
  Index i = begin;
  while (i < end) {
    if (ws.simple_var[static_cast<std::size_t>(i)] >= 0) {
      blocks[static_cast<std::size_t>(at++)] = RowBlock{i, -1};
      ++i;
      continue;
    }
    Index stop = i + 1;
    while (stop < end && ws.simple_var[static_cast<std::size_t>(stop)] < 0) ++stop;
    Index from = i;
    if (stop - from == 1) {
      if (stop < end) {
        ++stop;
      } else if (from > begin) {
        --from;
      }
    }
    blocks[static_cast<std::size_t>(at++)] = RowBlock{from, stop};
    i = stop;
  }
  return at;
}

void blocks_times(const Workspace& ws, std::span<const RowBlock> blocks, const Vector& v, Vector& out) {
  const auto x = v.head(ws.n);
  for (const RowBlock block : blocks) {
    if (block.stop < 0) {
      const Index i = block.from;
      out[i] = 0.0 + ws.simple_coef[i] * x[ws.simple_var[static_cast<std::size_t>(i)]];
    } else {
      out.segment(block.from, block.stop - block.from).noalias() =
          ws.h->A.middleRows(block.from, block.stop - block.from) * x;
    }
  }
}

void transpose_times_gathered(const Workspace& ws, Index begin, Index count, const GatheredRows& rows,
                              const double* v, Vector& out) {
  const Index n = ws.n;
  const Eigen::Map<const Vector> vv(v, count);
  if (!kUnfusedMultiplyAdd || rows.nz == nullptr || n < 2 || count >= 128 || !vv.allFinite()) {
    const RowMatrix& a = ws.h->A;
    colmajor_times_assign(ColMajorView{a.data() + begin * a.outerStride(), n, count, a.outerStride()}, v, out.data());
    return;
  }
  double* o = out.data();
  std::fill(o, o + n, 0.0);
  for (Index r = 0; r < count; ++r) {
    const Index i = begin + r;
    const double vr = v[r];
    const Index sv = ws.simple_var[static_cast<std::size_t>(i)];
    if (sv >= 0) {
      o[sv] += ws.simple_coef[i] * vr;
      continue;
    }
    const Index nz = rows.nz[r];
    if (nz >= 0) {
      const Index* cols = rows.cols + r * rows.stride;
      const double* vals = rows.vals + r * rows.stride;
      for (Index p = 0; p < nz; ++p) o[cols[p]] += vals[p] * vr;
    } else {  // every entry: the zeros add ±0, as in Eigen's kernel
      const double* a = ws.h->A.row(i).data();
      for (Index j = 0; j < n; ++j) o[j] += a[j] * vr;
    }
  }
}

}  // namespace crowdwalk::lexls::detail

namespace crowdwalk::lexls::detail {

namespace {

// Eigen's column blocks of general_matrix_vector_product<ColMajor>::run: all columns below 128,
// else 16 (4 for a column stride of 32000 bytes or more).
Index colmajor_block_cols(const ColMajorView& a) {
  if (a.cols < 128) return a.cols;
  return a.stride * static_cast<Index>(sizeof(double)) < 32000 ? 16 : 4;
}

// Rows [row0, row0 + Vectors · lanes) of out += α A x, V a vector of `lanes` doubles (entries of
// one column of A): per column block, the accumulators from +0, then a_ij x_j + c for each column
// j in order, then c α + out (Eigen's pmadd(a, b, c) = a b + c, unfused). Inlined into each
// instance below, so that it is compiled for the instance's instruction set.
template <typename V, Index Vectors>
[[gnu::always_inline]] inline void colmajor_rows(const ColMajorView& a, const double* x, double alpha, double* out,
                                                 Index row0, Index block_cols) {
  constexpr Index kLanes = static_cast<Index>(sizeof(V) / sizeof(double));
  V va;  // α in every lane
  broadcast(alpha, va);
  for (Index j2 = 0; j2 < a.cols; j2 += block_cols) {
    const Index jend = std::min(j2 + block_cols, a.cols);
    V c[Vectors];
    for (Index r = 0; r < Vectors; ++r) c[r] = V{};  // +0 in every lane
    const double* col = a.data + j2 * a.stride + row0;
    for (Index j = j2; j < jend; ++j, col += a.stride) {
      V b;  // x_j in every lane
      broadcast(x[j], b);
      for (Index r = 0; r < Vectors; ++r) {
        V e;
        load_vector(col + kLanes * r, e);
        c[r] = e * b + c[r];
      }
    }
    for (Index r = 0; r < Vectors; ++r) {
      V o;
      load_vector(out + row0 + kLanes * r, o);
      o = c[r] * va + o;
      store_vector(out + row0 + kLanes * r, o);
    }
  }
}

// Pair (two rows, SSE2): solver_workspace.hpp; Quad (four rows, AVX): solver_simd.hpp.

// Rows from `row` by V's, in Eigen's steps: blocks of 8 V's while they fit, then at most one
// block of 4, then of 3, 2 and 1 (fewer than lanes rows left); returns the first row left.
// Inlined into both instances.
template <typename V>
[[gnu::always_inline]] inline Index colmajor_steps(const ColMajorView& a, const double* x, double alpha, double* out,
                                                   Index row, Index block_cols) {
  constexpr Index kLanes = static_cast<Index>(sizeof(V) / sizeof(double));
  for (; row + 8 * kLanes <= a.rows; row += 8 * kLanes) colmajor_rows<V, 8>(a, x, alpha, out, row, block_cols);
  if (row + 4 * kLanes <= a.rows) {
    colmajor_rows<V, 4>(a, x, alpha, out, row, block_cols);
    row += 4 * kLanes;
  }
  if (row + 3 * kLanes <= a.rows) {
    colmajor_rows<V, 3>(a, x, alpha, out, row, block_cols);
    row += 3 * kLanes;
  }
  if (row + 2 * kLanes <= a.rows) {
    colmajor_rows<V, 2>(a, x, alpha, out, row, block_cols);
    row += 2 * kLanes;
  }
  if (row + kLanes <= a.rows) {
    colmajor_rows<V, 1>(a, x, alpha, out, row, block_cols);
    row += kLanes;
  }
  return row;
}

// The last row of an odd count as Eigen's scalar loop: c += a_ij x_j from 0, then out_i += α c.
[[gnu::always_inline]] inline void colmajor_last_row(const ColMajorView& a, const double* x, double alpha, double* out,
                                                     Index row, Index block_cols) {
  for (Index j2 = 0; j2 < a.cols; j2 += block_cols) {
    const Index jend = std::min(j2 + block_cols, a.cols);
    double c = 0.0;
    for (Index j = j2; j < jend; ++j) c += a.data[row + j * a.stride] * x[j];
    out[row] += alpha * c;
  }
}

// Eigen's own product on the same matrix (a dot product where it has one row).
void colmajor_times_eigen(const ColMajorView& a, const double* x, double alpha, double* out) {
  const Eigen::Map<const Matrix, 0, Eigen::OuterStride<>> m(a.data, a.rows, a.cols, Eigen::OuterStride<>(a.stride));
  const Eigen::Map<const Vector> v(x, a.cols);
  Eigen::Map<Vector> o(out, a.rows);
  if (alpha == 1.0) {
    o.noalias() += m * v;
  } else if (alpha == -1.0) {
    o.noalias() -= m * v;
  } else {
    o.noalias() += alpha * (m * v);
  }
}

}  // namespace

// Eigen's own steps: 16 rows (8 pairs) at a time, then 8, 6, 4 or 2, then the odd row.
void colmajor_times_sse2(const ColMajorView& a, const double* x, double alpha, double* out) {
  const Index block_cols = colmajor_block_cols(a);
  const Index row = colmajor_steps<Pair>(a, x, alpha, out, 0, block_cols);
  if (row < a.rows) colmajor_last_row(a, x, alpha, out, row, block_cols);
}

#ifdef CROWDWALK_LEXLS_AVX
// The same steps by quads (32 rows at a time, then 16, 12, 8 or 4), then a pair and the odd row
// (compiled here with AVX's encoding).
[[gnu::target("avx")]] void colmajor_times_avx(const ColMajorView& a, const double* x, double alpha, double* out) {
  const Index block_cols = colmajor_block_cols(a);
  Index row = colmajor_steps<Quad>(a, x, alpha, out, 0, block_cols);
  if (row + 2 <= a.rows) {
    colmajor_rows<Pair, 1>(a, x, alpha, out, row, block_cols);
    row += 2;
  }
  if (row < a.rows) colmajor_last_row(a, x, alpha, out, row, block_cols);
}
#else
void colmajor_times_avx(const ColMajorView& a, const double* x, double alpha, double* out) { colmajor_times_sse2(a, x, alpha, out); }
#endif

void colmajor_times(const ColMajorView& a, const double* x, double alpha, double* out) {
  if (!kUnfusedMultiplyAdd || a.rows == 1) {
    colmajor_times_eigen(a, x, alpha, out);
  } else if (cpu_has_avx()) {
    colmajor_times_avx(a, x, alpha, out);
  } else {
    colmajor_times_sse2(a, x, alpha, out);
  }
}

void colmajor_times_assign(const ColMajorView& a, const double* x, double* out) {
  std::fill(out, out + a.rows, 0.0);
  colmajor_times(a, x, 1.0, out);
}

}  // namespace crowdwalk::lexls::detail
