// The level factorization of doc/solver.md: R, d of the current level's objective rows in the
// free space, [A_W Z; εI] = Q_W [R; 0], rebuilt (normal equations, Givens folding or
// Householder) and updated (a row added or removed, a column appended). Definitions:
// solver_factor.cpp.
#pragma once

#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

bool r_append_last_column(Workspace& ws, Index rr);
bool r_remove_row(Workspace& ws, Index i);
// The LINPACK downdate's rotations (cosines μ, sines γ) applied to the size × size upper triangle
// of r (column-major, leading dimension ld): column j by rotations j … 0, the bits of the
// column-by-column loop (solver_factor.cpp).
void downdate_columns(double* r, Index ld, const double* cosines, const double* sines, Index size);
void recompute_d(Workspace& ws);
void rebuild_r(Workspace& ws, Index begin, Index end);
void fold_rows_into_r(Workspace& ws, Index rows, Index cols);
void fold_row(Workspace& ws, Index offset, Index size, double rhs);
bool cholesky_r(Workspace& ws, Index rows, Index cols, bool likely_rejected);
[[nodiscard]] bool llt_lower_conditioned(Eigen::Ref<Matrix> gram, double conditioning);
[[nodiscard]] bool llt_leading_blocks_pass(Eigen::Ref<Matrix> gram, Index block_size, double conditioning);
[[nodiscard]] bool gram_leading_blocks_reject(Workspace& ws, Index rows, Index cols, bool likely_rejected);
void householder_r(Workspace& ws, Index rows, Index cols);
void reflect_column(Workspace& ws, Index c, Index rows, Index cols, double norm);
[[nodiscard]] bool factor_well_conditioned(const Workspace& ws);
[[nodiscard]] double min_singular_value_estimate(Workspace& ws, const Matrix& f, Index size);
void r_add_row(Workspace& ws, Index i);
void solve_step(Workspace& ws);

}  // namespace crowdwalk::lexls::detail
