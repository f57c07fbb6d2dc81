#include "crowdwalk/sim/run_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <ostream>
#include <sstream>
#include <system_error>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/walking/format.hpp"
#include "settings_json.hpp"

namespace crowdwalk::sim {

using walking::format_number;

const std::string& trace_header() {
  static const std::string header =
      "t,com_x,com_y,com_vx,com_vy,com_ax,com_ay,cop_x,cop_y,foot_x,foot_y,support,status,iterations,"
      "solve_time_us,levels_satisfied,mode,ref_vx,ref_vy,build_time_us,cop_violation,leg_excess";
  return header;
}

void write_trace_csv(std::ostream& out, const std::vector<CycleRecord>& records) {
  out << trace_header() << '\n';
  for (const CycleRecord& r : records) {
    std::string levels;
    for (const auto s : r.level_satisfied) levels.push_back(s != 0 ? 'y' : 'n');
    out << format_number(r.t) << ',' << format_number(r.com.x()) << ',' << format_number(r.com.y()) << ','
        << format_number(r.com_velocity.x()) << ',' << format_number(r.com_velocity.y()) << ','
        << format_number(r.com_acceleration.x()) << ',' << format_number(r.com_acceleration.y()) << ','
        << format_number(r.cop.x()) << ',' << format_number(r.cop.y()) << ',' << format_number(r.foot.x()) << ','
        << format_number(r.foot.y()) << ',' << walking::to_string(r.support) << ','
        << (r.solved ? lexls::to_string(r.status) : std::string_view("none")) << ',' << r.iterations << ','
        << format_number(r.solve_time_us) << ',' << levels << ',' << walking::to_string(r.mode) << ','
        << format_number(r.reference_velocity.x()) << ',' << format_number(r.reference_velocity.y()) << ','
        << format_number(r.build_time_us) << ',' << format_number(r.cop_violation) << ',' << format_number(r.leg_excess)
        << '\n';
  }
}

std::string summary_json(const Scenario& scenario, const RunSummary& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["scenario"] = scenario.source;
  j["outcome"] = std::string(to_string(s.outcome));
  j["end_time"] = s.end_time;
  j["cycles"] = s.cycles;
  j["solves"] = s.solves;
  j["steps"] = s.steps;
  j["solver_not_solved"] = s.solver_not_solved;
  j["level_unsatisfied"] = s.level_unsatisfied;
  j["mean_velocity"] = {
      {"since", scenario.simulation.velocity_average_start}, {"x", s.mean_velocity.x()}, {"y", s.mean_velocity.y()}};
  j["max_cop_violation"] = s.max_cop_violation;
  j["max_leg_excess"] = s.max_leg_excess;
  j["feasibility_tolerance"] = scenario.simulation.feasibility_tolerance;
  j["solve_time_us"] = {{"median", s.solve_time_median_us}, {"p95", s.solve_time_p95_us}, {"max", s.solve_time_max_us}};
  j["cycle_time_us"] = {{"median", s.cycle_time_median_us}};
  j["iterations"] = {{"median", s.iterations_median}, {"max", s.iterations_max}};
  j["settings"] = detail::to_json(scenario);
  return j.dump(2) + "\n";
}

void write_file_atomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path tmp =
      path.parent_path() / ("." + path.filename().string() + ".tmp." + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InvalidInput(path.string() + ": cannot write (" + std::strerror(errno) + ")");
    out << contents;
    out.flush();
    if (!out) {
      std::error_code ignore;
      std::filesystem::remove(tmp, ignore);
      throw InvalidInput(path.string() + ": cannot write (error while writing)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw InvalidInput(path.string() + ": cannot write (" + ec.message() + ")");
  }
}

void write_run(const std::filesystem::path& dir, const Scenario& scenario, const RunResult& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InvalidInput(dir.string() + ": cannot create the output folder (" + ec.message() + ")");
  std::ostringstream trace;
  write_trace_csv(trace, result.records);
  const std::string summary = summary_json(scenario, result.summary);
  write_file_atomically(dir / "trace.csv", trace.str());
  write_file_atomically(dir / "summary.json", summary);
}

}  // namespace crowdwalk::sim
