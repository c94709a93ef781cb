// Sampling: rate invariance, determinism, noise statistics, occlusion gaps, option errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/synth/synth_test_util.h"

namespace holostep::synth {
namespace {

using test::take_or_die;

bool bit_equal(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(RateInvariance, SixtyOneTwentyAndFourEightyAgreeBitForBitAtCommonTimes) {
  for (const ScenarioInfo& info : scenario_list()) {
    TakeOptions o;
    o.rate_hz = 480.0;
    const SyntheticTake hi = take_or_die(info.name, o);
    for (double rate : {60.0, 120.0}) {
      o.rate_hz = rate;
      const SyntheticTake lo = take_or_die(info.name, o);
      const auto step = static_cast<std::size_t>(480.0 / rate);
      // Same span: the last low-rate sample is the last high-rate sample.
      ASSERT_EQ((lo.capture.frames - 1) * step, hi.capture.frames - 1) << info.name << " " << rate;
      std::size_t compared = 0;
      for (std::size_t m = 0; m < hi.capture.markers.size(); ++m) {
        const auto& a = lo.capture.markers[m].xyz;
        const auto& b = hi.capture.markers[m].xyz;
        for (std::size_t f = 0; f < lo.capture.frames; ++f) {
          for (int k = 0; k < 3; ++k) {
            ASSERT_TRUE(bit_equal(a[3 * f + k], b[3 * f * step + k]))
                << info.name << " " << lo.capture.markers[m].label << " frame " << f << " @"
                << rate;
            ++compared;
          }
        }
      }
      EXPECT_GT(compared, 1000u);
      // Same stances in time; frame indices scale with the rate.
      ASSERT_EQ(lo.truth.stances.size(), hi.truth.stances.size());
      for (std::size_t i = 0; i < lo.truth.stances.size(); ++i) {
        EXPECT_EQ(lo.truth.stances[i].start_s, hi.truth.stances[i].start_s);
        EXPECT_EQ(lo.truth.stances[i].end_s, hi.truth.stances[i].end_s);
        EXPECT_LE(lo.truth.stances[i].start_frame * step, hi.truth.stances[i].start_frame + step);
        EXPECT_GE(lo.truth.stances[i].start_frame * step, hi.truth.stances[i].start_frame);
      }
    }
  }
}

TEST(RateInvariance, AnyRateSamplesTheSameCurve) {
  // 100 Hz and 480 Hz share the instants k / 20 s; between them nothing is shared but the curve.
  TakeOptions o;
  o.rate_hz = 100.0;
  const SyntheticTake a = take_or_die("pivot-turn-180", o);
  o.rate_hz = 480.0;
  const SyntheticTake b = take_or_die("pivot-turn-180", o);
  for (std::size_t k = 0; 5 * k < a.capture.frames; ++k) {
    for (std::size_t m = 0; m < a.capture.markers.size(); ++m) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_TRUE(bit_equal(a.capture.markers[m].xyz[3 * 5 * k + c],
                              b.capture.markers[m].xyz[3 * 24 * k + c]));
      }
    }
  }
}

TEST(Determinism, SameSeedSameBitsOtherSeedOtherNoise) {
  TakeOptions o;
  o.noise_mm = 1.5;
  o.seed = 42;
  o.gaps = {{"M003", 1.0, 0.2}};
  const SyntheticTake a = take_or_die("micro-adjust-end", o);
  const SyntheticTake b = take_or_die("micro-adjust-end", o);
  ASSERT_EQ(a.capture.markers.size(), b.capture.markers.size());
  for (std::size_t m = 0; m < a.capture.markers.size(); ++m) {
    const auto& x = a.capture.markers[m].xyz;
    const auto& y = b.capture.markers[m].xyz;
    ASSERT_EQ(x.size(), y.size());
    EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size() * sizeof(float)), 0) << m;
  }
  o.seed = 43;
  const SyntheticTake c = take_or_die("micro-adjust-end", o);
  std::size_t differing = 0;
  const auto& x = a.capture.markers[0].xyz;
  const auto& z = c.capture.markers[0].xyz;
  for (std::size_t i = 0; i < x.size(); ++i) differing += x[i] != z[i];
  EXPECT_GT(differing, x.size() * 9 / 10);
}

