// The data the tests read, all of it in the repository: tests/data/lexls (the LexLS walking-MPC
// file, BSD), tests/data/mpc-sequence (forty control cycles as solver inputs) and data/ucy (the
// UCY recordings, also used by replays). Each folder holds its README with credit and licence.
#pragma once

#include <filesystem>

namespace crowdwalk::testing {

/// `relative` inside the source tree, e.g. repository_path("tests/data/mpc-sequence").
inline std::filesystem::path repository_path(const std::filesystem::path& relative) {
  return std::filesystem::path(CROWDWALK_SOURCE_DIR) / relative;
}

}  // namespace crowdwalk::testing
