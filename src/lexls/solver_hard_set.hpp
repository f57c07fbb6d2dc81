// The hard set of doc/solver.md: the active rows of the levels above, factored as
// Yᵀ [a_active] = T with Q = [Y Z] orthogonal, updated by Givens rotations as rows join and
// leave (the level factor R carried along where asked). Definitions: solver_hard_set.cpp.
#pragma once

#include "solver_workspace.hpp"

namespace crowdwalk::lexls::detail {

void project_row(Workspace& ws, Index i);
void solve_t(const Workspace& ws, Index k, double* rhs);
bool hard_add(Workspace& ws, Index i, bool update_r);
void hard_remove(Workspace& ws, Index p);
void refactor_hard(Workspace& ws);
bool swap_in_equality(Workspace& ws, Index i);
// True when hard_add and hard_remove rotate Q with the AVX kernel on this CPU (unless
// ws.q_chain_avx is false); the same bits as the SSE2 kernel.
bool q_chain_avx_available();

}  // namespace crowdwalk::lexls::detail
