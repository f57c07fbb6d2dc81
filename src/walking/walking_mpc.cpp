#include "crowdwalk/walking/walking_mpc.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/foot_orientation.hpp"

namespace crowdwalk::walking {
namespace {

double elapsed_us(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - since).count();
}

const RobotSettings& validated(const RobotSettings& robot, const ControllerSettings& controller) {
  robot.validate();
  controller.validate(robot);
  return robot;
}

}  // namespace

LevelLayout LevelLayout::walking() {
  LevelLayout layout;
  layout.levels = {{LevelEntry{kFeasibilityBlockName}, LevelEntry{kStopBlockName}}, {LevelEntry{kObjectiveBlockName}}};
  return layout;
}

WalkingMpc::WalkingMpc(const RobotSettings& robot, const ControllerSettings& controller)
    : robot_(validated(robot, controller)),
      controller_(controller),
      preview_(controller.num_samples(robot), robot.sampling_period, robot.com_height, robot.gravity),
      problem_(robot_, controller_, preview_),
      solver_(controller.solver) {
  blocks_.emplace_back(kFeasibilityBlockName, &feasibility_);
  blocks_.emplace_back(kStopBlockName, &stop_);
  blocks_.emplace_back(kObjectiveBlockName, &objective_);
  set_layout(LevelLayout::walking());

  const Index N = preview_.num_samples();
  const Index K = robot_.samples_per_step();
  const Index max_footsteps = N / K + 2;
  const Index max_variables = 2 * N + 2 * max_footsteps;
  const Index leg = FeasibilityBlock::leg_rows(robot_.leg_polygon_sides);
  const Index max_rows = N * (3 + leg) + 2 * max_footsteps + 3 + 6 * N;
  solver_.resize(max_variables, max_rows, 2);
  warm_x_ = Vector::Zero(max_variables);
  keys_.reserve(static_cast<std::size_t>(max_rows));
  warm_ws_.reserve(static_cast<std::size_t>(max_rows));
  for (Memory& memory : memory_) {
    memory.rows.reserve(static_cast<std::size_t>(max_rows));
    memory.footsteps.reserve(static_cast<std::size_t>(max_footsteps));
    memory.jerk.setZero(N, 2);
  }
  plan_.footsteps.reserve(static_cast<std::size_t>(max_footsteps));
  for (auto* m :
       {&plan_.jerk, &plan_.com, &plan_.com_velocity, &plan_.com_acceleration, &plan_.cop, &plan_.capture_point}) {
    m->setZero(N, 2);
  }
}

void WalkingMpc::add_block(const std::string& name, const Block& block) {
  for (const auto& [existing, _] : blocks_) {
    require(existing != name, "WalkingMpc::add_block: a block called '" + name + "' is already registered");
  }
  blocks_.emplace_back(name, &block);
}

void WalkingMpc::set_layout(const LevelLayout& layout) {
  std::vector<std::vector<ResolvedEntry>> resolved;
  for (std::size_t level = 0; level < layout.levels.size(); ++level) {
    auto& out = resolved.emplace_back();
    for (const LevelEntry& entry : layout.levels[level]) {
      ResolvedEntry r;
      std::string known;
      for (std::size_t b = 0; b < blocks_.size(); ++b) {
        known += (b == 0 ? "" : ", ") + blocks_[b].first;
        if (blocks_[b].first == entry.block) {
          r.block = blocks_[b].second;
          r.tag = static_cast<RowKey>(b + 1) << kRowKeyTagShift;
        }
      }
      require(r.block != nullptr, "level layout: level " + std::to_string(level + 1) + ": unknown block '" +
                                      entry.block + "' (expected one of: " + known + ")");
      require(entry.first_part >= 0, "level layout: level " + std::to_string(level + 1) + ", block '" + entry.block +
                                         "': first_part: expected >= 0, got " + std::to_string(entry.first_part));
      require(entry.num_parts >= 0 || entry.num_parts == kAllParts,
              "level layout: level " + std::to_string(level + 1) + ", block '" + entry.block +
                  "': num_parts: expected >= 0 or kAllParts, got " + std::to_string(entry.num_parts));
      r.first_part = entry.first_part;
      r.num_parts = entry.num_parts;
      r.part_rows.reserve(static_cast<std::size_t>(preview_.num_samples() + 1));
      out.push_back(std::move(r));
    }
  }
  resolved_ = std::move(resolved);
  layout_ = layout;
  level_sizes_.assign(resolved_.size(), 0);
  built_ = false;
  solved_ = false;
}

