// Block O, the walking objectives (paper (O)): follow the reference velocity and keep the CoP
// at the centre of the support, plus a small jerk regularization (formulation §3).
#pragma once

#include "crowdwalk/walking/block.hpp"

namespace crowdwalk::walking {

/// One part of 6N′ equality rows, each multiplied by the square root of its weight:
/// for i = 1..N′: √w_v ċx_i = √w_v ċref_x, √w_p (px_i − sx(i)) = 0, √w_v ċy_i = √w_v ċref_y,
/// √w_p (py_i − sy(i)) = 0 (s(i): centre of the support of sample i, the feet's midpoint in
/// double support); then √w_j u_j = 0 for the N′ jerks x and the N′ jerks y.
class ObjectiveBlock final : public Block {
 public:
  [[nodiscard]] Index num_parts(const HorizonProblem&) const override { return 1; }
  [[nodiscard]] Index num_rows(const HorizonProblem& problem, Index) const override {
    return 6 * problem.num_samples();
  }
  void write(const HorizonProblem& problem, Index part, lexls::Hierarchy& h, Index first_row,
             std::span<RowKey> keys) const override;
};

}  // namespace crowdwalk::walking
