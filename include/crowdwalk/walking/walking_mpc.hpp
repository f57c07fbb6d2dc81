// The walking model-predictive controller: builds the lexicographic hierarchy of one control
// cycle from blocks and a level layout, solves it warm-started, and returns the plan.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"
#include "crowdwalk/walking/block.hpp"
#include "crowdwalk/walking/controller_settings.hpp"
#include "crowdwalk/walking/feasibility_block.hpp"
#include "crowdwalk/walking/horizon_problem.hpp"
#include "crowdwalk/walking/level_layout.hpp"
#include "crowdwalk/walking/objective_block.hpp"
#include "crowdwalk/walking/preview.hpp"
#include "crowdwalk/walking/robot_settings.hpp"
#include "crowdwalk/walking/stop_block.hpp"

namespace crowdwalk::walking {

/// A footstep decision variable of the plan.
struct PlannedFootstep {
  Side side = Side::kLeft;
  Index first_sample = 0;           ///< first sample (1..N′) it supports
  Index absolute_first_sample = 0;  ///< the same as an absolute sample index
  Foot foot{};
};

/// The solution of one cycle, predicted over samples 1..N′ (matrices are N′ × 2, column = axis).
struct Plan {
  Index absolute_sample = 0;                      ///< k, the cycle's sample
  Index num_samples = 0;                          ///< N′
  /// The timing the plan was made for (the state's GaitState::first_support, current_period).
  Side first_support = Side::kRight;
  Index current_period = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 2> jerk;  ///< u_0..u_{N′−1} [m/s³]
  Eigen::Matrix<double, Eigen::Dynamic, 2> com, com_velocity, com_acceleration, cop, capture_point;
  std::vector<PlannedFootstep> footsteps;     ///< s₁..s_m
  std::vector<std::uint8_t> level_satisfied;  ///< per level, most important first
  Vector level_violation_sq;                  ///< per level ‖v_j‖²
  lexls::Info info{};          ///< info.stopped_at_level >= 0: a verdict-only solve (WalkingMpc::solve) stopped there
  double build_time_us = 0.0;  ///< building the hierarchy and the warm start

  [[nodiscard]] lexls::Status status() const { return info.status; }
  [[nodiscard]] bool satisfied(Index level) const { return level_satisfied[static_cast<std::size_t>(level)] != 0; }
  /// The planned landing of the swing foot: the first variable footstep, if any.
  [[nodiscard]] const PlannedFootstep* next_footstep() const { return footsteps.empty() ? nullptr : &footsteps[0]; }
};

/// One call of the solver as WalkingMpc::solve made it: the hierarchy, the warm start (nullptr for a
/// cold solve) and the answer. For an observer that re-solves a control cycle in isolation
/// (benchmarks/bench_lexls_sweeps.cpp); valid only during the call.
struct SolveCall {
  const lexls::Hierarchy& hierarchy;
  const lexls::WarmStart* warm;
  const lexls::Result& result;
};
using SolveObserver = std::function<void(const SolveCall&)>;

/// Build once, then call solve() every cycle. The control step does not allocate once its
/// buffers have grown to the largest sizes met (except inside lexls::Hierarchy::resize, see
/// doc/walking.md). Not thread-safe; one WalkingMpc per thread.
class WalkingMpc {
 public:
  /// Validates both settings (crowdwalk::InvalidInput), builds the preview and the built-in
  /// blocks "F", "S_N", "O", and uses LevelLayout::walking().
  WalkingMpc(const RobotSettings& robot, const ControllerSettings& controller);
  /// Not copyable nor movable: the problem and the block table refer to members.
  WalkingMpc(const WalkingMpc&) = delete;
  WalkingMpc& operator=(const WalkingMpc&) = delete;

  /// Registers a block (not owned; it must outlive this object) for use in layouts. Throws
  /// crowdwalk::InvalidInput when the name is taken.
  void add_block(const std::string& name, const Block& block);
  /// Throws crowdwalk::InvalidInput naming an unknown block or a negative part range.
  void set_layout(const LevelLayout& layout);
  [[nodiscard]] const LevelLayout& layout() const { return layout_; }

  /// Builds the hierarchy of the cycle at `state` with reference velocity ċ_ref [m/s] over the
  /// first `num_samples` samples of the horizon (default N), and prepares its warm start.
  void build(const RobotState& state, const Vector2& reference_velocity, Index num_samples) {
    build(state, reference_velocity, num_samples, std::numeric_limits<double>::quiet_NaN());
  }
  void build(const RobotState& state, const Vector2& reference_velocity) {
    build(state, reference_velocity, num_samples());
  }
  /// The same, with the caller's yaw reference ψ_ref [rad] for controller.turning.yaw_reference
  /// kAwayFromCollision (NaN: none, the heading of ċ_ref); ignored by every other reference.
  void build(const RobotState& state, const Vector2& reference_velocity, Index num_samples, double given_yaw);
  /// Solves the hierarchy last built and returns the plan; remembers it for the next warm start.
  const Plan& solve() { return solve(false); }
  /// With `verdict_only`, for a caller that keeps only whether the levels above the last can be
  /// satisfied (a deferrable stop's scan, for the horizons it rejects): a warm-started solve stops
  /// after the first level above the last whose optimum conflicts (lexls::WarmStart::
  /// stop_at_conflict); the plan's levels down to that one (Plan::info.stopped_at_level) are then
  /// at their optimum, the levels below only evaluated, and some level down to that one is not
  /// satisfied (else the hierarchy is solved again in full). A plan that satisfies those levels is
  /// always a full solve's. Not applied to a cold solve, nor with turning's kPlannedVelocity
  /// (the next build reads this plan).
  const Plan& solve(bool verdict_only);
  /// build() then solve().
  const Plan& step(const RobotState& state, const Vector2& reference_velocity) {
    build(state, reference_velocity);
    return solve();
  }

