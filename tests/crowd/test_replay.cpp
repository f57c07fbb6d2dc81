// Replayed recordings: every recorded sample of Zara 01 and 02 comes back exactly, people enter
// and leave as recorded, positions between samples are interpolated, a window outside the data
// is refused, and a replayed person handed over to ORCA or social force avoids the robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "crowdwalk/core/error.hpp"
#include "crowdwalk/crowd/crowd_model_settings.hpp"
#include "crowdwalk/crowd/replay_crowd.hpp"

namespace crowdwalk::crowd {
namespace {

const std::string kData = std::string(CROWDWALK_SOURCE_DIR) + "/data/ucy/";

UcyPlacement identity_at(double t0) {
  UcyPlacement p;
  p.time = t0;
  p.world_anchor = Vector2::Zero();
  p.placed_anchor = Vector2::Zero();
  p.rotation = 0.0;
  p.min_initial_distance = 0.0;
  return p;
}

double grid_time(int k) { return std::round(static_cast<double>(k) * 0.1 * 1e9) / 1e9; }

TEST(Replay, ReproducesEveryRecordedSampleExactly) {
  for (const char* name : {"crowds_zara01.txt", "crowds_zara02.txt"}) {
    const UcyRecording recording = load_ucy(kData + name);
    double first = kInfinity, last = -kInfinity;
    for (const UcyTrack& track : recording.tracks) {
      first = std::min(first, track.start_time());
      last = std::max(last, track.end_time());
    }
    ReplayCrowd replay(recording, identity_at(first));
    Index checked = 0;
    const RobotAgent robot{Vector2(1e3, 1e3), Vector2::Zero(), 0.25};
    for (int k = 0; first + grid_time(k) <= last + 1e-9; ++k) {
      if (k > 0) replay.advance(grid_time(k), robot);
      const double t = first + grid_time(k);
      // Who is present: exactly the tracks that cover t.
      std::set<Index> expected_ids, ids;
      for (const UcyTrack& track : recording.tracks) {
        if (track.start_time() - 1e-9 <= t && t <= track.end_time() + 1e-9) expected_ids.insert(track.id);
      }
      for (const Person& p : replay.people()) ids.insert(p.id);
      ASSERT_EQ(ids, expected_ids) << name << " t = " << t;
      for (const UcyTrack& track : recording.tracks) {
        for (const UcySample& s : track.samples) {
          if (std::abs(s.time - t) > 1e-9) continue;
          const auto it = std::find_if(replay.people().begin(), replay.people().end(),
                                       [&](const Person& p) { return p.id == track.id; });
          ASSERT_NE(it, replay.people().end());
          ASSERT_EQ(it->position, s.position) << name << " person " << track.id << " t = " << t;
          ASSERT_EQ(it->velocity, s.velocity) << name << " person " << track.id << " t = " << t;
          ++checked;
        }
      }
    }
    Index samples = 0;
    for (const UcyTrack& track : recording.tracks) samples += static_cast<Index>(track.samples.size());
    EXPECT_EQ(checked, samples) << name;
  }
}

UcyRecording synthetic(const std::string& text) {
  std::istringstream in(text);
  return parse_ucy(in, "s.txt");
}

TEST(Replay, InterpolatesBetweenSamplesAndPlacesTheRecording) {
  // Person 1 walks (0,0) → (0.4,0) → (0.8,0.4) at frames 0, 10, 20; person 2 appears at frame 10.
  const UcyRecording rec = synthetic("0 1 0 0\n10 1 0.4 0\n20 1 0.8 0.4\n10 2 5 5\n20 2 5 6\n");
  UcyPlacement placement = identity_at(0.0);
  placement.placed_anchor = Vector2(1.0, 2.0);
  placement.rotation = std::numbers::pi / 2;  // x → y
  ReplayCrowd replay(rec, placement);
  ASSERT_EQ(replay.people().size(), 1u);
  const RobotAgent robot{};
  replay.advance(0.2, robot);  // halfway between samples 0 and 1
  ASSERT_EQ(replay.people().size(), 1u);
  EXPECT_NEAR((replay.people()[0].position - Vector2(1.0, 2.2)).norm(), 0.0, 1e-12);
  replay.advance(0.6, robot);
  ASSERT_EQ(replay.people().size(), 2u);  // person 2 has entered
  EXPECT_EQ(replay.people()[1].id, 2);
  // (5, 5.5) rotated by 90°: (−5.5, 5), plus (1, 2).
  EXPECT_NEAR((replay.people()[1].position - Vector2(-4.5, 7.0)).norm(), 0.0, 1e-12);
  replay.advance(0.9, robot);
  EXPECT_TRUE(replay.people().empty());  // both tracks ended at 0.8 s
  replay.reset();
  EXPECT_EQ(replay.people().size(), 1u);
}

TEST(Replay, RefusesAWindowOutsideTheData) {
  const UcyRecording rec = synthetic("0 1 0 0\n10 1 0.4 0\n20 1 0.8 0.4\n");
  CrowdModelSettings s;
  s.model = "replay";
  s.replay.file = "s.txt";
  s.replay.start_time = 0.4;
  try {
    (void)make_crowd_model(s, CrowdModelInput{.recording = &rec, .duration = 1.0});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_STREQ(e.what(), "s.txt: replay window [0.40000000000000002, 1.3999999999999999] s: expected it within the "
                           "recording's [0, 0.80000000000000004] s");
  }
  s.replay.start_time = 0.0;
  EXPECT_NO_THROW((void)make_crowd_model(s, CrowdModelInput{.recording = &rec, .duration = 0.8}));
}

// A window as a seeded model (doc/crowd.md §12): the seed draws the start on the recording's
// samples, j·0.4 s with j uniform in {0, …, ⌊spread/step⌋}, and the lateral offset uniform in
// [−L, L); seed k gives its window back; no spread is the window itself.
TEST(Replay, SeededWindowsDrawTheirStartAndLateralOffsetInTheirRanges) {
  ReplaySettings r;
  r.start_time = 210.0;
  r.start_time_spread = 20.0;
  r.lateral_spread = 1.5;
  std::vector<Index> count(51, 0);
  double low = kInfinity, high = -kInfinity;
  for (std::uint64_t seed = 0; seed < 5100; ++seed) {
    r.seed = seed;
    const ReplaySettings w = r.seeded();
    EXPECT_EQ(w, r.seeded());  // seed k gives its window back
    const double j = (w.start_time - 210.0) / 0.4;
    ASSERT_NEAR(j, std::round(j), 1e-9) << seed;
    ASSERT_GE(std::round(j), 0.0);
    ASSERT_LE(std::round(j), 50.0);
    EXPECT_EQ(w.start_time, 210.0 + std::round(j) * 0.4);
    ++count[static_cast<std::size_t>(std::round(j))];
    const double d = w.placed_anchor.y() - r.placed_anchor.y();
    EXPECT_GE(d, -1.5);
    EXPECT_LT(d, 1.5);
    EXPECT_EQ(w.placed_anchor.x(), r.placed_anchor.x());
    low = std::min(low, d);
    high = std::max(high, d);
    EXPECT_EQ(w.start_time_spread, 0.0);
    EXPECT_EQ(w.lateral_spread, 0.0);
  }
  // 100 expected per start (σ ≈ 10): every start is drawn, none twice as often as another.
  EXPECT_GT(*std::min_element(count.begin(), count.end()), 60);
  EXPECT_LT(*std::max_element(count.begin(), count.end()), 140);
  EXPECT_LT(low, -1.49);
  EXPECT_GT(high, 1.49);
  // Without spreads the window is the settings, whatever the seed.
  ReplaySettings plain;
  plain.start_time = 220.0;
  plain.seed = 99;
  EXPECT_EQ(plain.seeded(), plain);
  // Spreads are checked.
  CrowdModelSettings bad;
  bad.replay.start_time_spread = -1.0;
  EXPECT_THROW(bad.validate(), InvalidInput);
  bad.replay.start_time_spread = 0.0;
  bad.replay.start_time_step = 0.0;
  EXPECT_THROW(bad.validate(), InvalidInput);
  // A step so small that the starts outnumber what one uniform draw can reach (spread / step
  // overflows to inf at the smallest denormal) is refused by name, not turned into an infinite start.
  bad.replay.start_time_spread = 20.0;
  bad.replay.start_time_step = 5e-324;
  try {
    bad.validate();
    ADD_FAILURE() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("replay.start_time_step: expected a step giving at most 2^53 starts"),
              std::string::npos)
        << e.what();
  }
  bad.replay.start_time_step = 20.0 / 9007199254740992.0;  // spread / step = 2^53: allowed
  EXPECT_NO_THROW(bad.validate());
}

// A seeded window still replays every recorded sample of its window exactly: the start falls on
// a sample and the lateral offset only adds δ to every y (identity placement otherwise). And the
// whole spread must lie in the data: every seed's window is then valid.
TEST(Replay, SeededWindowsReproduceEveryRecordedSampleExactly) {
  const UcyRecording recording = load_ucy(kData + "crowds_zara01.txt");
  CrowdModelSettings s;
  s.model = "replay";
  s.replay.file = "crowds_zara01.txt";
  s.replay.start_time = 210.0;
  s.replay.start_time_spread = 20.0;
  s.replay.lateral_spread = 1.5;
  s.replay.auto_anchor = false;
  s.replay.anchor = Vector2::Zero();
  s.replay.placed_anchor = Vector2::Zero();
  s.replay.auto_rotation = false;
  s.replay.rotation = 0.0;
  const double duration = 20.0;
  const RobotAgent robot{Vector2(1e3, 1e3), Vector2::Zero(), 0.25};
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    s.replay.seed = seed;
    const ReplaySettings w = s.replay.seeded();
    const double t0 = w.start_time;
    const double delta = w.placed_anchor.y();
    const auto model =
        make_crowd_model(s, CrowdModelInput{.recording = &recording, .duration = duration, .min_separation = 0.0});
    Index checked = 0, expected = 0;
    for (int k = 0; grid_time(k) <= duration + 1e-9; ++k) {
      if (k > 0) model->advance(grid_time(k), robot);
      const double t = t0 + grid_time(k);
      for (const UcyTrack& track : recording.tracks) {
        for (const UcySample& sample : track.samples) {
          if (std::abs(sample.time - t) > 1e-9) continue;
          ++expected;
          const auto it = std::find_if(model->people().begin(), model->people().end(),
                                       [&](const Person& p) { return p.id == track.id; });
          ASSERT_NE(it, model->people().end()) << "seed " << seed << " person " << track.id << " t = " << t;
          ASSERT_EQ(it->position, Vector2(sample.position.x(), sample.position.y() + delta)) << "seed " << seed;
          ASSERT_EQ(it->velocity, sample.velocity) << "seed " << seed;
          ++checked;
        }
      }
    }
    EXPECT_EQ(checked, expected);
    EXPECT_GT(checked, 200) << "seed " << seed;  // 20 s of Zara 01: hundreds of samples
  }
  // The spread reaches beyond the data: refused for every seed, before any draw.
  s.replay.start_time = 330.0;
  try {
    (void)make_crowd_model(s, CrowdModelInput{.recording = &recording, .duration = duration});
    FAIL() << "no error";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("replay window [330, 370] s: expected it within the recording's [0, "),
              std::string::npos)
        << e.what();
  }
}