TEST(Noise, SampleStandardDeviationMatchesTheRequestAndGapsDoNotShiftIt) {
  const SyntheticTake clean = take_or_die("forward-3-steps");
  for (double noise_mm : {0.5, 2.0}) {
    TakeOptions o;
    o.noise_mm = noise_mm;
    o.seed = 7;
    const SyntheticTake noisy = take_or_die("forward-3-steps", o);
    double sum = 0.0, sum2 = 0.0;
    std::size_t n = 0;
    for (std::size_t m = 0; m < clean.capture.markers.size(); ++m) {
      const auto& a = clean.capture.markers[m].xyz;
      const auto& b = noisy.capture.markers[m].xyz;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const double d_mm = (static_cast<double>(b[i]) - a[i]) * 1000.0;
        sum += d_mm;
        sum2 += d_mm * d_mm;
        ++n;
      }
    }
    ASSERT_GT(n, 100000u);
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sd, noise_mm, 0.1 * noise_mm);
    EXPECT_NEAR(mean, 0.0, 5.0 * noise_mm / std::sqrt(static_cast<double>(n)));

    // The same seed with a gap: every sample outside the gap is unchanged.
    o.gaps = {{"M007", 0.5, 1.0}};
    const SyntheticTake gapped = take_or_die("forward-3-steps", o);
    for (std::size_t m = 0; m < noisy.capture.markers.size(); ++m) {
      const auto& a = noisy.capture.markers[m].xyz;
      const auto& b = gapped.capture.markers[m].xyz;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!std::isnan(b[i])) {
          ASSERT_TRUE(bit_equal(a[i], b[i])) << m << " " << i;
        }
      }
    }
  }
}

TEST(Gaps, MarkersAreNanExactlyInTheRequestedWindows) {
  TakeOptions o;
  o.rate_hz = 480.0;
  // Edges chosen between samples: [1.001, 1.101) s covers frames 481..528 at 480 Hz, and
  // [2.5, 2.5415) s covers 1200..1219, and [3.0, 3.01) s 1440..1444.
  o.gaps = {{"M003", 1.001, 0.1}, {"M013", 2.5, 0.0415}, {"M003", 3.0, 0.01}};
  const SyntheticTake take = take_or_die("turn135-left50", o);
  const auto& c = take.capture;
  auto expected_missing = [](const std::string& label, std::size_t f) {
    if (label == "M003") return (f >= 481 && f <= 528) || (f >= 1440 && f <= 1444);
    if (label == "M013") return f >= 1200 && f <= 1219;
    return false;
  };
  std::size_t missing = 0;
  for (const auto& m : c.markers) {
    for (std::size_t f = 0; f < c.frames; ++f) {
      const bool nan = std::isnan(m.x(f));
      EXPECT_EQ(nan, std::isnan(m.y(f)));
      EXPECT_EQ(nan, std::isnan(m.z(f)));
      EXPECT_EQ(nan, expected_missing(m.label, f)) << m.label << " frame " << f;
      missing += nan;
    }
  }
  EXPECT_EQ(missing, 48u + 20u + 5u);
}

TEST(Options, BadValuesAreErrorsNamingTheOption) {
  const StepScript s = test::scenario_or_die("back-step");
  TakeOptions o;
  o.rate_hz = 0.0;
  auto r = generate_take(s, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "option rate_hz");
  EXPECT_NE(r.error().message().find("back-step"), std::string::npos);
  o = {};
  o.noise_mm = -1.0;
  r = generate_take(s, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "option noise_mm");
  o = {};
  o.gaps = {{"M003", 1.0, 0.1}, {"LHEE", 1.0, 0.1}};
  r = generate_take(s, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "gap 2");
  EXPECT_NE(r.error().reason.find("LHEE"), std::string::npos);
  o.gaps = {{"M003", 1.0, 0.0}};
  r = generate_take(s, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "gap 1");
}

TEST(Capture, IsASyntheticZUpMetreTakeWithFootEvents) {
  const SyntheticTake take = take_or_die("side-step-right");
  const auto& c = take.capture;
  EXPECT_EQ(c.format, "synthetic");
  EXPECT_EQ(c.up, io::UpAxis::kZ);
  EXPECT_EQ(c.rate_hz, 480.0);
  EXPECT_EQ(c.frames, take.truth.frames);
  EXPECT_DOUBLE_EQ(c.duration_s(), take.truth.duration_s);
  ASSERT_EQ(c.events.size(), 2 * take.truth.swings.size());
  EXPECT_EQ(c.events[0].label, "Foot Off");
  EXPECT_EQ(c.events[0].context, "Right");
  EXPECT_EQ(c.events[0].time_s, take.truth.swings[0].start_s);
  EXPECT_EQ(c.events[1].label, "Foot Strike");
  EXPECT_EQ(c.events[1].time_s, take.truth.swings[0].end_s);
}

}  // namespace
}  // namespace holostep::synth
