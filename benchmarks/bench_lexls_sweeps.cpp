// The solver's tail in the shipped sweeps (issue 20 item 2; doc/benchmarks.md §1.6): runs sweeps
// in full, like `crowdwalk sweep`, with a runner that also keeps every control cycle's solver
// record, and prints per strategy the maximum and the 99.99th percentile of the per-cycle solve
// time and iteration count (the iteration counts are the load-free evidence), how many cycles
// exceed 1 ms and 150 iterations, and which cycles those are: several solves in one cycle (the
// deferrable stop's scan), the alarm raised, people entering the field of view, the first cycle,
// the method of the cycle's last solve (dual path, level by level after the dual path was
// abandoned, level by level with the dual path skipped on the controller's expect_conflict, a
// warm start restarted cold).
//
// Then, after each sweep, its dearest cycles re-timed in isolation (the load-robust figure for "no
// solve over 1 ms"): the top K cycles of each strategy by iterations and the top K by wall time;
// each is replayed (its run again, on its stored crowd) to capture every solve of the cycle as the
// controller made it (hierarchy, warm start, hint: WalkingMpc::observe_solves) and the solve before
// it, then re-solved R times on a fresh Solver primed with that solve before, as the controller
// solved it; per cycle the minimum and the median of the R times (the cycle's solves summed), the
// iterations of the re-solve (checked equal to the controller's), and the maximum over the
// re-timed cycles of the per-cycle minimum. Each re-timed cycle's last solve is written in LexLS
// format to DIR/<sweep>-dear/<run>-<cycle>.dat (for `crowdwalk solve --use-guess`).
//
//   bench_lexls_sweeps --out DIR [--jobs J] [--top K] [--retime K] [--repeat R] SWEEP.yaml ...
//   bench_lexls_sweeps --replay SWEEP_DIR RUN_ID --dump CYCLE FILE   (one run of a finished sweep;
//       the hierarchy of its cycle CYCLE, last solve, with the warm start it had, in LexLS format)
//   bench_lexls_sweeps --replay SWEEP_DIR RUN_ID --retime-cycle CYCLE [--repeat R]   (that cycle
//       re-timed in isolation, as above)
//
// Each sweep's folder DIR/<name> is a sweep folder (runs.csv, manifest.json) as the CLI writes
// it, so that its outcomes can be compared with another build's (`cmp`, or crowdwalk compare).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "crowdwalk/eval/sim_runner.hpp"
#include "crowdwalk/eval/statistics.hpp"
#include "crowdwalk/eval/sweep.hpp"
#include "crowdwalk/eval/sweep_spec.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/solver.hpp"
#include "crowdwalk/sim/simulation.hpp"
#include "crowdwalk/walking/walking_mpc.hpp"

