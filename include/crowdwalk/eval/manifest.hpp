// manifest.json of a sweep folder: the sweep file's text and hash, the program version, the
// crowd files' hashes, the shard, whether the sweep is complete and the hash of its runs.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "crowdwalk/eval/grid.hpp"

namespace crowdwalk::eval {

struct CrowdFileHash {
  std::string file;    ///< relative to the sweep folder, e.g. "crowds/size-16_speed-0.5/crowd-000.csv"
  std::string sha256;  ///< of the file's bytes
  bool operator==(const CrowdFileHash&) const = default;
};

struct Manifest {
  std::string program_version;  ///< program_version() of the program that wrote it
  /// Runner::name() of the runs: "sim" for the simulation, "fake" for invented records
  /// (`--runner fake`); "" in a manifest written before the runner was recorded.
  std::string runner;
  std::string sweep_source;     ///< the sweep file's path as given
  std::string sweep_text;       ///< its text
  std::string sweep_sha256;     ///< SHA-256 of sweep_text
  std::string scenario_path;    ///< the base scenario as written in the sweep ("" when none)
  std::string scenario_text;
  std::string scenario_sha256;  ///< "" when none
  std::string sweep_hash;       ///< SweepSpec::hash(): what shards of one sweep share
  Index total_runs = 0;         ///< runs of the whole sweep
  Shard shard{};                ///< the runs of this folder: index % count == shard.index
  Index shard_runs = 0;         ///< runs of this shard
  /// Shards this folder was merged from (their folders as given to merge), empty otherwise.
  std::vector<std::string> merged_from{};
  std::vector<CrowdFileHash> crowd_files{};
  bool complete = false;      ///< every run of the shard is in runs.csv
  std::string runs_sha256{};  ///< SHA-256 of runs.csv when complete
  /// Informational only (never compared): worker threads and wall time of the last invocation.
  Index jobs = 0;
  double wall_seconds = 0.0;

  /// JSON text (2-space indent, keys in a fixed order, '\n' at the end).
  [[nodiscard]] std::string to_json() const;
  /// Throws crowdwalk::InvalidInput "<source>: …" when the JSON is malformed or a key is missing.
  [[nodiscard]] static Manifest from_json(const std::string& text, const std::string& source);
};

struct RunRow;
/// DIR/runs.csv of a complete sweep folder, checked against its manifest: the file's sha256 must
/// be manifest.runs_sha256 and its rows manifest.shard_runs (crowdwalk::InvalidInput
/// "<DIR>/runs.csv: expected the runs.csv recorded in manifest.json (sha256 …), got sha256 …"),
/// so that rows edited or deleted by hand are refused, not counted.
[[nodiscard]] std::vector<RunRow> read_recorded_runs(const std::filesystem::path& dir, const Manifest& manifest);

/// Reads DIR/manifest.json (crowdwalk::InvalidInput "<path>: cannot read" when absent).
[[nodiscard]] Manifest read_manifest(const std::filesystem::path& dir);

}  // namespace crowdwalk::eval
