// Timing of the lexicographic solver: the paper's MPC sequence (cold and warm-started), random
// conflicting hierarchies of the paper's size, and the walking-MPC file shipped with LexLS.
//
// Two ways to run it (doc/benchmarks.md):
//   bench_lexls [Google Benchmark flags]        one benchmark iteration = one solve; the
//                                               workload's files are solved in turn; counters
//                                               give the mean solver iterations (active-set
//                                               changes) and factorization updates per solve
//   bench_lexls --report [--repetitions=20] [--report-json=FILE]
//                                               a plain std::chrono pass outside Google
//                                               Benchmark: per-file times, then median / p95
//                                               over the files, printed as a Markdown table,
//                                               then issue 20's table against LexLS's figures
//   bench_lexls --passes=N --workload=GROUP/FAMILY/MODE
//                                               N untimed passes over one workload on one
//                                               Solver, as the benchmark solves it; prints the
//                                               solves, the iterations and a hash of every
//                                               answer's bits (x, the level violations): the
//                                               run to count instructions of under callgrind
//                                               (doc/benchmarks.md §1.7), and a bitwise
//                                               comparison of two builds
// Extra flags for all: --random-problems=K (default 20), --seed=S (default 2016).
// Shared data: $CROWDWALK_SHARED_DIR if set, else the folder configured by CMake.
//
// All data (files read, cold solutions, shifted warm starts) are built before any timing.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "crowdwalk/core/random.hpp"
#include "crowdwalk/core/types.hpp"
#include "crowdwalk/lexls/hierarchy.hpp"
#include "crowdwalk/lexls/io.hpp"
#include "crowdwalk/lexls/result.hpp"
#include "crowdwalk/lexls/solver.hpp"

