// Synthetic round trip: takes generated with known stances (pivots, side and back steps, final
// micro-adjustments, noise, occlusion gaps, 480 and 60 Hz) are recovered by the whole analysis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "analysis/io/marker_set.h"
#include "analysis/stance/analyze_take.h"
#include "analysis/stance/take_frame.h"
#include "analysis/synth/scenarios.h"
#include "analysis/synth/synthetic_take.h"

namespace holostep::stance {
namespace {

struct Case {
  std::string scenario;
  double rate_hz;
  double noise_mm;
  bool gap;
};

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string n = info.param.scenario + "_" + std::to_string(static_cast<int>(info.param.rate_hz)) +
                  "hz" + (info.param.noise_mm > 0 ? "_noise" : "") + (info.param.gap ? "_gap" : "");
  for (char& c : n) {
    if (c == '-') c = '_';
  }
  return n;
}

synth::SyntheticTake make(const Case& c) {
  auto script = synth::make_scenario(c.scenario);
  EXPECT_TRUE(script.ok()) << script.error().message();
  synth::TakeOptions opt;
  opt.rate_hz = c.rate_hz;
  opt.noise_mm = c.noise_mm;
  opt.seed = 7;
  if (c.gap) opt.gaps.push_back({"M001", 1.0, 0.2});  // one front marker of the left foot
  auto take = synth::generate_take(script.value(), opt);
  EXPECT_TRUE(take.ok()) << take.error().message();
  return take.value();
}

Take analyze(const io::Capture& capture) {
  AnalyzeTakeJob job;
  job.capture = &capture;
  auto take = job.Run();
  EXPECT_TRUE(take.ok()) << take.error().message();
  return take.ok() ? take.value() : Take{};
}

Foot foot_of(synth::Foot f) { return f == synth::Foot::kLeft ? Foot::kLeft : Foot::kRight; }

// Largest horizontal distance of any marker of `foot` from its mean position over the stance's
// pinned part (the BVH validation's "within 1 cm of its mean pose"; gaps skipped).
double pinned_slide_m(const io::Capture& capture, Foot foot, const Stance& s) {
  auto match = io::match_marker_set(capture);
  EXPECT_TRUE(match.ok());
  if (!match.ok()) return 1e9;
  const auto first = static_cast<std::size_t>(std::lround(s.pinned_start_s * capture.rate_hz));
  const auto last = static_cast<std::size_t>(std::lround(s.pinned_end_s * capture.rate_hz));
  double worst = 0.0;
  for (int index : foot == Foot::kLeft ? match->left_foot : match->right_foot) {
    const io::Trajectory& t = capture.markers[static_cast<std::size_t>(index)];
    double mx = 0.0;
    double my = 0.0;
    int n = 0;
    for (std::size_t f = first; f <= last && f < t.frames(); ++f) {
      if (!t.valid(f)) continue;
      mx += t.x(f);
      my += t.y(f);
      ++n;
    }
    if (n == 0) continue;
    mx /= n;
    my /= n;
    for (std::size_t f = first; f <= last && f < t.frames(); ++f) {
      if (t.valid(f)) worst = std::max(worst, std::hypot(t.x(f) - mx, t.y(f) - my));
    }
  }
  return worst;
}

class SyntheticRoundTrip : public testing::TestWithParam<Case> {};

TEST_P(SyntheticRoundTrip, RecoversStancesStartingFootAndSteps) {
  const synth::SyntheticTake synthetic = make(GetParam());
  const Take take = analyze(synthetic.capture);
  const synth::TakeTruth& truth = synthetic.truth;
  const std::vector<synth::TruthStance> expected = synth::merged_stances(truth);

  ASSERT_EQ(take.stances.size(), expected.size());
  EXPECT_EQ(take.step_count, truth.step_count);
  ASSERT_TRUE(take.starting_foot.has_value());
  ASSERT_TRUE(truth.starting_foot.has_value());
  EXPECT_EQ(*take.starting_foot, foot_of(*truth.starting_foot));
  EXPECT_TRUE(take.starts_at_rest);
  EXPECT_TRUE(take.ends_at_rest);

  double worst_slide_m = 0.0;
  // Stance times within one confirmation window of the truth, foot by foot in time order.
  const double tolerance_s = AnalysisSettings{}.stance.stance_confirm_s;
  for (Foot foot : {Foot::kLeft, Foot::kRight}) {
    std::vector<const Stance*> got;
    std::vector<const synth::TruthStance*> want;
    for (const Stance& s : take.stances) {
      if (s.foot == foot) got.push_back(&s);
    }
    for (const auto& s : expected) {
      if (foot_of(s.foot) == foot) want.push_back(&s);
    }
    ASSERT_EQ(got.size(), want.size()) << to_string(foot);
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i]->start_s, want[i]->start_s, tolerance_s) << to_string(foot) << " " << i;
      EXPECT_NEAR(got[i]->end_s, want[i]->end_s, tolerance_s) << to_string(foot) << " " << i;
      // The pinned part lies inside the stance, and the foot's markers hardly move during it. A
      // generated swing starts and ends at rest, so its first and last tens of ms run below the
      // threshold speed (0.096 bh/s, 0.17 m/s): pinned may overlap them by some millimetres.
      ASSERT_TRUE(got[i]->pinned) << to_string(foot) << " " << i;
      EXPECT_GE(got[i]->pinned_start_s, got[i]->start_s);
      EXPECT_LE(got[i]->pinned_end_s, got[i]->end_s);
      EXPECT_LE(got[i]->pinned_start_s, got[i]->pinned_end_s);
      worst_slide_m = std::max(worst_slide_m, pinned_slide_m(synthetic.capture, foot, *got[i]));
    }
  }
  std::printf("%s: pinned feet move at most %.1f mm from their mean\n", GetParam().scenario.c_str(),
              1000.0 * worst_slide_m);
  EXPECT_LT(worst_slide_m, 0.01) << "a pinned foot's markers move on the ground";
  // γ lives on a circle: a half turn may come out as -178 or +180.
  EXPECT_NEAR(wrap_deg_open_180(take.gamma_deg - truth.gamma_deg), 0.0, 3.0);
  EXPECT_NEAR(take.dx_m, truth.displacement_m.x, 0.03);
  EXPECT_NEAR(take.dy_m, truth.displacement_m.y, 0.03);
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& info : synth::scenario_list()) {
    out.push_back({info.name, 480.0, 0.0, false});
    out.push_back({info.name, 60.0, 0.0, false});
    out.push_back({info.name, 480.0, 0.5, true});
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, SyntheticRoundTrip, testing::ValuesIn(cases()), case_name);

