// Block S_N, the stop condition (paper (S)): the capture point at the last sample lies in the
// support polygon of that sample (0-step capturable).
#pragma once

#include "crowdwalk/walking/block.hpp"

namespace crowdwalk::walking {

/// One part: |u_r·(ξ_N − centre)| ≤ w_r, ξ = c + ċ/ω, for the support polygon of sample N′
/// (2 rows for one foot, 2 or 3 in double support).
class StopBlock final : public Block {
 public:
  [[nodiscard]] Index num_parts(const HorizonProblem&) const override { return 1; }
  [[nodiscard]] Index num_rows(const HorizonProblem& problem, Index part) const override;
  void write(const HorizonProblem& problem, Index part, lexls::Hierarchy& h, Index first_row,
             std::span<RowKey> keys) const override;
};

}  // namespace crowdwalk::walking
