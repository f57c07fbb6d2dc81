// The solver's dual path (doc/solver.md, "The dual path"): hierarchies whose last level is all
// equalities with a positive definite Gram matrix are first solved as one QP, the last level's
// least squares under every row above, by a dual active-set method; when the rows above conflict
// the path is abandoned and the hierarchy solved level by level. Every answer is checked
// against the oracles (enumeration on small problems, the level-by-level certificate on the
// others) and against the solver with the path switched off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/solver.hpp"
#include "oracle.hpp"
#include "random_hierarchy.hpp"
#include "solver_dual.hpp"
#include "solver_simd.hpp"
#include "test_solver_checks.hpp"

namespace crowdwalk::lexls {
namespace {

using oracle::compare_lexicographic;
using oracle::describe_levels;
using testing::bitwise_equal;
using testing::contract_errors;
using testing::describe;
using testing::dump;
using testing::recomputed_levels;
using testing::seed_count;

constexpr double kTol = oracle::kLevelTolerance;
constexpr std::uint64_t kFeasibleStream = 2101;
constexpr std::uint64_t kConflictStream = 2102;
constexpr std::uint64_t kWarmStream = 2103;
constexpr std::uint64_t kKeptStream = 2104;
constexpr std::uint64_t kFirstLevelStream = 2105;
constexpr double inf = kInfinity;

Settings without_dual() {
  Settings s;
  s.dual_path = false;
  return s;
}

// A problem of the family: a prefix (planted feasible or random, small or large) and a last
// level of n to 2n equality rows.
Hierarchy family(Random& rng, bool feasible, bool small) {
  const auto spec = small ? testing::small_spec() : testing::large_spec();
  const Hierarchy prefix = feasible ? testing::planted_feasible(rng, spec).hierarchy : testing::random_hierarchy(rng, spec);
  const Index n = prefix.num_variables();
  const Index rows = n + static_cast<Index>(rng.uniform() * static_cast<double>(n + 1));
  return testing::append_equality_level(rng, prefix, rows);
}

// A working-set guess marking every row active: equalities, and the others at their lower bound
// when it is finite, else at their upper bound when that is.
std::vector<RowState> every_bounded_row_active(const Hierarchy& h) {
  std::vector<RowState> guess(static_cast<std::size_t>(h.num_rows()), RowState::kInactive);
  for (Index i = 0; i < h.num_rows(); ++i) {
    RowState& a = guess[static_cast<std::size_t>(i)];
    if (h.lower[i] == h.upper[i]) {
      a = RowState::kEquality;
    } else if (std::isfinite(h.lower[i])) {
      a = RowState::kLower;
    } else if (std::isfinite(h.upper[i])) {
      a = RowState::kUpper;
    }
  }
  return guess;
}

// The checks of one answer r of the solver (dual path on), against `alone`, the same solve
// with the path off. An answer of the dual path must pass the oracle (exact enumeration when
// the problem is small enough, else the certificate of x) and be no worse than the
// level-by-level one; an answer after the path was abandoned (or not tried) must be that of
// the level-by-level solver, bitwise (the path leaves nothing behind), whose own correctness
// the tests of test_solver.cpp check. Returns an empty string when all pass.
std::string check(const Hierarchy& h, const Result& r, const Result& alone) {
  std::string out;
  if (!r.info.dual_path) {
    if (r.info.status != alone.info.status) {
      out += "status " + std::string(to_string(r.info.status)) + ", level by level " +
             std::string(to_string(alone.info.status)) + "\n";
    }
    if (alone.info.status == Status::kSolved && (r.x != alone.x || r.working_set != alone.working_set)) {
      out += "not the level-by-level answer\n";
    }
    return out;
  }
  out += contract_errors(h, r);
  const Vector ours = recomputed_levels(h, r);
  if (h.num_rows() <= 12) {
    const auto exact = oracle::enumerate_active_sets(h);
    if (!exact.complete) return out + "enumeration incomplete (oracle bug)";
    const auto cmp = compare_lexicographic(ours, exact.level_violation_sq, kTol);
    if (cmp.first_difference >= 0) out += "enumeration: " + cmp.describe() + "\n" + describe_levels(ours, exact.level_violation_sq);
  } else {
    const auto cert = oracle::certify(h, r.x);
    const auto cmp = compare_lexicographic(cert.ours, cert.oracle, kTol);
    if (!cmp.ok()) out += "certificate: " + cmp.describe() + "\n" + describe_levels(cert.ours, cert.oracle);
  }
  if (alone.info.status == Status::kSolved) {
    const auto same = compare_lexicographic(ours, recomputed_levels(h, alone), kTol);
    if (!same.ok()) out += "level by level: " + same.describe() + "\n" + describe_levels(ours, recomputed_levels(h, alone));
  }
  return out;
}

// Counts of a family's run, printed by each test.
struct Tally {
  int dual = 0, abandoned = 0, failures = 0, alone_failures = 0;
  long iterations = 0, alone_iterations = 0;
  std::string alone_failed;  // which problems the level-by-level solver itself failed
  void add(const Result& r, const Result& alone, const std::string& label) {
    dual += r.info.dual_path ? 1 : 0;
    abandoned += r.info.dual_abandoned ? 1 : 0;
    iterations += r.info.iterations;
    alone_iterations += alone.info.iterations;
    if (alone.info.status != Status::kSolved) {
      ++alone_failures;
      alone_failed += " " + label;
    }
  }
  // Counts a failure when `errors` is not empty, and reports the first five in full.
  void report(const std::string& errors, const std::string& what, const Hierarchy& h, const Result& r) {
    if (errors.empty() || ++failures > 5) return;
    ADD_FAILURE() << what << " " << describe(h) << " (dual " << r.info.dual_path << ", abandoned "
                  << r.info.dual_abandoned << "):\n"
                  << errors << dump(h);
  }
  [[nodiscard]] std::string summary() const {
    char b[200];
    std::snprintf(b, sizeof b, "%d by the dual path, %d abandoned, %d failures; iterations %ld (level by level %ld)",
                  dual, abandoned, failures, iterations, alone_iterations);
    return std::string(b) + (alone_failures > 0 ? "; the level-by-level solver alone fails on" + alone_failed +
                                                      " (doc/solver.md, known limits)"
                                                : "");
  }
};

// Satisfiable levels above: the dual path takes (nearly) every one of them, with the
// lexicographic optimum.
TEST(LexlsSolverDual, FeasiblePrefixesAreSolvedByTheDualPath) {
  Solver solver, alone_solver(without_dual());
  Tally tally;
  const std::uint64_t count = seed_count(200);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kFeasibleStream, seed));
    const Hierarchy h = family(rng, /*feasible=*/true, /*small=*/seed % 2 == 0);
    const Result& r = solver.solve(h);
    const Result& alone = alone_solver.solve(h);
    EXPECT_FALSE(alone.info.dual_path || alone.info.dual_abandoned) << "the setting is off";
    tally.add(r, alone, "seed " + std::to_string(seed));
    tally.report(check(h, r, alone), "feasible prefix seed " + std::to_string(seed), h, r);
  }
  EXPECT_EQ(tally.failures, 0);
  // A planted-feasible prefix is satisfiable: only the last level's Gram matrix may turn the
  // path away, when it is singular or too ill-conditioned for the normal equations (the
  // generator's single-variable rows can repeat a variable: with n to 2n rows, a few of the
  // default seeds' last levels are rank deficient; all 9 abandoned ones are turned away there).
  EXPECT_GE(tally.dual, static_cast<int>(count * 9 / 10));
  std::printf("[dual, feasible prefix] %llu problems: %s\n", static_cast<unsigned long long>(count),
              tally.summary().c_str());
}

