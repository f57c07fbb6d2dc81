#include "crowdwalk/lexls/io.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "test_data.hpp"

namespace crowdwalk::lexls {
namespace {

LexlsProblem parse(const std::string& text) {
  std::istringstream in(text);
  return parse_lexls(in, "src");
}

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

/// The message of the InvalidInput that parsing `text` throws ("" if none).
std::string parse_error(const std::string& text) {
  try {
    (void)parse(text);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

::testing::AssertionResult bit_equal(const Eigen::Ref<const Vector>& a, const Eigen::Ref<const Vector>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  for (Index i = 0; i < a.size(); ++i) {
    if (!same_bits(a[i], b[i])) {
      return ::testing::AssertionFailure() << "entry " << i << ": " << format_double(a[i]) << " vs " << format_double(b[i]);
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult bit_equal(const LexlsProblem& a, const LexlsProblem& b) {
  const Hierarchy& ha = a.hierarchy;
  const Hierarchy& hb = b.hierarchy;
  if (ha.level_offsets() != hb.level_offsets()) return ::testing::AssertionFailure() << "level offsets differ";
  if (ha.num_variables() != hb.num_variables()) return ::testing::AssertionFailure() << "variables differ";
  for (Index i = 0; i < ha.num_rows(); ++i) {
    if (auto r = bit_equal(ha.A.row(i).transpose(), hb.A.row(i).transpose()); !r) return r << " in row " << i << " of A";
  }
  if (auto r = bit_equal(ha.lower, hb.lower); !r) return r << " in lower";
  if (auto r = bit_equal(ha.upper, hb.upper); !r) return r << " in upper";
  if (a.working_set != b.working_set) return ::testing::AssertionFailure() << "working sets differ";
  for (const auto member : {&LexlsProblem::solution_guess, &LexlsProblem::solution}) {
    if ((a.*member).has_value() != (b.*member).has_value()) return ::testing::AssertionFailure() << "presence differs";
    if ((a.*member).has_value()) {
      if (auto r = bit_equal(*(a.*member), *(b.*member)); !r) return r << " in a vector";
    }
  }
  return ::testing::AssertionSuccess();
}

// A valid file: two variables, a simple-bound level and a general level (line numbers matter
// for the error tests below).
std::vector<std::string> base_lines() {
  return {
      "#HierType",          // 1
      "200",                // 2
      "",                   // 3
      "#nVar",              // 4
      "2",                  // 5
      "",                   // 6
      "#nObj",              // 7
      "2",                  // 8
      "",                   // 9
      "#nCtr",              // 10
      "1 2",                // 11
      "",                   // 12
      "#ObjType",           // 13
      "100 200",            // 14
      "",                   // 15
      "#OBJECTIVE 0",       // 16
      "1 -1 1",             // 17
      "",                   // 18
      "#OBJECTIVE 1",       // 19
      "1 0 0 1",            // 20
      "0 1 -1e12 1e12",     // 21
  };
}

TEST(LexlsIo, ParsesInequalitiesWithSimpleAndGeneralLevels) {
  const LexlsProblem p = parse(join(base_lines()));
  const Hierarchy& h = p.hierarchy;
  ASSERT_EQ(h.num_variables(), 2);
  ASSERT_EQ(h.num_levels(), 2);
  EXPECT_EQ(h.level_size(0), 1);
  EXPECT_EQ(h.level_size(1), 2);
  EXPECT_EQ(h.A(0, 0), 1.0);
  EXPECT_EQ(h.A(0, 1), 0.0);
  EXPECT_EQ(h.lower[0], -1.0);
  EXPECT_EQ(h.upper[0], 1.0);
  EXPECT_EQ(h.A(1, 0), 1.0);
  EXPECT_EQ(h.A(1, 1), 0.0);
  EXPECT_EQ(h.lower[1], 0.0);
  EXPECT_EQ(h.upper[1], 1.0);
  EXPECT_EQ(h.A(2, 1), 1.0);
  EXPECT_EQ(h.lower[2], -kInfinity);
  EXPECT_EQ(h.upper[2], kInfinity);
  EXPECT_TRUE(p.working_set.empty());
  EXPECT_FALSE(p.solution_guess.has_value());
  EXPECT_FALSE(p.solution.has_value());
}

TEST(LexlsIo, WindowsLineEndingsAndTabsAreFine) {
  std::string text;
  for (const auto& line : base_lines()) text += "\t" + line + " \r\n";
  const LexlsProblem p = parse(text);
  EXPECT_EQ(p.hierarchy.num_rows(), 3);
  EXPECT_EQ(p.hierarchy.upper[2], kInfinity);
  // Errors still point at the right line.
  std::string bad = text;
  bad.replace(bad.find("1 0 0 1"), 7, "1 0 0 x");
  EXPECT_EQ(parse_error(bad), "src:20: #OBJECTIVE 1: expected a number for upper, got \"x\"");
}

TEST(LexlsIo, ParsesWorkingSetSimpleLevelAnywhereCommentsAndVectors) {
  const std::string text =
      "# Exported at (some date)\n"
      "#Comment that is not a section\n"
      "#HierType\n210\n#nVar\n3\n#nObj\n2\n#nCtr\n2 2\n#ObjType\n200 100\n"
      "#OBJECTIVE 0\n"
      "1 2 3 4 4 3\n"
      "  -0.5\t0 +2.5e-3 -2e12 7 2\n"
      "#OBJECTIVE 1\n"
      "3 -1 1 0\n"
      "2 1e12 1e13 0\n"  // read as [+inf, +inf]: rejected below; replaced here
      "\n#SolGuess\n1\n2 3\n"
      "#Solution\n 4.5\n-5\n6\n";
  // +inf lower bound is not a bound: the row above is an error...
  EXPECT_EQ(parse_error(text), "src:18: #OBJECTIVE 1: expected a lower bound below 1e12 (+infinity), got \"1e12\"");
  // ...and with a proper one-sided row the file parses.
  std::string fixed = text;
  fixed.replace(fixed.find("2 1e12 1e13 0"), 13, "2 5 1e13 1");
  const LexlsProblem p = parse(fixed);
  const Hierarchy& h = p.hierarchy;
  ASSERT_EQ(h.num_rows(), 4);
  EXPECT_EQ(h.A(0, 2), 3.0);
  EXPECT_EQ(h.lower[0], 4.0);
  EXPECT_EQ(h.upper[0], 4.0);
  EXPECT_EQ(h.A(1, 0), -0.5);
  EXPECT_TRUE(std::signbit(h.A(1, 1)) == false);
  EXPECT_EQ(h.A(1, 2), 2.5e-3);
  EXPECT_EQ(h.lower[1], -kInfinity);
  EXPECT_EQ(h.upper[1], 7.0);
  // level 1 (the second) is a simple-bound level: x3 in [-1, 1], x2 >= 5
  EXPECT_EQ(h.A(2, 2), 1.0);
  EXPECT_EQ(h.A.row(2).cwiseAbs().sum(), 1.0);
  EXPECT_EQ(h.A(3, 1), 1.0);
  EXPECT_EQ(h.lower[3], 5.0);
  EXPECT_EQ(h.upper[3], kInfinity);
  const std::vector<RowState> expected{RowState::kEquality, RowState::kUpper, RowState::kInactive, RowState::kLower};
  EXPECT_EQ(p.working_set, expected);
  ASSERT_TRUE(p.solution_guess.has_value());
  EXPECT_EQ(*p.solution_guess, (Vector(3) << 1, 2, 3).finished());
  ASSERT_TRUE(p.solution.has_value());
  EXPECT_EQ(*p.solution, (Vector(3) << 4.5, -5, 6).finished());
}

TEST(LexlsIo, ParsesEqualities) {
  const std::string text =
      "#HierType\n100\n#nVar\n2\n#nObj\n2\n#nCtr\n1 2\n#ObjType\n100 200\n"
      "#OBJECTIVE 0\n2 0.25\n"
      "#OBJECTIVE 1\n1 1 3\n1 -1 -1e-300\n";
  const LexlsProblem p = parse(text);
  const Hierarchy& h = p.hierarchy;
  ASSERT_EQ(h.num_rows(), 3);
  EXPECT_EQ(h.A(0, 1), 1.0);
  EXPECT_EQ(h.A(0, 0), 0.0);
  EXPECT_EQ(h.lower[0], 0.25);
  EXPECT_EQ(h.upper[0], 0.25);
  EXPECT_EQ(h.A(2, 1), -1.0);
  EXPECT_EQ(h.lower[2], -1e-300);
  EXPECT_EQ(h.upper[2], -1e-300);
  EXPECT_TRUE(p.working_set.empty());

  std::string infinite = text;
  infinite.replace(infinite.find("2 0.25"), 6, "2 1e12");
  EXPECT_EQ(parse_error(infinite), "src:12: #OBJECTIVE 0: expected a finite right-hand side (|b| < 1e12), got \"1e12\"");
  std::string too_many = text;
  too_many.replace(too_many.find("1 1 3"), 5, "1 1 3 4");
  EXPECT_EQ(parse_error(too_many),
            "src:14: #OBJECTIVE 1: expected 3 numbers per row (2 coefficients, right-hand side), got 4");
}

TEST(LexlsIo, ExactErrorMessages) {
  struct Case {
    std::map<int, std::string> replace;  // 1-based line -> new text ("\x01" deletes the line)
    std::vector<std::string> append;
    std::string message;
  };
  const std::string del = "\x01";
  const std::vector<Case> cases{
      {{{20, "1 0 0"}}, {}, "src:20: #OBJECTIVE 1: expected 4 numbers per row (2 coefficients, lower, upper), got 3"},
      {{{20, "1 x 0 1"}}, {}, "src:20: #OBJECTIVE 1: expected a finite number for coefficient 2, got \"x\""},
      {{{20, "1 inf 0 1"}}, {}, "src:20: #OBJECTIVE 1: expected a finite number for coefficient 2, got \"inf\""},
      {{{20, "1 0 nan 1"}}, {}, "src:20: #OBJECTIVE 1: expected a number for lower, got \"nan\""},
      {{{20, "1 0 0 1.2.3"}}, {}, "src:20: #OBJECTIVE 1: expected a number for upper, got \"1.2.3\""},
      {{{20, "1 0 2 1"}}, {}, "src:20: #OBJECTIVE 1: expected lower <= upper, got lower 2 > upper 1"},
      {{{21, "0 1 -1e12 -1e13"}}, {}, "src:21: #OBJECTIVE 1: expected an upper bound above -1e12 (-infinity), got \"-1e13\""},
      {{{17, "3 -1 1"}}, {}, "src:17: #OBJECTIVE 0: expected a variable index in 1..2, got \"3\""},
      {{{17, "0 -1 1"}}, {}, "src:17: #OBJECTIVE 0: expected a variable index in 1..2, got \"0\""},
      {{{17, "1.5 -1 1"}}, {}, "src:17: #OBJECTIVE 0: expected a variable index in 1..2, got \"1.5\""},
      {{{2, "300"}}, {}, "src:2: expected #HierType 100, 200 or 210, got 300"},
      {{{2, "two"}}, {}, "src:2: expected an integer for #HierType, got \"two\""},
      {{{5, "2 3"}}, {}, "src:5: expected one integer for #nVar, got \"2 3\""},
      {{{5, "0"}}, {}, "src:5: expected #nVar >= 1, got 0"},
      {{{6, "3"}}, {}, "src:6: expected a section header after the value of #nVar, got \"3\""},
      {{{14, "100 300"}}, {}, "src:14: expected #ObjType 100 or 200 for level 1, got \"300\""},
      {{{11, "1 2 3"}}, {}, "src:11: expected 2 row counts in #nCtr (one per level, #nObj is 2), got 3"},
      {{{11, "1 -2"}}, {}, "src:11: expected a row count >= 0 in #nCtr, got \"-2\""},
      {{{11, "2 2"}}, {}, "src:19: expected 2 rows in #OBJECTIVE 0 (from #nCtr), got 1 before #OBJECTIVE 1"},
      {{{21, del}}, {}, "src:20: expected 2 rows in #OBJECTIVE 1 (from #nCtr), got 1 before end of file"},
      {{}, {"1 2 3 4"}, "src:22: expected 2 rows in #OBJECTIVE 1 (from #nCtr), got one more: \"1 2 3 4\""},
      {{{13, del}, {14, del}}, {}, "src:14: expected #ObjType before #OBJECTIVE 0, got #OBJECTIVE 0 first"},
      {{{10, "#nObj"}}, {}, "src:10: expected one #nObj section, got a second one (the first is at line 7)"},
      {{{4, "#nVar 2"}, {5, del}}, {}, "src:4: expected #nVar alone on its line (its values on the next), got \"#nVar 2\""},
      {{{8, "3"}, {11, "1 2 0"}, {14, "100 200 200"}}, {}, "src:21: expected #OBJECTIVE 2 (#nObj is 3), got end of file"},
      {{{19, "#OBJECTIVE 2"}}, {}, "src:19: expected #OBJECTIVE 1, got \"#OBJECTIVE 2\""},
      {{{19, "#OBJECTIVE"}}, {}, "src:19: expected \"#OBJECTIVE k\" with one level index k, got \"#OBJECTIVE\""},
      {{}, {"#OBJECTIVE 2"}, "src:22: expected no level after #OBJECTIVE 1 (#nObj is 2), got \"#OBJECTIVE 2\""},
      {{{1, "2"}}, {}, "src:1: expected a section header such as #HierType, got \"2\""},
      {{{1, del}, {2, del}}, {}, "src:14: expected #HierType before #OBJECTIVE 0, got #OBJECTIVE 0 first"},
      {{{2, del}}, {}, "src:3: expected the value of #HierType (one integer), got #nVar"},
      {{}, {"#Solution", "1"}, "src:23: expected 2 numbers in #Solution (#nVar), got 1 before end of file"},
      {{}, {"#SolGuess", "1 2", "3"}, "src:24: expected 2 numbers in #SolGuess (#nVar), got one more: \"3\""},
      {{}, {"#SolGuess", "1 nan"}, "src:23: expected a finite number in #SolGuess, got \"nan\""},
      {{{2, "210"}, {17, "1 -1 1 3"}, {20, "1 0 0 1 0"}, {21, "0 1 -1e12 1e12 0"}},
       {},
       "src:17: #OBJECTIVE 0: expected a working-set type in {0, 1, 2} for this row (type 3 needs lower = upper), got 3"},
      {{{2, "210"}, {17, "1 -1 1 0"}, {20, "1 0 0 1 0"}, {21, "0 1 -1e12 1e12 2"}},
       {},
       "src:21: #OBJECTIVE 1: expected a working-set type in {0} for this row (type 2 needs a finite upper bound), got 2"},
      {{{2, "210"}, {17, "1 -1 1 0"}, {20, "1 0 0 1 0"}, {21, "0 1 -1e12 1e12 4"}},
       {},
       "src:21: #OBJECTIVE 1: expected a working-set type 0, 1, 2 or 3, got \"4\""},
      {{{2, "210"}}, {}, "src:17: #OBJECTIVE 0: expected 4 numbers per row (index, lower, upper, type), got 3"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> lines;
    const auto base = base_lines();
    for (std::size_t i = 0; i < base.size(); ++i) {
      const auto it = c.replace.find(static_cast<int>(i) + 1);
      if (it == c.replace.end()) {
        lines.push_back(base[i]);
      } else if (it->second != del) {
        lines.push_back(it->second);
      }
    }
    lines.insert(lines.end(), c.append.begin(), c.append.end());
    EXPECT_EQ(parse_error(join(lines)), c.message) << join(lines);
  }
  EXPECT_EQ(parse_error(""), "src:1: expected a #HierType section, got end of file");
  EXPECT_EQ(parse_error("#HierType\n200\n#nVar\n2\n"), "src:4: expected a #nObj section, got end of file");
  EXPECT_EQ(parse_error(join(base_lines())), "");  // the base itself is valid
}

TEST(LexlsIo, TheExampleOfTheFormatDocumentParses) {
  std::ifstream doc(std::filesystem::path(CROWDWALK_SOURCE_DIR) / "doc" / "lexls-format.md");
  ASSERT_TRUE(doc.good());
  std::stringstream all;
  all << doc.rdbuf();
  const std::string text = all.str();
  const auto begin = text.find("```\n");
  ASSERT_NE(begin, std::string::npos);
  const auto end = text.find("```", begin + 4);
  ASSERT_NE(end, std::string::npos);
  const LexlsProblem p = parse(text.substr(begin + 4, end - begin - 4));
  const Hierarchy& h = p.hierarchy;
  EXPECT_EQ(h.num_variables(), 3);
  EXPECT_EQ(h.level_offsets(), (std::vector<Index>{0, 2, 4, 7}));
  EXPECT_EQ(h.lower[0], 0.5);
  EXPECT_EQ(h.upper[0], kInfinity);
  EXPECT_EQ(h.A(3, 2), -1.0);
  EXPECT_EQ(h.lower[3], -kInfinity);
  EXPECT_EQ(h.A(6, 2), 1.0);
  EXPECT_EQ(p.working_set[2], RowState::kEquality);
  ASSERT_TRUE(p.solution_guess.has_value());
  EXPECT_EQ((*p.solution_guess)[1], 0.5);
  EXPECT_FALSE(p.solution.has_value());
}

TEST(LexlsIo, ReadMissingFileNamesIt) {
  try {
    (void)read_lexls("/nonexistent/dir/problem.dat");
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/dir/problem.dat: expected a readable LexLS file, got No such file or directory");
  }
}

// A random hierarchy with awkward numbers: ±∞ bounds, −0, subnormals, values with 17 significant
// digits, a simple-bound level in the middle, a level of unit rows that has a −0 (not simple).
LexlsProblem random_problem(std::uint64_t seed, bool with_extras) {
  Random random(seed);
  const Index n = 7;
  const std::vector<Index> sizes{3, 4, 2, 5, 0};
  LexlsProblem p;
  p.hierarchy.resize(n, sizes);
  Hierarchy& h = p.hierarchy;
  const auto awkward = [&]() -> double {
    const double u = random.uniform();
    if (u < 0.1) return -0.0;
    if (u < 0.15) return 4.9e-324;
    if (u < 0.2) return 0.0;
    if (u < 0.25) return 1.0 / 3.0;
    if (u < 0.3) return -1e11;
    return random.normal(0.0, 10.0);
  };
  for (Index i = 0; i < h.num_rows(); ++i) {
    const Index level = h.level_of_row(i);
    if (level == 1) {  // simple bounds
      h.A(i, static_cast<Index>(random.uniform() * static_cast<double>(n))) = 1.0;
    } else if (level == 2) {  // unit rows, one with a −0 elsewhere: must stay general
      h.A(i, i % n) = 1.0;
      if (i == h.level_begin(2)) h.A(i, (i + 1) % n) = -0.0;
    } else {
      for (Index c = 0; c < n; ++c) h.A(i, c) = awkward();
    }
    const double a = awkward();
    const double b = a + std::abs(random.normal());
    const double u = random.uniform();
    if (u < 0.2) {
      h.lower[i] = -kInfinity, h.upper[i] = b;
    } else if (u < 0.4) {
      h.lower[i] = a, h.upper[i] = kInfinity;
    } else if (u < 0.5) {
      h.lower[i] = -kInfinity, h.upper[i] = kInfinity;
    } else if (u < 0.7) {
      h.lower[i] = a, h.upper[i] = a;
    } else {
      h.lower[i] = a, h.upper[i] = b;
    }
  }
  if (with_extras) {
    for (Index i = 0; i < h.num_rows(); ++i) {
      RowState s = RowState::kInactive;
      if (h.lower[i] == h.upper[i]) {
        s = RowState::kEquality;
      } else if (std::isfinite(h.lower[i]) && i % 3 == 1) {
        s = RowState::kLower;
      } else if (std::isfinite(h.upper[i]) && i % 3 == 2) {
        s = RowState::kUpper;
      }
      p.working_set.push_back(s);
    }
    p.solution_guess = Vector(n);
    p.solution = Vector(n);
    for (Index c = 0; c < n; ++c) {
      (*p.solution_guess)[c] = awkward();
      (*p.solution)[c] = random.normal(0.0, 1e-8);
    }
  }
  return p;
}

TEST(LexlsIo, WriteReadRoundTripIsBitExact) {
  for (const bool with_extras : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const LexlsProblem p = random_problem(seed, with_extras);
      ASSERT_NO_THROW(p.hierarchy.validate());
      std::ostringstream out;
      write_lexls(out, p);
      const std::string text = out.str();
      ASSERT_NE(text.find(with_extras ? "#HierType\n210\n" : "#HierType\n200\n"), std::string::npos);
      ASSERT_NE(text.find("#ObjType\n200 100 200 200 200\n"), std::string::npos) << text;
      const LexlsProblem q = parse(text);
      EXPECT_TRUE(bit_equal(p, q)) << "seed " << seed;
      std::ostringstream again;
      write_lexls(again, q);
      EXPECT_EQ(again.str(), text);
    }
  }
}

TEST(LexlsIo, WriterRejectsInconsistentProblems) {
  LexlsProblem p = random_problem(3, true);
  p.working_set.pop_back();
  std::ostringstream out;
  EXPECT_THROW(write_lexls(out, p), InvalidInput);
  p = random_problem(3, true);
  p.solution->resize(2);
  EXPECT_THROW(write_lexls(out, p), InvalidInput);
  p = random_problem(3, true);
  p.hierarchy.lower[0] = -kInfinity;
  p.hierarchy.upper[0] = 1.0;
  p.working_set[0] = RowState::kLower;
  try {
    write_lexls(out, p);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "write_lexls: working_set[0] (level 0): expected a state that the row's bounds allow, got 1 for bounds "
              "[-inf, 1]");
  }
  EXPECT_TRUE(out.str().empty());
}

std::vector<std::string> temporaries_in(const std::filesystem::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) found.push_back(entry.path().string());
  }
  return found;
}

TEST(LexlsIo, AtomicFileWrite) {
  const auto dir = std::filesystem::path(CROWDWALK_BINARY_DIR) / "test_io_scratch";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "problem.dat";
  const LexlsProblem p = random_problem(11, true);
  write_lexls(path, p);
  EXPECT_TRUE(bit_equal(p, read_lexls(path)));
  // Overwriting replaces the file as a whole.
  const LexlsProblem q = random_problem(12, false);
  write_lexls(path, q);
  EXPECT_TRUE(bit_equal(q, read_lexls(path)));
  EXPECT_TRUE(temporaries_in(dir).empty());

  // The target is a non-empty directory: the rename fails, the temporary is removed.
  const auto blocked = dir / "blocked";
  std::filesystem::create_directories(blocked / "inside");
  try {
    write_lexls(blocked, p);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(blocked.string() + ": cannot write the LexLS file: rename of ", 0), 0u) << message;
  }
  EXPECT_TRUE(temporaries_in(dir).empty());

  // A folder that does not exist.
  try {
    write_lexls(dir / "missing" / "x.dat", p);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind((dir / "missing" / "x.dat").string() + ": cannot write the LexLS file: cannot create", 0), 0u)
        << message;
  }
  // A bad problem throws before anything is created.
  LexlsProblem bad = p;
  bad.solution_guess->resize(1);
  EXPECT_THROW(write_lexls(dir / "bad.dat", bad), InvalidInput);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.dat"));
  EXPECT_TRUE(temporaries_in(dir).empty());
  std::filesystem::remove_all(dir);
}

bool is_unit_row(const Hierarchy& h, Index i) {
  Index nonzeros = 0;
  for (Index c = 0; c < h.num_variables(); ++c) {
    if (h.A(i, c) != 0.0) {
      if (h.A(i, c) != 1.0) return false;
      ++nonzeros;
    }
  }
  return nonzeros == 1;
}

TEST(LexlsIo, ReadsTheShippedWalkingMpcFile) {
  const auto path = ::crowdwalk::testing::repository_path("tests/data/lexls/walking_mpc_88vars_5levels.dat");
  const LexlsProblem p = read_lexls(path);
  const Hierarchy& h = p.hierarchy;
  EXPECT_EQ(h.num_variables(), 88);
  ASSERT_EQ(h.num_levels(), 5);
  const std::vector<Index> sizes{74, 33, 3, 2, 97};
  for (Index j = 0; j < 5; ++j) EXPECT_EQ(h.level_size(j), sizes[static_cast<std::size_t>(j)]) << "level " << j;
  for (Index i = h.level_begin(0); i < h.level_end(0); ++i) EXPECT_TRUE(is_unit_row(h, i)) << "row " << i;
  EXPECT_FALSE(is_unit_row(h, h.level_begin(1)));
  // First rows of level 0: "85 0 0 3", "86 -0.095 -0.095 3", "87 -0.2 0.2 0", "88 0.19 0.3 1".
  EXPECT_EQ(h.A(0, 84), 1.0);
  EXPECT_EQ(h.lower[0], 0.0);
  EXPECT_EQ(h.upper[0], 0.0);
  EXPECT_EQ(h.lower[1], -0.095);
  EXPECT_EQ(h.A(3, 87), 1.0);
  EXPECT_EQ(h.lower[3], 0.19);
  EXPECT_EQ(h.upper[3], 0.3);
  // Last row of level 0: "47 0 1000000000000 1": the upper side is +∞.
  EXPECT_EQ(h.A(73, 46), 1.0);
  EXPECT_EQ(h.upper[73], kInfinity);
  ASSERT_EQ(p.working_set.size(), 209u);
  EXPECT_EQ(p.working_set[0], RowState::kEquality);
  EXPECT_EQ(p.working_set[2], RowState::kInactive);
  EXPECT_EQ(p.working_set[3], RowState::kLower);
  EXPECT_EQ(p.working_set[73], RowState::kLower);
  ASSERT_TRUE(p.solution_guess.has_value());
  EXPECT_EQ(p.solution_guess->size(), 88);
  EXPECT_EQ((*p.solution_guess)[0], 2.35065866203777e-06);
  ASSERT_TRUE(p.solution.has_value());
  EXPECT_EQ(p.solution->size(), 88);
  EXPECT_EQ((*p.solution)[0], 2.3833316983348e-06);
  EXPECT_EQ((*p.solution)[87], 0.19);

  std::ostringstream out;
  write_lexls(out, p);
  EXPECT_NE(out.str().find("#ObjType\n100 200 200 200 200\n"), std::string::npos);
  EXPECT_TRUE(bit_equal(p, parse(out.str())));
}

TEST(LexlsIo, ReadsTheMpcSequence) {
  const auto dir = ::crowdwalk::testing::repository_path("tests/data/mpc-sequence");
  const std::map<std::string, Index> levels{{"emergency-stop", 2}, {"relaxed-all", 20}, {"relaxed-collisions", 21}};
  std::map<std::string, int> count;
  Index min_vars = 1000, max_vars = 0, min_rows = 100000, max_rows = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".dat") continue;
    const std::string name = entry.path().filename().string();
    const std::string kind = name.substr(0, name.rfind('-'));
    ASSERT_TRUE(levels.count(kind)) << name;
    const LexlsProblem p = read_lexls(entry.path());
    const Hierarchy& h = p.hierarchy;
    EXPECT_EQ(h.num_levels(), levels.at(kind)) << name;
    EXPECT_GE(h.num_variables(), 38) << name;
    EXPECT_LE(h.num_variables(), 42) << name;
    EXPECT_GE(h.num_rows(), 246) << name;
    EXPECT_LE(h.num_rows(), 332) << name;
    min_vars = std::min(min_vars, h.num_variables());
    max_vars = std::max(max_vars, h.num_variables());
    min_rows = std::min(min_rows, h.num_rows());
    max_rows = std::max(max_rows, h.num_rows());
    EXPECT_TRUE(p.working_set.empty()) << name;
    std::ostringstream out;
    write_lexls(out, p);
    EXPECT_TRUE(bit_equal(p, parse(out.str()))) << name;
    ++count[kind];
  }
  EXPECT_EQ(count["emergency-stop"], 40);
  EXPECT_EQ(count["relaxed-all"], 40);
  EXPECT_EQ(count["relaxed-collisions"], 40);
  // The README's ranges are attained.
  EXPECT_EQ(min_vars, 38);
  EXPECT_EQ(max_vars, 42);
  EXPECT_EQ(min_rows, 246);
  EXPECT_EQ(max_rows, 332);
}

}  // namespace
}  // namespace crowdwalk::lexls
