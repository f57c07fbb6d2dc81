// UCY loader: parsing (exact messages on strings), finite-difference velocities against a hand
// computation, and snapshots placed in front of the robot; the real recordings are read from
// data/ucy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/ucy.hpp"
#include "test_data.hpp"

namespace crowdwalk::crowd {
namespace {

UcyRecording from_text(const std::string& text) {
  std::istringstream in(text);
  return parse_ucy(in, "z.txt");
}

std::string parse_error(const std::string& text) {
  try {
    (void)from_text(text);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "no error";
}

TEST(Ucy, ParsesTracksWithFiniteDifferenceVelocities) {
  // Person 2 walks (0,0) → (0.4,0) → (1.2,0.4) at frames 0, 10, 20 (0.4 s apart); person 5 has one sample.
  const auto rec = from_text("0.0\t2.0\t0\t0\n10\t2\t0.4\t0\n0\t5\t3\t3\n\n20.0 2.0 1.2 0.4\n");
  ASSERT_EQ(rec.tracks.size(), 1u);
  EXPECT_EQ(rec.skipped_tracks, 1);
  const UcyTrack& t = rec.tracks[0];
  EXPECT_EQ(t.id, 2);
  ASSERT_EQ(t.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(t.samples[1].time, 0.4);
  EXPECT_NEAR((t.samples[0].velocity - Vector2(1.0, 0.0)).norm(), 0.0, 1e-12);  // forward
  EXPECT_NEAR((t.samples[1].velocity - Vector2(1.5, 0.5)).norm(), 0.0, 1e-12);  // central
  EXPECT_NEAR((t.samples[2].velocity - Vector2(2.0, 1.0)).norm(), 0.0, 1e-12);  // backward
  EXPECT_TRUE(t.covers(0.8));
  EXPECT_FALSE(t.covers(0.81));
  // Interpolation: at a sample it is the sample; halfway it is the mean.
  EXPECT_EQ(t.state_at(0.4).position, t.samples[1].position);
  EXPECT_EQ(t.state_at(0.8).position, t.samples[2].position);
  const Person mid = t.state_at(0.6);
  EXPECT_NEAR((mid.position - Vector2(0.8, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((mid.velocity - Vector2(1.75, 0.75)).norm(), 0.0, 1e-12);
}

TEST(Ucy, MalformedLinesGiveExactMessages) {
  EXPECT_EQ(parse_error("0 1 2\n"), "z.txt:1: expected 4 fields (frame person_id x y), got 3");
  EXPECT_EQ(parse_error("0 1 2 3\n10 1 x 3\n"), "z.txt:2: expected a finite number for x, got 'x'");
  EXPECT_EQ(parse_error("0 1.5 2 3\n"), "z.txt:1: expected a non-negative integer person_id, got '1.5'");
  EXPECT_EQ(parse_error("0 1 2 nan\n"), "z.txt:1: expected a finite number for y, got 'nan'");
  EXPECT_EQ(parse_error("0 1 2 3\n10 1 2 3\n0 1 4 4\n"),
            "z.txt:3: expected one sample per person and frame, got person 1 at frame 0 again (first on line 1)");
}

TEST(Ucy, SnapshotIsPlacedInFrontOfTheRobot) {
  // Three people walking toward +y in the world; the default rotation turns them toward −x.
  const auto rec = from_text("0 1 10 10\n10 1 10 10.4\n0 2 11 10\n10 2 11 10.4\n0 3 12 9\n10 3 12 9.4\n");
  const Crowd crowd = crowd_from_ucy(rec, UcyPlacement{.time = 0.2});
  ASSERT_EQ(crowd.size(), 3);
  Vector2 centroid = Vector2::Zero();
  for (const Person& p : crowd.people) {
    EXPECT_NEAR((p.velocity - Vector2(-1.0, 0.0)).norm(), 0.0, 1e-12);
    centroid += p.position / 3.0;
  }
  EXPECT_NEAR((centroid - Vector2(6.0, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(crowd.origin.has_value());
  EXPECT_EQ(crowd.description.substr(0, 22), "UCY z.txt at t0 = 0.20");
  // Explicit placement: no rotation, anchor mapped to (2, 0); the area filter drops person 3.
  const Crowd placed = crowd_from_ucy(
      rec, UcyPlacement{.time = 0.0, .world_anchor = Vector2(10, 10), .placed_anchor = Vector2(2, 0), .rotation = 0.0,
                        .area_x_max = 3.5});
  ASSERT_EQ(placed.size(), 2);
  EXPECT_EQ(placed.people[0].id, 1);
  EXPECT_NEAR((placed.people[1].position - Vector2(3, 0)).norm(), 0.0, 1e-12);
  // Nobody present.
  EXPECT_THROW((void)crowd_from_ucy(rec, UcyPlacement{.time = 5.0}), InvalidInput);
}

TEST(Ucy, Zara01MatchesItsReadme) {
  const auto path = ::crowdwalk::testing::repository_path("data/ucy/crowds_zara01.txt");
  const UcyRecording rec = load_ucy(path);
  // README: 148 people over about 360 s, median speed about 1.15 m/s; 5153 lines.
  EXPECT_EQ(static_cast<Index>(rec.tracks.size()) + rec.skipped_tracks, 148);
  std::size_t samples = 0;
  std::vector<double> speeds;
  double end = 0.0;
  for (const UcyTrack& t : rec.tracks) {
    samples += t.samples.size();
    end = std::max(end, t.end_time());
    for (std::size_t i = 1; i < t.samples.size(); ++i) ASSERT_GT(t.samples[i].time, t.samples[i - 1].time);
    for (const UcySample& s : t.samples) speeds.push_back(s.velocity.norm());
  }
  EXPECT_EQ(samples + static_cast<std::size_t>(rec.skipped_tracks), 5153u);
  EXPECT_NEAR(end, 360.0, 15.0);
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2), speeds.end());
  EXPECT_NEAR(speeds[speeds.size() / 2], 1.15, 0.15);

  // The first line of the file is person 1 at frame 0: check its forward difference by hand.
  std::ifstream file(path);
  double frame, id, x, y;
  std::vector<Vector2> person1;
  while (file >> frame >> id >> x >> y)
    if (id == 1.0) person1.push_back(Vector2(x, y));
  const auto track = std::find_if(rec.tracks.begin(), rec.tracks.end(), [](const UcyTrack& t) { return t.id == 1; });
  ASSERT_NE(track, rec.tracks.end());
  ASSERT_GE(person1.size(), 2u);
  EXPECT_NEAR((track->samples[0].velocity - (person1[1] - person1[0]) / 0.4).norm(), 0.0, 1e-12);

  // A snapshot at t0 = 220 s (18 people present): everybody inside the area and at ≥ d0 from the robot, walking toward −x on average.
  const Crowd crowd = crowd_from_ucy(rec, UcyPlacement{.time = 220.0});
  ASSERT_GT(crowd.size(), 0);
  Vector2 mean_velocity = Vector2::Zero();
  for (const Person& p : crowd.people) {
    EXPECT_GE(p.position.x(), 1.0);
    EXPECT_LE(p.position.x(), 11.0);
    EXPECT_GE(p.position.y(), -4.0);
    EXPECT_LE(p.position.y(), 4.0);
    EXPECT_GE(p.position.norm(), 0.5);
    mean_velocity += p.velocity / static_cast<double>(crowd.size());
  }
  EXPECT_LT(mean_velocity.x(), 0.0);
}

TEST(Ucy, Zara02Loads) {
  const auto path = ::crowdwalk::testing::repository_path("data/ucy/crowds_zara02.txt");
  const UcyRecording rec = load_ucy(path);
  EXPECT_EQ(static_cast<Index>(rec.tracks.size()) + rec.skipped_tracks, 204);
}

}  // namespace
}  // namespace crowdwalk::crowd