namespace {

using crowdwalk::Index;
using crowdwalk::Random;
using crowdwalk::Vector;
using crowdwalk::lexls::Hierarchy;
using crowdwalk::lexls::Result;
using crowdwalk::lexls::RowState;
using crowdwalk::lexls::Solver;
using crowdwalk::lexls::WarmStart;

// ------------------------------------------------------------------------------- options

struct Options {
  bool report = false;
  int repetitions = 20;          // --report: passes over each workload
  std::string report_json;       // --report: also write the raw numbers here
  Index random_problems = 20;    // random conflicting hierarchies
  std::uint64_t seed = 2016;     // their seed (problem k uses derive_seed(seed, k))
  int passes = 0;                // --passes: untimed passes over --workload (0: off)
  std::string workload;          // --workload: GROUP/FAMILY/MODE, a name of all_workload_keys()
};
Options g_options;

std::filesystem::path shared_dir() {
  if (const char* env = std::getenv("CROWDWALK_SHARED_DIR"); env != nullptr && *env != '\0') return env;
  return CROWDWALK_SHARED_DIR;
}

// ------------------------------------------------------------------------------- workloads

/// One solve of a workload: a hierarchy, cold or warm-started.
struct Solve {
  const Hierarchy* hierarchy = nullptr;
  bool warm = false;
  bool forget = false;                 // warm, on a Solver that forgot what it kept (reset())
  Vector x;                            // warm start x (n), when warm
  std::vector<RowState> working_set;   // warm start guess (m) or empty
  const Result* reference = nullptr;   // the cold solution of the same hierarchy (a check)
  std::string label;                   // file name or "seed k"
};

/// A named list of solves; `error` is set (and `solves` empty) when its data is absent.
struct Workload {
  std::string group;   // "mpc-sequence", "random", "lexls-88"
  std::string family;  // "relaxed-all", ...
  std::string mode;    // "cold", "warm_x", ...
  std::vector<Solve> solves;
  std::string error;
  [[nodiscard]] std::string name() const { return group + "/" + family + "/" + mode; }
};

/// Problems of one family with their cold solutions (computed once, untimed).
struct Problems {
  std::vector<Hierarchy> hierarchies;
  std::vector<std::string> labels;
  std::vector<Result> cold;                                    // cold solution of each
  std::vector<std::optional<crowdwalk::lexls::LexlsProblem>> files;  // as read (lexls-88 only)
  std::string error;
};

/// A solver sized for the largest of the given hierarchies (so that no solve allocates).
Solver solver_for(std::span<const Hierarchy* const> hierarchies) {
  Index n = 1, m = 1, levels = 1;
  for (const Hierarchy* h : hierarchies) {
    n = std::max(n, h->num_variables());
    m = std::max(m, h->num_rows());
    levels = std::max(levels, h->num_levels());
  }
  return Solver(n, m, levels);
}

void solve_cold_all(Problems& p) {
  std::vector<const Hierarchy*> all;
  for (const auto& h : p.hierarchies) all.push_back(&h);
  Solver solver = solver_for(all);
  p.cold.reserve(p.hierarchies.size());
  for (const auto& h : p.hierarchies) {
    solver.reset();
    p.cold.push_back(solver.solve(h));
  }
}

// ---- (a) the MPC sequence

constexpr Index kSamples = 18;  // N: jerks per axis in the sequence files
constexpr int kCycles = 40;

/// Reads <family>-000.dat ... <family>-039.dat.
Problems load_sequence(const std::string& family) {
  Problems p;
  const auto dir = shared_dir() / "data" / "mpc-sequence";
  try {
    for (int c = 0; c < kCycles; ++c) {
      char name[64];
      std::snprintf(name, sizeof name, "%s-%03d.dat", family.c_str(), c);
      const auto path = dir / name;
      if (!std::filesystem::exists(path)) {
        p.error = "shared data data/mpc-sequence/" + std::string(name) + " not found under " + shared_dir().string() +
                  " (set CROWDWALK_SHARED_DIR to the folder holding data/)";
        p.hierarchies.clear();
        return p;
      }
      auto file = crowdwalk::lexls::read_lexls(path);
      if (file.hierarchy.num_variables() < 2 * kSamples || (file.hierarchy.num_variables() - 2 * kSamples) % 2 != 0) {
        p.error = path.string() + ": expected 36 jerks + 2m footstep coordinates, got " +
                  std::to_string(file.hierarchy.num_variables()) + " variables";
        p.hierarchies.clear();
        return p;
      }
      p.hierarchies.push_back(std::move(file.hierarchy));
      p.labels.emplace_back(name);
    }
  } catch (const std::exception& e) {
    p.error = e.what();
    p.hierarchies.clear();
    return p;
  }
  solve_cold_all(p);
  return p;
}

/// x of cycle c−1 moved on by one sample for cycle c (n_new variables): each jerk block
/// (x then y, N each) shifted left by one sample repeating the last; footsteps (m x's then m
/// y's) copied as far as the counts match, zero beyond.
Vector shift_x(const Vector& prev, Index n_new) {
  const Index m_prev = (prev.size() - 2 * kSamples) / 2;
  const Index m_new = (n_new - 2 * kSamples) / 2;
  Vector x = Vector::Zero(n_new);
  for (Index b = 0; b < 2; ++b) {
    const Index o = b * kSamples;
    for (Index i = 0; i + 1 < kSamples; ++i) x[o + i] = prev[o + i + 1];
    x[o + kSamples - 1] = prev[o + kSamples - 1];
  }
  const Index common = std::min(m_prev, m_new);
  for (Index j = 0; j < common; ++j) {
    x[2 * kSamples + j] = prev[2 * kSamples + j];
    x[2 * kSamples + m_new + j] = prev[2 * kSamples + m_prev + j];
  }
  return x;
}

/// Working-set guess for `h`: level L takes the states of level source[L] of the previous
/// cycle (row by row) when the two levels have the same number of rows, else all inactive;
/// source[L] < 0 means inactive.
std::vector<RowState> map_working_set(const Hierarchy& prev_h, std::span<const RowState> prev_ws,
                                      const Hierarchy& h, std::span<const Index> source) {
  std::vector<RowState> ws(static_cast<std::size_t>(h.num_rows()), RowState::kInactive);
  for (Index L = 0; L < h.num_levels(); ++L) {
    const Index s = source[static_cast<std::size_t>(L)];
    if (s < 0 || s >= prev_h.num_levels() || prev_h.level_size(s) != h.level_size(L)) continue;
    for (Index r = 0; r < h.level_size(L); ++r) {
      ws[static_cast<std::size_t>(h.level_begin(L) + r)] = prev_ws[static_cast<std::size_t>(prev_h.level_begin(s) + r)];
    }
  }
  return ws;
}

/// Source levels of the shifted guess (see map_working_set), by family; empty: x only.
///   relaxed-all (P = 20: {F_i, C_i} for i = 1..18, S_N, O): sample level i ← sample level i+1,
///     the last sample level inactive, S_N and O ← themselves.
///   relaxed-collisions (P = 21: F, C_1..C_18, S_N, O): F ← F, C_i ← C_{i+1}, C_18 inactive,
///     S_N and O ← themselves.
///   emergency-stop: x only.
std::vector<Index> shift_sources(const std::string& family, Index levels) {
  std::vector<Index> src(static_cast<std::size_t>(levels), -1);
  const Index last_sample = levels - 3;  // index of the last per-sample level
  if (family == "relaxed-all") {
    for (Index L = 0; L < last_sample; ++L) src[static_cast<std::size_t>(L)] = L + 1;
  } else if (family == "relaxed-collisions") {
    src[0] = 0;
    for (Index L = 1; L < last_sample; ++L) src[static_cast<std::size_t>(L)] = L + 1;
  } else {
    return {};
  }
  src[static_cast<std::size_t>(levels - 2)] = levels - 2;
  src[static_cast<std::size_t>(levels - 1)] = levels - 1;
  return src;
}

/// The sample a row belongs to: the last jerk sample it touches (the largest jerk column with a
/// nonzero coefficient, modulo N, over the x and y blocks), −1 for a row without jerks.
Index row_sample(const Hierarchy& h, Index r) {
  Index sample = -1;
  for (Index c = 0; c < 2 * kSamples; ++c) {
    if (h.A(r, c) != 0.0) sample = std::max(sample, c % kSamples);
  }
  return sample;
}

/// Source levels of the sample-shifted guess (map_working_set_by_sample), by family: as
/// shift_sources, except that F and the emergency stop's levels take their own previous states
/// (shifted by sample inside the level) and the last sample level its own (the last sample
/// repeated, as in shift_x).
std::vector<Index> sample_sources(const std::string& family, Index levels) {
  std::vector<Index> src(static_cast<std::size_t>(levels));
  for (Index L = 0; L < levels; ++L) src[static_cast<std::size_t>(L)] = L;
  const Index last_sample = levels - 3;
  if (family == "relaxed-all") {
    for (Index L = 0; L < last_sample; ++L) src[static_cast<std::size_t>(L)] = L + 1;
  } else if (family == "relaxed-collisions") {
    for (Index L = 1; L < last_sample; ++L) src[static_cast<std::size_t>(L)] = L + 1;
  }
  return src;
}

/// Working-set guess for `h`, shifted by one sample row by row: row r of level L, of sample s
/// (row_sample) and rank j among the rows of L with sample s, takes the state of the row of
/// rank j among the previous cycle's rows of level source[L] with sample s + 1 (s itself at the
/// last sample and for rows without jerks); inactive when there is no such row. This is what
/// the controller does with its row keys (block, absolute sample, local index), recovered from
/// the coefficients since the files carry no keys.
std::vector<RowState> map_working_set_by_sample(const Hierarchy& prev_h, std::span<const RowState> prev_ws,
                                                const Hierarchy& h, std::span<const Index> source) {
  // prev_rows[(level, sample + 1)] = the previous cycle's rows of that level and sample, in order.
  std::map<std::pair<Index, Index>, std::vector<Index>> prev_rows;
  for (Index L = 0; L < prev_h.num_levels(); ++L) {
    for (Index r = prev_h.level_begin(L); r < prev_h.level_end(L); ++r) prev_rows[{L, row_sample(prev_h, r)}].push_back(r);
  }
  std::vector<RowState> ws(static_cast<std::size_t>(h.num_rows()), RowState::kInactive);
  for (Index L = 0; L < h.num_levels(); ++L) {
    const Index src = source[static_cast<std::size_t>(L)];
    if (src < 0 || src >= prev_h.num_levels()) continue;
    std::map<Index, Index> rank;  // sample → rows of this level seen so far
    for (Index r = h.level_begin(L); r < h.level_end(L); ++r) {
      const Index sample = row_sample(h, r);
      const Index j = rank[sample]++;
      const Index from = sample < 0 ? sample : std::min(sample + 1, kSamples - 1);
      const auto it = prev_rows.find({src, from});
      if (it == prev_rows.end() || j >= static_cast<Index>(it->second.size())) continue;
      ws[static_cast<std::size_t>(r)] = prev_ws[static_cast<std::size_t>(it->second[static_cast<std::size_t>(j)])];
    }
  }
  return ws;
}

/// The first sample at which each footstep variable of `h` appears (the smallest row_sample over
/// the rows with jerks that have a nonzero coefficient in its x column), −1 if none.
std::vector<Index> footstep_first_samples(const Hierarchy& h) {
  const Index m = (h.num_variables() - 2 * kSamples) / 2;
  std::vector<Index> first(static_cast<std::size_t>(m), -1);
  for (Index r = 0; r < h.num_rows(); ++r) {
    const Index sample = row_sample(h, r);
    if (sample < 0) continue;
    for (Index j = 0; j < m; ++j) {
      if (h.A(r, 2 * kSamples + j) == 0.0) continue;
      Index& f = first[static_cast<std::size_t>(j)];
      if (f < 0 || sample < f) f = sample;
    }
  }
  return first;
}

/// As shift_x, but each footstep of cycle c takes the position of the footstep of cycle c−1 that
/// starts one sample later in that cycle's horizon (the same step, matched by its absolute first
/// sample, as the controller matches them); a footstep with no match (a step just entering the
/// horizon) takes the last footstep of cycle c−1 that has one, the nearest known place.
Vector shift_x_by_step(const Vector& prev, const Hierarchy& prev_h, const Hierarchy& h) {
  Vector x = shift_x(prev, h.num_variables());
  const Index m_prev = (prev.size() - 2 * kSamples) / 2;
  const Index m_new = (h.num_variables() - 2 * kSamples) / 2;
  const std::vector<Index> first_prev = footstep_first_samples(prev_h);
  const std::vector<Index> first_new = footstep_first_samples(h);
  for (Index j = 0; j < m_new; ++j) {
    Index source = m_prev - 1;
    for (Index i = 0; i < m_prev; ++i) {
      if (first_new[static_cast<std::size_t>(j)] >= 0 &&
          first_prev[static_cast<std::size_t>(i)] == first_new[static_cast<std::size_t>(j)] + 1) {
        source = i;
        break;
      }
    }
    if (source < 0) continue;
    x[2 * kSamples + j] = prev[2 * kSamples + source];
    x[2 * kSamples + m_new + j] = prev[2 * kSamples + m_prev + source];
  }
  return x;
}

// ---- (b) random conflicting hierarchies of the paper's size

/// Seeded generator of conflicting hierarchies: n = 40 variables, 530 rows, 20 levels.
///   level 0 (70 rows): box rows |x_i| ≤ 3 (simple bounds) and 30 general inequalities, all
///     satisfied at a target t_0 (|t_0,i| ≤ 2.5): a feasible first level;
///   levels 1..18 (22 rows each): general inequalities satisfied, with slack, at the level's
///     own target t_j; the targets differ from level to level, so each level conflicts with
///     the optimum of the levels above;
///   level 19 (64 rows): objective-like equalities, 40 rows x_i = t_19,i scaled by 0.1 and
///     24 general equalities a·x = a·t_19.
/// General rows: 3..12 nonzeros at random columns, normal entries, unit norm. Inequality rows
/// of levels 0..18: 40 % two-sided [a·t − s₁, a·t + s₂], 27.5 % lower-only, 27.5 % upper-only,
/// 5 % equalities a·x = a·t; slacks s ~ U(0.3, 2.5). Targets t_j ~ N(0, 0.6²) per component.
struct ConflictSpec {
  Index variables = 40;
  Index first_level_general = 30;
  Index middle_levels = 18;
  Index middle_rows = 22;
  Index last_identity = 40;
  Index last_general = 24;
  double box = 3.0;
  double target_sigma = 0.6;
  double slack_lo = 0.3, slack_hi = 2.5;
  double p_two_sided = 0.40, p_lower = 0.275, p_upper = 0.275;  // rest: equality
  Index min_nonzeros = 3, max_nonzeros = 12;
  double last_identity_weight = 0.1;
};

Index uniform_index(Random& rng, Index lo, Index hi) {  // in [lo, hi]
  const auto k = lo + static_cast<Index>(rng.uniform() * static_cast<double>(hi - lo + 1));
  return std::min(k, hi);
}

Vector sparse_unit_row(Random& rng, const ConflictSpec& spec, std::vector<Index>& perm) {
  const Index n = spec.variables;
  const Index nz = uniform_index(rng, spec.min_nonzeros, std::min(spec.max_nonzeros, n));
  for (Index i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = i;
  Vector a = Vector::Zero(n);
  for (Index k = 0; k < nz; ++k) {  // partial Fisher-Yates: nz distinct columns
    const Index j = uniform_index(rng, k, n - 1);
    std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(j)]);
    a[perm[static_cast<std::size_t>(k)]] = rng.normal();
  }
  const double norm = a.norm();
  if (norm > 0.0) a /= norm;
  return a;
}

