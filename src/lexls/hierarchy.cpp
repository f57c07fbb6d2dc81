#include "crowdwalk/lexls/hierarchy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "crowdwalk/core/error.hpp"

namespace crowdwalk::lexls {

void Hierarchy::resize(Index num_variables, std::span<const Index> level_sizes) {
  require(num_variables >= 0, "Hierarchy: number of variables: expected >= 0, got " + std::to_string(num_variables));
  level_offsets_.assign(1, 0);
  for (std::size_t j = 0; j < level_sizes.size(); ++j) {
    require(level_sizes[j] >= 0, "Hierarchy: size of level " + std::to_string(j) + ": expected >= 0, got " +
                                     std::to_string(level_sizes[j]));
    require(level_sizes[j] <= std::numeric_limits<Index>::max() - level_offsets_.back(),
            "Hierarchy: size of level " + std::to_string(j) + ": expected a total number of rows that fits in " +
                "an Index, got " + std::to_string(level_offsets_.back()) + " + " + std::to_string(level_sizes[j]));
    level_offsets_.push_back(level_offsets_.back() + level_sizes[j]);
  }
  const Index m = level_offsets_.back();
  A.setZero(m, num_variables);
  lower.setConstant(m, -kInfinity);
  upper.setConstant(m, kInfinity);
}

Index Hierarchy::add_level(Index rows) {
  require(rows >= 0, "Hierarchy::add_level: rows: expected >= 0, got " + std::to_string(rows));
  const Index m = num_rows();
  require(rows <= std::numeric_limits<Index>::max() - m,
          "Hierarchy::add_level: rows: expected a total number of rows that fits in an Index, got " +
              std::to_string(m) + " + " + std::to_string(rows));
  A.conservativeResize(m + rows, Eigen::NoChange);
  A.bottomRows(rows).setZero();
  lower.conservativeResize(m + rows);
  upper.conservativeResize(m + rows);
  lower.tail(rows).setConstant(-kInfinity);
  upper.tail(rows).setConstant(kInfinity);
  level_offsets_.push_back(m + rows);
  return num_levels() - 1;
}

Index Hierarchy::level_of_row(Index row) const {
  require(row >= 0 && row < num_rows(), "Hierarchy::level_of_row: row: expected in [0, " +
                                            std::to_string(num_rows()) + "), got " + std::to_string(row));
  const auto it = std::upper_bound(level_offsets_.begin(), level_offsets_.end(), row);
  return static_cast<Index>(it - level_offsets_.begin()) - 1;
}

void Hierarchy::set_row(Index row, const Eigen::Ref<const Vector>& a, double lo, double up) {
  require(row >= 0 && row < num_rows(), "Hierarchy::set_row: row: expected in [0, " + std::to_string(num_rows()) +
                                            "), got " + std::to_string(row));
  require_size("Hierarchy::set_row: length of a", a.size(), num_variables());
  A.row(row) = a.transpose();
  lower[row] = lo;
  upper[row] = up;
}

namespace {

// "Hierarchy: level j, row r (row i overall)". Messages are built only on failure: validation
// runs inside every solve(), which must not allocate.
std::string where(const Hierarchy& h, Index i) {
  const Index j = h.level_of_row(i);
  return "Hierarchy: level " + std::to_string(j) + ", row " + std::to_string(i - h.level_begin(j)) + " (row " +
         std::to_string(i) + " overall)";
}

}  // namespace

void Hierarchy::check_layout() const {
  const Index m = num_rows();
  if (level_offsets_.empty() || level_offsets_.front() != 0 || level_offsets_.back() != m) {
    throw InvalidInput("Hierarchy: level offsets do not cover the " + std::to_string(m) + " rows");
  }
  require_size("Hierarchy: size of lower", lower.size(), m);
  require_size("Hierarchy: size of upper", upper.size(), m);
}

void Hierarchy::check_bounds(Index i) const {
  if (std::isnan(lower[i]) || std::isnan(upper[i])) {
    throw InvalidInput(where(*this, i) + ": expected bounds that are numbers or ±inf, got [" + format_double(lower[i]) +
                       ", " + format_double(upper[i]) + "]");
  }
  if (lower[i] > upper[i]) {
    throw InvalidInput(where(*this, i) + ": expected lower <= upper, got lower " + format_double(lower[i]) +
                       " > upper " + format_double(upper[i]));
  }
  if (lower[i] == upper[i] && std::isinf(lower[i])) {
    throw InvalidInput(where(*this, i) + ": an equality row needs a finite value, got " + format_double(lower[i]));
  }
}

void Hierarchy::validate_bounds() const {
  check_layout();
  // One pass over all bounds at once: lower <= upper holds for no NaN, and an equality needs a
  // finite value. check_bounds, row by row, runs only to name the first bad row (it was 3 % of a
  // warm solve of the controller's sequence, doc/benchmarks.md §1.7).
  const auto lo = lower.array();
  const auto up = upper.array();
  if ((lo <= up).all() && !((lo == up) && lo.isInf()).any()) return;
  for (Index i = 0; i < num_rows(); ++i) check_bounds(i);
}

void Hierarchy::validate() const {
  check_layout();
  // One vectorized pass: x·0 is 0 for every finite x and NaN for ±inf and NaN.
  const bool coefficients_finite = (A.array() * 0.0).sum() == 0.0;
  for (Index i = 0; i < num_rows(); ++i) {
    // The whole-matrix check above is vectorized; the scan runs only to name the entry (the
    // first bad row is reported, its entries before its bounds).
    for (Index c = 0; !coefficients_finite && c < A.cols(); ++c) {
      if (!std::isfinite(A(i, c))) {
        throw InvalidInput(where(*this, i) + ", column " + std::to_string(c) + ": expected a finite coefficient, got " +
                           format_double(A(i, c)));
      }
    }
    check_bounds(i);
  }
}

}  // namespace crowdwalk::lexls
