// Short, exact formatting of numbers for messages and files: the shortest text that reads back
// to the same double (0.1 prints as "0.1", not "0.10000000000000001").
#pragma once

#include <string>

namespace crowdwalk::walking {

/// Shortest round-trip decimal text of `value` ("inf", "-inf", "nan" for the special values).
[[nodiscard]] std::string format_number(double value);

}  // namespace crowdwalk::walking
