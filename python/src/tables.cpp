// The run's CSV files (trace, people, plan, footsteps) as numpy columns, read from the text their
// writers produce: every column the writer declares, under its name, without a second list here.
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "bindings.hpp"
#include "crowdwalk/core/error.hpp"

namespace crowdwalk::python {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    if (comma == std::string_view::npos) return cells;
    begin = comma + 1;
  }
}

bool parse_double(std::string_view cell, double& value) {
  if (cell.empty()) {
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  return ec == std::errc{} && end == cell.data() + cell.size();
}

}  // namespace

py::dict csv_columns(std::string_view text, std::string_view source) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  require(!lines.empty(), std::string(source) + ": expected a header line, got an empty text");
  const std::vector<std::string_view> names = split(lines[0]);
  const std::size_t rows = lines.size() - 1;
  std::vector<std::vector<std::string_view>> cells(names.size());
  for (auto& column : cells) column.reserve(rows);
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const std::vector<std::string_view> row = split(lines[r]);
    require(row.size() == names.size(), std::string(source) + ": line " + std::to_string(r + 1) + ": expected " +
                                            std::to_string(names.size()) + " cells, got " + std::to_string(row.size()));
    for (std::size_t c = 0; c < row.size(); ++c) cells[c].push_back(row[c]);
  }
  py::dict out;
  const py::object array = py::module_::import("numpy").attr("array");
  for (std::size_t c = 0; c < names.size(); ++c) {
    py::array_t<double> numbers(static_cast<py::ssize_t>(rows));
    double* data = numbers.mutable_data();
    bool numeric = true;
    for (std::size_t r = 0; r < rows && numeric; ++r) numeric = parse_double(cells[c][r], data[r]);
    if (numeric) {
      out[py::str(std::string(names[c]))] = numbers;
      continue;
    }
    py::list strings(rows);
    for (std::size_t r = 0; r < rows; ++r) strings[r] = py::str(std::string(cells[c][r]));
    out[py::str(std::string(names[c]))] = array(strings, py::arg("dtype") = "str");
  }
  return out;
}

}  // namespace crowdwalk::python