namespace {

using crowdwalk::Index;
namespace eval = crowdwalk::eval;
namespace sim = crowdwalk::sim;

// One control cycle that solved at least one hierarchy.
struct Cycle {
  std::string run_id;
  Index cycle = 0;
  Index iterations = 0;   // summed over the cycle's solves
  Index solves = 0;
  double solve_us = 0.0;  // summed over the cycle's solves (wall)
  bool alarm = false;
  bool entering = false;  // more people perceived than at the previous cycle
  bool first = false;     // the run's first solving cycle (a cold solve)
  // The cycle's last solve:
  bool dual = false, abandoned = false, skipped = false, restarted = false;
  Index levels = 0, rows = 0;
};

struct Collector {
  std::mutex mutex;
  std::map<std::string, std::vector<Cycle>> by_strategy;
};

class TailRunner final : public eval::Runner {
 public:
  TailRunner(sim::Scenario base, Collector& out, Index dump_cycle = -1, std::string dump_file = {})
      : inner_(base), base_(std::move(base)), out_(&out), dump_cycle_(dump_cycle), dump_file_(std::move(dump_file)) {}
  void check(const eval::RunSpec& spec) const override { inner_.check(spec); }
  [[nodiscard]] std::string_view name() const override { return "sim"; }
  [[nodiscard]] eval::RunRecord run(const eval::RunSpec& spec, const crowdwalk::crowd::Crowd& crowd) override {
    sim::Simulation simulation(eval::run_scenario(base_, spec), crowd);
    std::map<Index, crowdwalk::lexls::Info> last;  // the last solve of each solving cycle
    std::map<Index, std::pair<Index, Index>> sizes;
    const sim::RunResult result = simulation.run([&](Index k, const crowdwalk::walking::WalkingMpc& mpc) {
      last[k] = mpc.plan().info;
      if (k == dump_cycle_) crowdwalk::lexls::write_lexls(dump_file_, mpc.export_problem());
      sizes[k] = {mpc.hierarchy().num_levels(), mpc.hierarchy().num_rows()};
    });
    std::vector<Cycle> cycles;
    Index perceived = 0;
    bool first = true;
    const std::string id = eval::run_id(spec);
    for (std::size_t k = 0; k < result.records.size(); ++k) {
      const sim::CycleRecord& r = result.records[k];
      const bool entering = r.perceived > perceived;
      perceived = r.perceived;
      if (!r.solved) continue;
      Cycle c;
      c.run_id = id;
      c.cycle = static_cast<Index>(k);
      c.iterations = r.iterations;
      c.solves = r.solves;
      c.solve_us = r.solve_time_us;
      c.alarm = r.alarm;
      c.entering = entering;
      c.first = first;
      first = false;
      if (const auto it = last.find(c.cycle); it != last.end()) {
        c.dual = it->second.dual_path;
        c.abandoned = it->second.dual_abandoned;
        c.skipped = it->second.dual_skipped;
        c.restarted = it->second.warm_restarted;
        c.levels = sizes[c.cycle].first;
        c.rows = sizes[c.cycle].second;
      }
      cycles.push_back(std::move(c));
    }
    {
      const std::lock_guard<std::mutex> lock(out_->mutex);
      auto& all = out_->by_strategy[spec.strategy];
      all.insert(all.end(), std::make_move_iterator(cycles.begin()), std::make_move_iterator(cycles.end()));
    }
    return eval::record_of(result.summary);
  }

 private:
  eval::SimRunner inner_;
  sim::Scenario base_;
  Collector* out_;
  Index dump_cycle_;
  std::string dump_file_;
};

using eval::quantile;  // linear interpolation (numpy's default); NaN when empty

// How many of `cycles` are of each kind (a cycle counts in every kind it is).
std::string kinds(const std::vector<const Cycle*>& cycles) {
  Index scan = 0, alarm = 0, entering = 0, first = 0, dual = 0, abandoned = 0, skipped = 0, restarted = 0;
  for (const Cycle* c : cycles) {
    scan += c->solves > 1;
    alarm += c->alarm;
    entering += c->entering;
    first += c->first;
    dual += c->dual;
    abandoned += c->abandoned;
    skipped += c->skipped;
    restarted += c->restarted;
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "%td | %td | %td | %td | %td | %td | %td | %td", scan, alarm, entering, first, dual,
                abandoned, skipped, restarted);
  return buf;
}

void report(const std::string& sweep, Collector& c, std::size_t top) {
  std::printf("\n### %s\n\n", sweep.c_str());
  std::printf(
      "| strategy | solving cycles | solve µs p50 | p99.99 | max | iterations p50 | p99.99 | max | cycles > 1 ms | "
      "cycles > 150 it. |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (auto& [strategy, cycles] : c.by_strategy) {
    std::vector<double> us, it;
    Index over_ms = 0, over_it = 0;
    for (const Cycle& y : cycles) {
      us.push_back(y.solve_us);
      it.push_back(static_cast<double>(y.iterations));
      over_ms += y.solve_us > 1000.0;
      over_it += y.iterations > 150;
    }
    std::printf("| %s | %zu | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %td | %td |\n", strategy.c_str(), cycles.size(),
                quantile(us, 0.5), quantile(us, 0.9999), quantile(us, 1.0), quantile(it, 0.5), quantile(it, 0.9999),
                quantile(it, 1.0), over_ms, over_it);
  }
  std::printf(
      "\nThe cycles of more than 150 iterations, by kind (a cycle counts in each kind it is; the method is its last "
      "solve's):\n\n| strategy | cycles | several solves | alarm | people entering | first cycle | dual path | dual "
      "abandoned | dual skipped | warm restarted |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (auto& [strategy, cycles] : c.by_strategy) {
    std::vector<const Cycle*> heavy;
    for (const Cycle& y : cycles) {
      if (y.iterations > 150) heavy.push_back(&y);
    }
    std::printf("| %s | %zu | %s |\n", strategy.c_str(), heavy.size(), kinds(heavy).c_str());
  }
  std::printf("\nThe %zu cycles of most iterations:\n\n| strategy | run | cycle | iterations | solves | µs | alarm | "
              "entering | method | levels | rows |\n|---|---|---:|---:|---:|---:|---|---|---|---:|---:|\n",
              top);
  std::vector<std::pair<const std::string*, const Cycle*>> all;
  for (auto& [strategy, cycles] : c.by_strategy) {
    for (const Cycle& y : cycles) all.emplace_back(&strategy, &y);
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    if (a.second->iterations != b.second->iterations) return a.second->iterations > b.second->iterations;
    return a.second->run_id < b.second->run_id;
  });
  for (std::size_t i = 0; i < std::min(top, all.size()); ++i) {
    const Cycle& y = *all[i].second;
    const char* method = y.dual        ? "dual"
                         : y.restarted ? "restarted"
                         : y.abandoned ? "abandoned"
                         : y.skipped   ? "skipped"
                                       : "levels";
    std::printf("| %s | %s | %td | %td | %td | %.0f | %s | %s | %s | %td | %td |\n", all[i].first->c_str(),
                y.run_id.c_str(), y.cycle, y.iterations, y.solves, y.solve_us, y.alarm ? "yes" : "", y.entering ? "yes" : "",
                method, y.levels, y.rows);
  }
}

