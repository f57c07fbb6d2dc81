// The solver on recorded hierarchies: the 120 files of tests/data/mpc-sequence (the paper's
// controller, three strategies, 40 cycles) against the level-by-level certificate, and the LexLS
// walking-MPC test problem (tests/data/lexls) against the solution LexLS stored in it. Tolerances: doc/solver-testing.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"
#include "oracle.hpp"
#include "random_hierarchy.hpp"
#include "test_data.hpp"
#include "test_solver_checks.hpp"

namespace crowdwalk::lexls {
namespace {

using oracle::compare_lexicographic;
using oracle::describe_levels;
using testing::contract_errors;
using testing::recomputed_levels;

constexpr double kTol = oracle::kLevelTolerance;

std::vector<std::filesystem::path> dat_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".dat") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string strategy_of(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  return stem.substr(0, stem.rfind('-'));
}

// The 120 files against the certificate, cold and warm-started from the previous cycle's x,
// with the given settings (the dual path on, which takes every file of the sequence, or off:
// both methods are checked on the real hierarchies). Returns {solves, dual-path solves}.
std::pair<int, int> check_mpc_sequence(const std::filesystem::path& dir, const Settings& settings, const char* label) {
  const auto files = dat_files(dir);
  EXPECT_EQ(files.size(), 120u);
  Solver solver(settings), warm_solver(settings);
  int solves = 0, dual_solves = 0;
  struct Stats {
    int files = 0, failures = 0, warm_failures = 0;
    double worst = 0.0;
    long cold_iterations = 0, warm_iterations = 0;
    int warm_solves = 0;
  };
  std::map<std::string, Stats> stats;
  std::map<std::string, Result> previous;
  int failures = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const LexlsProblem problem = read_lexls(file);
    const Hierarchy& h = problem.hierarchy;
    const std::string strategy = strategy_of(file);
    Stats& st = stats[strategy];
    ++st.files;
    const Result res = solver.solve(h);
    ++solves;
    dual_solves += res.info.dual_path ? 1 : 0;
    const std::string contract = contract_errors(h, res);
    const auto cert = oracle::certify(h, res.x);
    const auto cmp = compare_lexicographic(cert.ours, cert.oracle, kTol);
    st.worst = std::max(st.worst, cmp.max_relative_gap);
    st.cold_iterations += res.info.iterations;
    if (!contract.empty() || !cmp.ok()) {
      ++st.failures;
      if (++failures <= 10) {
        ADD_FAILURE() << file.filename().string() << " (" << testing::describe(h) << "): "
                      << (contract.empty() ? "" : "contract: " + contract + "\n") << cmp.describe() << "\n"
                      << describe_levels(cert.ours, cert.oracle);
      }
    }
    // Warm start from the previous cycle's x (not shifted, so only a start point): same optimum.
    auto it = previous.find(strategy);
    if (it != previous.end() && it->second.x.size() == h.num_variables()) {
      // With the previous cycle's working set too (unshifted: a rough guess) every other cycle.
      const bool with_guess = st.files % 2 == 0 && it->second.working_set.size() == static_cast<std::size_t>(h.num_rows());
      const Result& warm = warm_solver.solve(h, WarmStart{it->second.x, with_guess ? std::span<const RowState>(it->second.working_set)
                                                                                    : std::span<const RowState>()});
      ++solves;
      dual_solves += warm.info.dual_path ? 1 : 0;
      const auto same = compare_lexicographic(recomputed_levels(h, warm), cert.ours, kTol);
      ++st.warm_solves;
      st.warm_iterations += warm.info.iterations;
      if (same.first_difference >= 0 || !contract_errors(h, warm).empty()) {
        ++st.warm_failures;
        if (++failures <= 10) {
          ADD_FAILURE() << file.filename().string() << ": warm start from the previous cycle's x: " << same.describe()
                        << "\n"
                        << contract_errors(h, warm) << describe_levels(recomputed_levels(h, warm), cert.ours);
        }
      }
    }
    previous[strategy] = res;
  }
  for (const auto& [strategy, st] : stats) {
    std::printf("[mpc-sequence, %s] %-20s %d files, %d failures, %d warm-start failures, max relative gap %.3g; "
                "iterations cold %ld, warm from the previous cycle %ld over %d solves\n",
                label, strategy.c_str(), st.files, st.failures, st.warm_failures, st.worst, st.cold_iterations,
                st.warm_iterations, st.warm_solves);
  }
  return {solves, dual_solves};
}