Vector random_target(Random& rng, const ConflictSpec& spec, double clamp) {
  Vector t(spec.variables);
  for (Index i = 0; i < t.size(); ++i) t[i] = std::clamp(rng.normal(0.0, spec.target_sigma), -clamp, clamp);
  return t;
}

void set_inequality_row(Hierarchy& h, Index row, Random& rng, const ConflictSpec& spec, const Vector& target,
                        std::vector<Index>& perm) {
  const Vector a = sparse_unit_row(rng, spec, perm);
  const double at = a.dot(target);
  const double s1 = rng.uniform(spec.slack_lo, spec.slack_hi);
  const double s2 = rng.uniform(spec.slack_lo, spec.slack_hi);
  const double u = rng.uniform();
  const double inf = crowdwalk::kInfinity;
  if (u < spec.p_two_sided) {
    h.set_row(row, a, at - s1, at + s2);
  } else if (u < spec.p_two_sided + spec.p_lower) {
    h.set_row(row, a, at - s1, inf);
  } else if (u < spec.p_two_sided + spec.p_lower + spec.p_upper) {
    h.set_row(row, a, -inf, at + s2);
  } else {
    h.set_row(row, a, at, at);
  }
}

Hierarchy conflicting_hierarchy(Random& rng, const ConflictSpec& spec = {}) {
  const Index n = spec.variables;
  std::vector<Index> sizes;
  sizes.push_back(n + spec.first_level_general);
  for (Index j = 0; j < spec.middle_levels; ++j) sizes.push_back(spec.middle_rows);
  sizes.push_back(spec.last_identity + spec.last_general);
  Hierarchy h(n, sizes);
  std::vector<Index> perm(static_cast<std::size_t>(n));

  // Level 0: box and general rows, all satisfied at t_0.
  const Vector t0 = random_target(rng, spec, spec.box - 0.5);
  Index row = 0;
  for (Index i = 0; i < n; ++i, ++row) {
    Vector e = Vector::Zero(n);
    e[i] = 1.0;
    h.set_row(row, e, -spec.box, spec.box);
  }
  for (Index k = 0; k < spec.first_level_general; ++k, ++row) set_inequality_row(h, row, rng, spec, t0, perm);
  // Levels 1..18: each satisfied at its own target.
  for (Index j = 0; j < spec.middle_levels; ++j) {
    const Vector t = random_target(rng, spec, spec.box);
    for (Index k = 0; k < spec.middle_rows; ++k, ++row) set_inequality_row(h, row, rng, spec, t, perm);
  }
  // Last level: objective-like equalities.
  const Vector t = random_target(rng, spec, spec.box);
  for (Index i = 0; i < spec.last_identity; ++i, ++row) {
    Vector e = Vector::Zero(n);
    e[i] = spec.last_identity_weight;
    h.set_row(row, e, spec.last_identity_weight * t[i], spec.last_identity_weight * t[i]);
  }
  for (Index k = 0; k < spec.last_general; ++k, ++row) {
    const Vector a = sparse_unit_row(rng, spec, perm);
    h.set_row(row, a, a.dot(t), a.dot(t));
  }
  h.validate();
  return h;
}

