// The closed loop (formulation §6), the robot alone for now: each cycle build the hierarchy,
// solve it warm-started, apply the first jerk to the exact plant, check what actually happened.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "crowdwalk/sim/reference_schedule.hpp"
#include "crowdwalk/sim/scenario.hpp"
#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace crowdwalk::sim {

/// How a run ended.
enum class Outcome : std::uint8_t {
  kCompleted,      ///< the whole duration without failure
  kInfeasibleCop,  ///< the applied CoP left the support polygon by more than the tolerance
  kInfeasibleLeg,  ///< the leg-length limit was exceeded by more than the tolerance
};
[[nodiscard]] std::string_view to_string(Outcome outcome);
[[nodiscard]] inline bool is_failure(Outcome outcome) { return outcome != Outcome::kCompleted; }

/// One control cycle: the state at t = k·T (before this cycle's jerk is applied) and the solve.
struct CycleRecord {
  double t = 0.0;
  Vector2 com{0.0, 0.0}, com_velocity{0.0, 0.0}, com_acceleration{0.0, 0.0};
  Vector2 cop{0.0, 0.0};   ///< applied CoP at t
  Vector2 foot{0.0, 0.0};  ///< centre of the support at t (midpoint in double support)
  walking::Support support = walking::Support::kDouble;
  walking::PlantMode mode = walking::PlantMode::kWalking;
  Vector2 reference_velocity{0.0, 0.0};
  bool solved = false;  ///< a hierarchy was solved this cycle (not when standing)
  lexls::Status status = lexls::Status::kSolved;
  Index iterations = 0;
  double solve_time_us = 0.0;
  double build_time_us = 0.0;
  std::vector<std::uint8_t> level_satisfied;  ///< per level, most important first
  double cop_violation = 0.0;                 ///< measured on the plant at t [m]
  double leg_excess = 0.0;                    ///< measured on the plant at t [m]
};

/// Statistics of a run (what summary.json reports besides the settings).
struct RunSummary {
  Outcome outcome = Outcome::kCompleted;
  double end_time = 0.0;  ///< time of the failure, or the duration
  Index cycles = 0;
  Index solves = 0;
  Index steps = 0;                       ///< footsteps landed
  Index solver_not_solved = 0;           ///< solves whose status was not "solved"
  std::vector<Index> level_unsatisfied;  ///< per level, solves where it was not satisfied
  Vector2 mean_velocity{0.0, 0.0};       ///< mean CoM velocity over t ≥ velocity_average_start
  double max_cop_violation = 0.0;        ///< over every sample checked [m]
  double max_leg_excess = 0.0;           ///< [m]
  double solve_time_median_us = 0.0, solve_time_p95_us = 0.0, solve_time_max_us = 0.0;
  double cycle_time_median_us = 0.0;  ///< build + solve
  double iterations_median = 0.0;
  Index iterations_max = 0;
};

struct RunResult {
  std::vector<CycleRecord> records;
  RunSummary summary;
};

/// Called after each solve with the cycle index and the controller (e.g. to save a hierarchy).
using CycleObserver = std::function<void(Index cycle, const walking::WalkingMpc& mpc)>;

/// One run of a scenario. Deterministic: the same scenario gives the same run.
class Simulation {
 public:
  /// Validates the scenario (crowdwalk::InvalidInput).
  explicit Simulation(Scenario scenario);

  /// Runs the scenario from the start [default state, walking::initial_state].
  [[nodiscard]] RunResult run(const CycleObserver& observer = {});

  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const walking::WalkingMpc& controller() const { return mpc_; }
  [[nodiscard]] const walking::Plant& plant() const { return plant_; }

 private:
  Scenario scenario_;
  ReferenceSchedule reference_;
  walking::WalkingMpc mpc_;
  walking::Plant plant_;
};

/// Summary statistics of a list of records (end state and outcome given).
[[nodiscard]] RunSummary summarize(const std::vector<CycleRecord>& records, const Scenario& scenario, Outcome outcome,
                                   double end_time, Index steps);

}  // namespace crowdwalk::sim
