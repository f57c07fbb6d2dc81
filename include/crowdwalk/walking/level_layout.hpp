// Which blocks go to which priority level of the walking hierarchy: a small description that a
// strategy writes (formulation §5); the controller resolves block names once.
#pragma once

#include <string>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::walking {

/// Every part from `first_part` on.
inline constexpr Index kAllParts = -1;

/// Parts [first_part, first_part + num_parts) of the block called `block` (per-sample blocks:
/// part p holds sample p + 1). Parts beyond the cycle's horizon are skipped.
struct LevelEntry {
  std::string block;
  Index first_part = 0;
  Index num_parts = kAllParts;
};

/// levels[0] is the most important level (the paper's level 1).
struct LevelLayout {
  std::vector<std::vector<LevelEntry>> levels;

  /// The robot alone: level 1 {F, S_N}, level 2 {O}.
  [[nodiscard]] static LevelLayout walking();
};

/// Names of the built-in blocks.
inline constexpr const char* kFeasibilityBlockName = "F";
inline constexpr const char* kStopBlockName = "S_N";
inline constexpr const char* kObjectiveBlockName = "O";

}  // namespace crowdwalk::walking
