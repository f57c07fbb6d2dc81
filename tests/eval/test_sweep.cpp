// The sweep machinery with the fake runner (a deterministic function of the run's settings and
// crowd): identical rows for the same cell, replay, resume after an interruption (stop, throw,
// torn journal line), shards merged equal the unsharded sweep, and the refusals.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "crowdwalk/core/files.hpp"
#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd_io.hpp"
#include "crowdwalk/crowd/crowd_set.hpp"
#include "crowdwalk/eval/fake_runner.hpp"
#include "crowdwalk/eval/journal.hpp"
#include "crowdwalk/eval/manifest.hpp"
#include "crowdwalk/eval/merge.hpp"
#include "crowdwalk/eval/sha256.hpp"
#include "crowdwalk/eval/sweep.hpp"

namespace crowdwalk::eval {
namespace {

std::string read_file_text(const std::filesystem::path& path) { return read_file(path, "a test file"); }

namespace fs = std::filesystem;

const char* const kSweep = R"(name: test sweep
seed: 5
crowds: 4
duration: 3
grid:
  strategy: [emergency-stop, relaxed-all]
  fov_radius: [2, 4]
  crowd_speed: [0.5, 1.5]
  uncertainty: [[0, 0], [0.15, 0.05]]
)";  // 2 × 2 × 2 × 2 × 4 = 64 runs

RunnerFactory fake_factory() {
  return [] { return std::make_unique<FakeRunner>(); };
}

/// A fake runner that throws from its sweep-wide call number `throw_at` on (a killed process runs
/// nothing more; every thread's next run throws, so exactly `throw_at` runs finish).
class ThrowingRunner final : public Runner {
 public:
  ThrowingRunner(std::atomic<int>& calls, int throw_at) : calls_(calls), throw_at_(throw_at) {}
  void check(const RunSpec& spec) const override { fake_.check(spec); }
  std::string_view name() const override { return "fake"; }
  RunRecord run(const RunSpec& spec, const crowd::Crowd& crowd) override {
    if (calls_.fetch_add(1) >= throw_at_) throw std::runtime_error("killed");
    return fake_.run(spec, crowd);
  }

 private:
  std::atomic<int>& calls_;
  int throw_at_;
  FakeRunner fake_;
};

class Sweep : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(CROWDWALK_BINARY_DIR) / "test_eval_scratch" /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_);
    spec_ = parse_sweep(kSweep, "test.yaml");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(root_);
  }

  SweepResult run(const std::string& name, SweepOptions options = {}, const RunnerFactory& factory = fake_factory()) {
    options.out = root_ / name;
    if (options.jobs == 0) options.jobs = 2;
    return run_sweep(spec_, options, factory);
  }
  std::string text(const std::string& relative) const { return read_file_text(root_ / relative); }

  fs::path root_;
  SweepSpec spec_;
};

TEST_F(Sweep, WritesRowsCrowdsAndManifest) {
  const SweepResult r = run("a");
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.total, 64);
  EXPECT_EQ(r.ran, 64);
  const auto rows = read_runs_csv(root_ / "a/runs.csv");
  ASSERT_EQ(rows.size(), 64u);
  const auto planned = expand_grid(spec_);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].run_index, static_cast<Index>(i));
    EXPECT_EQ(rows[i].run_id, planned[i].id);
    EXPECT_EQ(rows[i].spec, planned[i].spec);
  }
  // The fake runner's outcomes vary (the test would not see a mix-up otherwise).
  std::set<Outcome> outcomes;
  for (const auto& row : rows) outcomes.insert(row.record.outcome);
  EXPECT_EQ(outcomes.size(), 3u);
  // The crowds: generated once from the seeds and stored, as crowd::generate_crowd_set makes them.
  const auto stored = crowd::load_crowd_set(root_ / "a/crowds/size-16_speed-1.5");
  EXPECT_EQ(stored, crowd::generate_crowd_set(spec_.crowd_settings(16, 1.5), 5, 4));
  // The manifest: the sweep text and its hash, every crowd file's hash, runs.csv's hash.
  const Manifest m = read_manifest(root_ / "a");
  EXPECT_EQ(m.sweep_text, kSweep);
  EXPECT_EQ(m.sweep_sha256, sha256_hex(kSweep));
  EXPECT_EQ(m.sweep_hash, spec_.hash());
  EXPECT_TRUE(m.complete);
  EXPECT_EQ(m.total_runs, 64);
  EXPECT_EQ(m.shard, (Shard{0, 1}));
  EXPECT_EQ(m.runs_sha256, sha256_file_hex(root_ / "a/runs.csv"));
  ASSERT_EQ(m.crowd_files.size(), 8u);
  EXPECT_EQ(m.crowd_files[0].file, "crowds/size-16_speed-0.5/crowd-000.csv");
  for (const auto& f : m.crowd_files) EXPECT_EQ(f.sha256, sha256_file_hex(root_ / "a" / f.file));
  EXPECT_FALSE(m.program_version.empty());
  // The manifest reads back as written.
  EXPECT_EQ(Manifest::from_json(m.to_json(), "m").to_json(), m.to_json());
}

