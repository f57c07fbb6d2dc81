// crowdwalk solve: placeholder until the LexLS reader lands.
#include "commands.hpp"

namespace crowdwalk::app {
void add_solve_command(CLI::App& app) { app.add_subcommand("solve", "Solve a hierarchy in LexLS text format"); }
}  // namespace crowdwalk::app
