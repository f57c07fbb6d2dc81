// Block C, collision avoidance (paper eq. 9–11, formulation §3 C): one half-plane row on the CoM
// per perceived person and sample of the horizon, one part per sample (C_i), for WalkingMpc.
#pragma once

#include <span>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/collision.hpp"
#include "crowdwalk/crowd/perceived_person.hpp"
#include "crowdwalk/strategies/reference_com.hpp"
#include "crowdwalk/walking/half_plane_block.hpp"

namespace crowdwalk::strategies {

/// Name under which the strategies register this block in WalkingMpc ("C").
inline constexpr const char* kCollisionBlockName = "C";

/// For person k perceived at t_k and sample i (t_i = i·T after the perception):
///   m̂_k(t_i) = m̂_k + t_i ṁ̂_k,   d_k(t_i) = d0 + ‖m̃_k‖ + ‖ṁ̃_k‖ t_i          (9)
///   û_{k,i} = (c̄_i − m̂_k(t_i)) / ‖c̄_i − m̂_k(t_i)‖                         (11)
///   row: û_{k,i}ᵀ c_i ≥ û_{k,i}ᵀ m̂_k(t_i) + d_k(t_i)                         (10)
/// (crowd::collision_halfplane; when ‖c̄_i − m̂‖ < crowd::kDegenerateDistance, û = −x [default]).
/// Conservative: a CoM c_i that satisfies the row is at distance ≥ d_k(t_i) from m̂_k(t_i).
/// Part i−1 (= C_i) holds the rows of sample i, one per person in the order of `people`; the
/// row key is (absolute sample, person id), so person ids must be < 2^20.
class CollisionBlock {
 public:
  /// Room for horizons up to `max_samples` (≥ 1).
  explicit CollisionBlock(Index max_samples);

  /// Rewrites the rows for samples 1..N′, N′ = reference_com.rows() (≤ max_samples), from the
  /// people perceived at the current cycle, the reference CoM c̄ (N′ × 2) [m], d0 [m] and T [s].
  /// Throws crowdwalk::InvalidInput on N′ out of [1, max_samples], d0 < 0, T ≤ 0, a person id
  /// out of [0, 2^20), or a non-finite person or reference. Allocates only while the number of
  /// people grows past what it has seen.
  void update(std::span<const crowd::PerceivedPerson> people, const Eigen::Ref<const Trajectory2>& reference_com,
              double min_separation, double sampling_period);

  /// The block to register in WalkingMpc (it stays valid as long as this object).
  [[nodiscard]] const walking::HalfPlaneBlock& block() const { return block_; }
  [[nodiscard]] Index max_samples() const { return max_samples_; }
  /// N′ and the number of people of the last update.
  [[nodiscard]] Index num_samples() const { return num_samples_; }
  [[nodiscard]] Index num_people() const { return num_people_; }
  /// Rows of C for the last update: N′ × (people).
  [[nodiscard]] Index num_rows() const { return num_samples_ * num_people_; }
  /// The half-plane of sample i (1..N′) and person p (0..people−1, the order of `people`).
  [[nodiscard]] const crowd::HalfPlane& plane(Index sample, Index person) const {
    return planes_[static_cast<std::size_t>((sample - 1) * num_people_ + person)];
  }
  /// Rows whose normal fell back to −x in the last update.
  [[nodiscard]] Index num_degenerate() const { return num_degenerate_; }

 private:
  Index max_samples_;
  Index num_samples_ = 0;
  Index num_people_ = 0;
  Index num_degenerate_ = 0;
  walking::HalfPlaneBlock block_;
  std::vector<crowd::HalfPlane> planes_;
};

}  // namespace crowdwalk::strategies
