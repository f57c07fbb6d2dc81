// A block of rows of the walking problem (a constraint or an objective): it knows how many rows
// it needs and writes them into rows reserved for it in a flat lexls::Hierarchy.
#pragma once

#include <cstdint>
#include <span>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/walking/horizon_problem.hpp"

namespace crowdwalk::walking {

/// Identifies a row across control cycles, for warm starting: (absolute sample, local index)
/// written by the block; the controller adds the block's tag in the top bits.
using RowKey = std::uint64_t;

inline constexpr int kRowKeyTagShift = 58;
inline constexpr int kRowKeySampleShift = 20;
/// Local indices must be below 2^20; absolute samples below 2^38.
[[nodiscard]] inline RowKey make_row_key(Index absolute_sample, Index local) {
  return (static_cast<RowKey>(absolute_sample) << kRowKeySampleShift) | static_cast<RowKey>(local);
}

/// A block's rows are split into parts (per-sample blocks: part p holds the rows of sample p + 1,
/// so that a strategy can place F_i or C_i in level i). Blocks hold no per-cycle state other than
/// what they are given; they read the cycle from a HorizonProblem.
class Block {
 public:
  virtual ~Block() = default;
  /// Number of parts for this cycle (e.g. N′ for a per-sample block, 1 otherwise).
  [[nodiscard]] virtual Index num_parts(const HorizonProblem& problem) const = 0;
  /// Rows of part `part` (0 ≤ part < num_parts).
  [[nodiscard]] virtual Index num_rows(const HorizonProblem& problem, Index part) const = 0;
  /// Writes part `part` into rows [first_row, first_row + num_rows(part)) of `h`, whose A entries
  /// are zero on entry, and the key of each row into `keys` (size num_rows(part)).
  virtual void write(const HorizonProblem& problem, Index part, lexls::Hierarchy& h, Index first_row,
                     std::span<RowKey> keys) const = 0;
};

}  // namespace crowdwalk::walking
