#include "crowdwalk/eval/columns.hpp"

#include <nlohmann/json.hpp>

#include "crowdwalk/eval/report.hpp"
#include "crowdwalk/eval/run_row.hpp"
#include "crowdwalk/sim/run_output.hpp"

namespace crowdwalk::eval {
namespace {

nlohmann::ordered_json fields_json(const std::vector<sim::FieldInfo>& fields) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const sim::FieldInfo& f : fields) {
    a.push_back({{"name", f.name},
                 {"type", f.type},
                 {"unit", f.unit},
                 {"kind", f.kind == sim::FieldKind::kTiming ? "timing" : "result"},
                 {"optional", f.optional},
                 {"meaning", f.meaning}});
  }
  return a;
}

}  // namespace

std::string columns_json() {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["runs_csv"] = run_columns();
  std::vector<std::string> settings;
  RunSpec{}.visit([&](const char* name, const auto&) { settings.emplace_back(name); });
  j["settings"] = settings;
  j["run_fields"] = fields_json(sim::RunMetrics::fields());
  j["trace_csv"] = fields_json(sim::trace_columns());
  j["cells_csv"] = cells_columns();
  return j.dump(2) + "\n";
}

std::string run_fields_markdown() {
  std::string md = "| column | type | unit | meaning |\n|---|---|---|---|\n";
  for (const sim::FieldInfo& f : sim::RunMetrics::fields()) {
    md += "| `" + std::string(f.name) + "` | " + f.type + (f.optional ? " or empty" : "") + " | " +
          (*f.unit != '\0' ? std::string(f.unit) : std::string("—")) + " | " + f.meaning +
          (f.kind == sim::FieldKind::kTiming ? " **(timing)**" : "") + " |\n";
  }
  return md;
}

}  // namespace crowdwalk::eval
