// Sessions split at rests (analysis/model/episodes.h): a synthetic session of three known
// episodes (one beyond reach), a synthetic one-episode take, and the developer captures.
#include "analysis/model/episodes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/io/readers.h"
#include "analysis/stance/analysis_input.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

using synth::Foot;
using synth::step_to;

struct Analysed {
  stance::Take take;
  stance::PelvisPath path;
};

Analysed analyse(const io::Capture& c) {
  stance::AnalyzeTakeJob job;
  job.capture = &c;
  Analysed a;
  job.pelvis_path = &a.path;
  auto t = job.Run();
  EXPECT_TRUE(t.ok()) << t.error().message();
  if (t.ok()) a.take = t.value();
  return a;
}

// Three episodes with pauses of 2 s: two steps forward (left first), a side step to the right
// (right first), then four steps 0.85 m forward and to the left (right first): farther than 0.4
// body heights.
synth::StepScript three_episode_session() {
  synth::StepScript s;
  s.name = "session";
  s.pelvis_start = {0.2, -0.1, synth::deg_to_rad(20.0)};
  s.steps = {step_to(Foot::kLeft, 0.80, 0.50, -0.10, 0.30, 0.0),
             step_to(Foot::kRight, 1.45, 0.50, 0.10, 0.30, 0.0),
             step_to(Foot::kRight, 4.00, 0.50, 0.30, 0.30, 0.0),
             step_to(Foot::kLeft, 4.65, 0.50, 0.10, 0.30, 0.0),
             step_to(Foot::kRight, 7.20, 0.50, 0.10, 0.55, 0.0),
             step_to(Foot::kLeft, 7.85, 0.50, -0.10, 0.85, 0.0),
             step_to(Foot::kRight, 8.50, 0.50, 0.10, 1.05, 0.0),
             step_to(Foot::kLeft, 9.15, 0.50, -0.10, 1.20, 0.0)};
  return s;
}

TEST(Episodes, SyntheticSessionSplitsIntoItsKnownEpisodes) {
  auto take = synth::generate_take(three_episode_session());
  ASSERT_TRUE(take.ok()) << take.error().message();
  const Analysed a = analyse(take->capture);
  ASSERT_EQ(a.path.x.size(), a.take.analysed_last_frame - a.take.analysed_first_frame + 1);
  EpisodeSettings settings;
  const SessionSplit split = split_session(a.take, a.path, settings);
  EXPECT_FALSE(split.single);
  EXPECT_TRUE(split.not_rest_to_rest.empty());
  ASSERT_EQ(split.rests.size(), 4u);
  ASSERT_EQ(split.episodes.size(), 3u);
  const double bh = a.take.body_height_m;
  struct Truth {
    stance::Foot foot;
    int moves;
    double dx_m, dy_m;  // in the episode's initial body frame
    double first_lift_s;
  };
  const Truth truth[3] = {{stance::Foot::kLeft, 2, 0.0, 0.30, 0.80},
                          {stance::Foot::kRight, 2, 0.20, 0.0, 4.00},
                          {stance::Foot::kRight, 4, -0.20, 0.825, 7.20}};
  for (int i = 0; i < 3; ++i) {
    const TakeRecord& r = split.episodes[i];
    SCOPED_TRACE("episode " + std::to_string(i + 1));
    EXPECT_EQ(r.take.name, a.take.name + ".ep" + std::to_string(i + 1));
    EXPECT_EQ(r.episode.index, i + 1);
    EXPECT_EQ(r.episode.count, 3);
    ASSERT_TRUE(r.take.starting_foot.has_value());
    EXPECT_EQ(*r.take.starting_foot, truth[i].foot);
    EXPECT_EQ(r.take.step_count, truth[i].moves);
    EXPECT_NEAR(r.take.dx_m, truth[i].dx_m, 0.02);
    EXPECT_NEAR(r.take.dy_m, truth[i].dy_m, 0.02);
    EXPECT_NEAR(r.take.gamma_deg, 0.0, 2.0);
    EXPECT_NEAR(r.take.dx_bh, r.take.dx_m / bh, 1e-12);
    // The movement starts when the pelvis leaves its rest: the generator moves it from 0.1 s
    // after the first lift.
    EXPECT_NEAR(r.episode.motion_start_s, truth[i].first_lift_s + 0.1, 0.1);
    EXPECT_GT(r.episode.motion_end_s, r.episode.motion_start_s);
    // Stances lie inside the episode.
    for (const stance::Stance& s : r.take.stances) {
      EXPECT_GE(s.start_frame, r.take.analysed_first_frame);
      EXPECT_LE(s.end_frame, r.take.analysed_last_frame);
    }
  }
  EXPECT_TRUE(split.episodes[0].episode.in_range);
  EXPECT_TRUE(split.episodes[1].episode.in_range);
  EXPECT_FALSE(split.episodes[2].episode.in_range);
  EXPECT_EQ(split.episodes[2].episode.out_of_range_reason.rfind("out of range: target 0.45", 0), 0u)
      << split.episodes[2].episode.out_of_range_reason;
  // With a longer reach the third episode is in range.
  settings.max_reach_bh = 0.6;
  EXPECT_TRUE(split_session(a.take, a.path, settings).episodes[2].episode.in_range);
}