// Levels above that may conflict: the dual path either proves them satisfiable by solving, or
// is abandoned; either way the answer is the lexicographic optimum.
TEST(LexlsSolverDual, ConflictingPrefixesAreAbandonedAndSolvedLevelByLevel) {
  Solver solver, alone_solver(without_dual());
  Tally tally;
  const std::uint64_t count = seed_count(200);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kConflictStream, seed));
    const Hierarchy h = family(rng, /*feasible=*/false, /*small=*/seed % 2 == 0);
    const Result& r = solver.solve(h);
    const Result& alone = alone_solver.solve(h);
    tally.add(r, alone, "seed " + std::to_string(seed));
    std::string errors = check(h, r, alone);
    if (r.info.dual_path) {
      // Taken only when every level above is satisfiable.
      const Vector levels = recomputed_levels(h, r);
      for (Index j = 0; j + 1 < h.num_levels(); ++j) {
        if (levels[j] > 1e-12) errors += "dual path taken with level " + std::to_string(j) + " violated\n";
      }
    }
    tally.report(errors, "conflicting prefix seed " + std::to_string(seed), h, r);
  }
  EXPECT_EQ(tally.failures, 0);
  EXPECT_GT(tally.abandoned, 0);
  EXPECT_GT(tally.dual, 0);
  std::printf("[dual, random prefix] %llu problems: %s\n", static_cast<unsigned long long>(count),
              tally.summary().c_str());
}

// A singular Gram matrix G of the last level: where a variable is untouched by it (a zero
// diagonal entry of G), the unregularized factorization cannot succeed and G + δ²I is factored
// at once (one factorization); where G is singular with a nonzero diagonal, the unregularized
// attempt fails first (two). Either way the answer is the lexicographic optimum (the
// enumeration oracle), cold and warm from its own working set.
TEST(LexlsSolverDual, ASingularGramMatrixIsFactoredRegularized) {
  const std::vector<Index> sizes{2, 3};
  Hierarchy untouched(3, sizes), dependent(3, sizes);
  for (Hierarchy* h : {&untouched, &dependent}) {
    h->set_row(0, Vector{{1.0, 0.0, 1.0}}, 2.0, inf);  // x0 + x2 ≥ 2
    h->set_row(1, Vector{{0.0, 0.0, 1.0}}, -inf, 5.0);  // x2 ≤ 5
  }
  // x2 untouched by the last level: G = [2 1 0; 1 2 0; 0 0 0].
  untouched.set_row(2, Vector{{1.0, 0.0, 0.0}}, 1.0, 1.0);
  untouched.set_row(3, Vector{{0.0, 1.0, 0.0}}, 2.0, 2.0);
  untouched.set_row(4, Vector{{1.0, 1.0, 0.0}}, 3.5, 3.5);
  // Every variable touched, G of rank 2: x0 and x1 only as their sum.
  dependent.set_row(2, Vector{{1.0, 1.0, 0.0}}, 1.0, 1.0);
  dependent.set_row(3, Vector{{2.0, 2.0, 0.0}}, 2.2, 2.2);
  dependent.set_row(4, Vector{{0.0, 0.0, 1.0}}, 0.5, 0.5);
  Solver solver, alone_solver(without_dual());
  for (const auto& [h, factorizations] : {std::pair{&untouched, 1}, std::pair{&dependent, 2}}) {
    const std::string name = h == &untouched ? "untouched variable" : "dependent columns";
    solver.reset();
    const Result cold = solver.solve(*h);
    EXPECT_TRUE(cold.info.dual_path) << name;
    EXPECT_EQ(cold.info.refactorizations, factorizations) << name;
    EXPECT_EQ(check(*h, cold, alone_solver.solve(*h)), "") << name;
    Solver fresh;
    const Result& warm = fresh.solve(*h, WarmStart{cold.x, cold.working_set});
    EXPECT_TRUE(warm.info.dual_path) << name;
    EXPECT_EQ(warm.info.refactorizations, factorizations) << name;
    EXPECT_EQ(check(*h, warm, alone_solver.solve(*h, WarmStart{cold.x, cold.working_set})), "") << name;
  }
}

// Warm starts of the dual path (the guessed active rows seed its active set): from the cold
// solution, from a random guess and from a guess marking every bounded row active, each
// checked as above against the same warm start with the path off.
TEST(LexlsSolverDual, WarmStartsGiveTheColdOptimum) {
  Solver cold_solver, solver, alone_solver(without_dual());
  Tally tally;
  long cold_iterations = 0, warm_iterations = 0;
  const std::uint64_t count = seed_count(120);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kWarmStream, seed));
    const Hierarchy h = family(rng, /*feasible=*/seed % 3 != 0, /*small=*/seed % 2 == 0);
    const Result cold = cold_solver.solve(h);
    const Index m = h.num_rows();
    std::vector<RowState> random_guess(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i) {
      const double u = rng.uniform();
      RowState s = RowState::kInactive;
      if (h.lower[i] == h.upper[i]) {
        s = RowState::kEquality;
      } else {
        if (u < 0.3 && std::isfinite(h.lower[i])) s = RowState::kLower;
        if (u > 0.7 && std::isfinite(h.upper[i])) s = RowState::kUpper;
      }
      random_guess[static_cast<std::size_t>(i)] = s;
    }
    const std::vector<RowState> all_active = every_bounded_row_active(h);
    const struct {
      const char* what;
      std::span<const RowState> guess;
    } starts[] = {{"the cold solution", cold.working_set}, {"a random guess", random_guess}, {"every row active", all_active}};
    for (const auto& start : starts) {
      const WarmStart warm{cold.x, start.guess};
      const Result& r = solver.solve(h, warm);
      const Result& alone = alone_solver.solve(h, warm);
      if (start.guess.data() == cold.working_set.data()) {
        cold_iterations += cold.info.iterations;
        warm_iterations += r.info.iterations;
      }
      tally.add(r, alone, "seed " + std::to_string(seed) + " (from " + start.what + ")");
      tally.report(check(h, r, alone), std::string("warm start from ") + start.what + ", seed " + std::to_string(seed), h,
                   r);
    }
  }
  EXPECT_EQ(tally.failures, 0);
  std::printf("[dual, warm starts] %llu problems, 3 starts each: %s; iterations cold %ld, warm from the cold "
              "solution %ld\n",
              static_cast<unsigned long long>(count), tally.summary().c_str(), cold_iterations, warm_iterations);
}

