// The replay page of a run: one self-contained HTML file (page template, script, style and the
// run's data embedded; no network), written by `crowdwalk view` and `crowdwalk run --html`.
#pragma once

#include <filesystem>
#include <string>

#include "viewer/run_data.hpp"

namespace crowdwalk::viewer {

/// The page for `data` (the template of viewer.html with viewer.css, viewer.js and
/// run_data_json(data) in place).
[[nodiscard]] std::string viewer_page_html(const RunData& data);

/// Reads `run_dir` (read_run_dir) and writes its page to `html_path` through a temporary file
/// renamed into place. Throws crowdwalk::InvalidInput naming the damaged file and line, or
/// "<html_path>: cannot write (...)". Returns the page's size [bytes].
std::size_t write_viewer_page(const std::filesystem::path& run_dir, const std::filesystem::path& html_path);

/// Writes the still figure PREFIX.png and PREFIX.svg of `run_dir` by running
/// scripts/figure/run_figure.py with /usr/bin/python3 (matplotlib). Checks the run folder first
/// (read_run_dir). Throws crowdwalk::InvalidInput when the folder is damaged, when python3,
/// matplotlib or the script is missing, or when the script fails.
void write_run_figure(const std::filesystem::path& run_dir, const std::filesystem::path& prefix);

}  // namespace crowdwalk::viewer
