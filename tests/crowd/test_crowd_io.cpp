// Crowd files: bit-exact round trips, atomic saves, exact messages for malformed files, and the
// stored crowd sets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/core/random.hpp"
#include "crowdwalk/crowd/crowd_io.hpp"
#include "crowdwalk/crowd/crowd_set.hpp"

namespace crowdwalk::crowd {
namespace {

namespace fs = std::filesystem;

/// A fresh, empty folder for the current test (tests may run in parallel processes).
fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(::testing::TempDir()) /
                       (std::string("crowdwalk_crowd_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_bit_identical(const Crowd& a, const Crowd& b) {
  ASSERT_EQ(a.people.size(), b.people.size());
  for (std::size_t k = 0; k < a.people.size(); ++k) {
    EXPECT_EQ(a.people[k].id, b.people[k].id);
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE(same_bits(a.people[k].position[i], b.people[k].position[i])) << "person " << k;
      EXPECT_TRUE(same_bits(a.people[k].velocity[i], b.people[k].velocity[i])) << "person " << k;
    }
  }
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(a.description, b.description);
}

std::string to_text(const Crowd& crowd) {
  std::ostringstream out;
  write_crowd(out, crowd);
  return out.str();
}

Crowd from_text(const std::string& text) {
  std::istringstream in(text);
  return parse_crowd(in, "f.csv");
}

std::string parse_error(const std::string& text) {
  try {
    (void)from_text(text);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHeader = "# crowdwalk-crowd version: 1\nid,x,y,vx,vy\n";

TEST(CrowdIo, GeneratedCrowdRoundTripsBitExactly) {
  const Crowd crowd = generate_crowd(CrowdSettings{.size = 200, .lateral_speed_stddev = 0.3}, 77);
  const Crowd back = from_text(to_text(crowd));
  expect_bit_identical(crowd, back);
  EXPECT_EQ(crowd, back);
  EXPECT_EQ(to_text(back), to_text(crowd));
}

TEST(CrowdIo, AwkwardNumbersRoundTripBitExactly) {
  Crowd crowd;
  crowd.description = "hand-made: awkward numbers";
  // Within the crowd limits (|velocity| <= kMaxSpeed, which every value here is used as too).
  const double values[] = {0.1, -0.0, std::numeric_limits<double>::denorm_min(), kMaxSpeed,
                           -std::numeric_limits<double>::min(), 1.0 / 3.0, std::nextafter(kMaxSpeed, 0.0), -1e-300};
  Index id = 10;
  for (double a : values) {
    for (double b : values) crowd.people.push_back(Person{id++, Vector2(a, b), Vector2(b, -a)});
  }
  const Crowd back = from_text(to_text(crowd));
  expect_bit_identical(crowd, back);
  EXPECT_FALSE(back.origin.has_value());
  EXPECT_TRUE(std::signbit(back.people[8].position.x()));  // −0 stays −0
}

TEST(CrowdIo, WrittenFormat) {
  Crowd crowd;
  crowd.people = {Person{0, Vector2(1.5, -2.0), Vector2(-0.5, 0.1)}, Person{4, Vector2(3.0, 0.25), Vector2(-0.5, -0.2)}};
  EXPECT_EQ(to_text(crowd),
            "# crowdwalk-crowd version: 1\n"
            "id,x,y,vx,vy\n"
            "0,1.5,-2,-0.5,0.10000000000000001\n"
            "4,3,0.25,-0.5,-0.20000000000000001\n");
  crowd.origin = CrowdOrigin{18446744073709551615ULL, CrowdSettings{.size = 2}};
  crowd.description = "two people";
  EXPECT_EQ(to_text(crowd),
            "# crowdwalk-crowd version: 1\n"
            "# description: two people\n"
            "# seed: 18446744073709551615\n"
            "# settings.size: 2\n"
            "# settings.crowd_speed: 0.5\n"
            "# settings.lateral_speed_stddev: 0.20000000000000001\n"
            "# settings.clip_lateral_speed: true\n"
            "# settings.lateral_speed_clip: 0.20000000000000001\n"
            "# settings.area_x_min: 1\n"
            "# settings.area_x_max: 11\n"
            "# settings.area_y_min: -4\n"
            "# settings.area_y_max: 4\n"
            "# settings.min_initial_distance: 0.5\n"
            "# settings.max_placement_attempts: 10000\n"
            "id,x,y,vx,vy\n"
            "0,1.5,-2,-0.5,0.10000000000000001\n"
            "4,3,0.25,-0.5,-0.20000000000000001\n");
  EXPECT_EQ(from_text(to_text(crowd)), crowd);
}

TEST(CrowdIo, LaterSettingsAreWrittenOnlyWhenNotTheirDefault) {
  // lateral_speed_distribution came after format version 1: the default (normal) is not written,
  // so the file above stays a version-1 file byte for byte; uniform is written and read back.
  Crowd crowd = generate_crowd(CrowdSettings{.size = 3}, 5);
  EXPECT_EQ(to_text(crowd).find("lateral_speed_distribution"), std::string::npos);
  crowd = generate_crowd(CrowdSettings{.size = 3, .lateral_speed_distribution = LateralSpeedDistribution::kUniform}, 5);
  const std::string text = to_text(crowd);
  EXPECT_NE(text.find("# settings.lateral_speed_clip: 0.20000000000000001\n# settings.lateral_speed_distribution: uniform\n"),
            std::string::npos)
      << text;
  const Crowd back = from_text(text);
  EXPECT_EQ(back, crowd);
  EXPECT_EQ(back.origin->settings.lateral_speed_distribution, LateralSpeedDistribution::kUniform);
  std::string bad = text;
  bad.replace(bad.find(": uniform"), 9, ": triangular");
  EXPECT_NE(parse_error(bad).find("expected one of normal, uniform for settings.lateral_speed_distribution, got 'triangular'"),
            std::string::npos)
      << parse_error(bad);
}

TEST(CrowdIo, ReaderAcceptsCrlfAndBlanksAroundFields) {
  const Crowd crowd = from_text("# crowdwalk-crowd version: 1\r\nid,x,y,vx,vy\r\n 3 , 1.25,2, -0.5 ,0\r\n");
  ASSERT_EQ(crowd.size(), 1);
  EXPECT_EQ(crowd.people[0], (Person{3, Vector2(1.25, 2.0), Vector2(-0.5, 0.0)}));
  EXPECT_EQ(from_text(kHeader).size(), 0);  // an empty crowd is valid
}

TEST(CrowdIo, MalformedFilesGiveExactMessages) {
  EXPECT_EQ(parse_error(""), "f.csv:1: expected '# crowdwalk-crowd version: 1', got end of file");
  EXPECT_EQ(parse_error("id,x,y,vx,vy\n"), "f.csv:1: expected '# crowdwalk-crowd version: 1', got 'id,x,y,vx,vy'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 2\nid,x,y,vx,vy\n"), "f.csv:1: expected format version 1, got '2'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: one\n"), "f.csv:1: expected format version 1, got 'one'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 1\n"),
            "f.csv:2: expected the column header 'id,x,y,vx,vy', got end of file");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 1\nid,x,y\n"),
            "f.csv:2: expected the column header 'id,x,y,vx,vy', got 'id,x,y'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 1\n# colour: blue\nid,x,y,vx,vy\n"),
            "f.csv:2: expected a header key (description, seed or settings.<name>), got 'colour'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 1\n# just a remark\nid,x,y,vx,vy\n"),
            "f.csv:2: expected a header line '# key: value', got '# just a remark'");
  EXPECT_EQ(parse_error("# crowdwalk-crowd version: 1\n# description: a\n# description: b\nid,x,y,vx,vy\n"),
            "f.csv:3: expected each header key once, got 'description' again (first on line 2)");
  EXPECT_EQ(parse_error(kHeader + "0,1,2,3\n"), "f.csv:3: expected 5 comma-separated fields (id,x,y,vx,vy), got 4");
  EXPECT_EQ(parse_error(kHeader + "0,1,2,3,4,5\n"), "f.csv:3: expected 5 comma-separated fields (id,x,y,vx,vy), got 6");
  EXPECT_EQ(parse_error(kHeader + "0,1,2,3,4\n\n"), "f.csv:4: expected a row 'id,x,y,vx,vy', got an empty line");
  EXPECT_EQ(parse_error(kHeader + "0,1,nan,3,4\n"), "f.csv:3: expected a finite number in column y, got 'nan'");
  EXPECT_EQ(parse_error(kHeader + "0,1,2,inf,4\n"), "f.csv:3: expected a finite number in column vx, got 'inf'");
  EXPECT_EQ(parse_error(kHeader + "0,1,2,3,1e999\n"), "f.csv:3: expected a finite number in column vy, got '1e999'");
  EXPECT_EQ(parse_error(kHeader + "0,1x,2,3,4\n"), "f.csv:3: expected a finite number in column x, got '1x'");
  EXPECT_EQ(parse_error(kHeader + "0,,2,3,4\n"), "f.csv:3: expected a finite number in column x, got ''");
  EXPECT_EQ(parse_error(kHeader + "-1,1,2,3,4\n"), "f.csv:3: expected an integer id in [0, 1048575], got '-1'");
  EXPECT_EQ(parse_error(kHeader + "1.5,1,2,3,4\n"), "f.csv:3: expected an integer id in [0, 1048575], got '1.5'");
  EXPECT_EQ(parse_error(kHeader + "7,1,2,3,4\n2,1,2,3,4\n7,0,0,0,0\n"),
            "f.csv:5: expected a unique id, got 7 again (first on line 3)");
}

