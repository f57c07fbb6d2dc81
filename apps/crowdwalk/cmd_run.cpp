// crowdwalk run SCENARIO --out DIR: run one scenario (the robot alone for now) and write
// DIR/trace.csv and DIR/summary.json atomically; print a short summary.
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "commands.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/sim/run_output.hpp"
#include "crowdwalk/sim/scenario.hpp"
#include "crowdwalk/sim/simulation.hpp"

namespace crowdwalk::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out;
  std::vector<std::string> dump;  // {CYCLE, FILE}
};

void run_scenario(const RunOptions& options) {
  sim::Scenario scenario = sim::load_scenario(options.scenario);
  long long dump_cycle = -1;
  if (!options.dump.empty()) {
    const std::string& text = options.dump[0];
    std::size_t used = 0;
    try {
      dump_cycle = std::stoll(text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != text.size() || dump_cycle < 0) {
      throw InvalidInput("--dump-hierarchy: CYCLE: expected an integer >= 0, got '" + text + "'");
    }
  }
  sim::Simulation simulation(scenario);
  bool dumped = false;
  const sim::CycleObserver observer = [&](Index cycle, const walking::WalkingMpc& mpc) {
    if (cycle != dump_cycle) return;
    lexls::write_lexls(options.dump[1], mpc.export_problem());
    dumped = true;
  };
  const sim::RunResult result = simulation.run(options.dump.empty() ? sim::CycleObserver{} : observer);
  sim::write_run(options.out, scenario, result);

  const sim::RunSummary& s = result.summary;
  std::printf("%s: %s at t = %.1f s (%td cycles, %td steps)\n", options.scenario.c_str(),
              std::string(sim::to_string(s.outcome)).c_str(), s.end_time, s.cycles, s.steps);
  std::printf("mean CoM velocity after %.1f s: (%.3f, %.3f) m/s; max CoP violation %.2e m, max leg excess %.2e m\n",
              scenario.simulation.velocity_average_start, s.mean_velocity.x(), s.mean_velocity.y(), s.max_cop_violation,
              s.max_leg_excess);
  std::string unsatisfied;
  for (std::size_t j = 0; j < s.level_unsatisfied.size(); ++j) {
    unsatisfied += (j == 0 ? "" : ", ") + std::to_string(s.level_unsatisfied[j]);
  }
  std::printf("solves: %td (%td not solved); levels unsatisfied per level: [%s]\n", s.solves, s.solver_not_solved,
              unsatisfied.c_str());
  std::printf("solve time: median %.0f us, p95 %.0f us, max %.0f us; iterations median %.0f, max %td\n",
              s.solve_time_median_us, s.solve_time_p95_us, s.solve_time_max_us, s.iterations_median, s.iterations_max);
  std::string written = options.out + "/trace.csv and " + options.out + "/summary.json";
  if (dumped) written += "; the hierarchy of cycle " + options.dump[0] + " to " + options.dump[1];
  std::printf("wrote %s\n", written.c_str());
  if (!options.dump.empty() && !dumped) {
    throw InvalidInput("--dump-hierarchy: cycle " + options.dump[0] + " was not solved (the run has " +
                       std::to_string(s.cycles) + " cycles, and standing cycles solve nothing)");
  }
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run a scenario and write DIR/trace.csv and DIR/summary.json");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML, doc/scenario-format.md)")->required();
  cmd->add_option("--out", options->out, "Output folder (created if needed)")->required();
  cmd->add_option("--dump-hierarchy", options->dump,
                  "Also write the hierarchy of control cycle CYCLE (0-based) to FILE in LexLS format")
      ->expected(2)
      ->type_name("CYCLE FILE");
  cmd->callback([options] { run_scenario(*options); });
}

}  // namespace crowdwalk::app