// A warm start whose guess stalls the level-by-level method (every bounded row marked active, on
// the problem of seed 39 of the warm-start family, whose levels conflict: before the warm-start
// budget it ran into the iteration limit) gives up after 2 (m + n) iterations and restarts cold:
// solved, with the cold solve's optimum.
TEST(LexlsSolverDual, AStalledWarmStartRestartsCold) {
  if (!detail::kUnfusedMultiplyAdd) {
    GTEST_SKIP() << "a fused build (CROWDWALK_NATIVE on an FMA machine): the planted stall is the default build's "
                    "rounding (seed 39 of the warm-start family)";
  }
  Random rng(derive_seed(kWarmStream, 39));
  const Hierarchy h = family(rng, /*feasible=*/false, /*small=*/false);
  const Index m = h.num_rows();
  const std::vector<RowState> all_active = every_bounded_row_active(h);
  for (const bool dual : {false, true}) {
    SCOPED_TRACE(dual ? "dual path on" : "dual path off");
    Settings settings;
    settings.dual_path = dual;
    Solver cold_solver(settings), solver(settings);
    const Result cold = cold_solver.solve(h);
    ASSERT_TRUE(cold.is_success());
    const Result& r = solver.solve(h, WarmStart{cold.x, all_active});
    EXPECT_TRUE(r.is_success()) << to_string(r.info.status);
    EXPECT_TRUE(r.info.warm_restarted);
    EXPECT_LT(r.info.iterations, settings.iteration_limit_per_row * (m + h.num_variables()));
    const auto same = compare_lexicographic(recomputed_levels(h, r), recomputed_levels(h, cold), kTol);
    EXPECT_TRUE(same.ok()) << same.describe();
    EXPECT_FALSE(cold_solver.solve(h, WarmStart{cold.x, cold.working_set}).info.warm_restarted)
        << "a good guess converges within the budget";
  }
}

// The conflicting and warm-start families of the hint's tests: f(h, "stream S seed K") for each.
template <class F>
void for_each_hint_problem(F&& f) {
  const std::uint64_t count = seed_count(120);
  for (const std::uint64_t stream : {kConflictStream, kWarmStream}) {
    for (std::uint64_t seed = 0; seed < count; ++seed) {
      Random rng(derive_seed(stream, seed));
      const Hierarchy h = family(rng, /*feasible=*/stream == kWarmStream && seed % 3 != 0, /*small=*/seed % 2 == 0);
      f(h, "stream " + std::to_string(stream) + " seed " + std::to_string(seed));
    }
  }
}

// WarmStart::expect_conflict (doc/solver.md, "Skipping the dual path"): the solve goes level by
// level first and keeps that answer when its levels above the last conflict (Info::levels_conflict),
// else starts again with the dual path. The answer must be bitwise the one without the hint,
// whatever the hint says, and the dual path never skipped on an answer it could have given.
// The conflicting and warm-start families, warm-started from the cold solution and from a guess
// marking every bounded row active (which stalls some of them into the cold restart), with the
// hint on and off.
TEST(LexlsSolverDual, AnExpectedConflictChangesTheWorkNotTheAnswer) {
  Solver cold_solver, plain, hinted;
  int skipped = 0, conflicts = 0, wrong_hints = 0, restarted = 0, failures = 0;
  long plain_iterations = 0, hinted_iterations = 0, plain_conflicting = 0, hinted_conflicting = 0;
  for_each_hint_problem([&](const Hierarchy& h, const std::string& label) {
    const Result cold = cold_solver.solve(h);
    const std::vector<RowState> all_active = every_bounded_row_active(h);
    for (const std::span<const RowState> guess : {std::span<const RowState>(cold.working_set),
                                                  std::span<const RowState>(all_active)}) {
      const Result r = plain.solve(h, WarmStart{cold.x, guess});
      const Result& s = hinted.solve(h, WarmStart{cold.x, guess, /*expect_conflict=*/true});
      const std::string what = label + (guess.data() == all_active.data() ? " (every row active)" : " (cold solution)");
      std::string errors;
      if (!bitwise_equal(r, s) || r.violation != s.violation || r.info.status != s.info.status) {
        errors += "the hint changed the answer\n";
      }
      if (r.info.levels_conflict != s.info.levels_conflict) errors += "levels_conflict differs\n";
      if (s.info.dual_skipped != (r.info.levels_conflict && r.info.dual_abandoned)) {
        errors += "dual_skipped " + std::to_string(s.info.dual_skipped) + " where the path was " +
                  (r.info.dual_abandoned ? "abandoned" : "not abandoned") + "\n";
      }
      if (r.info.levels_conflict && r.info.dual_path) errors += "the dual path solved a conflicting hierarchy\n";
      if (!errors.empty() && ++failures <= 5) ADD_FAILURE() << what << ": " << errors << dump(h);
      conflicts += r.info.levels_conflict ? 1 : 0;
      skipped += s.info.dual_skipped ? 1 : 0;
      wrong_hints += !s.info.dual_skipped && r.info.dual_path ? 1 : 0;
      restarted += s.info.dual_skipped && s.info.warm_restarted ? 1 : 0;
      plain_iterations += r.info.iterations;
      hinted_iterations += s.info.iterations;
      if (s.info.dual_skipped) {
        EXPECT_LE(s.info.iterations, r.info.iterations) << what;
        plain_conflicting += r.info.iterations;
        hinted_conflicting += s.info.iterations;
      }
    }
  });
  EXPECT_EQ(failures, 0);
  EXPECT_GT(skipped, 0);
  EXPECT_GT(wrong_hints, 0);
  std::printf("[dual, expected conflict] %d warm starts with a conflicting answer, %d skipped the dual path (%d of "
              "them restarted cold), %d solved by the dual path after the hint was wrong; iterations %ld without the "
              "hint, %ld with it (on the skipped ones %ld without, %ld with)\n",
              conflicts, skipped, restarted, wrong_hints, plain_iterations, hinted_iterations, plain_conflicting,
              hinted_conflicting);
}

