// The cost of one control cycle of each safe-navigation strategy (Strategy::decide: build the
// hierarchy with the collision rows of 16 perceived people, solve it, and for the passive-safety
// strategies the stop logic), H = 1.8 s, along a recorded closed-loop run through a 16-person
// crowd (the Table III generator, seed 2016) in which every person is perceived (R = 100 m, no
// perception error). The run is recorded once per strategy outside the timed loop (the inputs of
// each cycle: robot state, perceived people); each timed iteration replays the next cycle, so
// warm starts and stored plans come from the previous cycle of the same run, exactly as in the
// simulation. At the end of the recording the strategy is reset (untimed) and the replay starts
// again. Counters: solves per cycle, solver iterations per cycle, rows and levels of the last
// hierarchy.
//
// BM_AlarmCycle_*: the cycles with the alarm raised, alone (manual time: each timed iteration
// replays, untimed, the cycles up to the next alarmed one and times that one). There the
// deferrable stop scans shorter horizons (up to N − N_min + 1 solves in one cycle) and the
// emergency stop solves its stop hierarchy. Recorded with the paper's field of view R = 4 m (no
// perception error) on the first Table III crowd from seed 2016 on whose run the strategy
// raises an alarm; counters: alarmed cycles in the recording, crowd seed, solves per alarmed
// cycle.
//
// BM_Cycle_*_FirstSupport, BM_Cycle_*_AdaptiveTiming: the same cycle with adaptive step timing
// (strategy.adaptive_timing: the first foot chosen in double support; and the current period's
// duration in [0.5, 1.0] s), recorded with that strategy. Each cycle solves one hierarchy per
// candidate timing; counters: solves (candidates) per cycle, and per solve the solver's time
// (solve_us_per_solve, lexls::Info) and iterations (iterations_per_solve).
//
// BM_GaitVsPaper_*: a gait option against the paper's gait on the same strategy, alternated cycle
// by cycle in one process so that both see the same machine load (doc/benchmarks.md §5). Each
// replays its own recording (the run of the 16-person crowd above with its own settings), each
// decide() is timed alone (wall clock), and which of the two goes first alternates. Options:
// turning feet (controller.turning.yaw_reference away_from_collision or planned_velocity) and
// adaptive timing (first foot and 0.5–1.0 s). Counters: the median cycle of each (paper_us,
// option_us), solves per cycle, the median over cycles of the time per solve (a cycle's time over
// its solves) and the mean solver iterations per solve, and for turning the share of the option's
// recorded cycles with a foot turned (turned_cycles).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/constant_velocity_model.hpp"
#include "crowdwalk/sim/closed_loop.hpp"
#include "crowdwalk/strategies/registry.hpp"

namespace {

using namespace crowdwalk;

constexpr int kCycles = 100;  // 10 s

struct RecordedCycle {
  strategies::CycleInput input;  // people filled at replay time
  std::vector<crowd::PerceivedPerson> people;
  bool alarm = false;            // the strategy raised the alarm in this cycle

