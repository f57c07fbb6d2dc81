// The lexicographic least-squares solver (paper eq. 1-3): the driver of doc/solver.md's
// algorithm. Level j minimizes ‖v_j‖² over the set the levels above leave (their rows held at
// their optimal violations); the stages are in their own files:
//
//   solver_workspace   the data every stage reads and writes (sizing, the start of a solve)
//   solver_hard_set    the active rows of the levels above, Q = [Y Z] and T, and their updates
//   solver_factor      the level's factor R, d in the free space, rebuilt and updated
//   solver_level       the primal active-set solve of one level, and freezing it
//   solver_warm        the guided warm start from a working-set guess
//   solver_polish      the exact step, the refinement test, uniqueness, the least-norm check
//   solver_dual        the dual path (Goldfarb-Idnani), with its own state
#include "crowdwalk/lexls/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "solver_dual.hpp"
#include "solver_level.hpp"
#include "solver_polish.hpp"
#include "solver_products.hpp"
#include "solver_workspace.hpp"

namespace crowdwalk::lexls {

using detail::Row;

struct Solver::Impl {
  detail::Workspace ws;
  detail::DualPath dual{ws};
  detail::LevelSolver level{ws};
  // A first attempt that gives up where its conflict is not there (Solver::attempt), and whether
  // it gave up: set and read within one solve, never carried to the next. kLevelsAboveLast:
  // WarmStart::expect_conflict's, which gives up before the last level when no level above it
  // conflicts; kFirstLevel: the dual path's probe, which gives up after the first level when
  // that level is not beyond the dual path's checks.
  enum class Probe { kNone, kLevelsAboveLast, kFirstLevel };
  Probe probe = Probe::kNone;
  bool gave_up = false;
  // WarmStart::stop_at_conflict of the solve under way (Solver::attempt).
  bool stop_at_conflict = false;
  // The dual path may pause for the probe of the first level (Solver::attempt): not when
  // expect_conflict's first attempt has already solved it and found no conflict.
  bool may_probe = true;