TEST_F(Sweep, SameCellTwiceGivesIdenticalRowsWhateverTheThreads) {
  SweepOptions one;
  one.jobs = 1;
  SweepOptions three;
  three.jobs = 3;
  run("a", one);
  run("b", three);
  EXPECT_EQ(text("a/runs.csv"), text("b/runs.csv"));
  EXPECT_EQ(read_manifest(root_ / "a").crowd_files, read_manifest(root_ / "b").crowd_files);
}

TEST_F(Sweep, OneRunnerPerThread) {
  std::mutex mutex;
  std::set<std::thread::id> threads;
  int made = 0;
  struct Recording final : Runner {
    std::mutex* mutex = nullptr;
    std::set<std::thread::id>* threads = nullptr;
    std::optional<std::thread::id> owner;
    FakeRunner fake;
    void check(const RunSpec&) const override {}
    std::string_view name() const override { return "fake"; }
    RunRecord run(const RunSpec& spec, const crowd::Crowd& crowd) override {
      if (!owner) owner = std::this_thread::get_id();
      EXPECT_EQ(*owner, std::this_thread::get_id()) << "a runner was shared between threads";
      {
        const std::lock_guard<std::mutex> g(*mutex);
        threads->insert(std::this_thread::get_id());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return fake.run(spec, crowd);
    }
  };
  SweepOptions options;
  options.jobs = 3;
  const SweepResult r = run("a", options, [&] {
    ++made;
    auto runner = std::make_unique<Recording>();
    runner->mutex = &mutex;
    runner->threads = &threads;
    return runner;
  });
  EXPECT_EQ(made, 3);
  EXPECT_EQ(r.jobs, 3);
  EXPECT_LE(threads.size(), 3u);
}

TEST_F(Sweep, ReplayedRunEqualsTheRowTheSweepWrote) {
  run("a");
  const auto rows = read_runs_csv(root_ / "a/runs.csv");
  for (const Index i : {0, 17, 42, 63}) {
    const RunRow replayed = replay_run(root_ / "a", i, fake_factory());
    EXPECT_EQ(replayed, rows[static_cast<std::size_t>(i)]);
    EXPECT_EQ(find_run_index(root_ / "a", rows[static_cast<std::size_t>(i)].run_id), i);
  }
  EXPECT_THROW((void)replay_run(root_ / "a", 64, fake_factory()), InvalidInput);
  EXPECT_THROW((void)find_run_index(root_ / "a", "0123456789abcdef"), InvalidInput);
}

TEST_F(Sweep, StoppedSweepResumesToTheSameRunsCsv) {
  run("whole");
  SweepOptions partial;
  partial.max_runs = 10;
  const SweepResult first = run("resumed", partial);
  EXPECT_FALSE(first.complete);
  EXPECT_EQ(first.done, 10);
  EXPECT_FALSE(fs::exists(root_ / "resumed/runs.csv"));
  EXPECT_FALSE(read_manifest(root_ / "resumed").complete);
  // A stop request (SIGINT in the program) during the second invocation.
  std::atomic<bool> stop{false};
  SweepOptions stopping;
  stopping.stop = &stop;
  stopping.on_progress = [&](const SweepProgress& p) {
    EXPECT_GT(p.eta_s, -1.0);
    if (p.done_now >= 7) stop = true;
  };
  const SweepResult second = run("resumed", stopping);
  EXPECT_FALSE(second.complete);
  EXPECT_EQ(second.resumed, 10);
  EXPECT_GE(second.ran, 7);
  EXPECT_LT(second.done, 64);
  // The rest, without redoing anything.
  const SweepResult third = run("resumed");
  EXPECT_TRUE(third.complete);
  EXPECT_EQ(third.resumed, second.done);
  EXPECT_EQ(third.ran, 64 - second.done);
  EXPECT_EQ(text("resumed/runs.csv"), text("whole/runs.csv"));
  EXPECT_EQ(read_manifest(root_ / "resumed").runs_sha256, read_manifest(root_ / "whole").runs_sha256);
  // Running a complete sweep again redoes nothing and rewrites the same runs.csv.
  const SweepResult again = run("resumed");
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(text("resumed/runs.csv"), text("whole/runs.csv"));
}

TEST_F(Sweep, KilledSweepResumesToTheSameRunsCsv) {
  run("whole");
  std::atomic<int> calls{0};
  const RunnerFactory killing = [&] { return std::make_unique<ThrowingRunner>(calls, 23); };
  EXPECT_THROW(run("killed", {}, killing), std::runtime_error);
  const std::string journal = text("killed/journal.csv");
  const auto lines = std::count(journal.begin(), journal.end(), '\n');
  EXPECT_EQ(lines, 1 + 23);  // the header and the 23 runs before the kill
  const SweepResult r = run("killed");
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.resumed + r.ran, 64);
  EXPECT_EQ(text("killed/runs.csv"), text("whole/runs.csv"));
}

