// crowdwalk columns [--markdown | --settings-markdown]: the machine-readable list of every output
// column, written from the declarations (eval/columns.hpp); --markdown and --settings-markdown
// print the tables of the per-run result fields and of the settings that doc/runs-columns.md holds.
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "crowdwalk/eval/columns.hpp"

namespace crowdwalk::app {

void add_columns_command(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto settings_markdown = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "columns", "Print the columns of runs.csv, summary.json, trace.csv and cells.csv as JSON, from their declarations");
  cmd->add_flag("--markdown", *markdown, "The table of the per-run result fields (doc/runs-columns.md) instead");
  cmd->add_flag("--settings-markdown", *settings_markdown,
                "The table of the run settings and sweep axes (doc/runs-columns.md) instead");
  cmd->callback([markdown, settings_markdown] {
    const std::string text = *markdown            ? eval::run_fields_markdown()
                             : *settings_markdown ? eval::settings_markdown()
                                                  : eval::columns_json();
    std::fwrite(text.data(), 1, text.size(), stdout);
  });
}

}  // namespace crowdwalk::app