  // The dual path's buffers first: if the workspace's then fail, the larger ones are harmless.
  void reserve(Index n, Index m, Index levels) {
    dual.reserve(detail::Workspace::capacity(n), detail::Workspace::capacity(m));
    ws.reserve(n, m, levels);
  }
};

namespace {

// v.resize(size) that leaves v valid when the allocation fails (Eigen's resize frees first).
void resize_vector(Vector& v, Index size) {
  if (v.size() == size) return;
  Vector fresh(size);
  v.swap(fresh);
}

// Per-row data: single-variable rows (the first nonzero, then whether a second follows:
// detail::next_nonzero, eight entries a test where they are zero), norms (detail::row_norm:
// Eigen's row.norm() bit for bit, its loop bounds found once a solve; a single-variable row's is
// |c|, which is what the norm computes: sqrt(fl(c²)) = |c| in binary floating point where c²
// neither overflows nor underflows, and the other terms are zeros). A non-finite entry makes its
// row's norm NaN or ∞; validate() then names it (and throws). A row of finite entries whose norm
// is above kMaxRowNorm cannot be represented (its square, the Gram matrix of the dual path and
// its products with x overflow): it is refused by name with the limit, rather than solved wrong.
// Both are found by one comparison a row (NaN compares false).
void prepare_rows(detail::Workspace& ws, const Hierarchy& hierarchy) {
  bool refused = false;  // some norm is above kMaxRowNorm, ∞ or NaN
  const Index n = ws.n;
  const detail::NormShape shape(n);
  for (Index i = 0; i < ws.m; ++i) {
    const auto row = hierarchy.A.row(i);
    const double* entries = row.data();
    const Index c = detail::next_nonzero(entries, 0, n);
    const Index var = c < n && detail::next_nonzero(entries, c + 1, n) == n ? c : -1;
    const double coef = var >= 0 ? entries[var] : 0.0;
    ws.simple_var[static_cast<std::size_t>(i)] = var;
    ws.simple_coef[i] = coef;
    const double size = std::abs(coef);
    ws.row_norm[i] = var >= 0 && size > 1e-150 && size < 1e150 ? size : detail::row_norm(entries, shape);
    refused |= !(ws.row_norm[i] <= kMaxRowNorm);
  }
  if (!refused) return;
  hierarchy.validate();  // names a non-finite entry
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", kMaxRowNorm);
  for (Index i = 0; i < ws.m; ++i) {
    if (ws.row_norm[i] <= kMaxRowNorm) continue;
    const Index level = hierarchy.level_of_row(i);
    throw InvalidInput("lexls::Solver::solve: level " + std::to_string(level) + ", row " +
                       std::to_string(i - hierarchy.level_begin(level)) + " (row " + std::to_string(i) +
                       " overall): expected a row norm of at most " + limit +
                       " (larger rows overflow in their squares and products; scale the row and its bounds), got " +
                       format_double(hierarchy.A.row(i).stableNorm()));
  }
}

// The result: x, the violations from a fresh A x (computed here, or by the dual path's final
// checks at this x), the working set (rows at or beyond a bound at x).
void write_result(detail::Workspace& ws, const Hierarchy& hierarchy, Result& result) {
  resize_vector(result.x, ws.n);
  result.x = ws.x.head(ws.n);
  resize_vector(result.violation, ws.m);
  resize_vector(result.level_violation_sq, ws.levels);
  result.working_set.resize(static_cast<std::size_t>(ws.m));
  if (!ws.info.dual_path) ws.y.head(ws.m).noalias() = hierarchy.A * ws.x.head(ws.n);
  for (Index j = 0; j < ws.levels; ++j) {
    double sum = 0.0;
    for (Index i = hierarchy.level_begin(j); i < hierarchy.level_end(j); ++i) {
      const double yi = ws.y[i];
      const double v = yi - std::clamp(yi, hierarchy.lower[i], hierarchy.upper[i]);
      result.violation[i] = v;
      sum += v * v;
      // The working set reported: rows at (or beyond) a bound at x, which is what a warm
      // start of a nearby problem needs.
      RowState state = RowState::kInactive;
      const double tol = ws.feas_tol(i);
      if (hierarchy.lower[i] == hierarchy.upper[i]) {
        state = RowState::kEquality;
      } else if (yi >= hierarchy.upper[i] - tol) {
        state = RowState::kUpper;
      } else if (yi <= hierarchy.lower[i] + tol) {
        state = RowState::kLower;
      }
      result.working_set[static_cast<std::size_t>(i)] = state;
    }
    result.level_violation_sq[j] = sum;
  }
}

// Level j's ‖v‖² is clearly above what the rows' feasibility tolerances allow: more than
// kConflictFactor² × Σ (feasibility tolerance × ‖a_i‖)² over its rows. The dual path cannot pass
// its final checks on a hierarchy where a level above the last has that optimum: they hold every
// row above the last within its feasibility tolerance at one x, where each of those levels' ‖v‖²
// is at most that sum (without the factor).
bool level_conflicts(const detail::Workspace& ws, const Hierarchy& hierarchy, Index j, double level_sq) {
  double tolerance_sq = 0.0;
  for (Index i = hierarchy.level_begin(j); i < hierarchy.level_end(j); ++i) tolerance_sq += ws.feas_tol(i) * ws.feas_tol(i);
  return level_sq > detail::kConflictFactor * detail::kConflictFactor * tolerance_sq;
}

// Info::levels_conflict of the answer just written: some level above the last conflicts.
bool levels_conflict(const detail::Workspace& ws, const Hierarchy& hierarchy, const Result& result) {
  for (Index j = 0; j + 1 < ws.levels; ++j) {
    if (level_conflicts(ws, hierarchy, j, result.level_violation_sq[j])) return true;
  }
  return false;
}

// The first level's ‖v‖² is above kDualCheckFactor² × Σ (feasibility tolerance × ‖a_i‖)² over its
// rows (`level_sq`; false when the hierarchy has one level). Its optimum is then, to far within
// that factor, above what the dual path's final checks allow: they hold every row above the last
// within its feasibility tolerance at one x, where the first level's ‖v‖² is at most that sum
// (without the factor), and no x has a first level below its optimum. So the dual path would be
// abandoned for certain. (Exact for the first level only: a lower level's optimum is taken with
// the levels above at theirs, which the checks relax by their tolerances; levels_conflict's
// factor covers those.) The stops' Hierarchy 1 has one level above the last.
bool first_level_beyond_checks(const detail::Workspace& ws, const Hierarchy& hierarchy, double level_sq) {
  if (ws.levels < 2) return false;
  double tolerance_sq = 0.0;
  for (Index i = hierarchy.level_begin(0); i < hierarchy.level_end(0); ++i) tolerance_sq += ws.feas_tol(i) * ws.feas_tol(i);
  return level_sq > detail::kDualCheckFactor * detail::kDualCheckFactor * tolerance_sq;
}

// Level j's ‖v‖² at the current x (its rows' values recomputed from x).
double level_sq_at_x(const detail::Workspace& ws, const Hierarchy& hierarchy, Index j) {
  double sum = 0.0;
  for (Index i = hierarchy.level_begin(j); i < hierarchy.level_end(j); ++i) {
    const double yi = ws.row_dot(i, ws.x);
    const double v = yi - std::clamp(yi, hierarchy.lower[i], hierarchy.upper[i]);
    sum += v * v;
  }
  return sum;
}

// first_level_beyond_checks at the current x (the first level's rows' values recomputed from x).
bool first_level_beyond_checks_at_x(const detail::Workspace& ws, const Hierarchy& hierarchy) {
  return first_level_beyond_checks(ws, hierarchy, level_sq_at_x(ws, hierarchy, 0));
}

// Level j conflicts at the current x (its rows' values recomputed from x).
bool level_conflicts_at_x(const detail::Workspace& ws, const Hierarchy& hierarchy, Index j) {
  return level_conflicts(ws, hierarchy, j, level_sq_at_x(ws, hierarchy, j));
}

// The same for every level above the last, before the last level is solved (the levels above
// it are at their optima, which the last level's solve keeps).
bool levels_above_last_conflict(const detail::Workspace& ws, const Hierarchy& hierarchy) {
  for (Index j = 0; j + 1 < ws.levels; ++j) {
    if (level_conflicts_at_x(ws, hierarchy, j)) return true;
  }
  return false;
}

}  // namespace

Solver::Solver(Settings settings) : settings_(settings), impl_(std::make_unique<Impl>()) {
  settings_.validate();
  impl_->reserve(1, 1, 1);
}

Solver::Solver(Index max_variables, Index max_rows, Index max_levels, Settings settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  settings_.validate();
  resize(max_variables, max_rows, max_levels);
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

void Solver::resize(Index max_variables, Index max_rows, Index max_levels) {
  require(max_variables >= 0 && max_rows >= 0 && max_levels >= 0,
          "lexls::Solver::resize: expected sizes >= 0, got " + std::to_string(max_variables) + ", " +
              std::to_string(max_rows) + ", " + std::to_string(max_levels));
  impl_->reserve(max_variables, max_rows, max_levels);
  resize_vector(result_.x, max_variables);
  resize_vector(result_.violation, max_rows);
  resize_vector(result_.level_violation_sq, max_levels);
  result_.working_set.reserve(static_cast<std::size_t>(std::max<Index>(max_rows, 1)));
}

void Solver::set_settings(const Settings& settings) {
  settings.validate();
  settings_ = settings;
}

void Solver::reset() {
  if (impl_) impl_->dual.forget();  // the dual path's kept factors: a fresh Solver's timing too
  result_.x.setZero();
  result_.violation.setZero();
  result_.level_violation_sq.setZero();
  std::fill(result_.working_set.begin(), result_.working_set.end(), RowState::kInactive);
  result_.info = Info{};
}

const Result& Solver::solve(const Hierarchy& hierarchy) {
  hierarchy.validate_bounds();  // A's entries: in prepare_rows's pass over the rows
  return solve_impl(hierarchy, nullptr, {}, false, false);
}

const Result& Solver::solve(const Hierarchy& hierarchy, const WarmStart& warm) {
  hierarchy.validate_bounds();  // A's entries: in prepare_rows's pass over the rows
  require_size("lexls::Solver::solve: warm start x", warm.x.size(), hierarchy.num_variables());
  require_all_finite("lexls::Solver::solve: warm start x", warm.x);
  if (!warm.working_set.empty()) {
    require_size("lexls::Solver::solve: warm start working set", static_cast<Index>(warm.working_set.size()),
                 hierarchy.num_rows());
  }
  return solve_impl(hierarchy, &warm.x, warm.working_set, warm.expect_conflict, warm.stop_at_conflict);
}

// doc/solver.md's algorithm: the dual path when it applies; else (or when it is abandoned)
// level by level, each level solved then frozen for the levels below, until a level's optimum
// is unique or no freedom is left; a warm start that stalls restarts cold once; then the
// least-norm stage, checked; then the result from a fresh A x. With expect_conflict, level by
// level first (below).
const Result& Solver::solve_impl(const Hierarchy& hierarchy, const Eigen::Ref<const Vector>* x0,
                                 std::span<const RowState> guess, bool expect_conflict,
                                 bool stop_at_conflict) {
  const auto start_time = std::chrono::steady_clock::now();
  detail::Workspace& ws = impl_->ws;
  const Index n = hierarchy.num_variables();
  const Index m = hierarchy.num_rows();
  const Index levels = hierarchy.num_levels();
  if (n > ws.cap_n || m > ws.cap_m || levels > ws.cap_levels) {
    resize(std::max(n, ws.cap_n), std::max(m, ws.cap_m), std::max(levels, ws.cap_levels));
  }
  ws.settings = &settings_;
  ws.h = &hierarchy;
  ws.n = n;
  ws.m = m;
  ws.levels = levels;
  prepare_rows(ws, hierarchy);
  ws.start(x0, /*identity_q=*/false);  // the bounds, which dual_eligible reads
  const bool dual_applies = settings_.dual_path && impl_->dual.dual_eligible();
  // Q = I only for a level-by-level attempt first: the dual path writes every column of Q it
  // reads (Q̂₁), and each attempt after it starts again (ws.start).
  if (!dual_applies || expect_conflict) ws.reset_q();
  impl_->probe = Impl::Probe::kNone;
  impl_->gave_up = false;
  impl_->stop_at_conflict = stop_at_conflict;
  impl_->may_probe = true;

  // Skipping the dual path (doc/solver.md): when the caller expects the rows above the last
  // level to conflict (a stop's alarmed cycles, the horizons a deferrable stop's scan rejects,
  // after an answer with levels_conflict), the dual path would be tried and abandoned, at more
  // cost than the solve. The solve goes level by level first. If that answer's levels above
  // the last conflict clearly (levels_conflict), or its first level's optimum is beyond the
  // final checks' tolerances (first_level_beyond_checks: unsatisfied although not clearly
  // conflicting), the dual path could not have passed its final checks (they hold every row
  // above the last within its feasibility tolerance at one x), so it would have been abandoned,
  // and the answer is the one it falls back to, bit for bit: the level-by-level method from the
  // same start, with the same budgets (an abandoned attempt only raises the limit by what it
  // spent), its cold restart included. Else the solve starts again with the dual path, exactly
  // as without the hint, the first attempt's iterations counted: the answer never depends on
  // the hint, only the work does. The first attempt gives up as soon as the levels above the
  // last are solved and neither test holds (before the last level, whose solve would be wasted).
  Status status = Status::kSolved;
  Index spent = 0;
  bool done = false;
  if (dual_applies && expect_conflict) {
    impl_->probe = Impl::Probe::kLevelsAboveLast;
    status = attempt(hierarchy, x0, guess, /*with_dual=*/false);
    impl_->probe = Impl::Probe::kNone;
    if (!impl_->gave_up && status == Status::kSolved &&
        (ws.info.levels_conflict || first_level_beyond_checks(ws, hierarchy, result_.level_violation_sq[0]))) {
      ws.info.dual_skipped = true;
      done = true;
    } else {
      spent = ws.info.iterations;
      ws.start(x0);
      impl_->may_probe = false;  // the probe below would repeat the attempt just made
    }
  }
  if (!done) status = attempt(hierarchy, x0, guess, dual_applies);
  ws.info.iterations += spent;  // counted, after the attempt's own limits
  ws.info.status = status;
  ws.info.solve_time_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start_time).count();
  result_.info = ws.info;
  return result_;
}

// One attempt at a solve from the state ws.start(x0) left: the dual path when `with_dual`, else
// (or when it is abandoned) level by level with the warm start's cold restart, then the
// least-norm stage and the result (result_, and ws.info but for its status and time). As
// expect_conflict's first attempt (impl_->probe kLevelsAboveLast), it stops before the last level
// when no level above it conflicts; as the dual path's probe (kFirstLevel, from this function's
// own dual stage), after the first level when that level is not beyond the dual path's checks;
// either sets impl_->gave_up and leaves the result unwritten.
Status Solver::attempt(const Hierarchy& hierarchy, const Eigen::Ref<const Vector>* x0,
                       std::span<const RowState> guess, bool with_dual) {
  detail::Workspace& ws = impl_->ws;
  detail::LevelSolver& level_solver = impl_->level;
  const Index n = ws.n, m = ws.m, levels = ws.levels;
  ws.info = Info{};
  ws.iteration_limit = settings_.iteration_limit_per_row * (m + n) + 10;
  level_solver.start(!guess.empty());

  // A warm start that has not converged within kWarmBudgetPerRow × (m + n) iterations is given
  // up and the solve restarts cold with the full limit (the iterations spent are counted but not
  // charged): a wrong guess can stall the level-by-level method far longer than a cold start
  // takes (doc/solver.md, "Warm start").
  const Index full_limit = ws.iteration_limit;
  if (x0 != nullptr) ws.iteration_limit = std::min(full_limit, detail::kWarmBudgetPerRow * (m + n) + 10);

  Status status = Status::kSolved;
  Index level = 0;
  bool skip_least_norm = false;  // some level's optimum is unique: nothing left to choose
  Index probe_spent = 0;         // iterations of a probe that found no conflict (counted at the end)
  if (with_dual) {
    using Outcome = detail::DualPath::Outcome;
    // The probe proves a conflict of the first level only: it is made where that level is the
    // only one above the last (Hierarchy 1). With levels between (Hierarchies 2 and 3, whose
    // conflicts are in the collision levels below F) it would cost F's solve and give up.
    const Index pause_after = impl_->may_probe && levels == 2 ? settings_.dual_probe_after : 0;
    Outcome outcome = impl_->dual.dual_solve(guess, pause_after);
    // The first level at risk: a probe can be kept only where the first level's optimum is
    // beyond the checks, and the dual path's x (the paused one) bounds that optimum from above.
    // Where x holds the first level within them, the probe would give up: the path goes on at once.
    if (outcome == Outcome::kPaused && !first_level_beyond_checks_at_x(ws, hierarchy)) {
      outcome = impl_->dual.dual_resume();
    }
    if (outcome == Outcome::kPaused) {
      // Probing the first level (doc/solver.md, "Probing the first level"): the dual path has
      // spent dual_probe_after iterations without an answer, where a conflict of the rows above
      // the last is likely (the path proves one only at its end, by a row that cannot join).
      // The first level is solved level by level now, from the same start and with the same
      // budgets as the fallback after an abandoned path. If its optimum is beyond the dual
      // path's final checks (first_level_beyond_checks: no x holds its rows within their
      // tolerances), the dual path could not have passed them: it would have been abandoned,
      // and the probe, which then goes on to the last level, is the fallback's solve, bit for
      // bit. Else the probe gives up after the first level and the dual path resumes where it
      // paused; the probe's iterations are only counted. (Only the first level's optimum is
      // such a proof: a lower level's is taken with the levels above frozen at the level-by-
      // level method's optima, and on random hierarchies that method has found a lower level
      // in conflict where the dual path solved every level at once.)
      const Info paused = ws.info;
      impl_->probe = Impl::Probe::kFirstLevel;
      impl_->gave_up = false;
      ws.start(x0);
      const Status probed = attempt(hierarchy, x0, guess, /*with_dual=*/false);
      impl_->probe = Impl::Probe::kNone;
      if (!impl_->gave_up && probed == Status::kSolved &&
          first_level_beyond_checks(ws, hierarchy, result_.level_violation_sq[0])) {
        ws.info.dual_abandoned = ws.info.dual_probed = true;
        ws.info.iterations += paused.iterations;
        ws.info.factorization_updates += paused.factorization_updates;
        ws.info.refactorizations += paused.refactorizations;
        ws.info.dual_factor_kept = paused.dual_factor_kept;
        ws.info.dual_joins_kept = paused.dual_joins_kept;
        return probed;
      }
      probe_spent = ws.info.iterations;
      ws.start(x0);
      outcome = impl_->dual.dual_resume();  // ws.info and the limit as they were at the pause
      ws.info.dual_probed = ws.info.dual_resumed = true;
    }
    if (outcome == Outcome::kSolved) {
      // x is the optimum of every level at once, unique (G is positive definite).
      ws.info.dual_path = true;
      ws.info.levels_with_freedom = levels;
      skip_least_norm = true;
      level = levels;
    } else {
      // Abandoned: back to the start, level by level, with the iterations spent counted but
      // not charged to the limit.
      ws.info.dual_abandoned = true;
      ws.iteration_limit += ws.info.iterations;
      ws.start(x0);
      level_solver.start(!guess.empty());
    }
  }
  for (;;) {  // twice at most: warm, then cold when the warm start gave up
    for (; level < levels && status == Status::kSolved; ++level) {
      if (impl_->probe == Impl::Probe::kLevelsAboveLast && level + 1 == levels &&
          !levels_above_last_conflict(ws, hierarchy) &&
          !first_level_beyond_checks_at_x(ws, hierarchy)) {
        impl_->gave_up = true;  // the expected conflict is not there: the caller starts again, dual path first
        return status;
      }
      if (impl_->probe == Impl::Probe::kFirstLevel && level == 1 &&
          !first_level_beyond_checks_at_x(ws, hierarchy)) {
        impl_->gave_up = true;  // the first level is not beyond the checks: the dual path resumes
        return status;
      }
      const Index begin = hierarchy.level_begin(level), end = hierarchy.level_end(level);
      // Values of this level's rows at the current x.
      ws.y.segment(begin, end - begin).noalias() = hierarchy.A.middleRows(begin, end - begin) * ws.x.head(n);
      if (ws.no_freedom()) {
        // No freedom left: the remaining levels are only evaluated.
        for (Index i = begin; i < end; ++i) ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
        continue;
      }
      ++ws.info.levels_with_freedom;
      status = level_solver.solve_level(begin, end, guess);
      // A level whose optimum is unique fixes x: the levels below are only evaluated, and there
      // is nothing for the least-norm stage to choose. The last level needs freezing only for
      // the least-norm stage.
      if (level_solver.last_level_unique() || (level + 1 == levels && !settings_.least_norm)) {
        skip_least_norm = true;
        ++level;
        break;
      }
      // WarmStart::stop_at_conflict: the caller wants only the verdict of the levels above the
      // last, and this one's is known (its optimum is final: the levels below keep it). The
      // levels below are only evaluated, and the least-norm stage has nothing to choose for.
      if (impl_->stop_at_conflict && status == Status::kSolved && level + 1 < levels &&
          level_conflicts_at_x(ws, hierarchy, level)) {
        ws.info.stopped_at_level = level;
        skip_least_norm = true;
        ++level;
        break;
      }
      level_solver.freeze_level(begin, end);
    }
    if (status != Status::kIterationLimit || x0 == nullptr || ws.info.warm_restarted) break;
    // The warm start gave up: from the beginning, cold (the dual path, if it was tried, was
    // abandoned and is not tried again).
    ws.info.warm_restarted = true;
    ws.info.levels_with_freedom = 0;
    ws.iteration_limit = ws.info.iterations + full_limit;
    x0 = nullptr;
    guess = {};
    ws.start(x0);
    level_solver.start(false);
    skip_least_norm = false;
    status = Status::kSolved;
    level = 0;
  }
  for (; level < levels; ++level) {
    for (Index i = hierarchy.level_begin(level); i < hierarchy.level_end(level); ++i) {
      ws.status[static_cast<std::size_t>(i)] = Row::kInactive;
    }
  }
  if (status == Status::kSolved && settings_.least_norm && !skip_least_norm && !ws.no_freedom()) {
    // The least-norm stage holds the rows of the hard set; rows found dependent on it
    // (implicit equalities) are held only as far as their dependence is exact, and a long
    // least-norm step along a direction they barely see (components ~1e-11 ‖a‖) can move
    // them. x is unique only as a tie-breaker: if any level got worse, keep x of the levels.
    ws.x_levels.head(n) = ws.x.head(n);
    detail::level_violations(ws, ws.level_sq);
    status = level_solver.solve_least_norm();
    if (status == Status::kSolved && !detail::no_worse_than(ws, ws.level_sq)) {
      ws.x.head(n) = ws.x_levels.head(n);
      ++ws.info.least_norm_reverted;
    }
  }
  ws.info.free_dimension = skip_least_norm ? 0 : ws.r();

  write_result(ws, hierarchy, result_);
  // A violation whose square is not finite (rows of representable norm, but values at x beyond
  // 1e154) is not an answer: the solve did not succeed, whatever the levels said.
  if (status == Status::kSolved && !result_.level_violation_sq.allFinite()) status = Status::kNumericalFailure;
  ws.info.levels_conflict = status == Status::kSolved && levels_conflict(ws, hierarchy, result_);
  ws.info.iterations += probe_spent;  // counted, after the attempt's own limits
  return status;
}

}  // namespace crowdwalk::lexls
