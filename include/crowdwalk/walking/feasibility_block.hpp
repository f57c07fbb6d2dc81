// Block F, dynamic and kinematic feasibility (paper eq. 5–7), one part per sample i = 1..N:
// CoP in the support polygon, leg length by an inscribed polygon, footstep regions.
#pragma once

#include "crowdwalk/walking/block.hpp"

namespace crowdwalk::walking {

/// Rows of part i−1 (sample i), in this order:
/// - CoP (5): |u_r·(p_i − centre)| ≤ w_r for the support polygon of sample i: 2 rows for one
///   foot (its rectangle, half sizes 0.12 × 0.07 m), 2 or 3 for a double support (hull of the
///   feet; 2 when the feet are aligned along an axis).
/// - Leg length (6), single support only: ‖c_i − s(i)‖ ≤ L by the regular S-gon inscribed in
///   the disc (apothem L·cos(π/S), edge normals at angles 2πk/S): S/2 two-sided rows when S is
///   even, else S one-sided rows. None in double support [default, see doc/walking.md].
/// - Footstep region (7), for the variable footstep whose support starts at sample i: in the
///   previous foot's frame, longitudinal offset within ±ℓ and lateral offset in [D, D_max] for
///   a left foot, [−D_max, −D] for a right foot: 2 rows.
class FeasibilityBlock final : public Block {
 public:
  [[nodiscard]] Index num_parts(const HorizonProblem& problem) const override { return problem.num_samples(); }
  [[nodiscard]] Index num_rows(const HorizonProblem& problem, Index part) const override;
  void write(const HorizonProblem& problem, Index part, lexls::Hierarchy& h, Index first_row,
             std::span<RowKey> keys) const override;

  /// Leg-length rows of one single-support sample: S/2 (S even) or S.
  [[nodiscard]] static Index leg_rows(Index sides) { return sides % 2 == 0 ? sides / 2 : sides; }
};

}  // namespace crowdwalk::walking
