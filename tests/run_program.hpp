// Running the built crowdwalk program from a test as a user would (a shell, through popen), and
// collecting its output and exit code. Shared by the command-line tests of apps and viewer.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace crowdwalk::testing {

struct ProgramRun {
  int exit_code = -1;  ///< the program's exit code, −1 when it did not exit normally
  std::string output;  ///< stdout (and stderr, unless the caller redirects it)
};

/// s in single quotes for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// Runs `prefix program arguments redirection` through /bin/sh and returns its stdout.
/// prefix: e.g. environment assignments ("VAR=1"); redirection: "2>&1" (default) or "2>/dev/null".
inline ProgramRun run_program(const std::string& program, const std::string& arguments,
                              const std::string& redirection = "2>&1", const std::string& prefix = "") {
  const std::string command = prefix + " " + shell_quote(program) + " " + arguments + " " + redirection;
  ProgramRun r;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t k = 0;
  while ((k = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, k);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace crowdwalk::testing
