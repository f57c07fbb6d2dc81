// Writing a run to disk: trace.csv (one row per control cycle), summary.json (settings, outcome,
// statistics), footsteps.csv (every footprint), people.csv and plan.csv (for the viewer), each
// written atomically (a temporary file renamed into place).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

#include "crowdwalk/sim/scenario.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::sim {

/// The per-sample fields of trace.csv, declared once (name, type, unit, meaning), in column order.
[[nodiscard]] const std::vector<FieldInfo>& trace_columns();
/// Their names, comma-separated (the header line).
[[nodiscard]] const std::string& trace_header();
/// Writes the header line and one line per record.
void write_trace_csv(std::ostream& out, const std::vector<CycleRecord>& records);
/// people.csv: one row per person and cycle (doc/scenario-format.md); estimates empty when unseen.
[[nodiscard]] const std::string& people_header();
void write_people_csv(std::ostream& out, const std::vector<PersonSample>& people, double sampling_period);
/// plan.csv: the plan applied at each cycle, samples i = 1..N′ from t on.
[[nodiscard]] const std::string& plan_header();
void write_plan_csv(std::ostream& out, const std::vector<PlanSample>& plan);
/// footsteps.csv (doc/scenario-format.md, the viewer's format): the landed feet, and with
/// `planned` the planned footsteps of every cycle too.
[[nodiscard]] const std::string& footsteps_header();
void write_footsteps_csv(std::ostream& out, const std::vector<FootstepSample>& footsteps, bool planned = true);
/// The summary as JSON text.
[[nodiscard]] std::string summary_json(const Scenario& scenario, const RunSummary& summary);

/// Creates `dir` if needed and writes dir/trace.csv, dir/summary.json and dir/footsteps.csv (its
/// landed feet; the planned footsteps too with `viewer_data`), and with `viewer_data` [default]
/// dir/people.csv (when there are people) and dir/plan.csv.
void write_run(const std::filesystem::path& dir, const Scenario& scenario, const RunResult& result,
               bool viewer_data = true);

}  // namespace crowdwalk::sim