  /// Forgets the previous plan (the next solve is cold); the layout and blocks are kept.
  void reset();
  /// reset(), but the next (cold) solve keeps one thing of the last answer: whether it was not the
  /// dual path's (lexls::Info::levels_conflict, dual_skipped or dual_abandoned). Then that solve is
  /// lexls::WarmStart::expect_conflict from x = 0 without a working set: level by level first,
  /// without the dual path's abandoned attempt, the cold solve's answer bit for bit (doc/solver.md,
  /// "Skipping the dual path"). For a caller that restarts the gait after a stop whose plans
  /// conflicted (strategies::PlanningStrategy::restart_planner).
  void restart();

  /// Calls `observer` after every solve of the solver (each of a cycle's solves; an empty function
  /// removes it). It sees, and changes, nothing of the controller's state, so it is set through a
  /// const controller (sim::Simulation::controller()); reset() keeps it.
  void observe_solves(SolveObserver observer) const { solve_observer_ = std::move(observer); }

  [[nodiscard]] Index num_samples() const { return preview_.num_samples(); }
  [[nodiscard]] const RobotSettings& robot() const { return robot_; }
  [[nodiscard]] const ControllerSettings& controller() const { return controller_; }
  [[nodiscard]] const Preview& preview() const { return preview_; }
  [[nodiscard]] const HorizonProblem& problem() const { return problem_; }
  [[nodiscard]] const lexls::Hierarchy& hierarchy() const { return hierarchy_; }
  /// Keys of the hierarchy's rows (see RowKey), one per row.
  [[nodiscard]] const std::vector<RowKey>& row_keys() const { return keys_; }
  /// Rows [begin, end) of layout entry `entry` of level `level` in the last build, part by part:
  /// part_rows(level, entry)[p] is the first row of the entry's p-th written part (plus the end).
  [[nodiscard]] const std::vector<Index>& part_rows(Index level, Index entry) const;
  [[nodiscard]] const Plan& plan() const { return plan_; }
  [[nodiscard]] const lexls::Result& result() const { return solver_.result(); }
  /// The warm start prepared by the last build() (x, working set; empty when cold).
  [[nodiscard]] Eigen::Ref<const Vector> warm_start_x() const { return warm_x_.head(problem_.num_variables()); }
  [[nodiscard]] const std::vector<lexls::RowState>& warm_start_working_set() const { return warm_ws_; }
  [[nodiscard]] bool has_warm_start() const { return has_warm_; }

  /// The last built hierarchy with its warm start (working set and #SolGuess) and, after a solve,
  /// the solution: ready for lexls::write_lexls.
  [[nodiscard]] lexls::LexlsProblem export_problem() const;

 private:
  struct ResolvedEntry {
    const Block* block = nullptr;
    RowKey tag = 0;
    Index first_part = 0;
    Index num_parts = kAllParts;
    std::vector<Index> part_rows;
  };
  struct Memory {
    bool valid = false;
    Index absolute_sample = 0;
    Index num_samples = 0;
    Eigen::Matrix<double, Eigen::Dynamic, 2> jerk;
    std::vector<PlannedFootstep> footsteps;
    std::vector<std::pair<RowKey, lexls::RowState>> rows;  ///< sorted by key
    /// The last answer was not the dual path's (Info::levels_conflict, dual_skipped or
    /// dual_abandoned): the next warm start passes lexls::WarmStart::expect_conflict.
    bool expect_conflict = false;
  };

  /// ψ_ref of the cycle for turning feet (yaw_target; kPlannedVelocity reads the last plan,
  /// kAwayFromCollision takes `given_yaw` unless it is NaN).
  [[nodiscard]] double turning_target(const RobotState& state, const Vector2& reference_velocity,
                                      double given_yaw) const;
  void prepare_warm_start();
  /// solver_.solve, cold (warm == nullptr) or warm, then the solve observer.
  void run_solver(const lexls::WarmStart* warm);
  void extract_plan();
  void remember();

  RobotSettings robot_;
  ControllerSettings controller_;
  Preview preview_;
  HorizonProblem problem_;
  FeasibilityBlock feasibility_;
  StopBlock stop_;
  ObjectiveBlock objective_;
  std::vector<std::pair<std::string, const Block*>> blocks_;
  LevelLayout layout_;
  std::vector<std::vector<ResolvedEntry>> resolved_;

  lexls::Hierarchy hierarchy_;
  std::vector<Index> level_sizes_;
  std::vector<RowKey> keys_;
  lexls::Solver solver_;
  Vector warm_x_;
  std::vector<lexls::RowState> warm_ws_;
  bool has_warm_ = false;
  bool cold_expects_conflict_ = false;  ///< restart(): the next cold solve passes expect_conflict
  bool built_ = false;
  bool solved_ = false;
  double build_time_us_ = 0.0;
  Plan plan_;
  mutable SolveObserver solve_observer_;  ///< observe_solves(): not part of the controller's state
  // The last solve over the full horizon N and the last over a shorter one; last_ is the
  // latest of the two, warm_from_ the one the last build's warm start came from.
  static constexpr std::size_t kFullHorizon = 0, kShorterHorizon = 1;
  std::array<Memory, 2> memory_;
  std::size_t last_ = kFullHorizon, warm_from_ = kFullHorizon;
};

}  // namespace crowdwalk::walking
