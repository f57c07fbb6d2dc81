#include "crowdwalk/crowd/neighbour_grid.hpp"

namespace crowdwalk::crowd {

void NeighbourGrid::build(const std::vector<Vector2>& positions, double cell_size) {
  positions_.assign(positions.begin(), positions.end());
  const auto n = static_cast<Index>(positions_.size());
  Vector2 lo = Vector2::Constant(kInfinity), hi = Vector2::Constant(-kInfinity);
  for (const Vector2& p : positions_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (n == 0) {
    lo.setZero();
    hi.setZero();
  }
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  cell_ = std::max(cell_size, extent / static_cast<double>(kMaxCellsPerAxis - 1));
  min_ = lo;
  nx_ = static_cast<Index>(std::floor((hi.x() - lo.x()) / cell_)) + 1;
  ny_ = static_cast<Index>(std::floor((hi.y() - lo.y()) / cell_)) + 1;
  nx_ = std::clamp<Index>(nx_, 1, kMaxCellsPerAxis);
  ny_ = std::clamp<Index>(ny_, 1, kMaxCellsPerAxis);
  start_.assign(static_cast<std::size_t>(nx_ * ny_ + 1), 0);
  cell_index_.resize(static_cast<std::size_t>(n));
  for (Index j = 0; j < n; ++j) {
    const Index c = cell_of(positions_[j].y(), min_.y(), ny_) * nx_ + cell_of(positions_[j].x(), min_.x(), nx_);
    cell_index_[j] = c;
    ++start_[c + 1];
  }
  for (Index c = 0; c < nx_ * ny_; ++c) start_[c + 1] += start_[c];
  order_.resize(static_cast<std::size_t>(n));
  // Counting sort, stable: points of a cell stay in index order.
  for (Index j = 0; j < n; ++j) order_[start_[cell_index_[j]]++] = j;
  for (Index c = nx_ * ny_; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

}  // namespace crowdwalk::crowd
