// Writing a run to disk: trace.csv (one row per control cycle) and summary.json (settings,
// outcome, statistics), each written atomically (a temporary file renamed into place).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "crowdwalk/sim/scenario.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {

/// The columns of trace.csv, comma-separated (doc/scenario-format.md describes them).
[[nodiscard]] const std::string& trace_header();
/// Writes the header line and one line per record.
void write_trace_csv(std::ostream& out, const std::vector<CycleRecord>& records);
/// The summary as JSON text.
[[nodiscard]] std::string summary_json(const Scenario& scenario, const RunSummary& summary);

/// Writes `contents` to `path` through a temporary file in the same folder renamed into place.
/// Throws crowdwalk::InvalidInput "<path>: cannot write (...)" on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& contents);

/// Creates `dir` if needed and writes dir/trace.csv and dir/summary.json.
void write_run(const std::filesystem::path& dir, const Scenario& scenario, const RunResult& result);

}  // namespace crowdwalk::sim