const std::vector<Index>& WalkingMpc::part_rows(Index level, Index entry) const {
  return resolved_.at(static_cast<std::size_t>(level)).at(static_cast<std::size_t>(entry)).part_rows;
}

void WalkingMpc::build(const RobotState& state, const Vector2& reference_velocity, Index num_samples,
                       double given_yaw) {
  const auto start = std::chrono::steady_clock::now();
  problem_.set(state, reference_velocity, num_samples, turning_target(state, reference_velocity, given_yaw));

  // Sizes of the levels, then the rows of every entry, part by part.
  const auto part_range = [this](const ResolvedEntry& e) {
    const Index parts = e.block->num_parts(problem_);
    const Index begin = std::min(e.first_part, parts);
    const Index end = e.num_parts == kAllParts ? parts : std::min(parts, e.first_part + e.num_parts);
    return std::pair<Index, Index>(begin, end);
  };
  for (std::size_t level = 0; level < resolved_.size(); ++level) {
    Index rows = 0;
    for (const ResolvedEntry& e : resolved_[level]) {
      const auto [begin, end] = part_range(e);
      for (Index p = begin; p < end; ++p) rows += e.block->num_rows(problem_, p);
    }
    level_sizes_[level] = rows;
  }
  hierarchy_.resize(problem_.num_variables(), level_sizes_);
  keys_.resize(static_cast<std::size_t>(hierarchy_.num_rows()));
  Index row = 0;
  for (auto& level : resolved_) {
    for (ResolvedEntry& e : level) {
      const auto [begin, end] = part_range(e);
      e.part_rows.clear();
      for (Index p = begin; p < end; ++p) {
        e.part_rows.push_back(row);
        const Index rows = e.block->num_rows(problem_, p);
        const std::span<RowKey> keys(keys_.data() + row, static_cast<std::size_t>(rows));
        e.block->write(problem_, p, hierarchy_, row, keys);
        for (RowKey& k : keys) k |= e.tag;
        row += rows;
      }
      e.part_rows.push_back(row);
    }
  }
  prepare_warm_start();
  built_ = true;
  solved_ = false;
  build_time_us_ = elapsed_us(start);
}

double WalkingMpc::turning_target(const RobotState& state, const Vector2& reference_velocity,
                                  double given_yaw) const {
  const TurningSettings& turning = controller_.turning;
  if (!turning.enabled()) return std::numeric_limits<double>::quiet_NaN();
  if (turning.yaw_reference == YawReference::kAwayFromCollision && !std::isnan(given_yaw)) return given_yaw;
  // The mean CoM velocity the last plan predicts from now to its last sample.
  Vector2 planned{0.0, 0.0};
  bool have_plan = false;
  if (memory_[last_].valid && plan_.num_samples > 0) {
    const Index left = plan_.absolute_sample + plan_.num_samples - state.sample;
    if (left > 0) {
      const Vector2 end = plan_.com.row(plan_.num_samples - 1).transpose();
      planned = (end - state.com_position()) / (static_cast<double>(left) * robot_.sampling_period);
      have_plan = true;
    }
  }
  return yaw_target(turning, reference_velocity, have_plan ? &planned : nullptr);
}