TEST(CrowdIo, MalformedOriginGivesExactMessages) {
  Crowd crowd = generate_crowd(CrowdSettings{.size = 2}, 3);
  const std::string good = to_text(crowd);
  const auto replace = [&good](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_EQ(parse_error(replace("# seed: 3\n", "# seed: -3\n")), "f.csv:2: expected an unsigned 64-bit integer seed, got '-3'");
  EXPECT_EQ(parse_error(replace("# seed: 3\n", "")),
            "f.csv:2: expected '# seed: <integer>' before the settings, got 'settings.size' without a seed");
  EXPECT_EQ(parse_error(replace("# settings.crowd_speed: 0.5\n", "")),
            "f.csv:13: expected '# settings.crowd_speed: <value>' (every setting is required with a seed), got "
            "'id,x,y,vx,vy'");
  EXPECT_EQ(parse_error(replace("# settings.crowd_speed: 0.5\n", "# settings.crowd_speed: fast\n")),
            "f.csv:4: expected a finite number for settings.crowd_speed, got 'fast'");
  EXPECT_EQ(parse_error(replace("clip_lateral_speed: true", "clip_lateral_speed: yes")),
            "f.csv:6: expected true or false for settings.clip_lateral_speed, got 'yes'");
  EXPECT_EQ(parse_error(replace("size: 2\n", "size: two\n")), "f.csv:3: expected an integer for settings.size, got 'two'");
  EXPECT_EQ(parse_error(replace("# settings.size: 2\n", "# settings.size: 2\n# settings.colour: blue\n")),
            "f.csv:4: expected a known setting, got 'settings.colour'");
  EXPECT_EQ(parse_error(replace("# settings.crowd_speed: 0.5\n", "# settings.crowd_speed: -1\n")),
            "f.csv: CrowdSettings::crowd_speed: expected a finite number >= 0, got -1");
  EXPECT_EQ(parse_error(replace("# settings.size: 2\n", "# settings.size: 3\n")),
            "f.csv: expected 3 rows (settings.size), got 2");
}

TEST(CrowdIo, WriteRefusesInvalidCrowds) {
  Crowd crowd;
  crowd.people = {Person{1, Vector2(0, 0), Vector2(0, 0)}, Person{1, Vector2(1, 0), Vector2(0, 0)}};
  try {
    (void)to_text(crowd);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "write_crowd: people[1].id: expected a unique id, got 1 (also people[0])");
  }
  crowd.people[1].id = 2;
  crowd.people[1].velocity.y() = std::nan("");
  EXPECT_THROW((void)to_text(crowd), InvalidInput);
  crowd.people[1].velocity.y() = 0;
  crowd.description = "two\nlines";
  EXPECT_THROW((void)to_text(crowd), InvalidInput);
  crowd.description.clear();
  crowd.origin = CrowdOrigin{1, CrowdSettings{}};  // size 16 ≠ 2 people
  try {
    (void)to_text(crowd);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "write_crowd: expected 16 people (origin.settings.size), got 2");
  }
}

