#include "crowdwalk/eval/merge.hpp"

#include <algorithm>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/files.hpp"
#include "crowdwalk/eval/journal.hpp"
#include "crowdwalk/eval/manifest.hpp"
#include "crowdwalk/eval/run_row.hpp"
#include "crowdwalk/eval/sha256.hpp"
#include "crowdwalk/eval/sweep.hpp"

namespace crowdwalk::eval {

namespace fs = std::filesystem;

MergeResult merge_sweeps(const std::vector<fs::path>& shard_dirs, const fs::path& out) {
  require(!shard_dirs.empty(), "merge: expected at least one shard folder, got none");
  std::vector<Manifest> manifests;
  for (const auto& dir : shard_dirs) manifests.push_back(read_manifest(dir));
  const Manifest& first = manifests.front();
  const std::string first_name = shard_dirs.front().string();
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    const Manifest& m = manifests[i];
    const std::string name = shard_dirs[i].string();
    if (!m.merged_from.empty()) throw InvalidInput(name + ": expected the folder of a shard, got a merged sweep");
    if (m.sweep_hash != first.sweep_hash) {
      throw InvalidInput(name + ": holds another sweep than " + first_name + " (sweep hash " + m.sweep_hash + " of " +
                         m.sweep_source + ", not " + first.sweep_hash + " of " + first.sweep_source + ")");
    }
    if (m.program_version != first.program_version) {
      throw InvalidInput(name + ": was written by crowdwalk " + m.program_version + ", " + first_name + " by crowdwalk " +
                         first.program_version + " (shards of one sweep come from one program)");
    }
    if (m.runner != first.runner) {
      throw InvalidInput(name + ": holds runs of the runner '" + m.runner + "', " + first_name + " of '" + first.runner +
                         "' (shards of one sweep come from one runner)");
    }
    if (m.shard.count != first.shard.count) {
      throw InvalidInput(name + ": holds shard " + to_string(m.shard) + ", " + first_name + " shard " +
                         to_string(first.shard) + " (expected shards of one split)");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (manifests[j].shard.index == m.shard.index) {
        throw InvalidInput(name + ": holds shard " + to_string(m.shard) + ", given already as " + shard_dirs[j].string());
      }
    }
    if (!m.complete) {
      throw InvalidInput(name + ": shard " + to_string(m.shard) +
                         " is not complete (run its sweep command again to finish it)");
    }
    if (!(m.crowd_files == first.crowd_files)) {
      throw InvalidInput(name + ": its crowd files differ from those of " + first_name +
                         " (expected the same stored crowds in every shard)");
    }
  }
  if (static_cast<Index>(manifests.size()) != first.shard.count) {
    for (Index s = 0; s < first.shard.count; ++s) {
      const bool present =
          std::any_of(manifests.begin(), manifests.end(), [&](const Manifest& m) { return m.shard.index == s; });
      if (!present) {
        throw InvalidInput("merge: expected all " + std::to_string(first.shard.count) + " shards, got " +
                           std::to_string(manifests.size()) + " (shard " + std::to_string(s) + "/" +
                           std::to_string(first.shard.count) + " is missing)");
      }
    }
  }

  // The rows: each shard's runs.csv as its manifest recorded it, ids as the sweep's.
  const SweepSpec spec = sweep_of_folder(shard_dirs.front());
  const std::vector<PlannedRun> runs = expand_grid(spec);
  std::vector<RunRow> rows;
  for (std::size_t i = 0; i < manifests.size(); ++i) {
    std::vector<RunRow> shard_rows = read_recorded_runs(shard_dirs[i], manifests[i]);
    for (const RunRow& row : shard_rows) {
      const bool known = row.run_index >= 0 && row.run_index < static_cast<Index>(runs.size()) &&
                         runs[static_cast<std::size_t>(row.run_index)].id == row.run_id &&
                         manifests[i].shard.contains(row.run_index);
      if (!known) {
        throw InvalidInput((shard_dirs[i] / "runs.csv").string() + ": run " + std::to_string(row.run_index) + " (" + row.run_id +
                           ") is not a run of shard " + to_string(manifests[i].shard) + " of this sweep");
      }
    }
    rows.insert(rows.end(), shard_rows.begin(), shard_rows.end());
  }
  std::sort(rows.begin(), rows.end(), [](const RunRow& a, const RunRow& b) { return a.run_index < b.run_index; });
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].run_index != static_cast<Index>(k)) {
      throw InvalidInput("merge: expected every run 0.." + std::to_string(runs.size() - 1) + " once, run " +
                         std::to_string(k) + " is " + (rows[k].run_index < static_cast<Index>(k) ? "twice" : "missing"));
    }
  }
  if (rows.size() != runs.size()) {
    throw InvalidInput("merge: expected " + std::to_string(runs.size()) + " runs, got " + std::to_string(rows.size()));
  }

  // The merged folder.
  if (fs::exists(out)) {
    if (fs::exists(out / "manifest.json")) throw InvalidInput(out.string() + ": holds a sweep already: use another --out folder");
    if (!fs::is_empty(out)) throw InvalidInput(out.string() + ": expected a new or empty folder, got a folder with files");
  }
  create_output_folder(out);
  if (fs::exists(shard_dirs.front() / "crowds")) {
    fs::copy(shard_dirs.front() / "crowds", out / "crowds", fs::copy_options::recursive);
  }
  for (const CrowdFileHash& f : first.crowd_files) {
    if (sha256_file_hex(out / f.file) != f.sha256) {
      throw InvalidInput((shard_dirs.front() / f.file).string() + ": expected the crowd file recorded in manifest.json");
    }
  }
  const std::string csv = runs_csv_text(rows);
  write_file_atomically(out / "runs.csv", csv);
  Manifest merged = first;
  merged.shard = Shard{};
  merged.shard_runs = static_cast<Index>(rows.size());
  merged.merged_from.clear();
  for (const auto& dir : shard_dirs) merged.merged_from.push_back(dir.string());
  merged.complete = true;
  merged.runs_sha256 = sha256_hex(csv);
  merged.jobs = 0;
  merged.wall_seconds = 0.0;
  for (const Manifest& m : manifests) merged.wall_seconds += m.wall_seconds;
  write_file_atomically(out / "manifest.json", merged.to_json());
  return MergeResult{static_cast<Index>(manifests.size()), static_cast<Index>(rows.size())};
}

}  // namespace crowdwalk::eval