TEST_F(Sweep, TornLastJournalLineIsDropped) {
  run("whole");
  SweepOptions partial;
  partial.max_runs = 9;
  run("torn", partial);
  const auto rows = read_runs_csv(root_ / "whole/runs.csv");
  {
    // Half of a row, no newline: a write cut short by a crash.
    std::ofstream out(root_ / "torn/journal.csv", std::ios::app | std::ios::binary);
    const std::string line = format_run_row(rows[40]);
    out << line.substr(0, line.size() / 2);
  }
  const SweepResult r = run("torn");
  EXPECT_TRUE(r.dropped_torn_line);
  EXPECT_EQ(r.resumed, 9);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(text("torn/runs.csv"), text("whole/runs.csv"));
  // The journal holds every row once, and no fragment.
  EXPECT_EQ(Journal(root_ / "torn/journal.csv").contents().rows.size(), 64u);
}

TEST_F(Sweep, GarbageLastLineIsDroppedButAMiddleOneIsRefused) {
  SweepOptions partial;
  partial.max_runs = 5;
  run("a", partial);
  {
    std::ofstream out(root_ / "a/journal.csv", std::ios::app | std::ios::binary);
    out << "3,zzz\n";
  }
  const fs::path journal = root_ / "a/journal.csv";
  {
    const Journal j(journal);
    EXPECT_TRUE(j.contents().dropped_torn_line);
    EXPECT_EQ(j.contents().rows.size(), 5u);
  }
  // Now a bad line followed by good ones: corruption, not an interruption.
  std::string data = read_file_text(journal);
  const std::size_t second_row = data.find('\n', data.find('\n') + 1) + 1;
  data.insert(second_row, "3,zzz\n");
  std::ofstream(journal, std::ios::binary | std::ios::trunc) << data;
  try {
    run("a");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), journal.string() + ":3: expected " + std::to_string(run_columns().size()) +
                                          " comma-separated fields (the runs.csv columns), got 2");
  }
}