// WarmStart::stop_at_conflict (doc/solver.md, "Stopping at a conflict"): a solve that does not
// stop is bitwise the one without the setting; one that stops after level j has spent no more
// iterations than the full solve, level j conflicts and no level above it does, and the levels
// down to j are the full solve's (to the oracle's tolerance: the same path up to the stop, the
// full solve then only keeping them). The conflicting and warm-start families, warm-started from
// the cold solution, with and without expect_conflict.
TEST(LexlsSolverDual, StoppingAtAConflictKeepsTheLevelsAboveIt) {
  Solver cold_solver, full_solver, stop_solver;
  int stopped = 0, failures = 0;
  long full_iterations = 0, stop_iterations = 0;
  for_each_hint_problem([&](const Hierarchy& h, const std::string& label) {
    const Result cold = cold_solver.solve(h);
    for (const bool hint : {false, true}) {
      const Result full = full_solver.solve(h, WarmStart{cold.x, cold.working_set, hint, false});
      const Result& s = stop_solver.solve(h, WarmStart{cold.x, cold.working_set, hint, true});
      const std::string what = label + (hint ? " (expect_conflict)" : "");
      std::string errors;
      const Index j = s.info.stopped_at_level;
      if (j < 0) {
        if (!bitwise_equal(full, s) || full.violation != s.violation || full.info.status != s.info.status) {
          errors += "not stopped, but not the answer without the setting\n";
        }
      } else {
        ++stopped;
        full_iterations += full.info.iterations;
        stop_iterations += s.info.iterations;
        if (j + 1 >= h.num_levels()) errors += "stopped at the last level\n";
        if (!s.info.levels_conflict) errors += "stopped without a conflict\n";
        if (s.info.iterations > full.info.iterations) errors += "more iterations than the full solve\n";
        const Vector ours = recomputed_levels(h, s).head(j + 1);
        const Vector reference = recomputed_levels(h, full).head(j + 1);
        const auto same = compare_lexicographic(ours, reference, kTol);
        if (same.first_difference >= 0) errors += "levels down to the stop: " + same.describe() + "\n";
        const auto back = compare_lexicographic(reference, ours, kTol);
        if (back.first_difference >= 0) errors += "the full solve differs there: " + back.describe() + "\n";
      }
      if (!errors.empty() && ++failures <= 5) ADD_FAILURE() << what << ": " << errors << dump(h);
    }
  });
  EXPECT_EQ(failures, 0);
  EXPECT_GT(stopped, 0);
  EXPECT_LT(stop_iterations, full_iterations);
  std::printf("[dual, stop at conflict] %d warm starts stopped at a conflicting level: %ld iterations, %ld in full\n",
              stopped, stop_iterations, full_iterations);
}

// The controller's stops' shape (Hierarchy 1, {F, C, S_N} then {O}): one random level above the
// last, which conflicts for most seeds (its bounds drawn away from a reference point), or
// planted feasible for every fourth seed; the last level is appended as in `family`.
template <class F>
void for_each_first_level_problem(F&& f) {
  const std::uint64_t count = seed_count(120);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kFirstLevelStream, seed));
    auto spec = seed % 2 == 0 ? testing::small_spec() : testing::large_spec();
    spec.min_levels = spec.max_levels = 1;
    spec.p_empty_level = 0.0;
    spec.min_rows_per_level = std::max<Index>(spec.min_rows_per_level, 2);
    if (seed % 2 == 1) spec.max_rows_per_level = 3 * spec.max_variables;
    const Hierarchy prefix =
        seed % 4 == 3 ? testing::planted_feasible(rng, spec).hierarchy : testing::random_hierarchy(rng, spec);
    const Index n = prefix.num_variables();
    const Index rows = n + static_cast<Index>(rng.uniform() * static_cast<double>(n + 1));
    f(testing::append_equality_level(rng, prefix, rows), "first-level stream seed " + std::to_string(seed));
  }
}