TEST(Episodes, OneEpisodeTakeKeepsItsOwnAnalysis) {
  auto script = synth::make_scenario("turn135-left50");
  ASSERT_TRUE(script.ok());
  auto take = synth::generate_take(script.value());
  ASSERT_TRUE(take.ok());
  const Analysed a = analyse(take->capture);
  const SessionSplit split = split_session(a.take, a.path, EpisodeSettings{});
  ASSERT_TRUE(split.single);
  ASSERT_EQ(split.episodes.size(), 1u);
  const TakeRecord& r = split.episodes[0];
  EXPECT_EQ(r.take.name, a.take.name);
  EXPECT_EQ(r.take.dx_bh, a.take.dx_bh);
  EXPECT_EQ(r.take.step_count, 4);
  // 0.5 m = 0.27 bh, in range.
  EXPECT_TRUE(r.episode.in_range) << r.episode.out_of_range_reason;
  EXPECT_NEAR(r.episode.motion_start_s, 0.90, 0.1);
}

TEST(Episodes, CmuWalkIsOneEpisodeBeyondReach) {
  HOLOSTEP_SHARED_FILE(file, "cmu-stepping/131_02.bvh");
  auto c = io::read_capture(file, stance::analysis_read_options("auto"));
  ASSERT_TRUE(c.ok()) << c.error().message();
  const Analysed a = analyse(c.value());
  const SessionSplit split = split_session(a.take, a.path, EpisodeSettings{});
  // SOURCE.md: rest, a 1.68 m stylised walk, rest.
  ASSERT_TRUE(split.single);
  EXPECT_FALSE(split.episodes[0].episode.in_range);
  EXPECT_EQ(split.episodes[0].episode.out_of_range_reason.rfind("out of range: target 1.0", 0), 0u)
      << split.episodes[0].episode.out_of_range_reason;
}

TEST(Episodes, CmuHopIsOneEpisodeBeyondReach) {
  HOLOSTEP_SHARED_FILE(file, "cmu-stepping/131_03.bvh");
  auto c = io::read_capture(file, stance::analysis_read_options("auto"));
  ASSERT_TRUE(c.ok()) << c.error().message();
  const Analysed a = analyse(c.value());
  const SessionSplit split = split_session(a.take, a.path, EpisodeSettings{});
  ASSERT_EQ(split.episodes.size(), 1u);
  EXPECT_FALSE(split.episodes[0].episode.in_range);
}

TEST(Episodes, HundredStyleTransitionsHaveNoRest) {
  HOLOSTEP_SHARED_FILE(file, "100style-transitions/Neutral_TR1.bvh");
  auto c = io::read_capture(file, stance::analysis_read_options("auto"));
  ASSERT_TRUE(c.ok()) << c.error().message();
  const Analysed a = analyse(c.value());
  const SessionSplit split = split_session(a.take, a.path, EpisodeSettings{});
  // SOURCE.md: no full rest in these 20 s (near-stops only), starting in motion.
  EXPECT_TRUE(split.episodes.empty());
  ASSERT_FALSE(split.not_rest_to_rest.empty());
  EXPECT_EQ(split.not_rest_to_rest[0].rfind("not rest to rest", 0), 0u);
}

TEST(Episodes, SeedTrialIsOneEpisode) {
  HOLOSTEP_SHARED_FILE(file, "epfl-stepping-subject12/101.c3d");
  auto c = io::read_capture(file, stance::analysis_read_options("auto"));
  ASSERT_TRUE(c.ok()) << c.error().message();
  const Analysed a = analyse(c.value());
  EpisodeSettings settings;
  settings.max_reach_bh = 0.6;
  const SessionSplit split = split_session(a.take, a.path, settings);
  ASSERT_TRUE(split.single);
  EXPECT_TRUE(split.episodes[0].episode.in_range);
  // The first lift of trial 101 is at 1.02 s; the weight shift starts before it.
  EXPECT_LT(split.episodes[0].episode.motion_start_s, 1.02);
  EXPECT_GT(split.episodes[0].episode.motion_start_s, 0.25);
}

}  // namespace
}  // namespace holostep::model