TEST_F(Sweep, TwoShardsMergedEqualTheUnshardedSweep) {
  run("whole");
  SweepOptions s0;
  s0.shard = {0, 2};
  SweepOptions s1;
  s1.shard = {1, 2};
  EXPECT_EQ(run("shard0", s0).total, 32);
  run("shard1", s1);
  for (const auto& row : read_runs_csv(root_ / "shard1/runs.csv")) EXPECT_EQ(row.run_index % 2, 1);
  const MergeResult m = merge_sweeps({root_ / "shard1", root_ / "shard0"}, root_ / "merged");
  EXPECT_EQ(m.shards, 2);
  EXPECT_EQ(m.runs, 64);
  EXPECT_EQ(text("merged/runs.csv"), text("whole/runs.csv"));
  Manifest merged = read_manifest(root_ / "merged");
  Manifest whole = read_manifest(root_ / "whole");
  EXPECT_EQ(merged.merged_from.size(), 2u);
  merged.merged_from.clear();
  merged.jobs = whole.jobs;
  merged.wall_seconds = whole.wall_seconds;
  EXPECT_EQ(merged.to_json(), whole.to_json());
  EXPECT_EQ(crowd::load_crowd_set(root_ / "merged/crowds/size-16_speed-0.5"),
            crowd::load_crowd_set(root_ / "whole/crowds/size-16_speed-0.5"));
  // The merged folder is a sweep folder: a run replays from it.
  EXPECT_EQ(replay_run(root_ / "merged", 5, fake_factory()), read_runs_csv(root_ / "whole/runs.csv")[5]);
}