// Settings::dual_probe_after (doc/solver.md, "Probing the first level"): the dual path
// paused after a few iterations, the levels above the last solved level by level, and then
// either that solve kept (a conflict: the fallback's own answer) or the dual path resumed where
// it paused. Either way the Result must be bitwise the one of a path never paused (0), with the
// same status, method and flags; a probe that is kept has spent no more iterations than the
// abandoned path and its fallback. Small thresholds (1, 3, 10) pause nearly every dual solve,
// the ones the path completes too, so that the resumed runs are exercised as much as the kept
// probes. The stops' shape (one level above the last: the probe is kept where it conflicts) and
// the conflicting and warm-start families (more levels above the last: never paused, the same
// Result and work), cold, warm from the cold solution and from every row active (which stalls
// into the cold restart), and with stop_at_conflict.
TEST(LexlsSolverDual, AProbeOfTheFirstLevelChangesTheWorkNotTheAnswer) {
  Settings never;
  never.dual_probe_after = 0;
  Solver cold_solver(never), reference(never);
  int kept = 0, resumed_solved = 0, resumed_abandoned = 0, failures = 0;
  long reference_iterations = 0, probed_iterations = 0;
  for (const Index after : {Index{1}, Index{3}, Index{10}, Settings{}.dual_probe_after}) {
    Settings settings;
    settings.dual_probe_after = after;
    Solver probing(settings);
    const auto each = [&](const Hierarchy& h, const std::string& label) {
      const Result cold = cold_solver.solve(h);
      const std::vector<RowState> all_active = every_bounded_row_active(h);
      const auto check = [&](const Result& r, const Result& s, const std::string& what) {
        std::string errors;
        if (!bitwise_equal(r, s) || r.violation != s.violation || r.info.status != s.info.status) {
          errors += "the probe changed the answer\n";
        }
        if (r.info.dual_path != s.info.dual_path || r.info.dual_abandoned != s.info.dual_abandoned ||
            r.info.levels_conflict != s.info.levels_conflict || r.info.warm_restarted != s.info.warm_restarted ||
            r.info.stopped_at_level != s.info.stopped_at_level || r.info.dual_probed || r.info.dual_resumed) {
          errors += "the flags differ\n";
        }
        const bool probe_kept = s.info.dual_probed && !s.info.dual_resumed;
        if (probe_kept && (!s.info.dual_abandoned || s.info.iterations > r.info.iterations)) {
          errors += "a kept probe: not abandoned, or more iterations than the abandoned path and its fallback\n";
        }
        if (s.info.dual_resumed && !s.info.dual_probed) errors += "resumed without a probe\n";
        if (h.num_levels() != 2 && (s.info.dual_probed || s.info.iterations != r.info.iterations)) {
          errors += "probed with more than one level above the last\n";
        }
        if (!errors.empty() && ++failures <= 5) ADD_FAILURE() << what << ": " << errors << dump(h);
        if (probe_kept) {
          ++kept;
        } else if (s.info.dual_resumed) {
          ++(s.info.dual_path ? resumed_solved : resumed_abandoned);
        }
        reference_iterations += r.info.iterations;
        probed_iterations += s.info.iterations;
      };
      const std::string at = label + ", probe after " + std::to_string(after);
      check(reference.solve(h), probing.solve(h), at + " (cold)");
      for (const std::span<const RowState> guess : {std::span<const RowState>(cold.working_set),
                                                    std::span<const RowState>(all_active)}) {
        const std::string what = at + (guess.data() == all_active.data() ? " (every row active)" : " (cold solution)");
        for (const bool stop : {false, true}) {
          const Result r = reference.solve(h, WarmStart{cold.x, guess, false, stop});
          check(r, probing.solve(h, WarmStart{cold.x, guess, false, stop}), what + (stop ? " (stop_at_conflict)" : ""));
        }
      }
    };
    for_each_hint_problem(each);
    for_each_first_level_problem(each);
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(kept, 0);
  EXPECT_GT(resumed_solved, 0);
  std::printf("[dual, probe] %d probes kept (a conflict), %d resumed and solved by the dual path, %d resumed and "
              "abandoned; iterations %ld never paused, %ld probed\n",
              kept, resumed_solved, resumed_abandoned, reference_iterations, probed_iterations);
}

// The leading columns in which two hierarchies' last levels agree bit for bit (0 when their
// row counts differ): what a Solver that solved `before` can keep of the dual path's factor of
// G = A_Pᵀ A_P when it solves `after` (Info::dual_factor_kept). Computed here independently.
Index agreeing_columns(const Hierarchy& before, const Hierarchy& after) {
  const Index b0 = before.level_begin(before.num_levels() - 1), a0 = after.level_begin(after.num_levels() - 1);
  const Index rows = before.num_rows() - b0;
  if (after.num_rows() - a0 != rows) return 0;
  Index lead = std::min(before.num_variables(), after.num_variables());
  for (Index r = 0; r < rows; ++r) {
    for (Index c = 0; c < lead; ++c) {
      const double u = before.A(b0 + r, c), v = after.A(a0 + r, c);
      if (std::memcmp(&u, &v, sizeof(double)) != 0) {
        lead = c;
        break;
      }
    }
  }
  return lead;
}

// A Solver keeps the dual path's factors L and J = L⁻ᵀ for the next solve and recomputes only
// the trailing columns in which the last level changed (a receding horizon changes the
// footstep columns, not the jerk ones). Each problem goes through the changes a controller
// makes: trailing columns of the last level changed (and the rows above moved), some rows'
// trailing columns zeroed and then one filled again (the last level's gathered nonzeros are
// kept too: such a row must be gathered again), a variable added, the first column changed, a
// row removed. Every answer, cold and warm, must be bitwise that of a fresh Solver, and the
// columns kept exactly those that agree.
TEST(LexlsSolverDual, KeptFactorsChangeTheTimeNotTheAnswer) {
  Solver carried;  // not sized: it grows on the way, and keeps its factors when it does
  int solves = 0, kept_solves = 0, differ = 0;
  long kept_columns = 0;
  const std::uint64_t count = seed_count(60);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kKeptStream, seed));
    const bool feasible = seed % 3 != 0;
    const auto spec = seed % 2 == 0 ? testing::small_spec() : testing::large_spec();
    const Hierarchy prefix = feasible ? testing::planted_feasible(rng, spec).hierarchy : testing::random_hierarchy(rng, spec);
    const Index n0 = prefix.num_variables();
    std::vector<Hierarchy> steps{testing::append_equality_level(rng, prefix, 2 * n0, /*p_simple=*/0.2)};
    const auto last_begin = [](const Hierarchy& h) { return h.level_begin(h.num_levels() - 1); };
    {  // trailing columns of the last level changed, the bounds above moved
      Hierarchy h = steps.back();
      const Index t = 1 + static_cast<Index>(rng.uniform() * static_cast<double>(std::max<Index>(n0 / 3, 1)));
      for (Index i = last_begin(h); i < h.num_rows(); ++i) {
        for (Index c = n0 - t; c < n0; ++c) {
          if (h.A(i, c) != 0.0) h.A(i, c) = rng.normal();
        }
      }
      for (Index i = 0; i < last_begin(h); ++i) {
        const double shift = rng.normal(0.0, 0.05);
        if (h.lower[i] != h.upper[i]) {
          h.lower[i] += shift;
          h.upper[i] += shift;
        }
      }
      steps.push_back(h);
    }
    {  // some rows' trailing columns zeroed (those rows add nothing to G's trailing rows: the
       // gathered nonzeros they keep are valid only before these columns), then a nonzero put
       // back in the last column of those rows alone (fewer columns change, so more are kept:
       // their kept nonzeros in between are stale and must not be used)
      Hierarchy h = steps.back();
      const Index t = std::min<Index>(n0 - 1, 2 + static_cast<Index>(rng.uniform() * 3.0));
      std::vector<Index> zeroed;  // a quarter of the rows at most, so that G stays clearly definite
      for (Index i = last_begin(h); i < h.num_rows(); ++i) {
        if (rng.uniform() < 0.75 || 4 * static_cast<Index>(zeroed.size() + 1) > h.num_rows() - last_begin(h)) continue;
        zeroed.push_back(i);
        for (Index c = n0 - t; c < n0; ++c) h.A(i, c) = 0.0;
      }
      steps.push_back(h);
      for (const Index i : zeroed) h.A(i, n0 - 1) = rng.normal();
      steps.push_back(h);
    }
    {  // a variable added: a new last column, zero above, random in the last level
      const Hierarchy& before = steps.back();
      std::vector<Index> sizes;
      for (Index j = 0; j < before.num_levels(); ++j) sizes.push_back(before.level_size(j));
      Hierarchy h(n0 + 1, sizes);
      h.A.leftCols(n0) = before.A;
      for (Index i = last_begin(h); i < h.num_rows(); ++i) h.A(i, n0) = rng.normal();
      h.lower = before.lower;
      h.upper = before.upper;
      steps.push_back(h);
    }
    {  // the first column of the last level changed
      Hierarchy h = steps.back();
      for (Index i = last_begin(h); i < h.num_rows(); ++i) h.A(i, 0) += 0.5;
      steps.push_back(h);
    }
    {  // a row fewer in the last level
      const Hierarchy& before = steps.back();
      std::vector<Index> sizes;
      for (Index j = 0; j < before.num_levels(); ++j) sizes.push_back(before.level_size(j));
      sizes.back() -= 1;
      Hierarchy h(before.num_variables(), sizes);
      h.A = before.A.topRows(h.num_rows());
      h.lower = before.lower.head(h.num_rows());
      h.upper = before.upper.head(h.num_rows());
      steps.push_back(h);
    }
    carried.reset();
    Result previous;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Hierarchy& h = steps[k];
      // The dual path needs at least n rows in the last level (else nothing is factored).
      const auto eligible = [](const Hierarchy& g) {
        return g.num_rows() - g.level_begin(g.num_levels() - 1) >= g.num_variables();
      };
      const Index expected = k == 0 || !eligible(h) || !eligible(steps[k - 1]) ? 0 : agreeing_columns(steps[k - 1], h);
      const std::string label = "seed " + std::to_string(seed) + ", step " + std::to_string(k) + " " + describe(h);
      // Cold, then warm from the previous step's answer when it has the size.
      const Result cold = carried.solve(h);
      Solver fresh;
      ++solves;
      if (!bitwise_equal(cold, fresh.solve(h)) || cold.info.iterations != fresh.result().info.iterations) {
        if (++differ <= 5) ADD_FAILURE() << label << ": cold answer differs from a fresh Solver's";
      }
      EXPECT_EQ(cold.info.dual_factor_kept, expected) << label;
      EXPECT_EQ(fresh.result().info.dual_factor_kept, 0) << label;
      kept_solves += cold.info.dual_factor_kept > 0 ? 1 : 0;
      kept_columns += cold.info.dual_factor_kept;
      if (previous.x.size() == h.num_variables()) {
        const WarmStart warm{previous.x, previous.working_set.size() == static_cast<std::size_t>(h.num_rows())
                                             ? std::span<const RowState>(previous.working_set)
                                             : std::span<const RowState>()};
        const Result& r = carried.solve(h, warm);
        Solver fresh_warm;
        ++solves;
        if (!bitwise_equal(r, fresh_warm.solve(h, warm)) || r.info.iterations != fresh_warm.result().info.iterations) {
          if (++differ <= 5) ADD_FAILURE() << label << ": warm answer differs from a fresh Solver's";
        }
        EXPECT_EQ(r.info.dual_factor_kept, eligible(h) ? h.num_variables() : 0) << label << " (the same problem again)";
      }
      previous = cold;
    }
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(kept_solves, static_cast<int>(count));  // steps 1 and 2 keep columns
  std::printf("[dual, kept factors] %llu problems, %d solves, %d differ from a fresh Solver; %d cold solves kept "
              "columns (%ld in all)\n",
              static_cast<unsigned long long>(count), solves, differ, kept_solves, kept_columns);
}

