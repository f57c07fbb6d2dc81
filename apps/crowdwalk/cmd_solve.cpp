// crowdwalk solve FILE: solve a hierarchy stored in LexLS text format (doc/lexls-format.md) and
// report status, iterations, time, per-level violations and x, as text or as one JSON object.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"

namespace crowdwalk::app {
namespace {

struct SolveOptions {
  std::string file;
  bool json = false;
  bool use_guess = false;
  long long repeat = 0;  // K >= 1 timing runs of each kind, 0 when --repeat is not given
  bool compare_solution = false;
  std::string write;
};

/// ‖v_j‖² per level for a given x, v_i = a_i·x − clamp(a_i·x, lower_i, upper_i) (as Result).
Vector level_violation_sq(const lexls::Hierarchy& h, const Vector& x) {
  Vector out = Vector::Zero(h.num_levels());
  for (Index j = 0; j < h.num_levels(); ++j) {
    for (Index i = h.level_begin(j); i < h.level_end(j); ++i) {
      const double ax = h.A.row(i).dot(x);
      const double v = ax - std::clamp(ax, h.lower[i], h.upper[i]);
      out[j] += v * v;
    }
  }
  return out;
}

/// Whether `ours` is lexicographically no worse than `theirs`: level by level, ours ≤ theirs +
/// 1e-9·max(1, theirs); the first level where ours < theirs − that tolerance decides (better).
struct Comparison {
  bool no_worse = true;
  Index deciding_level = -1;  ///< 0-based level that decided, −1 when all levels tie
};
Comparison compare_lexicographically(const Vector& ours, const Vector& theirs) {
  for (Index j = 0; j < ours.size(); ++j) {
    const double tolerance = 1e-9 * std::max(1.0, theirs[j]);
    if (ours[j] > theirs[j] + tolerance) return {false, j};
    if (ours[j] < theirs[j] - tolerance) return {true, j};
  }
  return {};
}

struct Timing {
  double median_us = 0.0;
  double max_us = 0.0;
};
Timing summarize(std::vector<double> times_us) {
  std::sort(times_us.begin(), times_us.end());
  const std::size_t k = times_us.size();
  Timing t;
  t.median_us = (k % 2 == 1) ? times_us[k / 2] : 0.5 * (times_us[k / 2 - 1] + times_us[k / 2]);
  t.max_us = times_us.back();
  return t;
}

double elapsed_us(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - since).count();
}

/// K cold solves (reset before each) and K warm solves, each from the previous solution.
std::pair<Timing, Timing> time_solves(lexls::Solver& solver, const lexls::Hierarchy& h, long long repeat) {
  std::vector<double> cold, warm;
  cold.reserve(static_cast<std::size_t>(repeat));
  warm.reserve(static_cast<std::size_t>(repeat));
  for (long long k = 0; k < repeat; ++k) {
    solver.reset();
    const auto start = std::chrono::steady_clock::now();
    (void)solver.solve(h);
    cold.push_back(elapsed_us(start));
  }
  Vector x = solver.result().x;  // copies: the warm start must not alias the result it overwrites
  std::vector<lexls::RowState> working_set = solver.result().working_set;
  for (long long k = 0; k < repeat; ++k) {
    const lexls::WarmStart start_from{x, working_set};
    const auto start = std::chrono::steady_clock::now();
    const lexls::Result& r = solver.solve(h, start_from);
    warm.push_back(elapsed_us(start));
    x = r.x;
    working_set = r.working_set;
  }
  return {summarize(std::move(cold)), summarize(std::move(warm))};
}

std::vector<double> to_std(const Vector& v) { return {v.data(), v.data() + v.size()}; }

void run_solve(const SolveOptions& options) {
  lexls::LexlsProblem problem = lexls::read_lexls(options.file);
  const lexls::Hierarchy& h = problem.hierarchy;
  const Index n = h.num_variables();

  if (options.use_guess && !problem.solution_guess && problem.working_set.empty()) {
    throw InvalidInput(options.file + ": --use-guess: expected a #SolGuess section or a working set (#HierType 210), got neither");
  }
  if (options.compare_solution && !problem.solution) {
    throw InvalidInput(options.file + ": --compare-solution: expected a #Solution section, got none");
  }

  lexls::Solver solver(n, h.num_rows(), h.num_levels());
  lexls::Result result;
  if (options.use_guess) {
    const Vector x0 = problem.solution_guess ? *problem.solution_guess : Vector::Zero(n);
    result = solver.solve(h, lexls::WarmStart{x0, problem.working_set});
  } else {
    result = solver.solve(h);
  }

  std::optional<std::pair<Timing, Timing>> timing;
  if (options.repeat > 0) timing = time_solves(solver, h, options.repeat);

  std::optional<Vector> stored_sq, ours_sq;
  Comparison comparison;
  if (options.compare_solution) {
    stored_sq = level_violation_sq(h, *problem.solution);
    ours_sq = level_violation_sq(h, result.x);  // same formula for both sides
    comparison = compare_lexicographically(*ours_sq, *stored_sq);
  }

  if (!options.write.empty()) {
    problem.working_set = result.working_set;
    problem.solution = result.x;
    lexls::write_lexls(options.write, problem);
  }

  const lexls::Info& info = result.info;
  if (options.json) {
    nlohmann::json j;
    j["file"] = options.file;
    j["status"] = std::string(lexls::to_string(info.status));
    j["warm_start"] = options.use_guess;
    j["num_variables"] = n;
    j["num_rows"] = h.num_rows();
    j["num_levels"] = h.num_levels();
    j["iterations"] = info.iterations;
    j["factorization_updates"] = info.factorization_updates;
    j["refactorizations"] = info.refactorizations;
    j["method"] = info.dual_path ? "dual" : (info.dual_abandoned ? "level_by_level_after_dual" : "level_by_level");
    j["warm_restarted"] = info.warm_restarted;
    j["solve_time_us"] = info.solve_time_us;
    j["level_violation_sq"] = to_std(result.level_violation_sq);
    j["x"] = to_std(result.x);
    if (timing) {
      j["repeat"] = options.repeat;
      j["cold"] = {{"median_us", timing->first.median_us}, {"max_us", timing->first.max_us}};
      j["warm"] = {{"median_us", timing->second.median_us}, {"max_us", timing->second.max_us}};
    }
    if (stored_sq) {
      j["stored_level_violation_sq"] = to_std(*stored_sq);
      j["ours_level_violation_sq"] = to_std(*ours_sq);
      j["no_worse_than_stored"] = comparison.no_worse;
      j["deciding_level"] = comparison.deciding_level < 0 ? nlohmann::json(nullptr)
                                                          : nlohmann::json(comparison.deciding_level + 1);
    }
    if (!options.write.empty()) j["written"] = options.write;
    std::cout << j.dump(2) << "\n";
    return;
  }

  std::printf("file:        %s\n", options.file.c_str());
  std::printf("problem:     %td variables, %td rows, %td levels\n", n, h.num_rows(), h.num_levels());
  std::printf("start:       %s\n", options.use_guess ? "warm (from the file's guess)" : "cold");
  std::printf("status:      %s\n", std::string(lexls::to_string(info.status)).c_str());
  std::printf("method:      %s\n", info.dual_path ? "dual path (one QP for the last level under every row above)"
                                     : info.dual_abandoned ? "level by level (the dual path was tried and abandoned)"
                                                           : "level by level");
  std::printf("iterations:  %td (%td factorization updates, %td refactorizations)%s\n", info.iterations,
              info.factorization_updates, info.refactorizations,
              info.warm_restarted ? "; the warm start gave up and the solve restarted cold" : "");
  std::printf("solve time:  %.1f us\n", info.solve_time_us);
  if (timing) {
    std::printf("timing (%lld runs): cold median %.1f us, max %.1f us; warm median %.1f us, max %.1f us\n",
                options.repeat, timing->first.median_us, timing->first.max_us, timing->second.median_us,
                timing->second.max_us);
  }
  std::printf("\n%5s %6s %24s", "level", "rows", "||v||^2");
  if (stored_sq) std::printf(" %24s", "||v||^2 of #Solution");
  std::printf("\n");
  for (Index lvl = 0; lvl < h.num_levels(); ++lvl) {
    std::printf("%5td %6td %24.17g", lvl + 1, h.level_size(lvl), result.level_violation_sq[lvl]);
    if (stored_sq) std::printf(" %24.17g", (*stored_sq)[lvl]);
    std::printf("\n");
  }
  if (stored_sq) {
    if (comparison.deciding_level < 0) {
      std::printf("ours vs #Solution: equal on every level (within 1e-9·max(1, theirs)): no worse\n");
    } else {
      std::printf("ours vs #Solution: %s (decided at level %td)\n", comparison.no_worse ? "better" : "WORSE",
                  comparison.deciding_level + 1);
    }
  }
  std::printf("\nx:\n");
  for (Index c = 0; c < n; ++c) std::printf("%5td %24.17g\n", c + 1, result.x[c]);
  if (!options.write.empty()) std::printf("\nwritten: %s\n", options.write.c_str());
}

}  // namespace

