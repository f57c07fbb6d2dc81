// A uniform grid over points for fixed-radius neighbour queries (the crowd models' neighbour
// search): build in O(n), query the cells around a point instead of every pair.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::crowd {

class NeighbourGrid {
 public:
  /// Reserves the cell table at its largest size, so that build() never allocates for it.
  NeighbourGrid() { start_.reserve(static_cast<std::size_t>(kMaxCellsPerAxis * kMaxCellsPerAxis + 1)); }

  /// Sorts `positions` [m] into square cells of side ≥ `cell_size` > 0 [m] (enlarged when the
  /// points spread over more than kMaxCellsPerAxis cells along an axis). Keeps a copy of the
  /// positions. No allocation once the buffers have the capacity.
  void build(const std::vector<Vector2>& positions, double cell_size);

  /// Calls f(j, squared distance) for every point j with ‖p_j − p‖ ≤ radius, in no fixed order
  /// (the caller sorts when order matters).
  template <class F>
  void for_each_within(const Vector2& p, double radius, F&& f) const {
    if (positions_.empty()) return;
    const double r2 = radius * radius;
    const Index x0 = cell_of(p.x() - radius, min_.x(), nx_), x1 = cell_of(p.x() + radius, min_.x(), nx_);
    const Index y0 = cell_of(p.y() - radius, min_.y(), ny_), y1 = cell_of(p.y() + radius, min_.y(), ny_);
    for (Index cy = y0; cy <= y1; ++cy) {
      for (Index cx = x0; cx <= x1; ++cx) {
        const Index cell = cy * nx_ + cx;
        for (Index s = start_[cell]; s < start_[cell + 1]; ++s) {
          const Index j = order_[s];
          const double d2 = (positions_[j] - p).squaredNorm();
          if (d2 <= r2) f(j, d2);
        }
      }
    }
  }

  static constexpr Index kMaxCellsPerAxis = 128;

 private:
  [[nodiscard]] Index cell_of(double coordinate, double origin, Index count) const {
    const double c = std::floor((coordinate - origin) / cell_);
    if (!(c > 0.0)) return 0;  // also NaN
    return std::min<Index>(count - 1, static_cast<Index>(std::min(c, 1e9)));
  }

  std::vector<Vector2> positions_;
  std::vector<Index> start_;  // (nx·ny + 1) offsets into order_
  std::vector<Index> order_;  // point indices grouped by cell
  std::vector<Index> cell_index_;
  Vector2 min_ = Vector2::Zero();
  double cell_ = 1.0;
  Index nx_ = 1, ny_ = 1;
};

}  // namespace crowdwalk::crowd