TEST(RateInvariance, SameMotionAt60_120_480HzGivesTheSameStances) {
  for (const auto& info : synth::scenario_list()) {
    std::vector<Take> takes;
    for (double rate : {60.0, 120.0, 480.0}) {
      takes.push_back(analyze(make({info.name, rate, 0.0, false}).capture));
    }
    for (std::size_t k = 1; k < takes.size(); ++k) {
      ASSERT_EQ(takes[k].stances.size(), takes[0].stances.size()) << info.name;
      for (std::size_t i = 0; i < takes[0].stances.size(); ++i) {
        EXPECT_EQ(takes[k].stances[i].foot, takes[0].stances[i].foot) << info.name;
        // One 60 Hz frame plus the rounding of the confirmation windows to whole frames.
        EXPECT_NEAR(takes[k].stances[i].start_s, takes[0].stances[i].start_s, 0.03) << info.name;
        EXPECT_NEAR(takes[k].stances[i].end_s, takes[0].stances[i].end_s, 0.03) << info.name;
      }
    }
  }
}

TEST(AnalyzeTakeJob, ValidateRejectsAbsurdSettings) {
  const synth::SyntheticTake t = make({"forward-3-steps", 120.0, 0.0, false});
  AnalyzeTakeJob job;
  job.capture = &t.capture;
  std::string why;
  EXPECT_TRUE(job.Validate(why)) << why;
  job.settings.stance.cutoff_hz = 70.0;  // above Nyquist at 120 Hz
  EXPECT_FALSE(job.Validate(why));
  EXPECT_NE(why.find("cut-off"), std::string::npos) << why;
  job.settings.stance.cutoff_hz = 5.0;
  job.settings.stance.threshold_per480 = -1.0;
  EXPECT_FALSE(job.Validate(why));
  EXPECT_FALSE(job.Run().ok());
  job.settings.stance.threshold_per480 = 0.0002;
  job.settings.body.body_height_m = std::nan("");
  EXPECT_FALSE(job.Validate(why));
  job.settings.body.body_height_m = 0.0;
  job.settings.contact.off_speed_mps = -1.2;
  EXPECT_FALSE(job.Validate(why));
  EXPECT_NE(why.find("off speed"), std::string::npos) << why;
  job.settings.contact.off_speed_mps = 1.2;
  job.settings.contact.smoothing_hz = std::nan("");
  EXPECT_FALSE(job.Validate(why));
  EXPECT_NE(why.find("contact smoothing"), std::string::npos) << why;
  job.settings.contact.smoothing_hz = 12.0;
  EXPECT_TRUE(job.Validate(why)) << why;
}

// Occludes all three front markers of the left foot for `duration_s` from `start_s`.
io::Result<Take> analyze_with_left_foot_lost(double start_s, double duration_s) {
  auto script = synth::make_scenario("forward-3-steps");
  EXPECT_TRUE(script.ok());
  synth::TakeOptions opt;
  opt.rate_hz = 120.0;
  for (const char* m : {"M000", "M001", "M002"}) opt.gaps.push_back({m, start_s, duration_s});
  static synth::SyntheticTake t;  // the job keeps a pointer to the capture
  t = synth::generate_take(script.value(), opt).value();
  AnalyzeTakeJob job;
  job.capture = &t.capture;
  return job.Run();
}

TEST(AnalyzeTakeJob, LongOcclusionRestrictsTheAnalysisToTheTrackedRange) {
  // Lost from 2.5 s to the end (gap longer than the 0.25 s fill limit): frames 0..~300 remain.
  auto take = analyze_with_left_foot_lost(2.5, 10.0);
  ASSERT_TRUE(take.ok()) << take.error().message();
  EXPECT_EQ(take->analysed_first_frame, 0u);
  EXPECT_NEAR(static_cast<double>(take->analysed_last_frame), 2.5 * 120.0, 2.0);
  bool warned = false;
  for (const std::string& w : take->warnings) {
    warned = warned || w.find("untracked outside frames 0-") != std::string::npos;
  }
  EXPECT_TRUE(warned);
  for (const Stance& s : take->stances) EXPECT_LE(s.end_frame, take->analysed_last_frame);
}

TEST(AnalyzeTakeJob, FeetTrackedTogetherTooBrieflyIsAnErrorNamingTheFrames) {
  auto take = analyze_with_left_foot_lost(0.6, 10.0);  // only 0.6 s with both feet tracked
  ASSERT_FALSE(take.ok());
  EXPECT_NE(take.error().reason.find("both feet are tracked together for at most"),
            std::string::npos)
      << take.error().reason;
  EXPECT_NE(take.error().reason.find("(frames 0-"), std::string::npos) << take.error().reason;
}

}  // namespace
}  // namespace holostep::stance