// ---- The dearest cycles re-timed in isolation --------------------------------------------------

namespace lexls = crowdwalk::lexls;

// One solve as the controller made it (WalkingMpc::observe_solves).
struct CapturedSolve {
  lexls::Hierarchy hierarchy;
  bool warm = false;
  crowdwalk::Vector x;
  std::vector<lexls::RowState> guess;
  bool expect_conflict = false, stop_at_conflict = false;
  crowdwalk::Vector solution;
  Index iterations = 0;  // the controller's
};

CapturedSolve capture(const crowdwalk::walking::SolveCall& call) {
  CapturedSolve s;
  s.hierarchy = call.hierarchy;
  s.warm = call.warm != nullptr;
  if (s.warm) {
    s.x = call.warm->x;
    s.guess.assign(call.warm->working_set.begin(), call.warm->working_set.end());
    s.expect_conflict = call.warm->expect_conflict;
    s.stop_at_conflict = call.warm->stop_at_conflict;
  }
  s.solution = call.result.x;
  s.iterations = call.result.info.iterations;
  return s;
}

const lexls::Result& solve_as_captured(lexls::Solver& solver, const CapturedSolve& s) {
  if (!s.warm) return solver.solve(s.hierarchy);
  return solver.solve(s.hierarchy, lexls::WarmStart{s.x, s.guess, s.expect_conflict, s.stop_at_conflict});
}

// Every solve of one control cycle, the solve before it (the previous solving cycle's last) and
// the controller's solver settings.
struct CapturedCycle {
  std::vector<CapturedSolve> before, solves;
  lexls::Settings settings;
  Index record_iterations = -1;  // the cycle's iterations in the run's record
};

// Replays a run and captures cycle `target`'s solves.
class CaptureRunner final : public eval::Runner {
 public:
  CaptureRunner(sim::Scenario base, Index target, CapturedCycle& out)
      : inner_(base), base_(std::move(base)), target_(target), out_(&out) {}
  void check(const eval::RunSpec& spec) const override { inner_.check(spec); }
  [[nodiscard]] std::string_view name() const override { return "sim"; }
  [[nodiscard]] eval::RunRecord run(const eval::RunSpec& spec, const crowdwalk::crowd::Crowd& crowd) override {
    sim::Simulation simulation(eval::run_scenario(base_, spec), crowd);
    std::vector<CapturedSolve> pending;
    simulation.controller().observe_solves([&](const crowdwalk::walking::SolveCall& call) {
      pending.push_back(capture(call));
    });
    out_->settings = simulation.controller().controller().solver;
    const sim::RunResult result = simulation.run([&](Index k, const crowdwalk::walking::WalkingMpc&) {
      if (k < target_ && !pending.empty()) {
        out_->before.assign(std::make_move_iterator(pending.end() - 1), std::make_move_iterator(pending.end()));
      } else if (k == target_) {
        out_->solves = std::move(pending);
      }
      pending.clear();
    });
    simulation.controller().observe_solves({});
    if (target_ < static_cast<Index>(result.records.size())) {
      out_->record_iterations = result.records[static_cast<std::size_t>(target_)].iterations;
    }
    return eval::record_of(result.summary);
  }

