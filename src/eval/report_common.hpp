// What report.cpp (the Markdown) and cells.cpp (the cell statistics and the CSV tables) share.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "crowdwalk/eval/run_spec.hpp"

namespace crowdwalk::eval::detail {

/// The text of one RunSpec field, by name (as in the canonical text; "" for an unknown name).
[[nodiscard]] std::string field_text(const RunSpec& spec, const std::string& name);
/// The settings that change from crowd to crowd within a cell (SettingRole::kCrowd).
[[nodiscard]] bool is_crowd_column(const std::string& name);
[[nodiscard]] inline bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace crowdwalk::eval::detail