TEST(Replay, HandedOverPeopleAvoidTheRobot) {
  // A person recorded walking straight through the robot's place (0, 0) at 1 m/s.
  std::string text;
  for (int i = 0; i <= 25; ++i) text += std::to_string(10 * i) + " 7 " + std::to_string(5.0 - 0.4 * i) + " 0.01\n";
  const UcyRecording rec = synthetic(text);
  for (const char* handover : {"none", "orca", "social-force"}) {
    CrowdModelSettings s;
    s.model = "replay";
    s.replay.file = "s.txt";
    s.replay.auto_anchor = false;
    s.replay.anchor = Vector2::Zero();
    s.replay.placed_anchor = Vector2::Zero();
    s.replay.auto_rotation = false;
    s.replay.handover = handover;
    s.replay.handover_distance = 3.0;
    s.orca.robot_share = 1.0;
    const auto model = make_crowd_model(s, CrowdModelInput{.recording = &rec, .duration = 10.0});
    const RobotAgent robot{Vector2::Zero(), Vector2::Zero(), 0.25};
    double min_distance = kInfinity;
    for (int k = 1; k <= 100; ++k) {
      model->advance(grid_time(k), robot);
      for (const Person& p : model->people()) min_distance = std::min(min_distance, p.position.norm());
    }
    if (std::string(handover) == "none") {
      EXPECT_LT(min_distance, 0.02);
    } else {
      // ORCA keeps the two discs apart; social force (soft) keeps clear of the robot's disc.
      EXPECT_GE(min_distance, std::string(handover) == "orca" ? 0.5 - 1e-9 : 0.25) << handover;
      const auto* replay = dynamic_cast<const ReplayCrowd*>(model.get());
      ASSERT_NE(replay, nullptr);
      EXPECT_EQ(replay->handed_over(), std::vector<Index>{7});
    }
  }
}

}  // namespace
}  // namespace crowdwalk::crowd
