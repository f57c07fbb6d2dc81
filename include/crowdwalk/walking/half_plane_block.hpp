// A generic block of half-planes on the CoM position, nᵀc_i ≥ b, one part per sample (the
// crowd's collision rows, paper eq. 10, are made of these).
#pragma once

#include <cstdint>
#include <vector>

#include "crowdwalk/walking/block.hpp"

namespace crowdwalk::walking {

struct HalfPlane {
  Vector2 normal{1.0, 0.0};  ///< n (any length; rows are written as given)
  double offset = 0.0;       ///< b [m × |n|]
  std::uint32_t id = 0;      ///< identifies the plane across cycles (e.g. a person), < 2^20
};

/// Rows of part i−1: one row nᵀc_i ≥ b (upper bound +∞) per plane of sample i, in insertion
/// order. Planes of samples beyond the cycle's horizon are ignored. clear() keeps the storage.
class HalfPlaneBlock final : public Block {
 public:
  /// Room for samples 1..max_samples.
  explicit HalfPlaneBlock(Index max_samples);

  void clear();
  /// Adds nᵀc_i ≥ b at sample i (1..max_samples). Throws crowdwalk::InvalidInput when the sample is
  /// out of range, n or b is not finite, n = 0, or id ≥ 2^20.
  void add(Index sample, const Vector2& normal, double offset, std::uint32_t id);
  [[nodiscard]] const std::vector<HalfPlane>& planes(Index sample) const {
    return planes_[static_cast<std::size_t>(sample - 1)];
  }

  [[nodiscard]] Index num_parts(const HorizonProblem& problem) const override { return problem.num_samples(); }
  [[nodiscard]] Index num_rows(const HorizonProblem& problem, Index part) const override;
  void write(const HorizonProblem& problem, Index part, lexls::Hierarchy& h, Index first_row,
             std::span<RowKey> keys) const override;

 private:
  std::vector<std::vector<HalfPlane>> planes_;
};

}  // namespace crowdwalk::walking