  /// The strategy's input for this cycle: the recorded state with its perceived people.
  [[nodiscard]] strategies::CycleInput replay() const {
    strategies::CycleInput in = input;
    in.people = people;
    return in;
  }
};

struct Recording {
  std::vector<RecordedCycle> cycles;
  double perceived = 0.0;  // mean number of perceived people per cycle
  int alarms = 0;          // cycles with the alarm
};

// Adaptive step timing of the _FirstSupport and _AdaptiveTiming cases (off: the paper's timing).
enum class Timing { kFixed, kFirstSupport, kAdaptive };

using walking::YawReference;

std::unique_ptr<strategies::Strategy> make(const std::string& name, Timing timing = Timing::kFixed,
                                           YawReference yaw = YawReference::kNone) {
  strategies::StrategySettings settings;
  settings.name = name;
  settings.adaptive_timing.first_support = timing != Timing::kFixed;
  if (timing == Timing::kAdaptive) {
    settings.adaptive_timing.min_step_duration = 0.5;
    settings.adaptive_timing.max_step_duration = 1.0;
  }
  walking::ControllerSettings controller;
  controller.turning.yaw_reference = yaw;
  return strategies::make_strategy(walking::RobotSettings{}, controller, settings);
}

// The inputs and alarms of each cycle of a closed-loop run (sim::ClosedLoop).
class Recorder final : public sim::StepObserver {
 public:
  explicit Recorder(Recording& out) : out_(out) {}
  void decided(const sim::ClosedLoop&, const strategies::CycleInput& input, const strategies::Decision& d) override {
    RecordedCycle& c = out_.cycles.emplace_back();
    c.people.assign(input.people.begin(), input.people.end());
    c.input = input;
    c.input.people = {};
    c.alarm = d.alarm;
    out_.perceived += static_cast<double>(c.people.size());
    out_.alarms += d.alarm ? 1 : 0;
  }