Problems make_random() {
  Problems p;
  for (Index k = 0; k < g_options.random_problems; ++k) {
    Random rng(crowdwalk::derive_seed(g_options.seed, static_cast<std::uint64_t>(k)));
    p.hierarchies.push_back(conflicting_hierarchy(rng));
    p.labels.push_back("seed " + std::to_string(g_options.seed) + " problem " + std::to_string(k));
  }
  solve_cold_all(p);
  return p;
}

// ---- (c) the LexLS walking-MPC file

Problems load_lexls88() {
  Problems p;
  const auto path = shared_dir() / "data" / "lexls" / "walking_mpc_88vars_5levels.dat";
  if (!std::filesystem::exists(path)) {
    p.error = "shared data data/lexls/walking_mpc_88vars_5levels.dat not found under " + shared_dir().string() +
              " (set CROWDWALK_SHARED_DIR to the folder holding data/)";
    return p;
  }
  try {
    auto file = crowdwalk::lexls::read_lexls(path);
    p.hierarchies.push_back(file.hierarchy);
    p.files.emplace_back(std::move(file));
    p.labels.emplace_back("walking_mpc_88vars_5levels.dat");
  } catch (const std::exception& e) {
    p.error = e.what();
    p.hierarchies.clear();
    return p;
  }
  solve_cold_all(p);
  return p;
}