TEST(CrowdIo, SaveIsAtomicAndLoadReadsItBack) {
  const fs::path dir = scratch_dir();
  const fs::path path = dir / "crowd.csv";
  const Crowd crowd = generate_crowd(CrowdSettings{}, 2016);
  save_crowd(path, crowd);
  for (const auto& entry : fs::directory_iterator(dir)) {  // no temporary left beside it
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  expect_bit_identical(load_crowd(path), crowd);
  // Overwrite in place.
  const Crowd other = generate_crowd(CrowdSettings{}, 2017);
  save_crowd(path, other);
  expect_bit_identical(load_crowd(path), other);
  // A failed save leaves the previous file untouched.
  Crowd bad = other;
  bad.people[0].position.x() = kInfinity;
  EXPECT_THROW(save_crowd(path, bad), InvalidInput);
  expect_bit_identical(load_crowd(path), other);

  try {
    (void)load_crowd(dir / "absent.csv");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "absent.csv").string() + ": expected a readable crowd file, got No such file or directory");
  }
  EXPECT_THROW(save_crowd(dir / "no" / "such" / "dir.csv", crowd), InvalidInput);
  // Errors from disk name the path and line.
  { std::ofstream(dir / "bad.csv") << kHeader << "0,1,2,3\n"; }
  try {
    (void)load_crowd(dir / "bad.csv");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "bad.csv").string() + ":3: expected 5 comma-separated fields (id,x,y,vx,vy), got 4");
  }
}