void WalkingMpc::prepare_warm_start() {
  const Index n = problem_.num_variables();
  const Index N = problem_.num_samples();
  const Index k = problem_.state().sample;
  // The last solve's memory; but a cycle's first solve over the full horizon, after a cycle that
  // ended on a shorter one (a deferrable stop's scan), starts from that cycle's own solve over
  // the full horizon: the same problem a sample later, where the shorter horizon's answer leaves
  // the samples beyond it without a guess (doc/walking.md, "Warm start").
  warm_from_ = last_;
  const Memory& full = memory_[kFullHorizon];
  if (last_ != kFullHorizon && N == num_samples() && full.valid && full.absolute_sample == k - 1 &&
      memory_[last_].absolute_sample < k) {
    warm_from_ = kFullHorizon;
  }
  const Memory& memory = memory_[warm_from_];
  has_warm_ = memory.valid && controller_.warm_start != WarmStartMode::kCold;
  warm_ws_.clear();
  if (!has_warm_) return;
  auto x = warm_x_.head(n);
  x.setZero();
  // Jerks: u_j acts over the absolute interval k + j; take the previous plan's value there.
  for (Index axis = 0; axis < 2; ++axis) {
    for (Index j = 0; j < N; ++j) {
      const Index old = k + j - memory.absolute_sample;
      if (old >= 0 && old < memory.num_samples) x[problem_.jerk_column(axis, j)] = memory.jerk(old, axis);
    }
  }
  // Footsteps: the previous plan's value for the same step (same absolute first sample and side),
  // else a nominal step from the previous support: ċ_ref × step duration (limited to ±ℓ) along,
  // (D + D_max)/2 across, in the previous foot's frame.
  const SupportSchedule& schedule = problem_.schedule();
  for (Index v = 0; v < problem_.num_footsteps(); ++v) {
    const Index interval = schedule.variable_interval_index(v);
    const SupportInterval& s = schedule.intervals()[static_cast<std::size_t>(interval)];
    const Index absolute_first = problem_.absolute_sample(s.first_sample);
    const Side side = s.kind == Support::kLeft ? Side::kLeft : Side::kRight;
    bool found = false;
    for (const PlannedFootstep& f : memory.footsteps) {
      if (f.absolute_first_sample == absolute_first && f.side == side) {
        x[problem_.footstep_column(0, v)] = f.foot.position.x();
        x[problem_.footstep_column(1, v)] = f.foot.position.y();
        found = true;
        break;
      }
    }
    if (found) continue;
    const SupportInterval& prev = schedule.intervals()[static_cast<std::size_t>(interval - 1)];
    const Vector2 prev_centre = prev.is_variable() ? Vector2(x[problem_.footstep_column(0, prev.variable)],
                                                             x[problem_.footstep_column(1, prev.variable)])
                                                   : prev.foot.position;
    const Eigen::Matrix2d R = rotation(prev.foot.yaw);
    Vector2 offset = R.transpose() * problem_.reference_velocity() * robot_.step_duration;
    offset.x() = std::clamp(offset.x(), -robot_.max_step_length, robot_.max_step_length);
    const double lateral = 0.5 * (robot_.feet_separation + robot_.max_feet_separation);
    offset.y() = side == Side::kLeft ? lateral : -lateral;
    const Vector2 guess = prev_centre + R * offset;
    x[problem_.footstep_column(0, v)] = guess.x();
    x[problem_.footstep_column(1, v)] = guess.y();
  }
  if (controller_.warm_start != WarmStartMode::kShiftedWorkingSet) return;
  // Working set: the state of the row with the same key in the previous cycle, made consistent
  // with the new bounds.
  const Index m = hierarchy_.num_rows();
  warm_ws_.resize(static_cast<std::size_t>(m));
  const auto& rows = memory.rows;
  for (Index r = 0; r < m; ++r) {
    const double lo = hierarchy_.lower[r];
    const double up = hierarchy_.upper[r];
    lexls::RowState state = lexls::RowState::kInactive;
    const RowKey key = keys_[static_cast<std::size_t>(r)];
    const auto it = std::lower_bound(rows.begin(), rows.end(), key,
                                     [](const auto& entry, RowKey value) { return entry.first < value; });
    if (it != rows.end() && it->first == key) state = it->second;
    if (lo == up) {
      state = lexls::RowState::kEquality;
    } else if (state == lexls::RowState::kEquality || (state == lexls::RowState::kLower && std::isinf(lo)) ||
               (state == lexls::RowState::kUpper && std::isinf(up))) {
      state = lexls::RowState::kInactive;
    }
    warm_ws_[static_cast<std::size_t>(r)] = state;
  }
}

