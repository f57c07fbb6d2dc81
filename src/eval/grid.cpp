#include "crowdwalk/eval/grid.hpp"

#include <stdexcept>
#include <unordered_set>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd_set.hpp"
#include "text.hpp"

namespace crowdwalk::eval {

std::string crowd_set_folder(const CrowdSetKey& key) {
  return "crowds/size-" + std::to_string(key.crowd_size) + "_speed-" + text::number(key.crowd_speed);
}

std::vector<PlannedRun> expand_grid(const SweepSpec& spec) {
  const SweepGrid& g = spec.grid;
  std::vector<std::uint64_t> crowd_seeds;
  for (Index k = 0; k < spec.crowds; ++k) crowd_seeds.push_back(crowd::crowd_set_seed(spec.seed, k));
  std::vector<PlannedRun> runs;
  runs.reserve(static_cast<std::size_t>(spec.num_runs()));
  for (const auto& strategy : g.strategy) {
    for (const double horizon : g.horizon) {
      for (const double fov : g.fov_radius) {
        for (const double speed : g.crowd_speed) {
          for (const Index size : g.crowd_size) {
            for (const auto& u : g.uncertainty) {
              for (const auto& model : g.error_model) {
              for (const double d0 : g.d0) {
              // No collision_d0 axis: the collision test uses each run's d0.
              const std::vector<double> collision = g.collision_d0.empty() ? std::vector<double>{d0} : g.collision_d0;
              for (const double collision_d0 : collision) {
              for (const std::string& crowd_model : g.crowd_model) {
              for (const bool sees_robot : g.sees_robot) {
                for (Index k = 0; k < spec.crowds; ++k) {
                  PlannedRun r;
                  r.index = static_cast<Index>(runs.size());
                  r.spec.strategy = strategy;
                  r.spec.horizon = horizon;
                  r.spec.fov_radius = fov;
                  r.spec.crowd_speed = speed;
                  r.spec.crowd_size = size;
                  r.spec.position_error = u.position_error;
                  r.spec.velocity_error = u.velocity_error;
                  r.spec.error_model = model;
                  r.spec.d0 = d0;
                  r.spec.collision_d0 = collision_d0;
                  r.spec.crowd_model = crowd_model;
                  r.spec.sees_robot = sees_robot;
                  r.spec.crowd_index = k;
                  r.spec.crowd_seed = crowd_seeds[static_cast<std::size_t>(k)];
                  r.spec.run_seed = run_seed_for_crowd(r.spec.crowd_seed);
                  r.spec.duration = spec.duration;
                  r.id = run_id(r.spec);
                  runs.push_back(std::move(r));
                }
              }
              }
              }
              }
              }
            }
          }
        }
      }
    }
  }
  std::unordered_set<std::string> ids;
  for (const auto& r : runs) {
    if (!ids.insert(r.id).second) throw std::logic_error("expand_grid: two runs share the id " + r.id);
  }
  return runs;
}

std::vector<CrowdSetKey> crowd_sets(const SweepSpec& spec) {
  std::vector<CrowdSetKey> sets;
  for (const double speed : spec.grid.crowd_speed) {
    for (const Index size : spec.grid.crowd_size) sets.push_back({size, speed});
  }
  return sets;
}

Shard parse_shard(std::string_view s) {
  const auto fail = [&] { throw InvalidInput("--shard: expected i/n with 0 <= i < n, got '" + std::string(s) + "'"); };
  const std::size_t slash = s.find('/');
  if (slash == std::string_view::npos) fail();
  const auto i = text::parse_index(s.substr(0, slash));
  const auto n = text::parse_index(s.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n) fail();
  return Shard{*i, *n};
}

std::string to_string(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

}  // namespace crowdwalk::eval