 private:
  Recording& out_;
};

// A run of the simulation's closed loop (d0 = 0.5 m, 1 mm tolerance), stopped at a collision or a
// fall as a run would be.
Recording record(const std::string& name, std::uint64_t crowd_seed = 2016, double fov_radius = 100.0,
                 Timing timing = Timing::kFixed, YawReference yaw = YawReference::kNone) {
  const walking::RobotSettings robot;
  const crowd::Crowd crowd = crowd::generate_crowd(crowd::CrowdSettings{}, crowd_seed);
  crowd::PerceptionSettings perception;
  perception.fov_radius = fov_radius;
  auto strategy = make(name, timing, yaw);
  crowd::ConstantVelocityModel people(crowd);
  sim::ClosedLoop loop(robot, *strategy, people, perception, sim::FailureSettings{0.5, 1e-3});
  Recording out;
  Recorder recorder(out);
  loop.add_observer(recorder);
  loop.reset(walking::initial_state(robot), 1);
  while (!loop.failed() && loop.sample() < kCycles) loop.step({0.5, 0.0});
  out.perceived /= static_cast<double>(out.cycles.size());
  return out;
}

void control_cycle(benchmark::State& state, const std::string& name, Timing timing = Timing::kFixed) {
  const Recording recording = record(name, 2016, 100.0, timing);
  auto strategy = make(name, timing);
  std::size_t k = 0;
  double solves = 0.0, iterations = 0.0, solve_us = 0.0;
  for (auto _ : state) {
    RecordedCycle const& c = recording.cycles[k];
    const strategies::CycleInput input = c.replay();
    const strategies::Decision& d = strategy->decide(input);
    solves += static_cast<double>(d.solves);
    iterations += static_cast<double>(d.iterations);
    solve_us += d.solve_time_us;
    benchmark::DoNotOptimize(d.jerk);
    if (++k == recording.cycles.size()) {
      state.PauseTiming();
      k = 0;
      strategy->reset();
      state.ResumeTiming();
    }
  }
  const auto& h = strategy->controller().hierarchy();
  state.counters["solves"] = benchmark::Counter(solves, benchmark::Counter::kAvgIterations);
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  if (timing != Timing::kFixed && solves > 0.0) {
    state.counters["solve_us_per_solve"] = solve_us / solves;
    state.counters["iterations_per_solve"] = iterations / solves;
  }
  state.counters["cycles"] = static_cast<double>(recording.cycles.size());
  state.counters["perceived"] = recording.perceived;
  state.counters["rows"] = static_cast<double>(h.num_rows());
  state.counters["levels"] = static_cast<double>(h.num_levels());
}

// A gait option against the paper's gait, alternated cycle by cycle (see the file comment).
void gait_vs_paper(benchmark::State& state, const std::string& name, Timing timing, YawReference yaw) {
  struct Side {
    Recording recording;
    std::unique_ptr<strategies::Strategy> strategy;
    std::size_t k = 0;
    std::vector<double> us, us_per_solve;
    double solves = 0.0, iterations = 0.0;

    void cycle() {
      const strategies::CycleInput input = recording.cycles[k].replay();
      const auto t0 = std::chrono::steady_clock::now();
      const strategies::Decision& d = strategy->decide(input);
      const double dt = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      benchmark::DoNotOptimize(d.jerk);
      us.push_back(dt);
      if (d.solves > 0) us_per_solve.push_back(dt / static_cast<double>(d.solves));
      solves += static_cast<double>(d.solves);
      iterations += static_cast<double>(d.iterations);
      if (++k == recording.cycles.size()) {
        k = 0;
        strategy->reset();
      }
    }
  };
  Side paper, option;
  paper.recording = record(name);
  paper.strategy = make(name);
  option.recording = record(name, 2016, 100.0, timing, yaw);
  option.strategy = make(name, timing, yaw);
  for (Side* s : {&paper, &option}) {
    s->us.reserve(1 << 16);
    s->us_per_solve.reserve(1 << 16);
  }
  bool paper_first = true;
  for (auto _ : state) {
    if (paper_first) {
      paper.cycle();
      option.cycle();
    } else {
      option.cycle();
      paper.cycle();
    }
    paper_first = !paper_first;
  }
  const auto median = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double cycles = static_cast<double>(paper.us.size());
  state.counters["paper_us"] = median(paper.us);
  state.counters["option_us"] = median(option.us);
  state.counters["paper_solves"] = paper.solves / cycles;
  state.counters["option_solves"] = option.solves / cycles;
  state.counters["paper_us_per_solve"] = median(paper.us_per_solve);
  state.counters["option_us_per_solve"] = median(option.us_per_solve);
  if (paper.solves > 0.0) state.counters["paper_iterations_per_solve"] = paper.iterations / paper.solves;
  if (option.solves > 0.0) state.counters["option_iterations_per_solve"] = option.iterations / option.solves;
  if (yaw != YawReference::kNone) {
    double turned = 0.0;
    for (const RecordedCycle& c : option.recording.cycles) {
      const auto& feet = c.input.state.gait.feet;
      turned += std::any_of(feet.begin(), feet.end(), [](const walking::Foot& f) { return f.yaw != 0.0; }) ? 1.0 : 0.0;
    }
    state.counters["turned_cycles"] = turned / static_cast<double>(option.recording.cycles.size());
  }
  state.counters["option_recorded_cycles"] = static_cast<double>(option.recording.cycles.size());
}

#define CROWDWALK_GAIT_VS_PAPER(Strategy, name)                                                                  \
  void BM_GaitVsPaper_##Strategy##_TurningAway(benchmark::State& s) {                                          \
    gait_vs_paper(s, name, Timing::kFixed, YawReference::kAwayFromCollision);                                  \
  }                                                                                                            \
  void BM_GaitVsPaper_##Strategy##_TurningPlanned(benchmark::State& s) {                                       \
    gait_vs_paper(s, name, Timing::kFixed, YawReference::kPlannedVelocity);                                    \
  }                                                                                                            \
  void BM_GaitVsPaper_##Strategy##_AdaptiveTiming(benchmark::State& s) {                                       \
    gait_vs_paper(s, name, Timing::kAdaptive, YawReference::kNone);                                            \
  }                                                                                                            \
  BENCHMARK(BM_GaitVsPaper_##Strategy##_TurningAway)->Unit(benchmark::kMicrosecond);                           \
  BENCHMARK(BM_GaitVsPaper_##Strategy##_TurningPlanned)->Unit(benchmark::kMicrosecond);                        \
  BENCHMARK(BM_GaitVsPaper_##Strategy##_AdaptiveTiming)->Unit(benchmark::kMicrosecond);
CROWDWALK_GAIT_VS_PAPER(EmergencyStop, "emergency-stop")
CROWDWALK_GAIT_VS_PAPER(DeferrableStop, "deferrable-stop")
CROWDWALK_GAIT_VS_PAPER(RelaxedCollisions, "relaxed-collisions")
CROWDWALK_GAIT_VS_PAPER(RelaxedAll, "relaxed-all")
#undef CROWDWALK_GAIT_VS_PAPER

// The alarmed cycles alone (see the file comment).
void alarm_cycle(benchmark::State& state, const std::string& name) {
  Recording recording;
  std::uint64_t seed = 2016;
  for (; seed < 2016 + 40; ++seed) {
    recording = record(name, seed, 4.0);
    if (recording.alarms > 0) break;
  }
  if (recording.alarms == 0) {
    state.SkipWithError("no alarm on 40 crowds");
    return;
  }
  auto strategy = make(name);
  std::size_t k = 0;
  double solves = 0.0;
  for (auto _ : state) {
    // Untimed: the cycles before the next alarmed one (they set the warm starts and stored plans).
    for (;;) {
      if (k == recording.cycles.size()) {
        k = 0;
        strategy->reset();
      }
      if (recording.cycles[k].alarm) break;
      benchmark::DoNotOptimize(strategy->decide(recording.cycles[k].replay()).jerk);
      ++k;
    }
    const strategies::CycleInput input = recording.cycles[k].replay();
    const auto start = std::chrono::steady_clock::now();
    const strategies::Decision& d = strategy->decide(input);
    benchmark::DoNotOptimize(d.jerk);
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    solves += static_cast<double>(d.solves);
    ++k;
  }
  state.counters["solves"] = benchmark::Counter(solves, benchmark::Counter::kAvgIterations);
  state.counters["alarm_cycles"] = recording.alarms;
  state.counters["cycles"] = static_cast<double>(recording.cycles.size());
  state.counters["crowd_seed"] = static_cast<double>(seed);
}

void BM_Cycle_EmergencyStop(benchmark::State& s) { control_cycle(s, "emergency-stop"); }
void BM_Cycle_DeferrableStop(benchmark::State& s) { control_cycle(s, "deferrable-stop"); }
void BM_Cycle_RelaxedCollisions(benchmark::State& s) { control_cycle(s, "relaxed-collisions"); }
void BM_Cycle_RelaxedAll(benchmark::State& s) { control_cycle(s, "relaxed-all"); }

BENCHMARK(BM_Cycle_EmergencyStop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_DeferrableStop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedCollisions)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedAll)->Unit(benchmark::kMicrosecond);
void BM_Cycle_EmergencyStop_FirstSupport(benchmark::State& s) { control_cycle(s, "emergency-stop", Timing::kFirstSupport); }
void BM_Cycle_EmergencyStop_AdaptiveTiming(benchmark::State& s) { control_cycle(s, "emergency-stop", Timing::kAdaptive); }
void BM_Cycle_RelaxedCollisions_FirstSupport(benchmark::State& s) {
  control_cycle(s, "relaxed-collisions", Timing::kFirstSupport);
}
void BM_Cycle_RelaxedCollisions_AdaptiveTiming(benchmark::State& s) {
  control_cycle(s, "relaxed-collisions", Timing::kAdaptive);
}
BENCHMARK(BM_Cycle_EmergencyStop_FirstSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_EmergencyStop_AdaptiveTiming)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedCollisions_FirstSupport)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedCollisions_AdaptiveTiming)->Unit(benchmark::kMicrosecond);
void BM_AlarmCycle_EmergencyStop(benchmark::State& s) { alarm_cycle(s, "emergency-stop"); }
void BM_AlarmCycle_DeferrableStop(benchmark::State& s) { alarm_cycle(s, "deferrable-stop"); }
BENCHMARK(BM_AlarmCycle_EmergencyStop)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AlarmCycle_DeferrableStop)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
