// Runs `crowdwalk solve` as a user would (the built program, through popen) on files the test
// writes itself: JSON output, the written file, and exit code 2 with file:line on bad input.
#include <gtest/gtest.h>

#include "run_program.hpp"
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "crowdwalk/lexls/io.hpp"

namespace crowdwalk {
namespace {

using testing::ProgramRun;

// stdout, and stderr too when asked.
ProgramRun run(const std::string& arguments, bool with_stderr) {
  return testing::run_program(CROWDWALK_EXE, arguments, with_stderr ? "2>&1" : "2>/dev/null");
}

class CmdSolve : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(CROWDWALK_BINARY_DIR) / "test_apps_scratch" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Planted problem, 2 variables. Level 1: x1 + x2 = 1 and x1 ≤ 0.2; level 2: x1 = 3, x2 = 3.
  // On the line x1 + x2 = 1 the closest point to (3, 3) is (0.5, 0.5), cut by x1 ≤ 0.2, so
  // x = (0.2, 0.8), ‖v_1‖² = 0, ‖v_2‖² = 2.8² + 2.2² = 12.68; x1 ≤ 0.2 is active at its upper
  // bound. The stored #Solution is that x.
  std::filesystem::path write_planted(bool with_solution) const {
    lexls::LexlsProblem p;
    const std::vector<Index> sizes{2, 2};
    p.hierarchy.resize(2, sizes);
    lexls::Hierarchy& h = p.hierarchy;
    h.set_row(0, Vector2(1.0, 1.0), 1.0, 1.0);
    h.set_row(1, Vector2(1.0, 0.0), -kInfinity, 0.2);
    h.set_row(2, Vector2(1.0, 0.0), 3.0, 3.0);
    h.set_row(3, Vector2(0.0, 1.0), 3.0, 3.0);
    if (with_solution) p.solution = Vector2(0.2, 0.8);
    const auto path = dir_ / "planted.dat";
    lexls::write_lexls(path, p);
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(CmdSolve, JsonReportOfAPlantedProblem) {
  const auto path = write_planted(true);
  const auto written = dir_ / "resaved.dat";
  const ProgramRun r = run("solve " + testing::shell_quote(path.string()) + " --json --repeat 3 --compare-solution --write " +
                        testing::shell_quote(written.string()),
                    false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.output)) << r.output;  // exactly one JSON value
  ASSERT_TRUE(j.is_object());
  for (const char* key : {"status", "x", "level_violation_sq", "iterations", "solve_time_us", "factorization_updates",
                          "num_variables", "num_rows", "num_levels", "cold", "warm", "stored_level_violation_sq",
                          "no_worse_than_stored"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["num_variables"], 2);
  EXPECT_EQ(j["num_rows"], 4);
  EXPECT_EQ(j["num_levels"], 2);
  ASSERT_EQ(j["x"].size(), 2u);
  EXPECT_NEAR(j["x"][0].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(j["x"][1].get<double>(), 0.8, 1e-9);
  ASSERT_EQ(j["level_violation_sq"].size(), 2u);
  EXPECT_NEAR(j["level_violation_sq"][0].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(j["level_violation_sq"][1].get<double>(), 12.68, 1e-8);
  EXPECT_NEAR(j["stored_level_violation_sq"][1].get<double>(), 12.68, 1e-12);
  EXPECT_EQ(j["no_worse_than_stored"], true);
  EXPECT_GE(j["iterations"].get<long long>(), 1);
  for (const char* kind : {"cold", "warm"}) {
    const double median = j[kind]["median_us"].get<double>();
    const double max = j[kind]["max_us"].get<double>();
    EXPECT_GT(median, 0.0) << kind;
    EXPECT_GE(max, median) << kind;
  }

  // The re-saved file: same hierarchy, our working set (x1 ≤ 0.2 at its upper bound), our x.
  const lexls::LexlsProblem back = lexls::read_lexls(written);
  EXPECT_EQ(back.hierarchy.A, lexls::read_lexls(path).hierarchy.A);
  ASSERT_EQ(back.working_set.size(), 4u);
  EXPECT_EQ(back.working_set[1], lexls::RowState::kUpper);
  ASSERT_TRUE(back.solution.has_value());
  EXPECT_NEAR((*back.solution)[0], 0.2, 1e-9);
  // ...and it solves again, now warm from its own working set.
  const ProgramRun again = run("solve " + testing::shell_quote(written.string()) + " --json --use-guess", false);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const auto j2 = nlohmann::json::parse(again.output);
  EXPECT_EQ(j2["warm_start"], true);
  EXPECT_NEAR(j2["x"][1].get<double>(), 0.8, 1e-9);
}

TEST_F(CmdSolve, TextReport) {
  const ProgramRun r = run("solve " + testing::shell_quote(write_planted(true).string()) + " --compare-solution", true);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("status:      solved"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no worse"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nx:\n"), std::string::npos) << r.output;
}

TEST_F(CmdSolve, MalformedFileGivesExitCode2AndFileLine) {
  const auto path = dir_ / "bad.dat";
  std::ofstream(path) << "#HierType\n200\n#nVar\n2\n#nObj\n1\n#nCtr\n1\n#ObjType\n200\n#OBJECTIVE 0\n1 2 3\n";
  const ProgramRun r = run("solve " + testing::shell_quote(path.string()), true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "crowdwalk: error: " + path.string() +
                          ":12: #OBJECTIVE 0: expected 4 numbers per row (2 coefficients, lower, upper), got 3\n");
}

TEST_F(CmdSolve, BadArgumentsGiveExitCode2) {
  const auto planted = write_planted(false);
  ProgramRun r = run("solve " + testing::shell_quote((dir_ / "absent.dat").string()), true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("absent.dat: expected a readable LexLS file"), std::string::npos) << r.output;
  r = run("solve " + testing::shell_quote(planted.string()) + " --compare-solution", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--compare-solution: expected a #Solution section, got none"), std::string::npos) << r.output;
  r = run("solve " + testing::shell_quote(planted.string()) + " --use-guess", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = run("solve " + testing::shell_quote(planted.string()) + " --repeat 0", true);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output, "crowdwalk: error: solve: --repeat: expected an integer >= 1, got 0\n");
}

}  // namespace
}  // namespace crowdwalk
