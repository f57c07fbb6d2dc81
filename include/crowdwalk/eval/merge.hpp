// Joining the folders of the shards of one sweep into one folder equal to the unsharded sweep.
#pragma once

#include <filesystem>
#include <vector>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::eval {

struct MergeResult {
  Index shards = 0;
  Index runs = 0;
};

/// Checks the shards' manifests (crowdwalk::InvalidInput naming the folder for: a different
/// sweep hash, program version or shard count; a shard given twice or missing; a shard not
/// complete; different crowd files), then writes out/runs.csv (every run, by run index),
/// out/crowds/ (copied from the first shard) and out/manifest.json (shard 0/1, merged_from).
/// `out` must not hold a sweep already.
MergeResult merge_sweeps(const std::vector<std::filesystem::path>& shard_dirs, const std::filesystem::path& out);

}  // namespace crowdwalk::eval
