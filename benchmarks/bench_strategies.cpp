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
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/crowd.hpp"
#include "crowdwalk/crowd/perception.hpp"
#include "crowdwalk/strategies/registry.hpp"
#include "crowdwalk/walking/plant.hpp"

namespace {

using namespace crowdwalk;

constexpr int kCycles = 100;  // 10 s
constexpr double kCollision = 0.5 - 1e-3;  // d0 − tolerance [m]

struct RecordedCycle {
  strategies::CycleInput input;  // people filled at replay time
  std::vector<crowd::PerceivedPerson> people;
};

struct Recording {
  std::vector<RecordedCycle> cycles;
  double perceived = 0.0;  // mean number of perceived people per cycle
};

std::unique_ptr<strategies::Strategy> make(const std::string& name) {
  strategies::StrategySettings settings;
  settings.name = name;
  return strategies::make_strategy(walking::RobotSettings{}, walking::ControllerSettings{}, settings);
}

// The closed loop of the sim module, reduced to what the strategies see; stops at a collision or
// a fall (1 mm tolerance), as a run would.
Recording record(const std::string& name) {
  const walking::RobotSettings robot;
  const crowd::Crowd crowd = crowd::generate_crowd(crowd::CrowdSettings{}, 2016);
  crowd::PerceptionSettings perception;
  perception.fov_radius = 100.0;
  auto strategy = make(name);
  walking::Plant plant(robot);
  plant.reset(walking::initial_state(robot));
  Random random(1);
  Recording out;
  std::vector<crowd::Person> now;
  for (int k = 0; k < kCycles; ++k) {
    const double t = k * robot.sampling_period;
    crowd.state_at(t, now);
    bool failed = !plant.check().feasible(1e-3);
    for (const crowd::Person& p : now) {
      failed = failed || (p.position - plant.state().com_position()).norm() < kCollision;
    }
    if (failed) break;
    RecordedCycle& c = out.cycles.emplace_back();
    crowd::perceive(now, plant.state().com_position(), perception, random, c.people);
    c.input = strategies::make_cycle_input(plant, c.people, {0.5, 0.0});
    c.input.people = {};
    out.perceived += static_cast<double>(c.people.size());
    strategies::CycleInput input = c.input;
    input.people = c.people;
    strategies::apply(strategy->decide(input), plant);
  }
  out.perceived /= static_cast<double>(out.cycles.size());
  return out;
}

void control_cycle(benchmark::State& state, const std::string& name) {
  const Recording recording = record(name);
  auto strategy = make(name);
  std::size_t k = 0;
  double solves = 0.0, iterations = 0.0;
  for (auto _ : state) {
    RecordedCycle const& c = recording.cycles[k];
    strategies::CycleInput input = c.input;
    input.people = c.people;
    const strategies::Decision& d = strategy->decide(input);
    solves += static_cast<double>(d.solves);
    iterations += static_cast<double>(d.iterations);
    benchmark::DoNotOptimize(d.jerk);
    if (++k == recording.cycles.size()) {
      state.PauseTiming();
      k = 0;
      strategy->reset();
      state.ResumeTiming();
    }
  }
  const auto& h = strategy->planner().controller().hierarchy();
  state.counters["solves"] = benchmark::Counter(solves, benchmark::Counter::kAvgIterations);
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["cycles"] = static_cast<double>(recording.cycles.size());
  state.counters["perceived"] = recording.perceived;
  state.counters["rows"] = static_cast<double>(h.num_rows());
  state.counters["levels"] = static_cast<double>(h.num_levels());
}

void BM_Cycle_EmergencyStop(benchmark::State& s) { control_cycle(s, "emergency-stop"); }
void BM_Cycle_DeferrableStop(benchmark::State& s) { control_cycle(s, "deferrable-stop"); }
void BM_Cycle_RelaxedCollisions(benchmark::State& s) { control_cycle(s, "relaxed-collisions"); }
void BM_Cycle_RelaxedAll(benchmark::State& s) { control_cycle(s, "relaxed-all"); }

BENCHMARK(BM_Cycle_EmergencyStop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_DeferrableStop)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedCollisions)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Cycle_RelaxedAll)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
