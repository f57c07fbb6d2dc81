#include "crowdwalk/eval/manifest.hpp"

#include "crowdwalk/core/files.hpp"
#include "crowdwalk/eval/sha256.hpp"
#include "crowdwalk/eval/run_row.hpp"

#include <nlohmann/json.hpp>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/eval/journal.hpp"

namespace crowdwalk::eval {

std::string Manifest::to_json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  j["format"] = "crowdwalk-sweep-manifest";
  j["format_version"] = 1;
  j["program_version"] = program_version;
  j["runner"] = runner;
  j["sweep_hash"] = sweep_hash;
  j["sweep"] = {{"source", sweep_source}, {"sha256", sweep_sha256}, {"text", sweep_text}};
  j["scenario"] = {{"path", scenario_path}, {"sha256", scenario_sha256}, {"text", scenario_text}};
  j["total_runs"] = total_runs;
  j["shard"] = {{"index", shard.index}, {"count", shard.count}, {"runs", shard_runs}};
  j["merged_from"] = merged_from;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& f : crowd_files) files.push_back({{"file", f.file}, {"sha256", f.sha256}});
  j["crowd_files"] = files;
  j["complete"] = complete;
  j["runs_csv_sha256"] = runs_sha256;
  j["execution"] = {{"jobs", jobs}, {"wall_seconds", wall_seconds}};
  return j.dump(2) + "\n";
}

Manifest Manifest::from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(source + ": expected a JSON manifest, got invalid JSON (" + e.what() + ")");
  }
  if (!j.is_object() || j.value("format", std::string()) != "crowdwalk-sweep-manifest") {
    throw InvalidInput(source + ": expected a crowdwalk sweep manifest (\"format\": \"crowdwalk-sweep-manifest\")");
  }
  if (j.value("format_version", 0) != 1) {
    throw InvalidInput(source + ": format_version: expected 1, got " + j.value("format_version", nlohmann::json()).dump());
  }
  Manifest m;
  try {
    m.program_version = j.at("program_version").get<std::string>();
    m.runner = j.value("runner", std::string());  // absent in manifests written before it was recorded
    m.sweep_hash = j.at("sweep_hash").get<std::string>();
    m.sweep_source = j.at("sweep").at("source").get<std::string>();
    m.sweep_sha256 = j.at("sweep").at("sha256").get<std::string>();
    m.sweep_text = j.at("sweep").at("text").get<std::string>();
    m.scenario_path = j.at("scenario").at("path").get<std::string>();
    m.scenario_sha256 = j.at("scenario").at("sha256").get<std::string>();
    m.scenario_text = j.at("scenario").at("text").get<std::string>();
    m.total_runs = j.at("total_runs").get<Index>();
    m.shard.index = j.at("shard").at("index").get<Index>();
    m.shard.count = j.at("shard").at("count").get<Index>();
    m.shard_runs = j.at("shard").at("runs").get<Index>();
    m.merged_from = j.at("merged_from").get<std::vector<std::string>>();
    for (const auto& f : j.at("crowd_files")) {
      m.crowd_files.push_back({f.at("file").get<std::string>(), f.at("sha256").get<std::string>()});
    }
    m.complete = j.at("complete").get<bool>();
    m.runs_sha256 = j.at("runs_csv_sha256").get<std::string>();
    m.jobs = j.at("execution").at("jobs").get<Index>();
    m.wall_seconds = j.at("execution").at("wall_seconds").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(source + ": expected every key of a sweep manifest (" + e.what() + ")");
  }
  if (m.shard.count < 1 || m.shard.index < 0 || m.shard.index >= m.shard.count) {
    throw InvalidInput(source + ": shard: expected index in [0, count), got " + std::to_string(m.shard.index) + "/" +
                       std::to_string(m.shard.count));
  }
  return m;
}

std::vector<RunRow> read_recorded_runs(const std::filesystem::path& dir, const Manifest& manifest) {
  const std::filesystem::path csv = dir / "runs.csv";
  if (!manifest.complete) {
    throw InvalidInput(csv.string() + ": expected a complete sweep (manifest.json says it is not): finish the sweep "
                       "first (run its sweep command again)");
  }
  const std::string text = read_file(csv, "the runs.csv of a complete sweep");
  const std::string hash = sha256_hex(text);
  if (hash != manifest.runs_sha256) {
    throw InvalidInput(csv.string() + ": expected the runs.csv recorded in manifest.json (sha256 " +
                       manifest.runs_sha256 + "), got sha256 " + hash + " (edited since the sweep wrote it?)");
  }
  std::vector<RunRow> rows = parse_runs_csv(text, csv.string());
  if (static_cast<Index>(rows.size()) != manifest.shard_runs) {
    throw InvalidInput(csv.string() + ": expected " + std::to_string(manifest.shard_runs) +
                       " rows (manifest.json), got " + std::to_string(rows.size()));
  }
  return rows;
}

Manifest read_manifest(const std::filesystem::path& dir) {
  const auto path = dir / "manifest.json";
  return Manifest::from_json(read_file(path, "a sweep manifest (manifest.json)"), path.string());
}

}  // namespace crowdwalk::eval
