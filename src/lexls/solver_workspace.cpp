// The workspace's sizing and the state each attempt at a solve starts from.
#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

void Workspace::reserve(Index cn, Index cm, Index cl) {
  // Leading dimensions are multiples of 8 doubles, so that every column (and row) of the
  // workspace starts on the same SIMD alignment whatever the capacity: Eigen's kernels then
  // round identically, and a solver that has grown gives the bitwise answer of a fresh one.
  // Every buffer is allocated in a fresh workspace, which replaces this one only when all
  // exist: a failed allocation (std::bad_alloc) leaves this workspace as it was, valid. (Eigen's
  // resize() frees the old buffer before allocating the new one, and a throw in between left a
  // dangling pointer that the destructor freed again: issue 16's double free.) Nothing else is
  // kept from one solve to the next: start() and the driver set the rest.
  Workspace next;
  next.cap_n = capacity(cn);
  next.cap_m = capacity(cm);
  next.cap_levels = std::max<Index>(cl, 1);
  const Index nn = next.cap_n, mm = next.cap_m;
  next.row_norm.resize(mm);
  next.simple_var.resize(static_cast<std::size_t>(mm));
  next.simple_coef.resize(mm);
  next.lo.resize(mm);
  next.up.resize(mm);
  next.x.resize(nn);
  next.x_levels.resize(nn);
  next.level_sq.resize(next.cap_levels);
  next.dx.resize(nn);
  next.y.resize(mm);
  next.dy.resize(mm);
  next.status.resize(static_cast<std::size_t>(mm));
  next.active_row.resize(static_cast<std::size_t>(nn));
  next.breakpoints.resize(static_cast<std::size_t>(mm));
  next.house.resize(nn + 1);
  next.pivot.resize(static_cast<std::size_t>(nn));
  next.basic_z.resize(nn);
  next.vertex_rows.resize(static_cast<std::size_t>(mm));
  next.q_chain.resize(static_cast<std::size_t>(nn));
  next.packet_index.resize(static_cast<std::size_t>(mm * (nn / kPacketDoubles)));
  next.packet_begin.resize(static_cast<std::size_t>(mm + 1));
  next.block_index.resize(static_cast<std::size_t>((mm / kBlockRows + 1) * (nn / kPacketDoubles + 1)));
  next.block_begin.resize(static_cast<std::size_t>(mm / kBlockRows + 2));
  next.packet_seen.resize(static_cast<std::size_t>((nn / kPacketDoubles + 63) / 64));
  next.d.resize(nn);
  next.z.resize(nn);
  next.w.resize(nn);
  next.g.resize(nn);
  next.mu.resize(nn);
  next.y_g.resize(nn);
  next.Q.resize(nn, nn);
  next.T.resize(nn, nn);
  next.R.resize(nn, nn);
  next.r_rows.resize(nn, nn);
  next.gathered.resize(mm, nn);
  next.M.resize(mm + nn, nn + 1);
  *this = std::move(next);
}

void Workspace::start(const Eigen::Ref<const Vector>* x0, bool identity_q) {
  lo.head(m) = h->lower;
  up.head(m) = h->upper;
  k = 0;
  updates_since_refactor = 0;
  r_valid = false;
  r_near_singular = false;
  packets_ready = false;  // h may be another hierarchy
  if (identity_q) reset_q();
  std::fill(status.begin(), status.begin() + m, Row::kPending);
  if (x0 != nullptr) {
    x.head(n) = *x0;
  } else {
    x.head(n).setZero();
  }
}

}  // namespace crowdwalk::lexls::detail