 private:
  eval::SimRunner inner_;
  sim::Scenario base_;
  Index target_;
  CapturedCycle* out_;
};

CapturedCycle capture_cycle(const std::filesystem::path& dir, const std::string& run_id, Index cycle) {
  const eval::SweepSpec spec = eval::sweep_of_folder(dir);
  const sim::Scenario base = eval::sweep_base_scenario(spec);
  CapturedCycle out;
  (void)eval::replay_run(dir, eval::find_run_index(dir, run_id),
                         [&] { return std::make_unique<CaptureRunner>(base, cycle, out); });
  return out;
}

struct Retimed {
  std::string strategy, run_id, chosen_by;
  Index cycle = 0, solves = 0, iterations = 0, resolved_iterations = 0;
  double sweep_us = 0.0, min_us = 0.0, median_us = 0.0;
  double cpu_min_us = 0.0, cpu_median_us = 0.0;  // the thread's CPU time (no preemption in it)
  bool as_controller = false;  // the re-solves' iterations equal the controller's, solve by solve
};

double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// R re-solves of the cycle, each on a fresh Solver sized for its problems and primed with the
// solve before it (untimed); the time is the cycle's solves summed.
void retime(const CapturedCycle& c, Index repeat, Retimed& out) {
  Index n = 0, m = 0, levels = 0;
  for (const auto* list : {&c.before, &c.solves}) {
    for (const CapturedSolve& s : *list) {
      n = std::max(n, s.hierarchy.num_variables());
      m = std::max(m, s.hierarchy.num_rows());
      levels = std::max(levels, s.hierarchy.num_levels());
    }
  }
  std::vector<double> us, cpu;
  out.solves = static_cast<Index>(c.solves.size());
  out.as_controller = true;
  for (Index r = 0; r < repeat; ++r) {
    lexls::Solver solver(n, m, levels, c.settings);
    for (const CapturedSolve& s : c.before) (void)solve_as_captured(solver, s);
    double total = 0.0, total_cpu = 0.0;
    Index iterations = 0;
    for (const CapturedSolve& s : c.solves) {
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      const lexls::Result& result = solve_as_captured(solver, s);
      total += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      total_cpu += thread_cpu_us() - c0;
      iterations += result.info.iterations;
      out.as_controller = out.as_controller && result.info.iterations == s.iterations;
    }
    us.push_back(total);
    cpu.push_back(total_cpu);
    out.resolved_iterations = iterations;
  }
  out.min_us = quantile(us, 0.0);
  out.median_us = quantile(us, 0.5);
  out.cpu_min_us = quantile(cpu, 0.0);
  out.cpu_median_us = quantile(cpu, 0.5);
}

void write_last_solve(const CapturedCycle& c, const std::filesystem::path& file) {
  if (c.solves.empty()) return;
  const CapturedSolve& s = c.solves.back();
  lexls::LexlsProblem problem;
  problem.hierarchy = s.hierarchy;
  if (s.warm) {
    problem.solution_guess = s.x;
    problem.working_set = s.guess;
  }
  problem.solution = s.solution;
  lexls::write_lexls(file, problem);
}