// The seeding's joins (the equalities above the last level, then the guessed rows) are taken from
// the previous solve while the same rows are attempted, bitwise the same, in the same order, on
// the same factor (DualPath::dual_join): on a hierarchy solved again and on the changes that keep
// a prefix of the joins, every answer, iteration count and update count is a fresh Solver's.
TEST(LexlsSolverDual, KeptJoinsChangeTheTimeNotTheAnswer) {
  constexpr std::uint64_t kJoinStream = 2105;
  int solves = 0, differ = 0, all_kept = 0, partly_kept = 0;
  long kept = 0;
  const std::uint64_t count = seed_count(60);
  for (std::uint64_t seed = 0; seed < count; ++seed) {
    Random rng(derive_seed(kJoinStream, seed));
    const Hierarchy h = family(rng, /*feasible=*/true, /*small=*/seed % 2 == 0);
    Solver first;
    const Result cold = first.solve(h);
    if (!cold.info.dual_path) continue;
    const Index top_end = h.level_begin(h.num_levels() - 1);
    Index attempts = 0, last_guessed = -1;
    for (Index i = 0; i < top_end; ++i) {
      const RowState g = cold.working_set[static_cast<std::size_t>(i)];
      if (h.lower[i] == h.upper[i]) {
        ++attempts;
      } else if ((g == RowState::kLower && std::isfinite(h.lower[i])) || (g == RowState::kUpper && std::isfinite(h.upper[i]))) {
        ++attempts;  // at most: dual_seed stops when no freedom is left
        last_guessed = i;
      }
    }
    const std::vector<RowState> guess = cold.working_set;
    // Variants of (hierarchy, guess), each solved on a Solver that has just solved (h, guess)
    // twice (so that it recorded its joins) and compared with a fresh Solver.
    struct Variant {
      const char* what;
      Hierarchy h;
      std::vector<RowState> guess;
      bool keeps_all;  // the same attempts, all taken from the log
    };
    std::vector<Variant> variants{{"the same again", h, guess, true}};
    {
      Hierarchy moved = h;  // the rows above keep their coefficients; their bounds move
      for (Index i = 0; i < top_end; ++i) {
        if (moved.lower[i] == moved.upper[i]) continue;
        const double shift = rng.normal(0.0, 0.05);
        moved.lower[i] += shift;
        moved.upper[i] += shift;
      }
      variants.push_back({"bounds moved", moved, guess, true});
    }
    if (last_guessed >= 0) {
      std::vector<RowState> fewer = guess;  // the last guessed row no longer guessed
      fewer[static_cast<std::size_t>(last_guessed)] = RowState::kInactive;
      variants.push_back({"the last guessed row dropped", h, fewer, false});
      Hierarchy changed = h;  // a coefficient of the last guessed row changed
      changed.A(last_guessed, 0) += 0.25;
      variants.push_back({"the last guessed row changed", changed, guess, false});
    }
    {
      Hierarchy last = h;  // the last level changed: a new factor, nothing kept
      last.A(top_end, 0) += 0.5;
      variants.push_back({"the last level changed", last, guess, false});
    }
    for (const Variant& v : variants) {
      Solver carried;
      const WarmStart primed{cold.x, guess};
      carried.solve(h, primed);
      carried.solve(h, primed);
      const WarmStart warm{cold.x, v.guess};
      const Result r = carried.solve(v.h, warm);
      Solver fresh;
      const Result& f = fresh.solve(v.h, warm);
      ++solves;
      const std::string label = "seed " + std::to_string(seed) + ", " + v.what + " " + describe(v.h);
      if (!bitwise_equal(r, f) || r.info.iterations != f.info.iterations ||
          r.info.factorization_updates != f.info.factorization_updates || r.info.dual_path != f.info.dual_path) {
        if (++differ <= 5) ADD_FAILURE() << label << ": differs from a fresh Solver's answer";
      }
      EXPECT_EQ(f.info.dual_joins_kept, 0) << label;
      if (std::string(v.what) == "the last level changed") {
        EXPECT_EQ(r.info.dual_joins_kept, 0) << label;
      } else if (v.keeps_all) {
        EXPECT_EQ(r.info.dual_joins_kept > 0, attempts > 0) << label << ", attempts " << attempts << ", dual " << r.info.dual_path;
        EXPECT_LE(r.info.dual_joins_kept, attempts) << label;
        all_kept += 1;
      } else {
        EXPECT_LT(r.info.dual_joins_kept, attempts) << label;
        partly_kept += r.info.dual_joins_kept > 0 ? 1 : 0;
      }
      kept += r.info.dual_joins_kept;
    }
    // Solved again and again with the same guess: the first solve factors G (and records no
    // join), the second keeps the factor and records its joins, every later one reuses them all.
    Solver carried;
    const WarmStart warm{cold.x, guess};
    EXPECT_EQ(carried.solve(h, warm).info.dual_joins_kept, 0) << "seed " << seed;
    EXPECT_EQ(carried.solve(h, warm).info.dual_joins_kept, 0) << "seed " << seed;
    const Index recorded = carried.solve(h, warm).info.dual_joins_kept;
    EXPECT_EQ(recorded > 0, attempts > 0) << "seed " << seed;
    EXPECT_EQ(carried.solve(h, warm).info.dual_joins_kept, recorded) << "seed " << seed;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(all_kept, 0);
  EXPECT_GT(partly_kept, 0);
  std::printf("[dual, kept joins] %llu problems, %d solves, %d differ from a fresh Solver; %d reused every join, "
              "%d a prefix (%ld joins reused in all)\n",
              static_cast<unsigned long long>(count), solves, differ, all_kept, partly_kept, kept);
}

// Hand-solved cases, one per branch of the path.
TEST(LexlsSolverDual, HandSolvedCasesTakeTheExpectedBranch) {
  struct Case {
    const char* name;
    Index n;
    std::vector<Index> sizes;
    std::vector<std::vector<double>> rows;  // a..., lower, upper
    std::vector<double> x;                  // the lexicographic optimum
    bool dual, abandoned;
  };
  const std::vector<Case> cases = {
      // x1 + x2 = 1 twice (the copy is implied), then x = (3, 0): min (x1−3)² + x2² on the line.
      {"implied equality", 2, {2, 2}, {{1, 1, 1, 1}, {2, 2, 2, 2}, {1, 0, 3, 3}, {0, 1, 0, 0}}, {2.0, -1.0}, true, false},
      // x1 + x2 = 1 and = 2 conflict: level 0's least squares holds x1 + x2 = 1.5.
      {"conflicting equalities", 2, {2, 2}, {{1, 1, 1, 1}, {1, 1, 2, 2}, {1, 0, 3, 3}, {0, 1, 0, 0}}, {2.25, -0.75}, false, true},
      // x1 ≥ 1, then x1 ≤ 0 (beaten by the row above: x1 = 1), then x = (5, 1).
      {"conflicting inequalities", 2, {1, 1, 2}, {{1, 0, 1, inf}, {1, 0, -inf, 0}, {1, 0, 5, 5}, {0, 1, 1, 1}}, {1.0, 1.0}, false, true},
      // The box |x| ≤ 1 and x1 + x2 ≤ 1, then x = (2, 2): the projection (0.5, 0.5), the box inactive.
      {"projection", 2, {5, 2}, {{1, 0, -1, 1}, {0, 1, -1, 1}, {1, 1, -inf, 1}, {1, 0, -1, 1}, {0, 1, -1, 1}, {1, 0, 2, 2}, {0, 1, 2, 2}},
       {0.5, 0.5}, true, false},
      // x1 ≤ 2.5 and x1 + x2 ≤ 2.4 under (x1 − 3)² + 100 x2²: from (3, 0) the first is the farther
      // and joins first, x = (2.5, 0); the second then joins, and its minimum alone, x1 = 3 + 100 x2
      // on x1 + x2 = 2.4, lies strictly inside the first: the first's multiplier reaches zero on
      // the way and it leaves (a partial step).
      {"a constraint leaves", 2, {2, 2}, {{1, 0, -inf, 2.5}, {1, 1, -inf, 2.4}, {1, 0, 3, 3}, {0, 10, 0, 0}},
       {3.0 - 60.0 / 101.0, -0.6 / 101.0}, true, false},
      // A zero row whose bounds exclude 0: level 0 cannot be met (its optimum is ‖v‖² = 1).
      {"unsatisfiable zero row", 1, {1, 1}, {{0, 1, inf}, {1, 2, 2}}, {2.0}, false, true},
      // Last level with fewer rows than variables: not eligible, not tried.
      {"last level too short", 2, {1, 1}, {{1, 0, -inf, 1}, {1, 1, 3, 3}}, {1.0, 2.0}, false, false},
      // Last level with an inequality: not eligible.
      {"last level with an inequality", 1, {1, 1}, {{1, 0, 1}, {1, 2, inf}}, {1.0}, false, false},
      // Nearly dependent columns: G's Cholesky factor has a diagonal ratio below 1e-4: turned away
      // (x is then known only to the feasibility tolerance: x2 · 1e-6 ≈ 0).
      {"ill-conditioned last level", 2, {1, 2}, {{1, 0, -inf, 5}, {1, 1, 2, 2}, {1, 1.0 + 1e-6, 2, 2}}, {}, false, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Hierarchy h(c.n, c.sizes);
    for (Index i = 0; i < h.num_rows(); ++i) {
      const auto& row = c.rows[static_cast<std::size_t>(i)];
      h.set_row(i, Eigen::Map<const Vector>(row.data(), c.n), row[static_cast<std::size_t>(c.n)],
                row[static_cast<std::size_t>(c.n + 1)]);
    }
    Solver solver, reference(without_dual());
    const Result& r = solver.solve(h);
    EXPECT_EQ(contract_errors(h, r), "");
    EXPECT_EQ(r.info.dual_path, c.dual);
    EXPECT_EQ(r.info.dual_abandoned, c.abandoned);
    const Result& ref = reference.solve(h);
    if (c.x.empty()) {
      // x is not unique to the tolerance here: the level-by-level answer, bitwise.
      EXPECT_EQ(r.x, ref.x);
      continue;
    }
    for (Index k = 0; k < c.n; ++k) {
      EXPECT_NEAR(r.x[k], c.x[static_cast<std::size_t>(k)], 1e-9) << "x[" << k << "]";
      EXPECT_NEAR(ref.x[k], c.x[static_cast<std::size_t>(k)], 1e-9) << "x[" << k << "], level by level";
    }
  }
}

// The dual path's element-wise kernel (detail::elementwise: y += a x, y −= a x, y = x / a) against
// the scalar loop and against the Eigen expressions it replaced, bit for bit, for each instance
// (SSE2, AVX where the CPU has it, the dispatch): every length 0–67 (every remainder of the 4-,
// 2- and 1-entry steps), x and y at every offset mod 4 (unaligned), y = x for the division (in
// place, as J₀'s columns), planted ±0, ±inf and NaN-free magnitudes 2^-40..2^40 (so that a fused
// or reordered operation shows in the last bits), and the entries around [0, len) left as they were.
enum class ElementwiseKernel { kSse2, kAvx, kDispatch };

bool same_double_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

double planted_entry(Random& rng) {
  const double u = rng.uniform();
  if (u < 0.08) return 0.0;
  if (u < 0.16) return -0.0;
  if (u < 0.18) return u < 0.17 ? INFINITY : -INFINITY;
  return (rng.uniform() < 0.5 ? -1.0 : 1.0) * std::ldexp(1.0 + rng.uniform(), static_cast<int>(rng.uniform(-40.0, 40.0)));
}

template <detail::ElementwiseOp Op>
void run_elementwise(ElementwiseKernel kernel, double a, const double* x, double* y, Index len) {
  if (kernel == ElementwiseKernel::kSse2) detail::elementwise_sse2<Op>(a, x, y, len);
  if (kernel == ElementwiseKernel::kAvx) detail::elementwise_avx<Op>(a, x, y, len);
  if (kernel == ElementwiseKernel::kDispatch) detail::elementwise<Op>(a, x, y, len);
}

// Returns the entries whose result differs from the other order of the operation (a x + y
// computed as a (x + y / a), say, for the add): the check's power; −1 at the first mismatch.
template <detail::ElementwiseOp Op>
Index check_elementwise(ElementwiseKernel kernel, Random& rng) {
  using Op_ = detail::ElementwiseOp;
  Index sensitive = 0;
  for (Index len = 0; len <= 67; ++len) {
    for (Index xoff = 0; xoff < 4; ++xoff) {
      for (Index yoff = 0; yoff < 4; ++yoff) {
        const bool in_place = Op == Op_::kDivide && xoff == yoff;
        std::vector<double> xs(static_cast<std::size_t>(len + 8)), ys(xs.size());
        for (auto& v : xs) v = planted_entry(rng);
        for (auto& v : ys) v = planted_entry(rng);
        double a = planted_entry(rng);
        if (!std::isfinite(a) || a == 0.0) a = 0.7 + rng.uniform();
        if (in_place) ys = xs;
        const double* x = (in_place ? ys.data() : xs.data()) + xoff;
        std::vector<double> expected = ys, eigen = ys, got = ys;
        for (Index i = 0; i < len; ++i) {
          double& e = expected[static_cast<std::size_t>(yoff + i)];
          const double xi = in_place ? e : x[i];
          if constexpr (Op == Op_::kAdd) e = e + a * xi;
          if constexpr (Op == Op_::kSubtract) e = e - a * xi;
          if constexpr (Op == Op_::kDivide) e = xi / a;
        }
        {
          const double* ex = in_place ? eigen.data() + xoff : x;
          Eigen::Map<Vector> ey(eigen.data() + yoff, len);
          if constexpr (Op == Op_::kAdd) ey += a * Eigen::Map<const Vector>(ex, len);
          if constexpr (Op == Op_::kSubtract) ey -= a * Eigen::Map<const Vector>(ex, len);
          if constexpr (Op == Op_::kDivide) ey = Eigen::Map<const Vector>(ex, len) / a;
        }
        run_elementwise<Op>(kernel, a, in_place ? got.data() + xoff : x, got.data() + yoff, len);
        // Where products and sums may be fused, the scalar loop here may be contracted: Eigen's
        // expression alone (the dispatch's then).
        const bool scalar_too = detail::kUnfusedMultiplyAdd;
        for (std::size_t i = 0; i < got.size(); ++i) {
          const bool same = (!scalar_too || same_double_bits(expected[i], got[i])) && same_double_bits(eigen[i], got[i]);
          EXPECT_TRUE(same) << "length " << len << ", offsets " << xoff << "/" << yoff << ", entry " << i << ": "
                            << expected[i] << " (scalar), " << eigen[i] << " (Eigen), " << got[i];
          if (!same) return -1;
        }
        for (Index i = 0; i < len; ++i) {
          const double yi = ys[static_cast<std::size_t>(yoff + i)], xi = in_place ? yi : x[i];
          double other = 0.0;
          if constexpr (Op == Op_::kAdd) other = a * (xi + yi / a);
          if constexpr (Op == Op_::kSubtract) other = -a * (xi - yi / a);
          if constexpr (Op == Op_::kDivide) other = xi * (1.0 / a);
          sensitive += same_double_bits(other, expected[static_cast<std::size_t>(yoff + i)]) ? 0 : 1;
        }
      }
    }
  }
  return sensitive;
}

void check_elementwise_kernel(ElementwiseKernel kernel) {
  Random rng(kernel == ElementwiseKernel::kAvx ? 20261222 : 20261223);
  using Op_ = detail::ElementwiseOp;
  const Index add = check_elementwise<Op_::kAdd>(kernel, rng);
  const Index subtract = check_elementwise<Op_::kSubtract>(kernel, rng);
  const Index divide = check_elementwise<Op_::kDivide>(kernel, rng);
  ASSERT_GE(add, 0);
  ASSERT_GE(subtract, 0);
  ASSERT_GE(divide, 0);
  if (!detail::kUnfusedMultiplyAdd) return;
  EXPECT_GT(add, 5000);
  EXPECT_GT(subtract, 5000);
  EXPECT_GT(divide, 2000);
}

TEST(LexlsSolverDual, ElementwiseKernelIsTheScalarLoopBitForBit) {
  // The AVX instance where this CPU runs it (on another, the dispatch takes SSE2 only); the
  // instances only where elementwise uses them: where products and sums may be fused
  // (-march=native on an FMA machine) it is Eigen's expression, and the dispatch is checked alone.
  for (const ElementwiseKernel kernel : {ElementwiseKernel::kSse2, ElementwiseKernel::kAvx, ElementwiseKernel::kDispatch}) {
    if (kernel == ElementwiseKernel::kAvx && !detail::cpu_has_avx()) continue;
    if (kernel != ElementwiseKernel::kDispatch && !detail::kUnfusedMultiplyAdd) continue;
    SCOPED_TRACE(kernel == ElementwiseKernel::kSse2 ? "SSE2" : (kernel == ElementwiseKernel::kAvx ? "AVX" : "dispatch"));
    check_elementwise_kernel(kernel);
  }
}

}  // namespace
}  // namespace crowdwalk::lexls
