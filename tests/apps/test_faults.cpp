// The fault campaign of issue 16 as tests, through the command line as a user meets them: every
// case must end with exit code 2 and a message naming the item and what was expected, before
// anything large is allocated, and leave no output file claiming success (doc/reliability.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_program.hpp"

namespace crowdwalk {
namespace {

namespace fs = std::filesystem;
using testing::ProgramRun;
using testing::shell_quote;

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(CROWDWALK_BINARY_DIR) / "test_faults_scratch" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes dir/name and returns its quoted path.
  std::string file(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return shell_quote((dir_ / name).string());
  }
  std::string out(const std::string& name = "out") const { return shell_quote((dir_ / name).string()); }

  /// Runs crowdwalk with `arguments` (after `prefix`, shell commands such as "ulimit -f 8;") and
  /// expects exit code 2 and `message` after "crowdwalk: error: ".
  void refused(const std::string& arguments, const std::string& message, const std::string& prefix = "") const {
    const ProgramRun r = testing::run_program(CROWDWALK_EXE, arguments, "2>&1", prefix);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find("crowdwalk: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << "expected: " << message << "\ngot: " << r.output;
  }

  /// No file of the folder (recursively) is a summary or a temporary.
  void no_result_left(const std::string& name = "out") const {
    if (!fs::exists(dir_ / name)) return;
    for (const auto& entry : fs::recursive_directory_iterator(dir_ / name)) {
      const std::string f = entry.path().filename().string();
      EXPECT_NE(f, "summary.json") << entry.path();
      EXPECT_NE(f, "runs.csv") << entry.path();
      EXPECT_EQ(f.find(".tmp"), std::string::npos) << entry.path();
    }
  }

  fs::path dir_;
};

// ---- crashes and a hang

TEST_F(Faults, HugeDurationIsRefusedNamingTheCycleLimit) {
  refused("run " + file("s.yaml", "simulation: {duration: 1e19}\n") + " --out " + out(),
          "simulation.duration: expected at most 1000000 cycles of robot.sampling_period (0.1 s), got 1e+19 s");
  refused("run " + file("s.yaml", "simulation: {duration: 1e19}\n") + " --out " + out() + " --dump-hierarchy 3 " +
              out("h.dat"),
          "simulation.duration: expected at most 1000000 cycles");
  no_result_left();
}

TEST_F(Faults, HugeHorizonIsRefusedNamingTheSampleLimit) {
  refused("run " + file("s.yaml", "controller: {horizon: 100}\n") + " --out " + out(),
          "controller.horizon: expected at most 100 samples of robot.sampling_period (0.1 s), got 100 s (1000 samples)");
}

TEST_F(Faults, TinySamplingPeriodIsRefusedNamingTheStepLimit) {
  for (const char* period : {"1e-9", "1e-300"}) {
    refused("run " + file("s.yaml", std::string("robot: {sampling_period: ") + period + "}\n") + " --out " + out(),
            "robot.step_duration: expected at most 1000 samples of robot.sampling_period");
  }
}

TEST_F(Faults, HugeCrowdIsRefusedNamingThePeopleLimit) {
  refused("run " + file("s.yaml", "crowd: {generate: {size: 1000000}}\nstrategy: {name: emergency-stop}\n") + " --out " +
              out(),
          "crowd.generate.size: expected an integer in [0, 10000], got 1000000");
}

TEST_F(Faults, LexlsRowCountsBeyondTheLimitAreRefusedBeforeAllocating) {
  const std::string header = "#HierType\n200\n#nVar\n2\n#nObj\n2\n#nCtr\n";
  refused("solve " + file("a.dat", header + "9223372036854775807 9223372036854775807\n"),
          "a.dat:8: expected at most 1000000 rows in all (the sum of #nCtr), got more");
  refused("solve " + file("b.dat", header + "600000 600000\n"), "b.dat:8: expected at most 1000000 rows in all");
  refused("solve " + file("c.dat", "#HierType\n200\n#nVar\n1000000000\n"), "c.dat:4: expected #nVar in [1, 10000], got 1000000000");
  refused("solve " + file("d.dat", "#HierType\n200\n#nVar\n10000\n#nObj\n1\n#nCtr\n10000\n"),
          "d.dat:8: expected at most 50000000 coefficients (rows x #nVar), got 10000 rows x 10000 variables");
}

// ---- inputs that were read as something else (exit 0 with a wrong result)

TEST_F(Faults, YamlDuplicateKeysSecondDocumentsAndNonScalarKeysAreRefused) {
  refused("run " + file("a.yaml", "simulation: {duration: 2}\nsimulation: {duration: 3}\n") + " --out " + out(),
          "a.yaml:2:1: expected each key once in a map, got 'simulation' again (first at line 1)");
  refused("run " + file("b.yaml", "simulation:\n  duration: 2\n  duration: x\n") + " --out " + out(),
          "b.yaml:3:3: expected each key once in a map, got 'duration' again (first at line 2)");
  refused("run " + file("c.yaml", "simulation: {duration: 2}\n---\nsimulation: {duration: 3}\n") + " --out " + out(),
          "c.yaml:2:1: expected one YAML document, got a second one ('---')");
  refused("run " + file("d.yaml", "? [a, b]\n: 1\n") + " --out " + out(), "d.yaml:1:3: expected a plain text as a key, got a list");
  refused("run " + file("e.yaml", "robot: &r {com_height: 0.8}\ncontroller: *r\n") + " --out " + out(),
          "e.yaml:1:8: expected plain values (anchors and aliases are not supported), got an anchor ('&')");
  const std::string sweep = "grid:\n  strategy: [emergency-stop]\ngrid:\n  strategy: [relaxed-all]\n";
  refused("sweep " + file("s.yaml", sweep) + " --out " + out(),
          "s.yaml:3:1: expected each key once in a map, got 'grid' again (first at line 1)");
  no_result_left();
}

TEST_F(Faults, FoldersAndDevicesAreRefusedAsInputFiles) {
  refused("run " + shell_quote(dir_.string()) + " --out " + out(), "expected a scenario file (YAML), got a folder");
  refused("run /dev/zero --out " + out(), "/dev/zero: expected a scenario file (YAML), got a device or other special file");
  refused("solve /dev/zero", "/dev/zero: expected a readable LexLS file, got a device or other special file");
  fs::create_directories(dir_ / "sweep");
  refused("sweep " + file("sweep/s.yaml", "scenario: .\ngrid:\n  strategy: [emergency-stop]\n") + " --out " + out(),
          "s.yaml: scenario: expected a readable scenario file, got '.' (");
  no_result_left();
}

// A run shorter than simulation.velocity_average_start has no mean velocity: null in summary.json
// (and empty in runs.csv), not 0 (which read as a robot that stood still).
TEST_F(Faults, NoMeanVelocityBeforeTheAveragingWindow) {
  ASSERT_EQ(testing::run_program(CROWDWALK_EXE, "run " + file("s.yaml", "simulation: {duration: 1, velocity_average_start: 3}\n") +
                                                    " --out " + out()).exit_code,
            0);
  std::ifstream in(dir_ / "out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  EXPECT_TRUE(summary.at("mean_velocity_x").is_null()) << summary.dump();
  EXPECT_TRUE(summary.at("mean_velocity_y").is_null()) << summary.dump();
}

TEST_F(Faults, NegativeSeedIsRefused) {
  const std::string scenario = file("s.yaml", "simulation: {duration: 1}\n");
  refused("run " + scenario + " --out " + out() + " --seed -1",
          "--seed: expected an integer in [0, 18446744073709551615], got '-1'");
  refused("compare " + scenario + " --seed -1", "--seed: expected an integer in [0, 18446744073709551615], got '-1'");
}

TEST_F(Faults, CommandLineParseErrorsExitTwo) {
  // CLI11's own errors (unknown option, missing option or argument, no sub-command) are bad input.
  const std::string scenario = file("s.yaml", "simulation: {duration: 1}\n");
  refused("run " + scenario + " --out " + out() + " --no-such-option", "--no-such-option");
  refused("run " + scenario, "--out is required");
  refused("", "A subcommand is required");
  refused("sweep", "is required");
  // --help is not an error.
  EXPECT_EQ(testing::run_program(CROWDWALK_EXE, "run --help", ">/dev/null 2>&1").exit_code, 0);
}

TEST_F(Faults, CrowdFileValuesBeyondTheLimitsAreRefusedNamingTheColumn) {
  const std::string head = "# crowdwalk-crowd version: 1\nid,x,y,vx,vy\n";
  const auto scenario = [&](const std::string& crowd) {
    return file("s.yaml", "crowd: {file: " + crowd + "}\nstrategy: {name: emergency-stop}\nsimulation: {duration: 1}\n");
  };
  file("far.csv", head + "0,1e300,0,0,0\n");
  refused("run " + scenario("far.csv") + " --out " + out(), "far.csv:3: expected a number within ±1000000 m in column x, got '1e300'");
  file("fast.csv", head + "0,3,0,-1e200,0\n");
  refused("run " + scenario("fast.csv") + " --out " + out(), "fast.csv:3: expected a number within ±100 m/s in column vx");
  file("id.csv", head + "1048576,3,0,0,0\n");
  refused("run " + scenario("id.csv") + " --out " + out(), "id.csv:3: expected an integer id in [0, 1048575], got '1048576'");
  no_result_left();
}

// A run folder whose people.csv lost its last lines (cut at a line boundary) or its last line
// break: `crowdwalk view` refuses it instead of showing a crowd that thins out.
TEST_F(Faults, ViewRefusesATruncatedPeopleCsv) {
  const std::string crowd = std::string(CROWDWALK_SOURCE_DIR) + "/scenarios/crowds/demo-seed1.csv";
  const std::string scenario =
      file("s.yaml", "crowd: {file: " + crowd + "}\nstrategy: {name: emergency-stop}\nsimulation: {duration: 1.5}\n");
  ASSERT_EQ(testing::run_program(CROWDWALK_EXE, "run " + scenario + " --out " + out()).exit_code, 0);
  const fs::path people = dir_ / "out" / "people.csv";
  std::string text;
  {
    std::ifstream in(people, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 15 * 16);  // header, 15 cycles of 16 people
  std::ofstream(people, std::ios::binary | std::ios::trunc) << text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  refused("view " + out(), "people.csv: expected 240 rows (summary.json rows.people.csv), got 239");
  std::ofstream(people, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 1);
  refused("view " + out(), "people.csv:241: expected the line to end with a line break, got the end of the file");
}

// ---- output: unwritable folders and full disks

TEST_F(Faults, AnUnwritableOutputFolderIsRefusedClearly) {
  const std::string scenario = file("s.yaml", "simulation: {duration: 1}\n");
  file("plain", "a file, not a folder\n");
  refused("run " + scenario + " --out " + shell_quote((dir_ / "plain" / "out").string()),
          "cannot create the output folder (Not a directory)");
  refused("sweep " + file("w.yaml", "grid:\n  strategy: [emergency-stop]\n") + " --out " +
              shell_quote((dir_ / "plain" / "out").string()),
          "cannot create the output folder (Not a directory)");
}

// A file-size limit (ulimit -f, SIGXFSZ ignored) makes every write beyond it fail as a full disk does.
TEST_F(Faults, AFullDiskLeavesNoSummaryAndNoTemporaryFile) {
  const std::string scenario = file("s.yaml", "simulation: {duration: 4}\n");
  refused("run " + scenario + " --out " + out(), "cannot write: write: File too large", "trap '' XFSZ; ulimit -f 8;");
  no_result_left();
  // A previous run's summary goes too: the folder does not claim the new run succeeded.
  ASSERT_EQ(testing::run_program(CROWDWALK_EXE, "run " + scenario + " --out " + out()).exit_code, 0);
  ASSERT_TRUE(fs::exists(dir_ / "out" / "summary.json"));
  refused("run " + scenario + " --out " + out(), "cannot write: write: File too large", "trap '' XFSZ; ulimit -f 8;");
  no_result_left();
}

}  // namespace
}  // namespace crowdwalk
