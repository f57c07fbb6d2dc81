// Sub-commands of the crowdwalk program: each lives in its own cmd_<name>.cpp and registers
// itself on the CLI11 application. Errors of user input are reported by main() as
// "crowdwalk: error: <message>" with exit code 2.
#pragma once

#include <CLI/CLI.hpp>

namespace crowdwalk::app {

/// `crowdwalk solve FILE [--json] [--repeat K]`: solve a hierarchy stored in LexLS format.
void add_solve_command(CLI::App& app);

/// `crowdwalk run SCENARIO --out DIR [--dump-hierarchy CYCLE FILE]`: run a scenario, write
/// DIR/trace.csv and DIR/summary.json.
void add_run_command(CLI::App& app);

/// `crowdwalk compare SCENARIO --strategies a,b,... [--seed K]`: run a scenario with each strategy
/// and print a comparison table.
void add_compare_command(CLI::App& app);

/// `crowdwalk view DIR [--out FILE] [--figure PREFIX]`: write the replay page of a run directory
/// (doc/viewer.md) and/or its still figure.
void add_view_command(CLI::App& app);

/// `crowdwalk sweep FILE --out DIR [--jobs J] [--shard i/n]`: run a sweep's grid of runs (doc/eval.md).
void add_sweep_command(CLI::App& app);

/// `crowdwalk merge DIR... --out DIR`: join the shards of one sweep.
void add_merge_command(CLI::App& app);

/// `crowdwalk report DIR`: DIR/report/report.md, tables and plots of a sweep folder.
void add_report_command(CLI::App& app);

/// `crowdwalk columns [--markdown]`: every output column, from the declarations (JSON).
void add_columns_command(CLI::App& app);

}  // namespace crowdwalk::app
