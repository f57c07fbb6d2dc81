// The cost of one control cycle of the walking controller (building the hierarchy + solving it)
// at H = 1.8 s, along a recorded 20 s walk from rest at ċ_ref = (0.5, 0), for each warm start.
// The states are recorded once outside the timed loop; each timed step replays the next state,
// so the controller's warm start comes from the previous cycle of the same walk.
#include <benchmark/benchmark.h>

#include <vector>

#include "crowdwalk/walking/plant.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace {

using namespace crowdwalk;
using namespace crowdwalk::walking;

const std::vector<RobotState>& recorded_walk() {
  static const std::vector<RobotState> states = [] {
    const RobotSettings robot;
    WalkingMpc mpc(robot, ControllerSettings{});
    Plant plant(robot);
    std::vector<RobotState> out;
    for (int k = 0; k < 200; ++k) {
      out.push_back(plant.state());
      const Plan& plan = mpc.step(plant.state(), {0.5, 0.0});
      plant.advance(plan.jerk.row(0).transpose(), plan.next_footstep()->foot);
    }
    return out;
  }();
  return states;
}

void control_cycle(benchmark::State& state, WarmStartMode mode, bool solve) {
  const auto& walk = recorded_walk();
  ControllerSettings settings;
  settings.warm_start = mode;
  WalkingMpc mpc(RobotSettings{}, settings);
  constexpr std::size_t kFirst = 10;  // skip the start from rest
  std::size_t k = kFirst;
  mpc.step(walk[k - 1], {0.5, 0.0});
  double iterations = 0.0;
  for (auto _ : state) {
    if (solve) {
      const Plan& plan = mpc.step(walk[k], {0.5, 0.0});
      iterations += static_cast<double>(plan.info.iterations);
      benchmark::DoNotOptimize(plan.jerk(0, 0));
    } else {
      mpc.build(walk[k], {0.5, 0.0});
      benchmark::DoNotOptimize(mpc.hierarchy().A(0, 0));
    }
    if (++k == walk.size()) {  // wrap around: restart the warm-start chain outside the timing
      state.PauseTiming();
      k = kFirst;
      mpc.reset();
      mpc.step(walk[k - 1], {0.5, 0.0});
      state.ResumeTiming();
    }
  }
  state.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["rows"] = static_cast<double>(mpc.hierarchy().num_rows());
  state.counters["variables"] = static_cast<double>(mpc.hierarchy().num_variables());
}

void BM_ControlCycle_ShiftedWorkingSet(benchmark::State& s) {
  control_cycle(s, WarmStartMode::kShiftedWorkingSet, true);
}
void BM_ControlCycle_ShiftedSolution(benchmark::State& s) { control_cycle(s, WarmStartMode::kShiftedSolution, true); }
void BM_ControlCycle_Cold(benchmark::State& s) { control_cycle(s, WarmStartMode::kCold, true); }
void BM_BuildOnly(benchmark::State& s) { control_cycle(s, WarmStartMode::kShiftedWorkingSet, false); }

BENCHMARK(BM_ControlCycle_ShiftedWorkingSet)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlCycle_ShiftedSolution)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControlCycle_Cold)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