// ---- the workload table (built on first use, kept for the whole run)

const std::vector<std::string> kFamilies = {"emergency-stop", "relaxed-collisions", "relaxed-all"};

std::map<std::string, Problems>& problem_cache() {
  static std::map<std::string, Problems> cache;
  return cache;
}

const Problems& problems(const std::string& key) {
  auto& cache = problem_cache();
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Problems p = key == "random" ? make_random() : key == "lexls-88" ? load_lexls88() : load_sequence(key);
  return cache.emplace(key, std::move(p)).first->second;
}

Solve cold_solve(const Problems& p, std::size_t i) {
  Solve s;
  s.hierarchy = &p.hierarchies[i];
  s.reference = &p.cold[i];
  s.label = p.labels[i];
  return s;
}

Workload build_workload(const std::string& group, const std::string& family, const std::string& mode) {
  Workload w{group, family, mode, {}, {}};
  const Problems& p = problems(group == "mpc-sequence" ? family : group);
  if (!p.error.empty()) {
    w.error = p.error;
    return w;
  }
  const std::size_t count = p.hierarchies.size();
  if (mode == "cold") {
    for (std::size_t i = 0; i < count; ++i) w.solves.push_back(cold_solve(p, i));
  } else if (mode == "warm_self") {
    for (std::size_t i = 0; i < count; ++i) {
      Solve s = cold_solve(p, i);
      s.warm = true;
      s.x = p.cold[i].x;
      s.working_set = p.cold[i].working_set;
      w.solves.push_back(std::move(s));
    }
  } else if (mode == "warm_file" || mode == "warm_file_fresh") {
    // lexls-88: the file's own #SolGuess and working set; solved again and again on one Solver
    // (warm_file: the factor of G and the seeding's joins are kept from the solve before, as for
    // a problem solved again), or each time on a Solver that has forgotten them (warm_file_fresh:
    // reset() first, as for a new problem; LexLS's warm start factors once).
    const auto& file = *p.files.at(0);
    Solve s = cold_solve(p, 0);
    s.warm = true;
    s.forget = mode == "warm_file_fresh";
    s.x = file.solution_guess.value_or(Vector::Zero(file.hierarchy.num_variables()));
    s.working_set = file.working_set;
    w.solves.push_back(std::move(s));
  } else if (mode == "warm_sample") {
    // Cycle c from cycle c−1's (cold) solution, the working set shifted by sample row by row.
    for (std::size_t c = 1; c < count; ++c) {
      Solve s = cold_solve(p, c);
      s.warm = true;
      s.x = shift_x_by_step(p.cold[c - 1].x, p.hierarchies[c - 1], p.hierarchies[c]);
      s.working_set = map_working_set_by_sample(p.hierarchies[c - 1], p.cold[c - 1].working_set, p.hierarchies[c],
                                                sample_sources(family, p.hierarchies[c].num_levels()));
      w.solves.push_back(std::move(s));
    }
  } else if (mode == "warm_x" || mode == "warm_shifted" || mode == "warm_shifted_noF") {
    // Cycle c from cycle c−1's (cold) solution: cycles 1..39, 39 solves.
    for (std::size_t c = 1; c < count; ++c) {
      Solve s = cold_solve(p, c);
      s.warm = true;
      s.x = shift_x(p.cold[c - 1].x, p.hierarchies[c].num_variables());
      if (mode != "warm_x") {
        auto src = shift_sources(family, p.hierarchies[c].num_levels());
        if (mode == "warm_shifted_noF" && !src.empty()) src[0] = -1;  // diagnostic: no guess for F
        if (!src.empty()) s.working_set = map_working_set(p.hierarchies[c - 1], p.cold[c - 1].working_set, p.hierarchies[c], src);
      }
      w.solves.push_back(std::move(s));
    }
  }
  if (w.solves.empty() && w.error.empty()) w.error = "no solves in workload " + w.name();
  return w;
}

struct WorkloadKey {
  std::string group, family, mode;
};

std::vector<WorkloadKey> all_workload_keys() {
  std::vector<WorkloadKey> keys;
  for (const auto& f : kFamilies) {
    for (const char* m : {"cold", "warm_x", "warm_shifted", "warm_sample", "warm_self"}) keys.push_back({"mpc-sequence", f, m});
    if (f == "relaxed-collisions") keys.push_back({"mpc-sequence", f, "warm_shifted_noF"});
  }
  keys.push_back({"random", "conflicting-40x530x20", "cold"});
  keys.push_back({"lexls-88", "walking_mpc_88vars_5levels", "cold"});
  keys.push_back({"lexls-88", "walking_mpc_88vars_5levels", "warm_self"});
  keys.push_back({"lexls-88", "walking_mpc_88vars_5levels", "warm_file"});
  keys.push_back({"lexls-88", "walking_mpc_88vars_5levels", "warm_file_fresh"});
  return keys;
}

const Workload& workload(const WorkloadKey& key) {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  const std::string name = key.group + "/" + key.family + "/" + key.mode;
  auto& slot = cache[name];
  if (!slot) slot = std::make_unique<Workload>(build_workload(key.group, key.family, key.mode));
  return *slot;
}

Solver sized_solver(const Workload& w) {
  std::vector<const Hierarchy*> all;
  for (const auto& solve : w.solves) all.push_back(solve.hierarchy);
  return solver_for(all);
}

