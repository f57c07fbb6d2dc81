// The program version recorded in every manifest: the CMake project version and, when the
// source was a git checkout at configure time, `git describe --always --dirty`.
#pragma once

#include <string>

namespace crowdwalk::eval {

/// "0.1.0 (git 5a91172-dirty)", or "0.1.0" without git.
[[nodiscard]] const std::string& program_version();

}  // namespace crowdwalk::eval