TEST(CrowdSet, SaveLoadRoundTrip) {
  const fs::path dir = scratch_dir() / "set";
  const auto crowds = generate_crowd_set(CrowdSettings{}, 2016, 12);
  save_crowd_set(dir, crowds);
  EXPECT_TRUE(fs::exists(dir / "crowd-000.csv"));
  EXPECT_TRUE(fs::exists(dir / "crowd-011.csv"));
  const auto back = load_crowd_set(dir);
  ASSERT_EQ(back.size(), crowds.size());
  for (std::size_t k = 0; k < crowds.size(); ++k) expect_bit_identical(back[k], crowds[k]);
  // Every stored crowd can be replayed alone from its seed.
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(generate_crowd(back[k].origin->settings, back[k].origin->seed).people, back[k].people);
  }
  // Re-saving the same number (or more) overwrites; fewer is refused before anything is written.
  save_crowd_set(dir, crowds);
  try {
    save_crowd_set(dir, std::span<const Crowd>(crowds).first(5));
    FAIL();
  } catch (const InvalidInput& e) {
    const std::string message = e.what();
    const std::string prefix = dir.string() + ": expected no crowd file beyond crowd 4 (the set being saved has 5), got crowd-0";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix);
    EXPECT_NE(message.find(".csv (remove it or save into an empty folder)"), std::string::npos) << message;
  }
  EXPECT_EQ(load_crowd_set(dir).size(), 12u);
}

TEST(CrowdSet, NamesAndMissingMembers) {
  EXPECT_EQ(crowd_set_file_name(0), "crowd-000.csv");
  EXPECT_EQ(crowd_set_file_name(99), "crowd-099.csv");
  EXPECT_EQ(crowd_set_file_name(1234), "crowd-1234.csv");
  EXPECT_EQ(crowd_set_seed(5, 3), derive_seed(5, 3));

  const fs::path dir = scratch_dir();
  try {
    (void)load_crowd_set(dir);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": expected crowd files crowd-000.csv, crowd-001.csv, …, got none");
  }
  const auto crowds = generate_crowd_set(CrowdSettings{.size = 3}, 1, 3);
  save_crowd_set(dir, crowds);
  { std::ofstream(dir / "notes.txt") << "ignored\n"; }
  EXPECT_EQ(load_crowd_set(dir).size(), 3u);
  fs::remove(dir / "crowd-001.csv");
  try {
    (void)load_crowd_set(dir);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": expected crowd-001.csv, got crowd-002.csv next (a member is missing)");
  }
  fs::rename(dir / "crowd-002.csv", dir / "crowd-1.csv");
  try {
    (void)load_crowd_set(dir);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), dir.string() + ": expected crowd file names like crowd-001.csv, got crowd-1.csv");
  }
  try {
    (void)load_crowd_set(dir / "notes.txt");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "notes.txt").string() + ": expected a folder of crowd files, got a file");
  }
}

}  // namespace
}  // namespace crowdwalk::crowd