TEST(LexlsSolverData, MpcSequencePassesCertificate) {
  const auto dir = ::crowdwalk::testing::repository_path("tests/data/mpc-sequence");
  // Every level above the last is satisfiable on these files: the dual path takes every solve.
  const auto [solves, dual] = check_mpc_sequence(dir, Settings{}, "dual path");
  EXPECT_EQ(dual, solves);
  Settings level_by_level;
  level_by_level.dual_path = false;
  EXPECT_EQ(check_mpc_sequence(dir, level_by_level, "level by level").second, 0);
}

// Along each strategy's 40 cycles, warm-started from the previous cycle's answer as a controller
// does: the dual path keeps its factor's 36 jerk columns from one cycle to the next (the
// receding horizon changes only the footstep columns of the last level), and every answer is
// bitwise that of a fresh Solver.
TEST(LexlsSolverData, MpcSequenceKeepsTheJerkColumnsOfTheFactor) {
  const auto dir = ::crowdwalk::testing::repository_path("tests/data/mpc-sequence");
  const auto files = dat_files(dir);
  ASSERT_EQ(files.size(), 120u);
  Solver carried;
  std::map<std::string, Result> previous;
  int warm = 0, kept = 0, differ = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Hierarchy h = read_lexls(file).hierarchy;
    const std::string strategy = strategy_of(file);
    auto it = previous.find(strategy);
    if (it == previous.end()) {
      carried.reset();
      previous[strategy] = carried.solve(h);
      EXPECT_EQ(carried.result().info.dual_factor_kept, 0);
      continue;
    }
    const Result before = it->second;
    const bool same_rows = before.working_set.size() == static_cast<std::size_t>(h.num_rows());
    const Vector x0 = before.x.size() == h.num_variables() ? before.x : Vector::Zero(h.num_variables());
    const WarmStart start{x0, same_rows ? std::span<const RowState>(before.working_set) : std::span<const RowState>()};
    const Result& r = carried.solve(h, start);
    ++warm;
    EXPECT_TRUE(r.info.dual_path);
    EXPECT_EQ(r.info.dual_factor_kept, 36) << "the jerk columns";
    kept += r.info.dual_factor_kept == 36 ? 1 : 0;
    Solver fresh;
    if (!testing::bitwise_equal(r, fresh.solve(h, start)) || r.info.iterations != fresh.result().info.iterations) {
      ++differ;
      ADD_FAILURE() << "differs from a fresh Solver's answer";
    }
    EXPECT_EQ(fresh.result().info.dual_factor_kept, 0);
    it->second = r;
  }
  EXPECT_EQ(warm, 117);
  std::printf("[mpc-sequence, kept factors] %d warm solves, %d kept the 36 jerk columns, %d differ from a fresh Solver\n",
              warm, kept, differ);
}