const Plan& WalkingMpc::solve(bool verdict_only) {
  if (!built_) throw std::logic_error("WalkingMpc::solve: build() must be called first");
  if (has_warm_) {
    // After an answer whose levels above the last conflicted (an alarm; the horizons a
    // deferrable stop's scan rejects), the solver goes level by level first: the same answer
    // without the dual path's abandoned attempt (doc/solver.md, "Skipping the dual path").
    // A verdict-only solve stops at the first level that conflicts (doc/solver.md, "Stopping at
    // a conflict"), unless the next build reads this plan (turning toward the planned velocity).
    const bool stop = verdict_only && !(controller_.turning.enabled() &&
                                        controller_.turning.yaw_reference == YawReference::kPlannedVelocity);
    const auto x = warm_x_.head(problem_.num_variables());
    const std::span<const lexls::RowState> guess(warm_ws_.data(), warm_ws_.size());
    const lexls::WarmStart warm{x, guess, memory_[warm_from_].expect_conflict, stop};
    run_solver(&warm);
    extract_plan();
    const Index stopped = plan_.info.stopped_at_level;
    bool unsatisfied = false;
    for (Index j = 0; j <= stopped && !unsatisfied; ++j) unsatisfied = !plan_.satisfied(j);
    if (stopped >= 0 && !unsatisfied) {
      // The solver's conflict (its feasibility tolerances) and this controller's satisfaction
      // tolerance disagree: the plan may be used, so it must be the full solve's.
      const lexls::Info first = plan_.info;
      const lexls::WarmStart full{x, guess, memory_[warm_from_].expect_conflict, false};
      run_solver(&full);
      extract_plan();
      plan_.info.iterations += first.iterations;
      plan_.info.solve_time_us += first.solve_time_us;
    }
  } else if (cold_expects_conflict_) {
    // After restart() from an answer whose levels above the last conflicted: x = 0 and no
    // working set, as cold, but level by level first (the same answer as run_solver(nullptr)).
    warm_x_.head(problem_.num_variables()).setZero();
    const lexls::WarmStart cold{warm_x_.head(problem_.num_variables()), {}, true, false};
    run_solver(&cold);
    extract_plan();
  } else {
    run_solver(nullptr);
    extract_plan();
  }
  cold_expects_conflict_ = false;
  remember();
  solved_ = true;
  return plan_;
}

void WalkingMpc::run_solver(const lexls::WarmStart* warm) {
  const lexls::Result& result = warm != nullptr ? solver_.solve(hierarchy_, *warm) : solver_.solve(hierarchy_);
  if (solve_observer_) solve_observer_(SolveCall{hierarchy_, warm, result});
}

void WalkingMpc::extract_plan() {
  const lexls::Result& result = solver_.result();
  const Index N = problem_.num_samples();
  plan_.absolute_sample = problem_.state().sample;
  plan_.num_samples = N;
  plan_.first_support = problem_.state().gait.first_support;
  plan_.current_period = problem_.state().gait.current_period;
  for (auto* m :
       {&plan_.jerk, &plan_.com, &plan_.com_velocity, &plan_.com_acceleration, &plan_.cop, &plan_.capture_point}) {
    if (m->rows() != N) m->setZero(N, 2);
  }
  for (Index axis = 0; axis < 2; ++axis) {
    for (Index j = 0; j < N; ++j) plan_.jerk(j, axis) = result.x[problem_.jerk_column(axis, j)];
  }
  const std::pair<Quantity, Eigen::Matrix<double, Eigen::Dynamic, 2>*> outputs[] = {
      {Quantity::kPosition, &plan_.com},
      {Quantity::kVelocity, &plan_.com_velocity},
      {Quantity::kAcceleration, &plan_.com_acceleration},
      {Quantity::kCop, &plan_.cop},
      {Quantity::kCapturePoint, &plan_.capture_point}};
  const Eigen::Matrix<double, 3, 2>& x0 = problem_.state().com;
  for (const auto& [q, out] : outputs) {
    const auto U = preview_.U(q).topLeftCorner(N, N);
    const auto P = preview_.P(q).topRows(N);
    for (Index axis = 0; axis < 2; ++axis) {
      out->col(axis).noalias() = U.triangularView<Eigen::Lower>() * plan_.jerk.col(axis);
      out->col(axis).noalias() += P * x0.col(axis);
    }
  }
  plan_.footsteps.clear();
  const SupportSchedule& schedule = problem_.schedule();
  for (Index v = 0; v < problem_.num_footsteps(); ++v) {
    const SupportInterval& s = schedule.variable_interval(v);
    PlannedFootstep f;
    f.side = s.kind == Support::kLeft ? Side::kLeft : Side::kRight;
    f.first_sample = s.first_sample;
    f.absolute_first_sample = problem_.absolute_sample(s.first_sample);
    f.foot.position = {result.x[problem_.footstep_column(0, v)], result.x[problem_.footstep_column(1, v)]};
    f.foot.yaw = s.foot.yaw;
    plan_.footsteps.push_back(f);
  }
  const Index levels = hierarchy_.num_levels();
  plan_.level_satisfied.resize(static_cast<std::size_t>(levels));
  if (plan_.level_violation_sq.size() != levels) plan_.level_violation_sq.resize(levels);
  const double tol = controller_.satisfaction_tolerance;
  const bool have_violation = result.violation.size() == hierarchy_.num_rows();
  for (Index j = 0; j < levels; ++j) {
    bool ok = true;
    for (Index r = hierarchy_.level_begin(j); r < hierarchy_.level_end(j) && ok; ++r) {
      double v = 0.0;
      if (have_violation) {
        v = result.violation[r];
      } else {  // recompute from x
        const double ax = hierarchy_.A.row(r).dot(result.x);
        v = ax - std::clamp(ax, hierarchy_.lower[r], hierarchy_.upper[r]);
      }
      ok = std::abs(v) <= tol * std::max(1.0, hierarchy_.A.row(r).norm());
    }
    plan_.level_satisfied[static_cast<std::size_t>(j)] = ok ? 1 : 0;
    plan_.level_violation_sq[j] = result.level_violation_sq.size() == levels ? result.level_violation_sq[j] : 0.0;
  }
  plan_.info = result.info;
  plan_.build_time_us = build_time_us_;
}

