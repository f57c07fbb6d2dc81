// A lexicographic least-squares problem (paper eq. 1-3), stored flat: one row-major matrix of
// stacked rows with their bounds, and the offsets where each priority level begins.
#pragma once

#include <span>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::lexls {

/// P levels of rows `lower_i ≤ a_i·x − v_i ≤ upper_i` over n variables, level 0 the most
/// important (the paper's level 1). A row with lower = upper is an equality; ±∞ bounds make a
/// row one-sided (or free). Rows that touch a single variable are detected by the solver and
/// handled as simple bounds, at any level.
///
/// Storage: `A` is (m × n) row-major, `lower`/`upper` are (m), and level j owns rows
/// [level_begin(j), level_end(j)). Fill rows in place after `resize()`; the solver never
/// copies a hierarchy.
class Hierarchy {
 public:
  Hierarchy() = default;
  /// n variables, levels of the given row counts; A = 0, bounds = (−∞, +∞).
  Hierarchy(Index num_variables, std::span<const Index> level_sizes) { resize(num_variables, level_sizes); }

  /// Resizes (allocating only when the size grows) and clears to A = 0, bounds (−∞, +∞).
  void resize(Index num_variables, std::span<const Index> level_sizes);

  /// Appends a level of `rows` rows (A = 0, bounds (−∞, +∞)) and returns its index. Allocates.
  Index add_level(Index rows);

  [[nodiscard]] Index num_variables() const { return A.cols(); }
  [[nodiscard]] Index num_rows() const { return A.rows(); }
  [[nodiscard]] Index num_levels() const { return static_cast<Index>(level_offsets_.size()) - 1; }
  [[nodiscard]] Index level_begin(Index level) const { return level_offsets_[static_cast<std::size_t>(level)]; }
  [[nodiscard]] Index level_end(Index level) const { return level_offsets_[static_cast<std::size_t>(level) + 1]; }
  [[nodiscard]] Index level_size(Index level) const { return level_end(level) - level_begin(level); }
  /// Level offsets, (P + 1) entries, first 0 and last m.
  [[nodiscard]] const std::vector<Index>& level_offsets() const { return level_offsets_; }
  /// The level that owns `row`.
  [[nodiscard]] Index level_of_row(Index row) const;

  /// Sets row `row` to `lower ≤ a·x ≤ upper`.
  void set_row(Index row, const Eigen::Ref<const Vector>& a, double lower, double upper);

  /// Throws crowdwalk::InvalidInput, naming level and row, if a size is inconsistent, an entry
  /// of A or a bound is NaN, an entry of A is infinite, lower > upper, or lower = upper = ±∞.
  void validate() const;
  /// validate() without the check of A's entries: the layout, the sizes and the bounds. For a
  /// caller that reads every entry of A anyway and calls validate() when one is not finite (the
  /// solver does, in its pass over the rows for their norms).
  void validate_bounds() const;

  RowMatrix A;    ///< (m × n) stacked rows a_i
  Vector lower;   ///< (m) lower bounds, −∞ allowed
  Vector upper;   ///< (m) upper bounds, +∞ allowed

 private:
  void check_layout() const;         // offsets cover the rows, bounds have m entries
  void check_bounds(Index i) const;  // row i's bounds
  std::vector<Index> level_offsets_{0};
};

}  // namespace crowdwalk::lexls