/// One solve as timed in both modes: cold = reset() then solve.
inline const Result& run_one(Solver& solver, const Solve& s) {
  if (!s.warm) {
    solver.reset();
    return solver.solve(*s.hierarchy);
  }
  if (s.forget) solver.reset();
  const WarmStart warm{s.x, s.working_set};
  return solver.solve(*s.hierarchy, warm);
}

// ------------------------------------------------------------------------------- Google Benchmark

void bm_workload(benchmark::State& state, WorkloadKey key) {
  const Workload& w = workload(key);
  if (!w.error.empty()) {
    state.SkipWithError(w.error.c_str());
    return;
  }
  Solver solver = sized_solver(w);
  std::size_t i = 0;
  double iterations = 0.0, updates = 0.0, failures = 0.0;
  for (auto _ : state) {
    const Result& r = run_one(solver, w.solves[i]);
    benchmark::DoNotOptimize(&r);
    benchmark::ClobberMemory();
    iterations += static_cast<double>(r.info.iterations);
    updates += static_cast<double>(r.info.factorization_updates);
    failures += r.is_success() ? 0.0 : 1.0;
    if (++i == w.solves.size()) i = 0;
  }
  state.counters["solver_iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
  state.counters["fact_updates"] = benchmark::Counter(updates, benchmark::Counter::kAvgIterations);
  state.counters["failures"] = benchmark::Counter(failures);
  state.counters["files"] = benchmark::Counter(static_cast<double>(w.solves.size()));
  state.SetLabel(std::to_string(w.solves.size()) + " problems");
}

void register_benchmarks() {
  for (const auto& key : all_workload_keys()) {
    const std::string name = key.group + "/" + key.family + "/" + key.mode;
    benchmark::RegisterBenchmark(name.c_str(), bm_workload, key)->Unit(benchmark::kMicrosecond);
  }
}

// ------------------------------------------------------------------------------- --report

double quantile(std::vector<double> v, double q) {  // linear interpolation (numpy's default)
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Same optimum as the cold solve, level by level (relative 1e-6 of max(1, ‖v_j‖²) + 1e-9).
bool same_optimum(const Result& a, const Result& b) {
  if (a.level_violation_sq.size() != b.level_violation_sq.size()) return false;
  for (Index j = 0; j < a.level_violation_sq.size(); ++j) {
    const double x = a.level_violation_sq[j], y = b.level_violation_sq[j];
    if (std::abs(x - y) > 1e-6 * std::max({1.0, std::abs(x), std::abs(y)}) + 1e-9) return false;
  }
  return true;
}

/// CPU time of the calling thread [µs]: unlike wall time, it does not count the time the
/// thread waits while other processes run on the shared machine.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

struct Row {
  std::string name, group, family, mode, error;
  std::vector<std::string> labels;
  std::vector<double> time_us;      // per solve: median over the repetitions
  std::vector<double> time_min_us;  // per solve: minimum over the repetitions
  std::vector<double> cpu_us;       // per solve: median thread CPU time over the repetitions
  std::vector<double> iterations, updates, active_rows, violated_rows, levels_with_freedom;
  Index n_min = 0, n_max = 0, m_min = 0, m_max = 0, p_min = 0, p_max = 0;
  Index failures = 0, mismatches = 0;
};

Row measure(const Workload& w, int repetitions) {
  Row row;
  row.name = w.name();
  row.group = w.group;
  row.family = w.family;
  row.mode = w.mode;
  row.error = w.error;
  if (!w.error.empty()) return row;
  Solver solver = sized_solver(w);
  const std::size_t count = w.solves.size();
  std::vector<std::vector<double>> times(count), cpu_times(count);
  row.n_min = row.m_min = row.p_min = std::numeric_limits<Index>::max();
  // One untimed pass: counters, correctness, sizes (and warm caches).
  for (std::size_t i = 0; i < count; ++i) {
    const Solve& s = w.solves[i];
    const Result& r = run_one(solver, s);
    row.labels.push_back(s.label);
    row.iterations.push_back(static_cast<double>(r.info.iterations));
    row.updates.push_back(static_cast<double>(r.info.factorization_updates));
    row.levels_with_freedom.push_back(static_cast<double>(r.info.levels_with_freedom));
    Index active = 0, violated = 0;
    for (std::size_t k = 0; k < r.working_set.size(); ++k) {
      if (r.working_set[k] != RowState::kInactive) ++active;
      const auto ki = static_cast<Index>(k);
      if (std::abs(r.violation[ki]) > 1e-9 * std::max(1.0, s.hierarchy->A.row(ki).norm())) ++violated;
    }
    row.active_rows.push_back(static_cast<double>(active));
    row.violated_rows.push_back(static_cast<double>(violated));
    if (!r.is_success()) ++row.failures;
    if (s.reference != nullptr && !same_optimum(r, *s.reference)) ++row.mismatches;
    const Hierarchy& h = *s.hierarchy;
    row.n_min = std::min(row.n_min, h.num_variables());
    row.n_max = std::max(row.n_max, h.num_variables());
    row.m_min = std::min(row.m_min, h.num_rows());
    row.m_max = std::max(row.m_max, h.num_rows());
    row.p_min = std::min(row.p_min, h.num_levels());
    row.p_max = std::max(row.p_max, h.num_levels());
  }
  for (int rep = 0; rep < repetitions; ++rep) {
    for (std::size_t i = 0; i < count; ++i) {
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      const Result& r = run_one(solver, w.solves[i]);
      const auto t1 = std::chrono::steady_clock::now();
      const double c1 = thread_cpu_us();
      benchmark::DoNotOptimize(&r);
      times[i].push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      cpu_times[i].push_back(c1 - c0);
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    row.time_us.push_back(quantile(times[i], 0.5));
    row.time_min_us.push_back(*std::min_element(times[i].begin(), times[i].end()));
    row.cpu_us.push_back(quantile(cpu_times[i], 0.5));
  }
  return row;
}

std::string fmt(double v, int digits = 1) {
  if (std::isnan(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

void print_json_array(std::ostream& out, const std::vector<double>& v) {
  out << '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    out << (i ? "," : "") << buf;
  }
  out << ']';
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "\"";
}

void write_json(const std::string& path, const std::vector<Row>& rows, int repetitions) {
  std::ofstream out(path);
  if (!out) {
    std::cerr << "bench_lexls: cannot write " << path << "\n";
    std::exit(2);
  }
  out << "{\"repetitions\":" << repetitions << ",\"random_problems\":" << g_options.random_problems
      << ",\"seed\":" << g_options.seed << ",\"shared_dir\":" << json_string(shared_dir().string()) << ",\"rows\":[\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    out << (k ? ",\n" : "") << "{\"name\":" << json_string(r.name) << ",\"group\":" << json_string(r.group)
        << ",\"family\":" << json_string(r.family) << ",\"mode\":" << json_string(r.mode)
        << ",\"error\":" << json_string(r.error) << ",\"n\":[" << r.n_min << "," << r.n_max << "],\"m\":[" << r.m_min
        << "," << r.m_max << "],\"levels\":[" << r.p_min << "," << r.p_max << "],\"failures\":" << r.failures
        << ",\"mismatches\":" << r.mismatches << ",\"labels\":[";
    for (std::size_t i = 0; i < r.labels.size(); ++i) out << (i ? "," : "") << json_string(r.labels[i]);
    out << "]";
    const std::pair<const char*, const std::vector<double>*> arrays[] = {
        {"time_us", &r.time_us},         {"time_min_us", &r.time_min_us},   {"cpu_us", &r.cpu_us},
        {"iterations", &r.iterations},
        {"fact_updates", &r.updates},    {"active_rows", &r.active_rows},   {"violated_rows", &r.violated_rows},
        {"levels_with_freedom", &r.levels_with_freedom}};
    for (const auto& [key, v] : arrays) {
      out << ",\"" << key << "\":";
      print_json_array(out, *v);
    }
    out << "}";
  }
  out << "\n]}\n";
}

// LexLS's published figures (doc/benchmarks.md §1.4; LexLS is not built here): cold and warm
// medians in µs, 0 where there is none.
struct LexlsReference {
  const char* cold_row;  // the report row of our cold solve
  const char* warm_row;  // and of our warm solve, or nullptr
  double cold_us, warm_us;
  const char* source;
};
constexpr LexlsReference kLexlsReferences[] = {
    {"mpc-sequence/emergency-stop/cold", "mpc-sequence/emergency-stop/warm_sample", 1800.0, 210.0,
     "sequence README; warm: drifting sequence, solver-notes.md"},
    {"mpc-sequence/relaxed-collisions/cold", "mpc-sequence/relaxed-collisions/warm_sample", 3700.0, 210.0,
     "sequence README; warm: drifting sequence, solver-notes.md"},
    {"mpc-sequence/relaxed-all/cold", "mpc-sequence/relaxed-all/warm_sample", 8600.0, 210.0,
     "sequence README; warm: drifting sequence, solver-notes.md"},
    {"random/conflicting-40x530x20/cold", nullptr, 60000.0, 0.0, "solver-notes.md (~60 ms)"},
    {"lexls-88/walking_mpc_88vars_5levels/cold", "lexls-88/walking_mpc_88vars_5levels/warm_file", 4800.0, 400.0,
     "issue 20 (side by side, loaded machine)"},
    {"lexls-88/walking_mpc_88vars_5levels/cold", "lexls-88/walking_mpc_88vars_5levels/warm_file_fresh", 4800.0, 400.0,
     "issue 20 (side by side, loaded machine)"},
};

// Issue 20's table: our medians (this run) against LexLS's published figures.
void print_lexls_table(const std::vector<Row>& rows) {
  auto find = [&](const char* name) -> const Row* {
    if (name == nullptr) return nullptr;
    for (const Row& r : rows) {
      if (r.name == name && r.error.empty() && !r.time_us.empty()) return &r;
    }
    return nullptr;
  };
  std::cout << "\nAgainst LexLS (its figures are published ones, doc/benchmarks.md §1.4, not measured in this run):\n\n"
            << "| workload | cold µs | cold iter. | LexLS cold µs | × LexLS cold | warm | warm µs | warm iter. | "
               "LexLS warm µs | × LexLS warm | LexLS source |\n"
            << "|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---|\n";
  for (const LexlsReference& ref : kLexlsReferences) {
    const Row* cold = find(ref.cold_row);
    const Row* warm = find(ref.warm_row);
    if (cold == nullptr) continue;
    const std::string& name = cold->family;  // not the group: benchmarks/ab.sh greps the rows above by it
    const double cold_us = quantile(cold->time_us, 0.5);
    std::cout << "| " << name << " | " << fmt(cold_us) << " | " << fmt(quantile(cold->iterations, 0.5), 0) << " | "
              << fmt(ref.cold_us, 0) << " | " << fmt(ref.cold_us / cold_us) << "× | ";
    if (warm != nullptr && ref.warm_us > 0.0) {
      const double warm_us = quantile(warm->time_us, 0.5);
      std::cout << warm->mode << " | " << fmt(warm_us) << " | " << fmt(quantile(warm->iterations, 0.5), 0) << " | "
                << fmt(ref.warm_us, 0) << " | " << fmt(ref.warm_us / warm_us) << "× | ";
    } else {
      std::cout << "– | | | | | ";
    }
    std::cout << ref.source << " |\n";
  }
}

int run_report() {
  std::vector<Row> rows;
  for (const auto& key : all_workload_keys()) rows.push_back(measure(workload(key), g_options.repetitions));
  std::cout << "Per-solve wall time: median over " << g_options.repetitions
            << " repetitions of each problem, then median / p95 / max over the problems.\n\n"
            << "| workload | problems | median µs | p95 µs | max µs | median CPU µs | median iter | p95 iter | "
               "median updates | failures | ≠ cold optimum |\n"
            << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      std::cout << "| " << r.name << " | skipped: " << r.error << " ||||||||||\n";
      continue;
    }
    std::cout << "| " << r.name << " | " << r.time_us.size() << " | " << fmt(quantile(r.time_us, 0.5)) << " | "
              << fmt(quantile(r.time_us, 0.95)) << " | " << fmt(quantile(r.time_us, 1.0)) << " | "
              << fmt(quantile(r.cpu_us, 0.5)) << " | "
              << fmt(quantile(r.iterations, 0.5), 0) << " | " << fmt(quantile(r.iterations, 0.95), 1) << " | "
              << fmt(quantile(r.updates, 0.5), 0) << " | " << r.failures << " | " << r.mismatches << " |\n";
  }
  print_lexls_table(rows);
  if (!g_options.report_json.empty()) write_json(g_options.report_json, rows, g_options.repetitions);
  return 0;
}

// --passes=N --workload=NAME: N passes over the workload's solves on one Solver (run_one, as
// bm_workload solves them), untimed; the answers' bits hashed (FNV-1a over x and the level
// violations, in solve order). Exit code 2 when the name is not a workload.
int run_passes() {
  for (const auto& key : all_workload_keys()) {
    if (key.group + "/" + key.family + "/" + key.mode != g_options.workload) continue;
    const Workload& w = workload(key);
    if (!w.error.empty()) {
      std::cerr << "bench_lexls: " << g_options.workload << ": " << w.error << "\n";
      return 2;
    }
    Solver solver = sized_solver(w);
    std::uint64_t hash = 1469598103934665603ULL, iterations = 0, failures = 0;
    const auto mix = [&](const Vector& v) {
      for (Index q = 0; q < v.size(); ++q) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v[q], sizeof bits);
        hash = (hash ^ bits) * 1099511628211ULL;
      }
    };
    for (int pass = 0; pass < g_options.passes; ++pass) {
      for (const Solve& s : w.solves) {
        const Result& r = run_one(solver, s);
        iterations += static_cast<std::uint64_t>(r.info.iterations);
        failures += r.is_success() ? 0 : 1;
        mix(r.x);
        mix(r.level_violation_sq);
      }
    }
    std::printf("%s: %d passes, %zu solves, %llu iterations, %llu failures, answers hash %016llx\n",
                g_options.workload.c_str(), g_options.passes, w.solves.size() * static_cast<std::size_t>(g_options.passes),
                static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(failures),
                static_cast<unsigned long long>(hash));
    return 0;
  }
  std::cerr << "bench_lexls: --workload: expected one of the workload names (bench_lexls --benchmark_list_tests), got '"
            << g_options.workload << "'\n";
  return 2;
}

bool parse_own_flag(std::string_view arg) {
  auto value = [&](std::string_view flag) -> std::optional<std::string> {
    if (arg.substr(0, flag.size()) == flag && arg.size() > flag.size() && arg[flag.size()] == '=') {
      return std::string(arg.substr(flag.size() + 1));
    }
    return std::nullopt;
  };
  auto number = [&](std::string_view flag, const std::string& text) -> long long {
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || v < 0) {
      std::cerr << "bench_lexls: " << flag << ": expected a non-negative integer, got '" << text << "'\n";
      std::exit(2);
    }
    return v;
  };
  if (arg == "--report") {
    g_options.report = true;
  } else if (auto v = value("--repetitions")) {
    g_options.repetitions = static_cast<int>(std::max(1LL, number("--repetitions", *v)));
  } else if (auto v2 = value("--report-json")) {
    g_options.report = true;
    g_options.report_json = *v2;
  } else if (auto v3 = value("--random-problems")) {
    g_options.random_problems = static_cast<Index>(std::max(1LL, number("--random-problems", *v3)));
  } else if (auto v4 = value("--seed")) {
    g_options.seed = static_cast<std::uint64_t>(number("--seed", *v4));
  } else if (auto v5 = value("--passes")) {
    g_options.passes = static_cast<int>(std::max(1LL, number("--passes", *v5)));
  } else if (auto v6 = value("--workload")) {
    g_options.workload = *v6;
  } else {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // Our flags first; the rest go to Google Benchmark.
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!parse_own_flag(argv[i])) rest.push_back(argv[i]);
  }
  if (g_options.report) return run_report();
  if (g_options.passes > 0 || !g_options.workload.empty()) {
    if (g_options.passes == 0 || g_options.workload.empty()) {
      std::cerr << "bench_lexls: --passes=N and --workload=NAME go together\n";
      return 2;
    }
    return run_passes();
  }
  int rest_argc = static_cast<int>(rest.size());
  register_benchmarks();
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
