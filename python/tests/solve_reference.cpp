// The C++ side of python/tests/test_lexls.py: solves LexLS files with crowdwalk::lexls::Solver and
// prints every double's 64 bits in hex, so that the Python solve can be compared bit for bit.
//   python_solve_reference cold|guess|chain FILE...
// cold: a fresh Solver per file; guess: warm-started from the file's #SolGuess and working set
// (as `crowdwalk solve --use-guess`); chain: one Solver along the files, each solve warm-started
// from the previous solution (x and working set) when the sizes match, else cold.
// One line per file: name, status, iterations, then x, level_violation_sq, violation.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"

namespace {

using namespace crowdwalk;

void print_bits(const Vector& v) {
  std::printf("\t");
  for (Index i = 0; i < v.size(); ++i) {
    std::uint64_t bits = 0;
    const double d = v[i];
    std::memcpy(&bits, &d, sizeof bits);
    std::printf("%s%016llx", i == 0 ? "" : ",", static_cast<unsigned long long>(bits));
  }
}

void print(const std::string& file, const lexls::Result& r) {
  std::printf("%s\t%s\t%td", file.c_str(), std::string(lexls::to_string(r.info.status)).c_str(), r.info.iterations);
  print_bits(r.x);
  print_bits(r.level_violation_sq);
  print_bits(r.violation);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s cold|guess|chain FILE...\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  try {
    lexls::Solver chained;
    bool has_previous = false;
    Vector x;
    std::vector<lexls::RowState> working_set;
    for (int a = 2; a < argc; ++a) {
      const lexls::LexlsProblem p = lexls::read_lexls(argv[a]);
      const lexls::Hierarchy& h = p.hierarchy;
      if (mode == "cold") {
        lexls::Solver solver;
        print(argv[a], solver.solve(h));
      } else if (mode == "guess") {
        lexls::Solver solver;
        const Vector x0 = p.solution_guess ? *p.solution_guess : Vector::Zero(h.num_variables());
        print(argv[a], solver.solve(h, lexls::WarmStart{x0, p.working_set}));
      } else if (mode == "chain") {
        const bool warm = has_previous && x.size() == h.num_variables() &&
                          static_cast<Index>(working_set.size()) == h.num_rows();
        const lexls::Result& r = warm ? chained.solve(h, lexls::WarmStart{x, working_set}) : chained.solve(h);
        print(argv[a], r);
        x = r.x;
        working_set = r.working_set;
        has_previous = true;
      } else {
        std::fprintf(stderr, "mode: expected cold, guess or chain, got '%s'\n", mode.c_str());
        return 2;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
