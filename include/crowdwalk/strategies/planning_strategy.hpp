// The common machinery of the built-in strategies: a CrowdPlanner, the plan being followed, and
// the Decision written each cycle (the strategies differ only in their rules).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "crowdwalk/strategies/crowd_planner.hpp"
#include "crowdwalk/strategies/strategy.hpp"
#include "crowdwalk/strategies/strategy_settings.hpp"

namespace crowdwalk::strategies {

/// A timing of the current support period to plan for (adaptive timing).
struct TimingCandidate {
  walking::Side first_support = walking::Side::kRight;
  Index current_period = 0;  ///< GaitState::current_period (0: nominal K)
};

/// The candidates of `gait` under `timing`, the current timing first (ties keep it), then the
/// other first foot (double support, timing.first_support), then every period length L ∈
/// [L_min, L_max] with L > phase by increasing |L − L_current| (for each, the current foot first).
void timing_candidates(const walking::GaitState& gait, const AdaptiveTiming& timing,
                       const walking::RobotSettings& robot, std::vector<TimingCandidate>& out);
/// The hierarchy's own order on two plans of one cycle: at the first constraint level (every level
/// but the last) whose violation norms ‖v_j‖ (0 when satisfied) differ by more than `tolerance`,
/// the smaller wins. A numerical failure loses to any plan without one. True when `a` beats `b`.
[[nodiscard]] bool better_timing(const walking::Plan& a, const walking::Plan& b, double tolerance);

class PlanningStrategy : public Strategy {
 public:
  [[nodiscard]] std::string_view name() const override { return name_; }
  [[nodiscard]] const walking::LevelLayout& layout() const override { return layout_; }
  [[nodiscard]] const walking::WalkingMpc& controller() const override { return planner_.controller(); }
  /// The controller with the C rows, and the reference CoM of the last plan.
  [[nodiscard]] const CrowdPlanner& planner() const { return planner_; }
  [[nodiscard]] const StrategySettings& settings() const { return planner_.settings(); }
  void reset() override;

  /// The plan the robot follows (the last one applied), if any.
  [[nodiscard]] const walking::Plan* followed_plan() const { return has_followed_ ? &followed_ : nullptr; }

 protected:
  PlanningStrategy(std::string name, const walking::RobotSettings& robot, const walking::ControllerSettings& controller,
                   const StrategySettings& settings, walking::LevelLayout layout);

  /// Clears the decision of the last cycle (keeps storage).
  void begin_cycle();
  /// Forgets the controller's warm start (after a change of gait, e.g. from a standing state); its next
  /// solve skips the dual path when the last answer conflicted (walking::WalkingMpc::restart).
  void restart_planner();
  /// planner().plan(...) over N′ samples with the followed plan as reference when `with_reference`;
  /// adds the solve to the decision's counters; the first solve of a cycle sets its report. With
  /// settings().adaptive_timing enabled: one plan per candidate timing (timing_candidates), the
  /// lexicographically best kept (better_timing); its Plan::first_support, current_period say
  /// which, and apply() retimes the plant to it. `verdict_only`: the caller keeps only whether
  /// the levels above the last can be satisfied (CrowdPlanner::plan; a plan that satisfies them
  /// is a full solve's).
  const walking::Plan& solve(const walking::RobotState& state, const CycleInput& input, Index num_samples,
                             bool with_reference, bool verdict_only = false);
  /// The plan of the last solve() (the chosen candidate under adaptive timing).
  [[nodiscard]] const walking::Plan& last_plan() const { return adaptive_ ? best_ : planner_.controller().plan(); }
  /// Adopts `plan` (made this cycle from `state`): it becomes the followed plan; command kWalk or
  /// kResume with its first jerk; the decision's report becomes this plan's.
  void adopt(const walking::Plan& plan, const walking::RobotState& state, Command command);
  /// Applies `plan` (made this cycle from `state`) without storing it: command kWalk with its first
  /// jerk (a best effort when no safe plan exists at all).
  void apply_unstored(const walking::Plan& plan, const walking::RobotState& state);
  /// Samples of the followed plan left at absolute sample k (0 when none or consumed).
  [[nodiscard]] Index remaining(Index k) const;
  /// Applies the followed plan's jerk of absolute sample state.sample (precondition: remaining > 0).
  void follow(const walking::RobotState& state);
  /// Command kStand; the followed plan is dropped.
  void stand();

  /// True when level 1 is satisfied and the solver did not break down.
  [[nodiscard]] static bool level1_safe(const walking::Plan& plan);
  /// True when every level but the last (O) is satisfied.
  [[nodiscard]] static bool constraints_satisfied(const walking::Plan& plan);

  Decision decision_;

 private:
  void report(const walking::Plan& plan);
  const walking::Plan& solve_once(const walking::RobotState& state, const CycleInput& input, Index num_samples,
                                  bool with_reference, bool verdict_only);

  std::string name_;
  walking::LevelLayout layout_;
  CrowdPlanner planner_;
  walking::Plan followed_;
  bool has_followed_ = false;
  bool adaptive_ = false;
  std::vector<TimingCandidate> candidates_;
  walking::Plan best_;
};

}  // namespace crowdwalk::strategies
