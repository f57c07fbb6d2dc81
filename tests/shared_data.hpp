// Locating ../shared/data for tests: tests that need it call GTEST_SKIP with a clear message
// when it is absent (a user's clone has no ../shared).
#pragma once

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

namespace crowdwalk::testing {

/// The shared data folder: $CROWDWALK_SHARED_DIR if set, else the path configured by CMake.
inline std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("CROWDWALK_SHARED_DIR"); env != nullptr && *env != '\0') return env;
  return CROWDWALK_SHARED_DIR;
}

/// shared_dir()/relative, or an empty path when it does not exist.
inline std::filesystem::path shared_path(const std::filesystem::path& relative) {
  auto path = shared_dir() / relative;
  return std::filesystem::exists(path) ? path : std::filesystem::path{};
}

}  // namespace crowdwalk::testing

/// Skips the current test when shared data `relative` is absent.
#define CROWDWALK_REQUIRE_SHARED(var, relative)                                                  \
  const auto var = ::crowdwalk::testing::shared_path(relative);                                 \
  if (var.empty()) {                                                                             \
    GTEST_SKIP() << "shared data " << (relative) << " not found under "                          \
                 << ::crowdwalk::testing::shared_dir()                                            \
                 << " (set CROWDWALK_SHARED_DIR to the folder holding data/); skipping";          \
  }