void WalkingMpc::remember() {
  const lexls::Result& result = solver_.result();
  last_ = plan_.num_samples == num_samples() ? kFullHorizon : kShorterHorizon;
  Memory& memory = memory_[last_];
  memory.valid = true;
  memory.absolute_sample = plan_.absolute_sample;
  memory.num_samples = plan_.num_samples;
  if (memory.jerk.rows() < plan_.num_samples) memory.jerk.setZero(plan_.num_samples, 2);
  memory.jerk.topRows(plan_.num_samples) = plan_.jerk;
  memory.footsteps = plan_.footsteps;
  // An answer that was not the dual path's (its levels above the last conflict, or the dual path
  // was skipped or abandoned on them): the next warm start goes level by level first.
  memory.expect_conflict = result.info.levels_conflict || result.info.dual_skipped || result.info.dual_abandoned;
  const Index m = hierarchy_.num_rows();
  memory.rows.resize(static_cast<std::size_t>(m));
  const bool have_ws = static_cast<Index>(result.working_set.size()) == m;
  for (Index r = 0; r < m; ++r) {
    memory.rows[static_cast<std::size_t>(r)] = {
        keys_[static_cast<std::size_t>(r)],
        have_ws ? result.working_set[static_cast<std::size_t>(r)] : lexls::RowState::kInactive};
  }
  std::sort(memory.rows.begin(), memory.rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
}

void WalkingMpc::restart() {
  const bool conflicted = memory_[last_].valid && memory_[last_].expect_conflict;
  reset();
  cold_expects_conflict_ = conflicted;
}

void WalkingMpc::reset() {
  cold_expects_conflict_ = false;
  for (Memory& memory : memory_) {
    memory.valid = false;
    memory.expect_conflict = false;
    memory.footsteps.clear();
    memory.rows.clear();
  }
  last_ = warm_from_ = kFullHorizon;
  has_warm_ = false;
  warm_ws_.clear();
  solver_.reset();
}

lexls::LexlsProblem WalkingMpc::export_problem() const {
  if (!built_) throw std::logic_error("WalkingMpc::export_problem: build() must be called first");
  lexls::LexlsProblem out;
  out.hierarchy = hierarchy_;
  if (has_warm_) {
    out.solution_guess = Vector(warm_x_.head(problem_.num_variables()));
    out.working_set = warm_ws_;
  }
  if (solved_) out.solution = solver_.result().x;
  return out;
}

}  // namespace crowdwalk::walking
