// Running a sweep into a folder: crowds generated once and stored, runs on J threads (one runner
// each), finished rows journaled so that an interrupted sweep resumes, runs.csv rebuilt
// atomically in the canonical order at the end; and replaying one run alone.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "crowdwalk/eval/grid.hpp"
#include "crowdwalk/eval/run_row.hpp"
#include "crowdwalk/eval/runner.hpp"
#include "crowdwalk/eval/sweep_spec.hpp"

namespace crowdwalk::eval {

/// Progress of a sweep, after each finished run.
struct SweepProgress {
  Index done = 0;          ///< runs of the shard finished (including those found in the journal)
  Index total = 0;         ///< runs of the shard
  Index done_now = 0;      ///< runs finished by this invocation
  double elapsed_s = 0.0;  ///< since this invocation started running
  /// Remaining time at the rate of this invocation [s]; < 0 while unknown.
  double eta_s = -1.0;
};

struct SweepOptions {
  std::filesystem::path out;  ///< the sweep folder (created if needed)
  Index jobs = 0;             ///< worker threads; 0: std::thread::hardware_concurrency()
  Shard shard{};
  /// Set (e.g. by a SIGINT handler) to stop: no new run starts; running ones finish and are
  /// journaled. Optional.
  const std::atomic<bool>* stop = nullptr;
  /// Start at most this many runs in this invocation (< 0: no limit); for tests of resuming.
  Index max_runs = -1;
  /// Called after each finished run, serialized (never concurrently). Optional.
  std::function<void(const SweepProgress&)> on_progress{};
};

struct SweepResult {
  Index total = 0;         ///< runs of the shard
  Index done = 0;          ///< finished, journal included
  Index resumed = 0;       ///< found in the journal at the start
  Index ran = 0;           ///< run by this invocation
  bool complete = false;   ///< done == total: runs.csv and the final manifest are written
  bool dropped_torn_line = false;  ///< the journal's torn last line was dropped
  Index jobs = 0;
  double wall_seconds = 0.0;
};

/// Runs the shard's runs of `spec` into options.out:
/// 1. expands the grid and calls runner.check() on every run (errors before any run starts);
/// 2. refuses an out folder that holds another sweep, another shard of it, or a manifest written
///    by another program version (crowdwalk::InvalidInput naming both);
/// 3. loads the crowd sets from out/crowds/… when present, else generates them
///    (crowd::generate_crowd_set with the sweep's seed) and saves them; writes manifest.json;
/// 4. reads out/journal.csv and skips the runs it holds; runs the rest on `jobs` threads, each
///    with its own runner from `factory`, appending each finished row to the journal;
/// 5. when every run is done, writes out/runs.csv (rows by run index) and the final manifest
///    atomically.
/// A runner's exception stops the sweep (rows already finished stay in the journal) and is
/// rethrown, an InvalidInput prefixed with "run <index> (<id>): ".
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options, const RunnerFactory& factory);

/// Runs planned run `run_index` of the sweep in `dir` alone, on its stored crowd, with a fresh
/// runner: the row the sweep should have written. Throws crowdwalk::InvalidInput when the folder
/// is not a sweep folder or the index is not a run of it.
[[nodiscard]] RunRow replay_run(const std::filesystem::path& dir, Index run_index, const RunnerFactory& factory);
/// The index of the run with this id in the sweep of `dir` (crowdwalk::InvalidInput when none).
[[nodiscard]] Index find_run_index(const std::filesystem::path& dir, const std::string& run_id);

/// The sweep of a sweep folder, parsed back from its manifest (the scenario text included).
[[nodiscard]] SweepSpec sweep_of_folder(const std::filesystem::path& dir);

}  // namespace crowdwalk::eval