void add_solve_command(CLI::App& app) {
  auto options = std::make_shared<SolveOptions>();
  CLI::App* cmd = app.add_subcommand("solve", "Solve a hierarchy in LexLS text format (see doc/lexls-format.md)");
  cmd->add_option("FILE", options->file, "LexLS file (#HierType 100, 200 or 210)")->required();
  cmd->add_flag("--json", options->json, "print one JSON object instead of the text report");
  cmd->add_flag("--use-guess", options->use_guess,
                "warm-start from the file's #SolGuess and working set (default: cold start)");
  CLI::Option* repeat = cmd->add_option("--repeat", options->repeat,
                  "also time K cold solves (reset before each) and K warm solves (each from the previous "
                  "solution) with a steady clock; report median and max");
  cmd->add_flag("--compare-solution", options->compare_solution,
                "compare the per-level violations with those of the file's #Solution");
  cmd->add_option("--write", options->write,
                  "write the problem back to this file, with our working set and our x as #Solution "
                  "(the file's #SolGuess is kept)");
  cmd->callback([options, repeat] {
    // Not given: no timing runs; given: K >= 1.
    if (repeat->count() > 0 && options->repeat < 1) {
      throw InvalidInput("solve: --repeat: expected an integer >= 1, got " + std::to_string(options->repeat));
    }
    run_solve(*options);
  });
}

}  // namespace crowdwalk::app
