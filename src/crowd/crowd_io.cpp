#include "crowdwalk/crowd/crowd_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/files.hpp"
#include "crowdwalk/core/setting_text.hpp"

namespace crowdwalk::crowd {

namespace {

constexpr std::string_view kVersionKey = "crowdwalk-crowd version";
constexpr std::string_view kColumns = "id,x,y,vx,vy";
constexpr std::string_view kSettingsPrefix = "settings.";

/// Settings added to CrowdSettings after format version 1: optional in a file (absent means the
/// default) and not written when they have their default, so every version-1 file still reads
/// and writes byte for byte.
bool is_later_setting(std::string_view name) { return name == "lateral_speed_distribution" || name == "archetype"; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

class Reader {
 public:
  Reader(std::istream& in, std::string_view source) : in_(in), source_(source) {}

  /// Next line (trailing '\r' removed); false at end of file.
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  [[nodiscard]] Index line_number() const { return line_number_; }

  [[noreturn]] void fail(Index line, const std::string& message) const {
    throw InvalidInput(source_ + ":" + std::to_string(line) + ": " + message);
  }
  [[noreturn]] void fail(const std::string& message) const { fail(line_number_, message); }
  [[noreturn]] void fail_file(const std::string& message) const { throw InvalidInput(source_ + ": " + message); }

 private:
  std::istream& in_;
  std::string source_;
  Index line_number_ = 0;
};

struct HeaderValue {
  std::string value;
  Index line = 0;
};

/// Splits "# key: value" into key and value; false if the line is not of that form.
bool split_header(std::string_view line, std::string_view& key, std::string_view& value) {
  if (line.empty() || line.front() != '#') return false;
  line.remove_prefix(1);
  const auto colon = line.find(':');
  if (colon == std::string_view::npos) return false;
  key = trim(line.substr(0, colon));
  value = trim(line.substr(colon + 1));
  return !key.empty();
}

}  // namespace

void write_crowd(std::ostream& out, const Crowd& crowd) {
  validate_crowd(crowd, "write_crowd");
  out << "# " << kVersionKey << ": " << kCrowdFormatVersion << '\n';
  if (!crowd.description.empty()) out << "# description: " << crowd.description << '\n';
  if (crowd.origin) {
    out << "# seed: " << crowd.origin->seed << '\n';
    crowd.origin->settings.visit([&out](const char* name, const auto& value) {
      using T = std::decay_t<decltype(value)>;
      if constexpr (std::is_enum_v<T>) {
        if (is_later_setting(name) && value == T{}) return;  // version-1 files stay byte for byte
      }
      out << "# " << kSettingsPrefix << name << ": ";
      if constexpr (std::is_same_v<T, bool>) {
        out << (value ? "true" : "false");
      } else if constexpr (std::is_enum_v<T>) {
        out << to_string(value);
      } else if constexpr (std::is_floating_point_v<T>) {
        out << format_double(value);
      } else {
        out << value;
      }
      out << '\n';
    });
  }
  out << kColumns << '\n';
  for (const Person& p : crowd.people) {
    out << p.id << ',' << format_double(p.position.x()) << ',' << format_double(p.position.y()) << ','
        << format_double(p.velocity.x()) << ',' << format_double(p.velocity.y()) << '\n';
  }
}

void save_crowd(const std::filesystem::path& path, const Crowd& crowd) {
  std::ostringstream text;
  write_crowd(text, crowd);
  write_file_atomically(path, text.str());
}

Crowd parse_crowd(std::istream& in, std::string_view source_name) {
  Reader reader(in, source_name);
  std::string line;
  const std::string version_line = "# " + std::string(kVersionKey) + ": " + std::to_string(kCrowdFormatVersion);

  // Line 1: the version.
  if (!reader.next(line)) reader.fail(1, "expected " + in_quotes(version_line) + ", got end of file");
  {
    std::string_view key, value;
    if (!split_header(line, key, value) || key != kVersionKey) {
      reader.fail("expected " + in_quotes(version_line) + ", got " + in_quotes(line));
    }
    if (parse_index(value) != Index{kCrowdFormatVersion}) {
      reader.fail("expected format version " + std::to_string(kCrowdFormatVersion) + ", got " + in_quotes(value));
    }
  }

  // Header lines "# key: value", up to the column line.
  std::map<std::string, HeaderValue, std::less<>> header;
  bool columns_found = false;
  while (reader.next(line)) {
    if (line.empty() || line.front() != '#') {
      if (line != kColumns) reader.fail("expected the column header " + in_quotes(kColumns) + ", got " + in_quotes(line));
      columns_found = true;
      break;
    }
    std::string_view key, value;
    if (!split_header(line, key, value)) reader.fail("expected a header line '# key: value', got " + in_quotes(line));
    const bool known = key == "description" || key == "seed" || key.starts_with(kSettingsPrefix);
    if (!known) {
      reader.fail("expected a header key (description, seed or settings.<name>), got " + in_quotes(key));
    }
    const auto [it, inserted] = header.emplace(std::string(key), HeaderValue{std::string(value), reader.line_number()});
    if (!inserted) {
      reader.fail("expected each header key once, got " + in_quotes(key) + " again (first on line " +
                  std::to_string(it->second.line) + ")");
    }
  }
  if (!columns_found) {
    reader.fail(reader.line_number() + 1, "expected the column header " + in_quotes(kColumns) + ", got end of file");
  }
  const Index columns_line = reader.line_number();

  Crowd crowd;
  if (const auto it = header.find("description"); it != header.end()) crowd.description = it->second.value;

  // The origin: the seed and every setting, or none of them.
  const auto seed_it = header.find("seed");
  Index settings_keys = 0;
  for (const auto& [key, value] : header) settings_keys += key.starts_with(kSettingsPrefix) ? 1 : 0;
  if (seed_it == header.end()) {
    if (settings_keys > 0) {
      auto first = header.end();
      for (auto it = header.begin(); it != header.end(); ++it) {
        if (it->first.starts_with(kSettingsPrefix) && (first == header.end() || it->second.line < first->second.line)) {
          first = it;
        }
      }
      reader.fail(first->second.line, "expected '# seed: <integer>' before the settings, got " + in_quotes(first->first) +
                                          " without a seed");
    }
  } else {
    CrowdOrigin origin;
    if (!parse_setting(seed_it->second.value, origin.seed)) {
      reader.fail(seed_it->second.line, "expected an unsigned 64-bit integer seed, got " + in_quotes(seed_it->second.value));
    }
    Index used = 0;
    origin.settings.visit([&](const char* name, auto& field) {
      using T = std::decay_t<decltype(field)>;
      const std::string key = std::string(kSettingsPrefix) + name;
      const auto it = header.find(key);
      if (it == header.end() && is_later_setting(name)) return;  // its default, as in a version-1 file
      if (it == header.end()) {
        reader.fail(columns_line, "expected '# " + key + ": <value>' (every setting is required with a seed), got " +
                                      in_quotes(kColumns));
      }
      ++used;
      const std::string& text = it->second.value;
      bool ok = parse_setting(text, field);
      if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(field);  // drawn numbers: finite
      if (!ok) {
        reader.fail(it->second.line, "expected " + (std::is_floating_point_v<T> ? "a finite number" : expected_setting(field)) +
                                         " for " + key + ", got " + in_quotes(text));
      }
    });
    if (used != settings_keys) {
      for (const auto& entry : header) {  // not a structured binding: clang 14 cannot capture one
        const auto& key = entry.first;
        const auto& value = entry.second;
        if (!key.starts_with(kSettingsPrefix)) continue;
        bool is_field = false;
        origin.settings.visit([&](const char* name, const auto&) { is_field |= key.substr(kSettingsPrefix.size()) == name; });
        if (!is_field) reader.fail(value.line, "expected a known setting, got " + in_quotes(key));
      }
    }
    try {
      origin.settings.validate();
    } catch (const InvalidInput& e) {
      reader.fail_file(e.what());
    }
    crowd.origin = origin;
  }

  // Rows "id,x,y,vx,vy".
  std::unordered_map<Index, Index> id_lines;
  static constexpr const char* kColumnNames[] = {"x", "y", "vx", "vy"};
  std::string_view fields[5];
  while (reader.next(line)) {
    const std::string_view row = line;
    std::size_t count = 0;
    std::size_t begin = 0;
    while (true) {
      const std::size_t comma = row.find(',', begin);
      const std::string_view piece = trim(row.substr(begin, comma == std::string_view::npos ? row.npos : comma - begin));
      if (count < 5) fields[count] = piece;
      ++count;
      if (comma == std::string_view::npos) break;
      begin = comma + 1;
    }
    if (row.empty()) reader.fail("expected a row " + in_quotes(kColumns) + ", got an empty line");
    if (count != 5) {
      reader.fail("expected 5 comma-separated fields (" + std::string(kColumns) + "), got " + std::to_string(count));
    }
    if (crowd.size() == kMaxPeople) {
      reader.fail("expected at most " + std::to_string(kMaxPeople) + " people (rows), got more");
    }
    Person person;
    if (!parse_setting(fields[0], person.id) || person.id < 0 || person.id > kMaxPersonId) {
      reader.fail("expected an integer id in [0, " + std::to_string(kMaxPersonId) + "], got " + in_quotes(fields[0]));
    }
    double values[4];
    for (int c = 0; c < 4; ++c) {
      if (!parse_setting(fields[c + 1], values[c]) || !std::isfinite(values[c])) {
        reader.fail(std::string("expected a finite number in column ") + kColumnNames[c] + ", got " +
                    in_quotes(fields[c + 1]));
      }
      const double limit = c < 2 ? kMaxCoordinate : kMaxSpeed;
      if (std::abs(values[c]) > limit) {
        reader.fail(std::string("expected a number within ±") + format_double(limit) + (c < 2 ? " m" : " m/s") +
                    " in column " + kColumnNames[c] + ", got " + in_quotes(fields[c + 1]));
      }
    }
    const auto [it, inserted] = id_lines.emplace(person.id, reader.line_number());
    if (!inserted) {
      reader.fail("expected a unique id, got " + std::to_string(person.id) + " again (first on line " +
                  std::to_string(it->second) + ")");
    }
    person.position = Vector2(values[0], values[1]);
    person.velocity = Vector2(values[2], values[3]);
    crowd.people.push_back(person);
  }
  if (crowd.origin && crowd.origin->settings.size != crowd.size()) {
    reader.fail_file("expected " + std::to_string(crowd.origin->settings.size) + " rows (settings.size), got " +
                     std::to_string(crowd.size()));
  }
  return crowd;
}

Crowd load_crowd(const std::filesystem::path& path) {
  std::istringstream file(read_file(path, "a readable crowd file"));
  return parse_crowd(file, path.string());
}

}  // namespace crowdwalk::crowd
