#include "crowdwalk/walking/format.hpp"

#include <charconv>
#include <cmath>

namespace crowdwalk::walking {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc{}) return "?";
  return std::string(buffer, end);
}

}  // namespace crowdwalk::walking
