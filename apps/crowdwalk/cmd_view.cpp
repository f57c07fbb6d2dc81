// crowdwalk view DIR [--out FILE] [--figure PREFIX]: the replay page of a run directory (one
// self-contained HTML file) and, on request, its still figure (PREFIX.png, PREFIX.svg).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "commands.hpp"
#include "viewer/viewer_page.hpp"

namespace crowdwalk::app {
namespace {

struct ViewOptions {
  std::string dir;
  std::string out;
  std::string figure;
};

void view_run(const ViewOptions& options) {
  // The page is written unless only a figure was asked for.
  if (!options.out.empty() || options.figure.empty()) {
    const std::filesystem::path out =
        options.out.empty() ? std::filesystem::path(options.dir) / "view.html" : std::filesystem::path(options.out);
    const std::size_t bytes = viewer::write_viewer_page(options.dir, out);
    std::printf("wrote %s (%.0f kB)\n", out.string().c_str(), static_cast<double>(bytes) / 1000.0);
  }
  if (!options.figure.empty()) {
    viewer::write_run_figure(options.dir, options.figure);
    std::printf("wrote %s.png and %s.svg\n", options.figure.c_str(), options.figure.c_str());
  }
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto options = std::make_shared<ViewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write the replay page of a run directory (one HTML file, no network) and/or its still figure");
  cmd->add_option("dir", options->dir, "Run directory (trace.csv, summary.json, ...: doc/viewer.md)")->required();
  cmd->add_option("--out", options->out, "The page to write [default: DIR/view.html]");
  cmd->add_option("--figure", options->figure,
                  "Also (or, without --out, only) write the still figure PREFIX.png and PREFIX.svg "
                  "(needs /usr/bin/python3 with matplotlib)")
      ->type_name("PREFIX");
  cmd->callback([options] { view_run(*options); });
}

}  // namespace crowdwalk::app