TEST(LexlsSolverData, WalkingMpcNoWorseThanStoredSolution) {
  const auto file = ::crowdwalk::testing::repository_path("tests/data/lexls/walking_mpc_88vars_5levels.dat");
  const LexlsProblem problem = read_lexls(file);
  const Hierarchy& h = problem.hierarchy;
  ASSERT_TRUE(problem.solution.has_value());
  ASSERT_EQ(h.num_variables(), 88);
  ASSERT_EQ(h.num_levels(), 5);
  // Their violations, computed here from the stored #Solution.
  const Vector theirs = oracle::level_violations_sq(h, *problem.solution);
  Solver solver;
  const Result cold = solver.solve(h);
  EXPECT_EQ(contract_errors(h, cold), "");
  // The last level (97 equalities of rank 71) leaves G = A_Pᵀ A_P singular, yet every level
  // above is satisfiable: the dual path solves it, with G regularized (doc/solver.md).
  EXPECT_TRUE(cold.info.dual_path);
  EXPECT_FALSE(cold.info.dual_abandoned);
  // G has zero columns (x37..x50 are not in the last level): G + δ²I factored at once.
  EXPECT_EQ(cold.info.refactorizations, 1);
  const Vector ours = recomputed_levels(h, cold);
  // Level by level in order: at the first level that differs by more than 1e-7·max(1, theirs),
  // ours must be the smaller.
  const auto cmp = compare_lexicographic(ours, theirs, kTol);
  EXPECT_TRUE(cmp.ok()) << cmp.describe() << "\n" << describe_levels(ours, theirs);
  std::printf("[walking_mpc] ours vs LexLS #Solution: %s\n%s", cmp.describe().c_str(), describe_levels(ours, theirs).c_str());
  // And ours passes the certificate.
  const auto cert = oracle::certify(h, cold.x);
  const auto cc = compare_lexicographic(cert.ours, cert.oracle, kTol);
  EXPECT_TRUE(cc.ok()) << cc.describe() << "\n" << describe_levels(cert.ours, cert.oracle);
  // Warm started from the file's guess (x and working set): the same optimum.
  if (problem.solution_guess.has_value()) {
    const WarmStart guess{*problem.solution_guess, problem.working_set};
    const Result& warm = solver.solve(h, guess);
    EXPECT_EQ(contract_errors(h, warm), "");
    EXPECT_TRUE(warm.info.dual_path);
    // The regularized factor is kept whole (the same rows): bitwise a fresh Solver's answer.
    EXPECT_EQ(warm.info.dual_factor_kept, 88);
    Solver fresh;
    EXPECT_TRUE(testing::bitwise_equal(warm, fresh.solve(h, guess)));
    EXPECT_EQ(fresh.result().info.dual_factor_kept, 0);
    const auto same = compare_lexicographic(recomputed_levels(h, warm), ours, kTol);
    EXPECT_EQ(same.first_difference, -1) << same.describe();
    // Solved again from the same guess: the seeding's joins (the 28 equalities above the last
    // level, then the guessed rows) are taken from the solve before (recorded there because its
    // factor was kept whole), and the answer is still a fresh Solver's, bitwise.
    EXPECT_EQ(solver.result().info.dual_joins_kept, 0);
    const Result& again = solver.solve(h, guess);
    EXPECT_GE(again.info.dual_joins_kept, 28);
    EXPECT_TRUE(testing::bitwise_equal(again, fresh.result()));
    EXPECT_EQ(again.info.iterations, fresh.result().info.iterations);
    EXPECT_EQ(again.info.factorization_updates, fresh.result().info.factorization_updates);
    std::printf("[walking_mpc] warm from the file's guess, solved again: %ld joins of the seeding reused\n",
                static_cast<long>(again.info.dual_joins_kept));
  }
}

// A dear control cycle of tests/data/tail (tests/data/tail/README.md), with its warm start.
LexlsProblem tail_problem(const char* name) {
  LexlsProblem problem = read_lexls(::crowdwalk::testing::repository_path(std::string("tests/data/tail/") + name));
  EXPECT_TRUE(problem.solution_guess.has_value());
  if (!problem.solution_guess.has_value()) problem.solution_guess = Vector::Zero(problem.hierarchy.num_variables());
  return problem;
}

// x is the lexicographic optimum by the interior-point certificate (oracle.hpp).
void expect_lexicographically_optimal(const Hierarchy& h, const Vector& x) {
  const auto cert = oracle::certify(h, x);
  const auto optimal = compare_lexicographic(cert.ours, cert.oracle, kTol);
  EXPECT_TRUE(optimal.ok()) << optimal.describe() << "\n" << describe_levels(cert.ours, cert.oracle);
}

// A cold solve that converges to the lexicographic optimum, with the solver's contract.
Result certified_cold_solve(Solver& solver, const Hierarchy& h) {
  const Result cold = solver.solve(h);
  EXPECT_EQ(cold.info.status, Status::kSolved);
  EXPECT_EQ(contract_errors(h, cold), "");
  expect_lexicographically_optimal(h, cold.x);
  return cold;
}

// A warm answer with the solver's contract and the cold solve's level residuals (to kTol).
void expect_warm_as_cold(const Hierarchy& h, const Result& warm, const Result& cold) {
  EXPECT_EQ(contract_errors(h, warm), "");
  const auto same = compare_lexicographic(recomputed_levels(h, warm), recomputed_levels(h, cold), kTol);
  EXPECT_EQ(same.first_difference, -1) << same.describe();
}

// The problem's warm start, with and without the controller's expect_conflict: solved, the cold
// solve's levels, restarted cold or not as `restarted` says, within one warm budget
// 2 (m + n) + 10 (the limit is 20 (m + n) + 10).
void expect_warm_within_budget(Solver& solver, const LexlsProblem& problem, const Result& cold, bool restarted,
                               const char* label) {
  const Hierarchy& h = problem.hierarchy;
  for (const bool hint : {false, true}) {  // the controller passes expect_conflict there
    SCOPED_TRACE(hint ? "expect_conflict" : "no hint");
    const Result& warm = solver.solve(h, WarmStart{*problem.solution_guess, problem.working_set, hint});
    ASSERT_EQ(warm.info.status, Status::kSolved);
    expect_warm_as_cold(h, warm, cold);
    EXPECT_EQ(warm.info.warm_restarted, restarted);
    EXPECT_LT(warm.info.iterations, 2 * (h.num_rows() + h.num_variables()) + 10);
    std::printf("[tail, %s] warm%s: %ld iterations (cold %ld)\n", label, hint ? " with expect_conflict" : "",
                static_cast<long>(warm.info.iterations), static_cast<long>(cold.info.iterations));
  }
}