TEST_F(Sweep, MergeRefusesShardsThatDoNotBelongTogether) {
  SweepOptions s0;
  s0.shard = {0, 2};
  SweepOptions s1;
  s1.shard = {1, 2};
  run("shard0", s0);
  run("shard1", s1);
  const auto error_of = [&](const std::vector<fs::path>& dirs, const std::string& out) {
    try {
      (void)merge_sweeps(dirs, root_ / out);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // Another sweep (another seed): refused by its sweep hash.
  spec_ = parse_sweep(std::string(kSweep) + "# another\n", "other.yaml");
  SweepOptions o1;
  o1.shard = {1, 2};
  run("other1", o1);
  const std::string other = error_of({root_ / "shard0", root_ / "other1"}, "m1");
  EXPECT_EQ(other.find((root_ / "other1").string() + ": holds another sweep than " + (root_ / "shard0").string()), 0u)
      << other;
  EXPECT_FALSE(fs::exists(root_ / "m1"));
  EXPECT_EQ(error_of({root_ / "shard0", root_ / "shard0"}, "m2"),
            (root_ / "shard0").string() + ": holds shard 0/2, given already as " + (root_ / "shard0").string());
  EXPECT_EQ(error_of({root_ / "shard1"}, "m3"), "merge: expected all 2 shards, got 1 (shard 0/2 is missing)");
  // An unfinished shard.
  spec_ = parse_sweep(kSweep, "test.yaml");
  SweepOptions partial;
  partial.shard = {1, 2};
  partial.max_runs = 3;
  run("partial1", partial);
  EXPECT_EQ(error_of({root_ / "shard0", root_ / "partial1"}, "m4"),
            (root_ / "partial1").string() + ": shard 1/2 is not complete (run its sweep command again to finish it)");
  // Another split.
  SweepOptions third;
  third.shard = {1, 3};
  run("third1", third);
  EXPECT_EQ(error_of({root_ / "shard0", root_ / "third1"}, "m5"),
            (root_ / "third1").string() + ": holds shard 1/3, " + (root_ / "shard0").string() +
                " shard 0/2 (expected shards of one split)");
  // A runs.csv edited after the shard finished.
  fs::copy(root_ / "shard1", root_ / "edited1", fs::copy_options::recursive);
  {
    std::ofstream out(root_ / "edited1/runs.csv", std::ios::app);
    out << "\n";
  }
  EXPECT_EQ(error_of({root_ / "shard0", root_ / "edited1"}, "m6").find((root_ / "edited1/runs.csv").string() +
                                                                       ": expected the runs.csv recorded in manifest.json"),
            0u);
  // An output folder that holds a sweep already.
  EXPECT_EQ(error_of({root_ / "shard0", root_ / "shard1"}, "shard0"),
            (root_ / "shard0").string() + ": holds a sweep already: use another --out folder");
}

TEST_F(Sweep, RefusesAFolderOfAnotherSweepOrShard) {
  SweepOptions partial;
  partial.max_runs = 2;
  run("a", partial);
  const auto error_of = [&](SweepOptions options) {
    try {
      run("a", options);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  SweepOptions other_shard;
  other_shard.shard = {1, 2};
  EXPECT_EQ(error_of(other_shard),
            (root_ / "a").string() + ": holds shard 0/1 of this sweep, not 1/2: use another --out folder");
  const std::string hash = spec_.hash();
  spec_ = parse_sweep(std::string(kSweep) + "description: another sweep\n", "other.yaml");
  EXPECT_EQ(error_of({}), (root_ / "a").string() + ": holds another sweep (" + (root_ / "a/manifest.json").string() +
                              ": sweep hash " + hash + " of test.yaml; other.yaml has " + spec_.hash() +
                              "): use another --out folder");
  // A folder with other files and no manifest.
  fs::create_directories(root_ / "b");
  std::ofstream(root_ / "b/notes.txt") << "mine\n";
  EXPECT_EQ(error_of({}).find((root_ / "a").string()), 0u);
  try {
    SweepOptions o;
    o.out = root_ / "b";
    run_sweep(spec_, o, fake_factory());
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), (root_ / "b").string() +
                                         ": expected a new or empty folder for a new sweep, got a folder holding "
                                         "'notes.txt' and no manifest.json");
  }
}

TEST_F(Sweep, EditedCrowdFileIsRefusedOnResume) {
  SweepOptions partial;
  partial.max_runs = 2;
  run("a", partial);
  const fs::path file = root_ / "a/crowds/size-16_speed-0.5/crowd-001.csv";
  crowd::Crowd c = crowd::load_crowd(file);
  c.people[0].position.x() += 0.25;
  c.origin.reset();
  crowd::save_crowd(file, c);
  EXPECT_THROW(run("a"), InvalidInput);
}

TEST_F(Sweep, ImpossibleRunIsRefusedBeforeAnyRunStarts) {
  struct Picky final : Runner {
    std::string_view name() const override { return "fake"; }
    void check(const RunSpec& spec) const override {
      require(spec.fov_radius != 4.0 || spec.strategy != "relaxed-all", "fov_radius: expected anything but 4");
    }
    RunRecord run(const RunSpec&, const crowd::Crowd&) override {
      ADD_FAILURE() << "a run started";
      return {};
    }
  };
  try {
    run("a", {}, [] { return std::make_unique<Picky>(); });
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("test.yaml: run 48 (", 0), 0u) << message;
    EXPECT_NE(message.find("strategy=relaxed-all;horizon=1.8;fov_radius=4;"), std::string::npos) << message;
    EXPECT_NE(message.find("): fov_radius: expected anything but 4"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(root_ / "a"));
}

// A grid cell whose crowds cannot be drawn (too many people for the archetype's region) is refused
// with the sweep file and the crowd set, before the sweep's folder is made.
TEST_F(Sweep, UndrawableCrowdIsRefusedBeforeTheFolderIsMade) {
  spec_ = parse_sweep(R"(name: dense
seed: 5
crowds: 2
duration: 3
grid:
  strategy: [emergency-stop]
  crowd_size: [200]
  crowd_archetype: [frontal-approach]
)",
                      "dense.yaml");
  try {
    run("a");
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("dense.yaml: the crowds of crowds/frontal-approach_size-200_speed-0.5: generate_crowd: "
                            "archetype frontal-approach, person ",
                            0),
              0u)
        << message;
  }
  EXPECT_FALSE(fs::exists(root_ / "a"));
}

TEST_F(Sweep, BadRecordFromTheRunnerStopsTheSweep) {
  struct Liar final : Runner {
    void check(const RunSpec&) const override {}
    std::string_view name() const override { return "fake"; }
    RunRecord run(const RunSpec&, const crowd::Crowd&) override {
      RunRecord r;
      r.failure_time = 1.0;  // a success with a failure time
      return r;
    }
  };
  SweepOptions one;
  one.jobs = 1;
  try {
    run("a", one, [] { return std::make_unique<Liar>(); });
    FAIL() << "no exception";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("run 0 (", 0), 0u) << message;
    EXPECT_NE(message.find("the runner's record: failure_time: expected nothing for a success, got 1"), std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace crowdwalk::eval
