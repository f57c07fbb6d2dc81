// The stored crowd sets of the paper (§V): for each (M, ṁˣ), `count` crowds drawn from seeds
// derived from one base seed, saved as crowd-000.csv, crowd-001.csv, … in one folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "crowdwalk/crowd/crowd.hpp"

namespace crowdwalk::crowd {

/// The seed of crowd k of a set: derive_seed(base_seed, k) (crowdwalk/core/random.hpp).
[[nodiscard]] std::uint64_t crowd_set_seed(std::uint64_t base_seed, Index k);

/// "crowd-%03d.csv" (k = 7 → "crowd-007.csv"; k ≥ 1000 simply gets more digits).
[[nodiscard]] std::string crowd_set_file_name(Index k);

/// `count` crowds, crowd k = generate_crowd(settings, crowd_set_seed(base_seed, k)), its
/// description naming the set. Throws crowdwalk::InvalidInput for count < 0 or bad settings.
[[nodiscard]] std::vector<Crowd> generate_crowd_set(const CrowdSettings& settings, std::uint64_t base_seed,
                                                    Index count = 100);

/// Saves crowd k to dir/crowd_set_file_name(k) (each file atomically), creating `dir` if needed.
/// Throws crowdwalk::InvalidInput, before writing anything, if `dir` already holds a crowd-<n>.csv
/// with n ≥ crowds.size() (so that a smaller set never leaves stale members behind).
void save_crowd_set(const std::filesystem::path& dir, std::span<const Crowd> crowds);

/// Loads every dir/crowd-<n>.csv in order of n. Throws crowdwalk::InvalidInput if `dir` is not a
/// folder, holds no crowd file, or the numbers are not exactly 0..count−1 (a missing member).
[[nodiscard]] std::vector<Crowd> load_crowd_set(const std::filesystem::path& dir);

}  // namespace crowdwalk::crowd