// A deferrable stop's dear cycle (tests/data/tail/README.md): warm-started from the controller's
// guess, level 1 used to go round between points (a line-search step, a drop, a full step back)
// until the warm start's budget, then restart cold: its steps left a direction that level 1 does
// not see at zero in the middle of R and went up (doc/solver.md, "Dead directions"). With the
// exact step there, the warm start converges without a restart to the cold solve's optimum, and
// the level-by-level method does less work warm than cold. That is compared with the dual path
// off (Settings::dual_path): with it, both totals hold the abandoned dual attempt (this
// hierarchy's level 1 conflicts), whose iterations are the dual path's, not what this tests.
// LexLS's file has a block diagonal G (36 of its 88 rows diagonal or zero), so J₀ = L⁻ᵀ is
// sparse (554 nonzeros of 3 916) and the dual path computes its columns, and a row's ũ, on the
// rows and columns that can be nonzero (DualPath::dual_factor, chol_jfirst / chol_jlast, and the
// nonzeros of L's rows listed by cholesky_lower). A Solver that keeps its factors through a
// change that fills J₀ (the last level's rows coupled to the variables it does not touch) and
// back again (the kept columns then hold entries the new support does not have) must give each
// answer bitwise as a fresh Solver does: the stored support is cleared where it shrinks.
TEST(LexlsSolverData, ABlockDiagonalFactorKeepsFreshAnswers) {
  const LexlsProblem problem = read_lexls(::crowdwalk::testing::repository_path("tests/data/lexls/walking_mpc_88vars_5levels.dat"));
  const Hierarchy& h = problem.hierarchy;
  ASSERT_TRUE(problem.solution_guess.has_value());
  const WarmStart guess{*problem.solution_guess, problem.working_set};
  Hierarchy coupled = h;  // every general row of the last level also touches one of x37..x50
  const Index last = h.level_begin(h.num_levels() - 1);
  for (Index i = last; i < h.num_rows(); ++i) {
    if ((h.A.row(i).array() != 0.0).count() > 1) coupled.A(i, 36 + (i - last) % 14) = 0.01 * static_cast<double>(1 + (i - last) % 5);
  }
  Solver carried;
  int checked = 0;
  for (const Hierarchy* step : std::vector<const Hierarchy*>{&h, &coupled, &h, &coupled, &h}) {
    for (const bool warm : {true, false}) {
      const Result r = warm ? carried.solve(*step, guess) : carried.solve(*step);
      Solver fresh;
      const Result& f = warm ? fresh.solve(*step, guess) : fresh.solve(*step);
      EXPECT_TRUE(testing::bitwise_equal(r, f)) << "solve " << checked << (warm ? " (warm)" : " (cold)");
      EXPECT_EQ(r.info.iterations, f.info.iterations) << "solve " << checked;
      EXPECT_TRUE(r.info.dual_path) << "solve " << checked;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 10);
}

// The dual path computes A x with each single-variable row as its one product and the other
// rows by blocks (blocks_times, solver_products.hpp), claimed to give every row's bits as the one product
// of the whole A does. Checked against that product, computed here as write_result does off the
// dual path: the violations of the last level's equalities (v = a·x − b, every bit of a·x) and of
// every row, on LexLS's file (136 single-variable rows of 209) and on controller cycles (45 of 294).
TEST(LexlsSolverData, TheDualPathsRowProductsAreTheWholeProducts) {
  std::vector<std::string> files{"tests/data/lexls/walking_mpc_88vars_5levels.dat"};
  for (const char* f : {"emergency-stop-010", "relaxed-collisions-020", "relaxed-all-030"}) {
    files.push_back(std::string("tests/data/mpc-sequence/") + f + ".dat");
  }
  int compared = 0;
  for (const auto& file : files) {
    const LexlsProblem problem = read_lexls(::crowdwalk::testing::repository_path(file));
    const Hierarchy& h = problem.hierarchy;
    Solver solver;
    std::vector<Result> results{solver.solve(h)};
    if (problem.solution_guess.has_value() && problem.working_set.size() == static_cast<std::size_t>(h.num_rows())) {
      results.push_back(solver.solve(h, WarmStart{*problem.solution_guess, problem.working_set}));
    }
    for (const Result& r : results) {
      ASSERT_TRUE(r.info.dual_path) << file;
      const Vector y = h.A * r.x;
      for (Index i = 0; i < h.num_rows(); ++i) {
        const double v = y[i] - std::clamp(y[i], h.lower[i], h.upper[i]);
        EXPECT_EQ(std::memcmp(&v, &r.violation[i], sizeof v), 0) << file << " row " << i << ": " << v << " vs " << r.violation[i];
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 5);
}

TEST(LexlsSolverData, ADeferrableStopCycleConvergesWarm) {
  const LexlsProblem problem = tail_problem("deferrable-stop-cycle.dat");
  const Hierarchy& h = problem.hierarchy;
  Settings level_by_level;
  level_by_level.dual_path = false;
  for (const bool dual : {true, false}) {
    SCOPED_TRACE(dual ? "dual path on (the default)" : "dual path off");
    Solver solver(dual ? Settings{} : level_by_level);
    const Result cold = solver.solve(h);
    ASSERT_TRUE(cold.is_success());
    EXPECT_TRUE(cold.info.levels_conflict);
    expect_lexicographically_optimal(h, cold.x);
    for (const bool hint : {false, true}) {  // the controller passes expect_conflict there
      SCOPED_TRACE(hint ? "expect_conflict" : "no hint");
      const Result& warm = solver.solve(h, WarmStart{*problem.solution_guess, problem.working_set, hint});
      EXPECT_TRUE(warm.is_success()) << to_string(warm.info.status);
      expect_warm_as_cold(h, warm, cold);
      EXPECT_FALSE(warm.info.warm_restarted);
      if (!dual) {
        EXPECT_LT(warm.info.iterations, cold.info.iterations);
      }
      std::printf("[tail, deferrable stop] dual path %s, warm start%s: %ld iterations (cold %ld)\n", dual ? "on" : "off",
                  hint ? " with expect_conflict" : "", static_cast<long>(warm.info.iterations),
                  static_cast<long>(cold.info.iterations));
    }
  }
}

// A deferrable stop's scan candidate (tests/data/tail/README.md: N′ = 11, warm-started from the
// verdict-only answer of N′ = 12): both the warm start and its cold restart reached the iteration
// limit (level 1 went round three optima, each above the one before, on steps that left a dead
// direction at zero, doc/solver.md "Dead directions"). Cold, warm and warm as the controller
// solves it (expect_conflict and stop_at_conflict): converged, lexicographically optimal by the
// interior-point certificate, the same optimum of level 1.
TEST(LexlsSolverData, ADeferrableStopCandidateConvergesColdAndWarm) {
  const LexlsProblem problem = tail_problem("deferrable-stop-candidate.dat");
  const Hierarchy& h = problem.hierarchy;
  const Index m = h.num_rows(), n = h.num_variables();
  Solver solver;
  const Result cold = certified_cold_solve(solver, h);
  EXPECT_TRUE(cold.info.levels_conflict);
  // Far within one budget of a warm start, 2 (m + n) + 10 (the limit is 20 (m + n) + 10).
  EXPECT_LT(cold.info.iterations, 2 * (m + n) + 10);
  for (const bool controller : {false, true}) {
    SCOPED_TRACE(controller ? "expect_conflict, stop_at_conflict" : "plain warm start");
    const Result& warm =
        solver.solve(h, WarmStart{*problem.solution_guess, problem.working_set, controller, controller});
    ASSERT_EQ(warm.info.status, Status::kSolved);
    EXPECT_FALSE(warm.info.warm_restarted);
    EXPECT_LT(warm.info.iterations, 2 * (m + n) + 10);
    EXPECT_EQ(warm.info.stopped_at_level, controller ? 0 : -1);
    if (!controller) {
      EXPECT_EQ(contract_errors(h, warm), "");
      expect_lexicographically_optimal(h, warm.x);
    }
    const Vector levels = recomputed_levels(h, warm);
    const Vector cold_levels = recomputed_levels(h, cold);
    EXPECT_NEAR(levels[0], cold_levels[0], kTol * std::max(1.0, cold_levels[0]));
    std::printf("[tail, deferrable stop candidate] %s: %ld iterations (cold %ld, limit %ld)\n",
                controller ? "as the controller" : "warm", static_cast<long>(warm.info.iterations),
                static_cast<long>(cold.info.iterations), static_cast<long>(20 * (m + n) + 10));
  }
}

// Hierarchy 2's dearest cycle of paper-tables (tests/data/tail/README.md): its collision levels
// start at a degenerate vertex (41 of 42 directions held, many more rows of F at their bounds),
// which Bland's rule walked one exchange at a time (403 iterations cold; warm 1127, to the warm
// budget and the cold restart). The vertex tested whole (doc/solver.md, "Degenerate vertices"):
// converged, cold and warm, without a restart, lexicographically optimal by the interior-point
// certificate, the warm start's levels those of the cold solve.
TEST(LexlsSolverData, ADegenerateVertexIsTestedWhole) {
  const LexlsProblem problem = tail_problem("hierarchy2-vertex.dat");
  const Hierarchy& h = problem.hierarchy;
  Solver solver;
  const Result cold = certified_cold_solve(solver, h);
  EXPECT_TRUE(cold.info.cycling_detected);  // Bland's rule came on: the vertex test ran
  EXPECT_LT(cold.info.iterations, 200);
  expect_warm_within_budget(solver, problem, cold, /*restarted=*/false, "Hierarchy 2 vertex");
}

// Hierarchy 3's dearest cycle of paper-tables (tests/data/tail/README.md): warm-started from the
// controller's guess, a collision level reached its optimum, then dropped one W row whose
// multiplier was of the wrong sign at the level of rounding (3e-12, 4x the dual tolerance), the
// next step crossed it again, and x slid by 9e-4 a round along a direction the level does not
// see, its ‖v‖² unchanged, until the warm budget; then the cold restart (1 163 iterations in all,
// 161 cold). Such optima, reached by moving without going down after only W rows left, are a
// stall (doc/solver.md, "A warm start that cycles or slides"): the warm start gives up after
// degenerate_steps_before_bland + 1 of them and restarts cold, within one warm budget
// 2 (m + n) + 10 for the two attempts together. Cold and warm, with and without the
// controller's hint: converged, certified, the cold solve's levels.
TEST(LexlsSolverData, AWarmStartThatSlidesRestartsCold) {
  const LexlsProblem problem = tail_problem("hierarchy3-slide.dat");
  const Hierarchy& h = problem.hierarchy;
  const Index m = h.num_rows(), n = h.num_variables();
  Settings level_by_level;
  level_by_level.dual_path = false;  // the counts below without the dual path's abandoned attempt
  Solver solver(level_by_level);
  const Result cold = certified_cold_solve(solver, h);
  EXPECT_TRUE(cold.info.levels_conflict);
  expect_warm_within_budget(solver, problem, cold, /*restarted=*/true, "Hierarchy 3 slide");
  Solver controller;  // as the controller solves it: the default settings, expect_conflict
  const Result& answer = controller.solve(h, WarmStart{*problem.solution_guess, problem.working_set, true});
  ASSERT_EQ(answer.info.status, Status::kSolved);
  expect_warm_as_cold(h, answer, cold);
  EXPECT_LT(answer.info.iterations, 2 * (m + n) + 10);
}

// A slide that ends is not given up (doc/solver.md, "A warm start that cycles or slides"): the
// seeded random hierarchy "large 30" of lexls_golden (tests/lexls/golden.cpp: seed 9030,
// large_spec()), warm-started from its own cold answer on the same Solver, slides on one row for
// more than 9 rounds and then converges; given up after 9 slides it restarted cold (67 -> 660
// iterations). It must converge warm, without the restart, to a lexicographic optimum by the
// oracle's certificate (not to the cold answer's levels: cold, after 624 iterations and a detected
// cycle, ends 8.6e-4 (5e-6 relative) above the warm answer at level 3, beyond expect_warm_as_cold's
// tolerance; the certificate accepts both).
TEST(LexlsSolverData, ASlideThatEndsIsNotGivenUp) {
  crowdwalk::Random rng(9030);
  const Hierarchy h = testing::random_hierarchy(rng, testing::large_spec());
  Solver solver;
  const Result cold = solver.solve(h);
  ASSERT_EQ(cold.info.status, Status::kSolved);
  const Result warm = solver.solve(h, WarmStart{cold.x, cold.working_set});
  ASSERT_EQ(warm.info.status, Status::kSolved);
  EXPECT_FALSE(warm.info.warm_restarted);
  EXPECT_LT(warm.info.iterations, cold.info.iterations);
  EXPECT_EQ(contract_errors(h, warm), "");
  expect_lexicographically_optimal(h, warm.x);
}

// The hint changes the work, never the answer, on every dear cycle of tests/data/tail (doc/solver.md,
// "Skipping the dual path"): warm with and without expect_conflict, and cold against the
// controller's restart after a stop (x = 0, no working set, expect_conflict) give bitwise the same
// Result; where the first level is beyond the dual path's checks the hinted solve skips it.
TEST(LexlsSolverData, TheConflictHintChangesTheWorkNotTheAnswer) {
  for (const char* name : {"deferrable-stop-cycle.dat", "deferrable-stop-candidate.dat", "hierarchy2-vertex.dat",
                           "hierarchy2-rounding.dat", "hierarchy3-slide.dat", "stop-first-alarm.dat",
                           "hierarchy3-first-conflict.dat"}) {
    SCOPED_TRACE(name);
    const LexlsProblem problem = tail_problem(name);
    const Hierarchy& h = problem.hierarchy;
    Solver plain, hinted;
    const Result warm = plain.solve(h, WarmStart{*problem.solution_guess, problem.working_set, false});
    const Result warm_hinted = hinted.solve(h, WarmStart{*problem.solution_guess, problem.working_set, true});
    EXPECT_TRUE(testing::bitwise_equal(warm, warm_hinted));
    const Vector zero = Vector::Zero(h.num_variables());
    const Result cold = plain.solve(h);
    const Result cold_hinted = hinted.solve(h, WarmStart{zero, {}, true});
    EXPECT_TRUE(testing::bitwise_equal(cold, cold_hinted));
    if (cold.info.dual_abandoned) {
      EXPECT_TRUE(cold_hinted.info.dual_skipped);
      EXPECT_LT(cold_hinted.info.iterations, cold.info.iterations);
    }
    std::printf("[tail, hint] %s: warm %ld / %ld iterations, cold %ld / %ld (without / with expect_conflict)\n", name,
                static_cast<long>(warm.info.iterations), static_cast<long>(warm_hinted.info.iterations),
                static_cast<long>(cold.info.iterations), static_cast<long>(cold_hinted.info.iterations));
  }
}

// The probe of the first level (doc/solver.md, "Probing the first level") on an emergency stop's
// first alarmed cycle (tests/data/tail/stop-first-alarm.dat: Hierarchy 1, one level above the
// last, which conflicts; the controller gives no hint, its previous answer being the dual
// path's): the dual path pauses after Settings::dual_probe_after iterations, the first level's
// optimum is beyond its checks, and the probe's level-by-level solve is the answer: bitwise the
// answer of a path never paused (the abandoned path's fallback), in fewer iterations. With the
// hint, there is no probe (the first attempt has solved the first level) and the same answer.
// The answer is certified by the interior-point oracle.
TEST(LexlsSolverData, TheProbeEndsTheStopsFirstAlarmedCycleEarlier) {
  const LexlsProblem problem = tail_problem("stop-first-alarm.dat");
  const Hierarchy& h = problem.hierarchy;
  const WarmStart warm{*problem.solution_guess, problem.working_set};
  Settings never;
  never.dual_probe_after = 0;
  Solver unpaused(never), probing, hinted;
  const Result reference = unpaused.solve(h, warm);
  const Result& r = probing.solve(h, warm);
  ASSERT_EQ(r.info.status, Status::kSolved);
  EXPECT_TRUE(reference.info.dual_abandoned && reference.info.levels_conflict);
  EXPECT_TRUE(r.info.dual_probed && !r.info.dual_resumed && r.info.dual_abandoned);
  EXPECT_TRUE(testing::bitwise_equal(reference, r));
  EXPECT_EQ(reference.violation, r.violation);
  EXPECT_LT(r.info.iterations, reference.info.iterations);
  const Result& with_hint = hinted.solve(h, WarmStart{*problem.solution_guess, problem.working_set, true});
  EXPECT_TRUE(with_hint.info.dual_skipped && !with_hint.info.dual_probed);
  EXPECT_TRUE(testing::bitwise_equal(reference, with_hint));
  expect_lexicographically_optimal(h, r.x);
  std::printf("[tail, probe] stop-first-alarm.dat: %ld iterations never paused, %ld with the probe, %ld with the hint\n",
              static_cast<long>(reference.info.iterations), static_cast<long>(r.info.iterations),
              static_cast<long>(with_hint.info.iterations));
}

// Hierarchy 3's first conflicting cycle on paper-tables-dmax06 (tests/data/tail/README.md: the
// previous answer the dual path's, so no hint; doc/benchmarks.md §1.6, "Hierarchies 2 and 3's
// first conflicting cycles"): its levels above the last conflict far beyond the dual path's
// checks (the rows above the last, as one level, have a least ‖v‖² above 10² × Σ (feasibility
// tolerance × ‖a_i‖)²: no x holds them all within their tolerances), so the dual path is
// abandoned, and the answer is bitwise the level-by-level method's from the same start (the dual
// path off) and the hinted solve's; certified by the interior-point oracle, with the cold solve's
// levels.
TEST(LexlsSolverData, AFirstConflictingCycleIsItsFallbacksAnswer) {
  const LexlsProblem problem = tail_problem("hierarchy3-first-conflict.dat");
  const Hierarchy& h = problem.hierarchy;
  const WarmStart warm{*problem.solution_guess, problem.working_set};
  Settings level_by_level;
  level_by_level.dual_path = false;
  Solver controller, fallback(level_by_level), hinted, cold_solver;
  const Result r = controller.solve(h, warm);
  ASSERT_EQ(r.info.status, Status::kSolved);
  EXPECT_TRUE(r.info.dual_abandoned && r.info.levels_conflict && !r.info.warm_restarted);
  const Result& lbl = fallback.solve(h, warm);
  EXPECT_TRUE(testing::bitwise_equal(r, lbl));
  const Result& with_hint = hinted.solve(h, WarmStart{*problem.solution_guess, problem.working_set, true});
  EXPECT_TRUE(with_hint.info.dual_skipped);
  EXPECT_TRUE(testing::bitwise_equal(r, with_hint));
  const Result cold = certified_cold_solve(cold_solver, h);
  expect_warm_as_cold(h, r, cold);
  expect_lexicographically_optimal(h, r.x);

  // The rows above the last as one level: its optimum is beyond the dual path's checks.
  const Index top = h.level_begin(h.num_levels() - 1);
  const Index sizes[] = {top};
  Hierarchy above(h.num_variables(), sizes);
  above.A = h.A.topRows(top);
  above.lower = h.lower.head(top);
  above.upper = h.upper.head(top);
  Solver merged;
  const Result& together = merged.solve(above);
  ASSERT_EQ(together.info.status, Status::kSolved);
  expect_lexicographically_optimal(above, together.x);
  double tolerance_sq = 0.0;
  for (Index i = 0; i < top; ++i) {
    const double t = merged.settings().feasibility_tolerance * h.A.row(i).norm();
    tolerance_sq += t * t;
  }
  EXPECT_GT(together.level_violation_sq[0], 1e2 * tolerance_sq);
  std::printf("[tail, first conflict] hierarchy3-first-conflict.dat: warm %ld iterations (level by level %ld), "
              "cold %ld; the rows above the last as one level: least ||v||^2 %.3g against 1e2 x %.3g\n",
              static_cast<long>(r.info.iterations), static_cast<long>(lbl.info.iterations),
              static_cast<long>(cold.info.iterations), together.level_violation_sq[0], tolerance_sq);
}

// A Hierarchy 2 of paper-tables-dmax06 (tests/data/tail/README.md) whose level F ends at
// ‖v‖² = 5e-23 with a gradient of 7.5e-15, all rounding: its exchanges moved x by 2e-14 a step,
// which reset the anti-cycling rules, until the iteration limit (8 133 iterations cold). Steps that
// short count as zero (negligible_step), the vertex test then runs, and a vertex step that short
// ends the level (doc/solver.md, "Degenerate vertices"): converged, cold and warm, certified.
TEST(LexlsSolverData, ARoundingVertexEndsTheLevel) {
  const LexlsProblem problem = tail_problem("hierarchy2-rounding.dat");
  const Hierarchy& h = problem.hierarchy;
  const Index m = h.num_rows(), n = h.num_variables();
  Solver solver;
  const Result cold = certified_cold_solve(solver, h);
  EXPECT_LT(cold.info.iterations, 2 * (m + n) + 10);
  const Result& warm = solver.solve(h, WarmStart{*problem.solution_guess, problem.working_set, true});
  ASSERT_EQ(warm.info.status, Status::kSolved);
  expect_warm_as_cold(h, warm, cold);
  std::printf("[tail, Hierarchy 2 at a rounding vertex] cold %ld, warm %ld iterations\n",
              static_cast<long>(cold.info.iterations), static_cast<long>(warm.info.iterations));
}

}  // namespace
}  // namespace crowdwalk::lexls
