// Internal: numbers as text for the eval module's files (shortest round-trip form), and parsing
// them back exactly.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "crowdwalk/core/types.hpp"

namespace crowdwalk::eval::text {

/// Shortest text that reads back to the same double ("0.1", "20", "1e-07"); "inf", "-inf", "nan".
inline std::string number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

inline std::string number(Index value) { return std::to_string(value); }
inline std::string number(std::uint64_t value) { return std::to_string(value); }

/// The whole of `s` as a double (from_chars, correctly rounded; "inf"/"-inf" accepted), or nullopt.
inline std::optional<double> parse_double(std::string_view s) {
  if (s == "inf" || s == "+inf") return HUGE_VAL;
  if (s == "-inf") return -HUGE_VAL;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size() || std::isnan(value)) return std::nullopt;
  return value;
}

inline std::optional<Index> parse_index(std::string_view s) {
  Index value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

inline std::optional<std::uint64_t> parse_u64(std::string_view s) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return value;
}

}  // namespace crowdwalk::eval::text