void report_retimed(const std::string& title, std::vector<Retimed>& rows, Index repeat) {
  std::printf("\n#### %s: the dearest cycles re-timed in isolation (%td re-solves each)\n\n", title.c_str(), repeat);
  std::printf("| strategy | run | cycle | chosen by | solves | iterations | re-solved as the controller | µs in the sweep "
              "| wall µs min | median | CPU µs min | median |\n|---|---|---:|---|---:|---:|---|---:|---:|---:|---:|---:|\n");
  std::sort(rows.begin(), rows.end(), [](const Retimed& a, const Retimed& b) {
    if (a.strategy != b.strategy) return a.strategy < b.strategy;
    return a.min_us > b.min_us;
  });
  for (const Retimed& r : rows) {
    const std::string as = r.as_controller ? "yes" : "no: " + std::to_string(r.resolved_iterations) + " it.";
    std::printf("| %s | %s | %td | %s | %td | %td | %s | %.0f | %.0f | %.0f | %.0f | %.0f |\n", r.strategy.c_str(),
                r.run_id.c_str(), r.cycle, r.chosen_by.c_str(), r.solves, r.iterations, as.c_str(), r.sweep_us, r.min_us,
                r.median_us, r.cpu_min_us, r.cpu_median_us);
  }
  std::printf("\n| strategy | re-timed cycles | max over cycles of the per-cycle min wall µs | its cycle | its iterations "
              "| max of the per-cycle min CPU µs | cycles with min wall > 1 ms | re-solves not as the controller "
              "|\n|---|---:|---:|---|---:|---:|---:|---:|\n");
  std::map<std::string, std::vector<const Retimed*>> by;
  for (const Retimed& r : rows) by[r.strategy].push_back(&r);
  const Retimed* worst_all = nullptr;
  for (auto& [strategy, list] : by) {
    const Retimed* worst = *std::max_element(list.begin(), list.end(),
                                             [](const Retimed* a, const Retimed* b) { return a->min_us < b->min_us; });
    const double cpu = (*std::max_element(list.begin(), list.end(), [](const Retimed* a, const Retimed* b) {
                         return a->cpu_min_us < b->cpu_min_us;
                       }))->cpu_min_us;
    const auto over = std::count_if(list.begin(), list.end(), [](const Retimed* r) { return r->min_us > 1000.0; });
    const auto off = std::count_if(list.begin(), list.end(), [](const Retimed* r) { return !r->as_controller; });
    std::printf("| %s | %zu | **%.0f** | %s %td | %td | %.0f | %td | %td |\n", strategy.c_str(), list.size(),
                worst->min_us, worst->run_id.c_str(), worst->cycle, worst->iterations, cpu, over, off);
    if (worst_all == nullptr || worst->min_us > worst_all->min_us) worst_all = worst;
  }
  if (worst_all != nullptr) {
    std::printf("\nMax over the re-timed cycles of the per-cycle minimum: %.0f µs (%s, run %s, cycle %td, %td "
                "iterations in %td solves).\n",
                worst_all->min_us, worst_all->strategy.c_str(), worst_all->run_id.c_str(), worst_all->cycle,
                worst_all->iterations, worst_all->solves);
  }
}

// The top `k` cycles of each strategy by iterations and by wall time, re-timed.
void retime_dearest(const std::filesystem::path& dir, const std::string& name, Collector& c, std::size_t k,
                    Index repeat) {
  std::vector<Retimed> rows;
  const std::filesystem::path dumps = dir.parent_path() / (name + "-dear");
  std::filesystem::create_directories(dumps);
  for (auto& [strategy, cycles] : c.by_strategy) {
    std::map<std::pair<std::string, Index>, std::string> chosen;  // (run, cycle) -> by what
    for (const bool by_time : {false, true}) {
      std::vector<const Cycle*> order;
      for (const Cycle& y : cycles) order.push_back(&y);
      std::sort(order.begin(), order.end(), [by_time](const Cycle* a, const Cycle* b) {
        const double ka = by_time ? a->solve_us : static_cast<double>(a->iterations);
        const double kb = by_time ? b->solve_us : static_cast<double>(b->iterations);
        if (ka != kb) return ka > kb;
        return std::tie(a->run_id, a->cycle) < std::tie(b->run_id, b->cycle);
      });
      for (std::size_t i = 0; i < std::min(k, order.size()); ++i) {
        std::string& by = chosen[{order[i]->run_id, order[i]->cycle}];
        by += by.empty() ? "" : ", ";
        by += by_time ? "time" : "iterations";
      }
    }
    for (const auto& [key, by] : chosen) {
      const auto it = std::find_if(cycles.begin(), cycles.end(),
                                   [&](const Cycle& y) { return y.run_id == key.first && y.cycle == key.second; });
      const CapturedCycle captured = capture_cycle(dir, key.first, key.second);
      Retimed r;
      r.strategy = strategy;
      r.run_id = key.first;
      r.cycle = key.second;
      r.chosen_by = by;
      r.iterations = it->iterations;
      r.sweep_us = it->solve_us;
      retime(captured, repeat, r);
      r.as_controller = r.as_controller && captured.record_iterations == it->iterations;
      write_last_solve(captured, dumps / (key.first + "-" + std::to_string(key.second) + ".dat"));
      rows.push_back(std::move(r));
    }
  }
  report_retimed(name, rows, repeat);
}

}  // namespace

