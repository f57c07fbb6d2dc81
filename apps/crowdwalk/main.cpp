// The crowdwalk command line: one sub-command per file (see commands.hpp).
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "crowdwalk/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"crowdwalk: safe navigation of a biped robot walking in a crowd"};
  app.require_subcommand(1);
  crowdwalk::app::add_solve_command(app);
  crowdwalk::app::add_run_command(app);
  crowdwalk::app::add_compare_command(app);
  crowdwalk::app::add_view_command(app);
  crowdwalk::app::add_sweep_command(app);
  crowdwalk::app::add_merge_command(app);
  crowdwalk::app::add_report_command(app);
  crowdwalk::app::add_columns_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A command's own exit code (e.g. 130 for an interrupted sweep), already reported by it.
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0; every other parse error (an unknown option, a
    // missing or malformed value) is bad input like any other: exit 2 with the house's prefix.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "crowdwalk: error: %s\nRun with --help for more information.\n", e.what());
    return 2;
  } catch (const crowdwalk::InvalidInput& e) {
    std::fprintf(stderr, "crowdwalk: error: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "crowdwalk: error: out of memory (the inputs are within the documented limits, doc/reliability.md, "
                 "but larger than this machine's memory)\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crowdwalk: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
