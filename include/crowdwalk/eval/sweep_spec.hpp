// A sweep file (YAML, doc/eval.md): the grid of strategies × H × R × ṁˣ × M × (‖m̃‖, ‖ṁ̃‖) ×
// error model × d0 × collision d0 × crowd model × sees_robot,
// the number of stored crowds per (M, ṁˣ), the duration and the base seed. Validated whole
// before any run starts.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "crowdwalk/core/types.hpp"
#include "crowdwalk/crowd/crowd_settings.hpp"

namespace crowdwalk::eval {

/// (‖m̃‖ [m], ‖ṁ̃‖ [m/s]): the perception error bounds of eq. (8)–(9).
struct UncertaintyPair {
  double position_error = 0.0;
  double velocity_error = 0.0;
  bool operator==(const UncertaintyPair&) const = default;
};

/// The values of each grid axis, in the order written in the file (the runs' order follows it).
/// Defaults are the paper's Table III, except `strategy`, which a file must give.
struct SweepGrid {
  std::vector<std::string> strategy{};
  std::vector<double> horizon{1.8};      ///< H [s], > 0
  std::vector<double> fov_radius{4.0};   ///< R [m], > 0 (.inf allowed)
  std::vector<double> crowd_speed{0.5};  ///< ṁˣ [m/s], ≥ 0
  std::vector<Index> crowd_size{16};     ///< M ≥ 1
  std::vector<UncertaintyPair> uncertainty{UncertaintyPair{}};
  /// perception.error_model of the runs (crowd::error_model_from_string names).
  std::vector<std::string> error_model{"exact"};
  std::vector<double> d0{0.5};  ///< planning distance of eq. (9) [m], > 0
  /// The collision test's distance (simulation.collision_distance) [m], > 0; empty: each run's d0.
  std::vector<double> collision_d0{};
  /// crowd.model of each run (crowd/crowd_model_settings.hpp; replay is not a sweep value: its
  /// people are not the stored crowd sets) [default: the paper's constant-velocity].
  std::vector<std::string> crowd_model{"constant-velocity"};
  /// crowd.sees_robot of each run (read by the reactive models only).
  std::vector<bool> sees_robot{true};
};

struct SweepSpec {
  std::string name{};         ///< optional label (reports)
  std::string description{};  ///< optional free text
  SweepGrid grid{};
  Index crowds = 100;         ///< crowds per (M, ṁˣ) set, ≥ 1
  double duration = 20.0;     ///< of each run [s], > 0
  std::uint64_t seed = 2016;  ///< base seed: crowd k of every set has seed crowd_set_seed(seed, k)
  /// Generator settings of the crowd sets; size, crowd_speed come from the grid and
  /// min_initial_distance is the largest d0 or collision_d0 of the grid (nobody starts within
  /// any run's d0).
  crowd::CrowdSettings crowd{};
  /// Optional base scenario (robot, controller, simulation settings), as written in the file
  /// (relative to the sweep file's folder), and its text (read by load_sweep; "" when none).
  std::string scenario_path{};
  std::string scenario_text{};

  std::string source{};  ///< where it was read from (messages)
  std::string text{};    ///< the file's text, as read

  /// Number of runs: the product of the grid's sizes × crowds.
  [[nodiscard]] Index num_runs() const;
  /// The generator settings of the (M, ṁˣ) set.
  [[nodiscard]] crowd::CrowdSettings crowd_settings(Index crowd_size, double crowd_speed) const;
  /// The sweep hash: SHA-256 of the sweep text, or, with a base scenario, SHA-256 of
  /// "<SHA-256 of the sweep text>\n<SHA-256 of the scenario text>\n". Shards of one sweep share it.
  [[nodiscard]] std::string hash() const;
};

/// The grid keys, in the order of the runs' loops (outermost first); crowd_index is innermost.
[[nodiscard]] const std::vector<std::string>& grid_keys();

/// Parses a sweep file's text. Every error is crowdwalk::InvalidInput naming the item:
/// "<source>: unknown key 'grid.horizons' (expected one of: …)", "<source>: grid.strategy:
/// expected a non-empty list, got an empty list", "<source>: grid.horizon[1]: expected a number
/// > 0, got -1", "<source>: grid.fov_radius: expected distinct values, got 4 twice", …
/// `scenario_text` is left empty (load_sweep reads it).
[[nodiscard]] SweepSpec parse_sweep(std::string_view text, std::string_view source);
/// Reads and parses a file, and the base scenario it names (relative to the file's folder).
/// Throws crowdwalk::InvalidInput "<path>: cannot read" when unreadable.
[[nodiscard]] SweepSpec load_sweep(const std::filesystem::path& path);

}  // namespace crowdwalk::eval