constexpr const char* kUsage =
    "usage: bench_lexls_sweeps --out DIR [--jobs J] [--top K] [--retime K] [--repeat R] SWEEP.yaml ...\n"
    "       bench_lexls_sweeps --replay SWEEP_DIR RUN_ID (--dump CYCLE FILE | --retime-cycle CYCLE [--repeat R])\n";

int main(int argc, char** argv) {
  std::filesystem::path out, replay_dir, dump_file;
  std::string replay_id;
  Index jobs = 0, dump_cycle = -1, retime_cycle = -1, repeat = 15;
  std::size_t top = 12, retime_top = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--replay" && i + 2 < argc) {
      replay_dir = argv[++i];
      replay_id = argv[++i];
    } else if (a == "--dump" && i + 2 < argc) {
      dump_cycle = std::atol(argv[++i]);
      dump_file = argv[++i];
    } else if ((a == "--out" || a == "--jobs" || a == "--top" || a == "--retime" || a == "--repeat" ||
                a == "--retime-cycle") &&
               i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--out") out = v;
      if (a == "--jobs") jobs = std::atol(v.c_str());
      if (a == "--top") top = static_cast<std::size_t>(std::atol(v.c_str()));
      if (a == "--retime") retime_top = static_cast<std::size_t>(std::atol(v.c_str()));
      if (a == "--repeat") repeat = std::max<Index>(1, std::atol(v.c_str()));
      if (a == "--retime-cycle") retime_cycle = std::atol(v.c_str());
    } else if (!a.empty() && a[0] != '-') {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "%s", kUsage);
      return 2;
    }
  }
  if (!replay_dir.empty() && retime_cycle >= 0) {
    const CapturedCycle captured = capture_cycle(replay_dir, replay_id, retime_cycle);
    if (captured.solves.empty()) {
      std::fprintf(stderr, "bench_lexls_sweeps: run %s: cycle %td solved no hierarchy\n", replay_id.c_str(),
                   retime_cycle);
      return 2;
    }
    Retimed r;
    r.strategy = eval::sweep_of_folder(replay_dir).name;
    r.run_id = replay_id;
    r.cycle = retime_cycle;
    r.chosen_by = "--retime-cycle";
    for (const CapturedSolve& s : captured.solves) r.iterations += s.iterations;
    retime(captured, repeat, r);
    std::vector<Retimed> rows{r};
    report_retimed(r.strategy + ", run " + replay_id, rows, repeat);
    return 0;
  }
  if (!replay_dir.empty()) {
    const eval::SweepSpec spec = eval::sweep_of_folder(replay_dir);
    Collector collector;
    const sim::Scenario base = eval::sweep_base_scenario(spec);
    const Index index = eval::find_run_index(replay_dir, replay_id);
    (void)eval::replay_run(replay_dir, index, [&] {
      return std::make_unique<TailRunner>(base, collector, dump_cycle, dump_file.string());
    });
    report(spec.name + ", run " + replay_id, collector, top);
    return 0;
  }
  if (out.empty() || files.empty()) {
    std::fprintf(stderr, "%s", kUsage);
    return 2;
  }
  for (const std::string& file : files) {
    const eval::SweepSpec spec = eval::load_sweep(file);
    Collector collector;
    const sim::Scenario base = eval::sweep_base_scenario(spec);
    eval::SweepOptions options;
    options.out = out / spec.name;
    options.jobs = jobs;
    if (std::filesystem::exists(options.out)) {
      std::fprintf(stderr, "bench_lexls_sweeps: %s exists: expected a new folder (a resumed sweep misses cycles)\n",
                   options.out.c_str());
      return 2;
    }
    const eval::SweepResult r =
        eval::run_sweep(spec, options, [&] { return std::make_unique<TailRunner>(base, collector); });
    std::fprintf(stderr, "%s: %td runs in %.1f s\n", spec.name.c_str(), r.ran, r.wall_seconds);
    report(spec.name, collector, top);
    if (retime_top > 0) retime_dearest(options.out, spec.name, collector, retime_top, repeat);
    std::fflush(stdout);
  }
  return 0;
}
