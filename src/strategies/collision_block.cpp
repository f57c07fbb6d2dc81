#include "crowdwalk/strategies/collision_block.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::strategies {

CollisionBlock::CollisionBlock(Index max_samples) : max_samples_(max_samples), block_(std::max<Index>(max_samples, 1)) {
  require(max_samples >= 1, "CollisionBlock: max_samples: expected >= 1, got " + std::to_string(max_samples));
}

void CollisionBlock::update(std::span<const crowd::PerceivedPerson> people,
                            const Eigen::Ref<const Trajectory2>& reference_com, double min_separation,
                            double sampling_period) {
  const Index N = reference_com.rows();
  if (N < 1 || N > max_samples_) {
    throw InvalidInput("CollisionBlock::update: reference_com: expected 1 to " + std::to_string(max_samples_) +
                       " rows, got " + std::to_string(N));
  }
  if (!std::isfinite(min_separation) || min_separation < 0.0) {
    throw InvalidInput("CollisionBlock::update: min_separation: expected a finite number >= 0");
  }
  if (!std::isfinite(sampling_period) || sampling_period <= 0.0) {
    throw InvalidInput("CollisionBlock::update: sampling_period: expected a finite number > 0");
  }
  if (!reference_com.allFinite()) throw InvalidInput("CollisionBlock::update: reference_com: expected finite entries");
  const auto M = static_cast<Index>(people.size());
  for (Index p = 0; p < M; ++p) {
    const crowd::PerceivedPerson& person = people[static_cast<std::size_t>(p)];
    const bool id_ok = person.id >= 0 && person.id < (Index{1} << 20);
    const bool state_ok = person.position.allFinite() && person.velocity.allFinite();
    const bool bounds_ok = std::isfinite(person.position_error_bound) && person.position_error_bound >= 0.0 &&
                           std::isfinite(person.velocity_error_bound) && person.velocity_error_bound >= 0.0;
    if (id_ok && state_ok && bounds_ok) continue;  // messages are built only on failure
    const std::string where = "CollisionBlock::update: people[" + std::to_string(p) + "]";
    require(id_ok, where + ".id: expected in [0, 2^20), got " + std::to_string(person.id));
    require(state_ok, where + ": expected a finite position and velocity");
    require(bounds_ok, where + ": expected finite error bounds >= 0");
  }

  block_.clear();
  num_samples_ = N;
  num_people_ = M;
  num_degenerate_ = 0;
  planes_.resize(static_cast<std::size_t>(N * M));
  for (Index i = 1; i <= N; ++i) {
    const double t = static_cast<double>(i) * sampling_period;
    const Vector2 reference = reference_com.row(i - 1).transpose();
    for (Index p = 0; p < M; ++p) {
      const crowd::PerceivedPerson& person = people[static_cast<std::size_t>(p)];
      const crowd::HalfPlane plane = crowd::collision_halfplane(reference, person, min_separation, t);
      planes_[static_cast<std::size_t>((i - 1) * M + p)] = plane;
      if (plane.degenerate) ++num_degenerate_;
      block_.add(i, plane.normal, plane.offset, static_cast<std::uint32_t>(person.id));
    }
  }
}

}  // namespace crowdwalk::strategies
