#include "analysis/stance/criterion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;

struct Track {
  std::vector<double> x, y, h;
  FootTrack view() const { return {x, y, h}; }
};

Track sample(double rate_hz, std::size_t frames, const std::function<double(double)>& x,
             const std::function<double(double)>& y, const std::function<double(double)>& h) {
  Track t;
  for (std::size_t i = 0; i < frames; ++i) {
    const double s = static_cast<double>(i) / rate_hz;
    t.x.push_back(x(s));
    t.y.push_back(y(s));
    t.h.push_back(h(s));
  }
  return t;
}

double zero(double) { return 0.0; }

TEST(Gradient, BitIdenticalToNumpy) {
  for (const auto& c : test::scipy_vectors()["gradient"]) {
    const auto f = doubles(c["f"]);
    const auto expected = doubles(c["expected"]);
    EXPECT_EQ(gradient(f), expected);
  }
  EXPECT_TRUE(gradient(std::vector<double>{1.0}).empty());
}

// 0.5 m/s along x for a 1.75 m subject: (0.5 / 1.75) body heights per second, / 480 per frame.
TEST(Criterion, ConstantVelocity) {
  const StanceSettings s;
  const double bh = 1.75;
  const Track moving = sample(
      480.0, 200, [](double t) { return 0.5 * t; }, zero, zero);
  const Track diagonal = sample(
      480.0, 200, [](double t) { return -0.3 * t; }, [](double t) { return 0.4 * t; }, zero);
  auto c = compute_criteria(moving.view(), diagonal.view(), 480.0, bh, s);
  ASSERT_TRUE(c.ok()) << c.error().message();
  const double vl = 0.5 / bh / 480.0;
  const double vr = (0.3 + 0.4) / bh / 480.0;  // |vx| + |vy|, not the Euclidean speed
  for (std::size_t i = 0; i < 200; ++i) {
    EXPECT_NEAR(c->v_left[i], vl, 1e-12) << i;
    EXPECT_NEAR(c->v_right[i], vr, 1e-12) << i;
    EXPECT_NEAR(c->c_left[i], vl - 0.5 * vr, 1e-12) << i;
    EXPECT_NEAR(c->c_right[i], vr - 0.5 * vl, 1e-12) << i;
  }
}

// Turning on the spot at 1 rad/s: V = 0.11 · 1 / 480, whatever the direction of the turn.
TEST(Criterion, PureRotation) {
  const StanceSettings s;
  const Track left = sample(480.0, 100, zero, zero, [](double t) { return 1.0 * t; });
  const Track right = sample(480.0, 100, zero, zero, [](double t) { return 3.0 - 1.0 * t; });
  auto c = compute_criteria(left.view(), right.view(), 480.0, 1.6, s);
  ASSERT_TRUE(c.ok());
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_NEAR(c->v_left[i], 0.11 / 480.0, 1e-12);
    EXPECT_NEAR(c->v_right[i], 0.11 / 480.0, 1e-12);
  }
}

// The planted foot's C goes negative while the other foot swings: C_L = 0 − 0.5·V_R.
TEST(Criterion, OneFootMovingOtherResting) {
  const StanceSettings s;
  const Track rest = sample(
      120.0, 60, [](double) { return 0.2; }, [](double) { return -0.1; },
      [](double) { return 0.7; });
  const Track swing = sample(
      120.0, 60, [](double t) { return 1.2 * t; }, zero, zero);
  auto c = compute_criteria(rest.view(), swing.view(), 120.0, 1.5, s);
  ASSERT_TRUE(c.ok());
  const double vr = 1.2 / 1.5 / 480.0;
  for (std::size_t i = 0; i < 60; ++i) {
    EXPECT_EQ(c->v_left[i], 0.0);
    EXPECT_NEAR(c->v_right[i], vr, 1e-12);
    EXPECT_NEAR(c->c_left[i], -0.5 * vr, 1e-12);
    EXPECT_NEAR(c->c_right[i], vr, 1e-12);
    EXPECT_LT(c->c_left[i], s.threshold_per480);
  }
}

// The same motion sampled at 60, 120 and 480 Hz gives the same V at the same instants: the
// per-480-frame unit removes the rate. Differences come only from the finite differences and
// the 5-frame smoothing at 480 Hz.
TEST(Criterion, RateInvariant) {
  const StanceSettings s;
  const double two_pi = 2.0 * std::numbers::pi;
  auto x = [&](double t) { return 0.3 * std::sin(two_pi * 0.8 * t) + 0.2 * t; };
  auto y = [&](double t) { return 0.1 * std::cos(two_pi * 0.5 * t); };
  auto h = [&](double t) { return 0.5 * std::sin(two_pi * 0.3 * t); };
  auto still = [](double) { return 0.0; };
  const double seconds = 4.0;
  std::vector<std::vector<double>> v;
  for (double rate : {60.0, 120.0, 480.0}) {
    const auto frames = static_cast<std::size_t>(seconds * rate) + 1;
    const Track foot = sample(rate, frames, x, y, h);
    const Track other = sample(rate, frames, still, still, still);
    auto c = compute_criteria(foot.view(), other.view(), rate, 1.7, s);
    ASSERT_TRUE(c.ok());
    v.push_back(c->v_left);
  }
  double peak = 0.0;
  for (double value : v[2]) peak = std::max(peak, value);
  ASSERT_GT(peak, 1e-4);  // comparable to the stance threshold, so the test is meaningful
  // Compare at the 60 Hz instants away from the ends (one-sided differences there).
  for (std::size_t k = 2; k + 2 < v[0].size(); ++k) {
    EXPECT_NEAR(v[0][k], v[2][8 * k], 0.02 * peak) << "60 vs 480 Hz at t=" << k / 60.0;
    EXPECT_NEAR(v[1][2 * k], v[2][8 * k], 0.006 * peak) << "120 vs 480 Hz at t=" << k / 60.0;
  }
}

TEST(MovingAverage, CentredWindowShrinksSymmetricallyAtEnds) {
  const std::vector<double> v = {0, 0, 0, 10, 0, 0, 0};
  const auto m = centred_moving_average(v, 5);
  EXPECT_EQ(m, (std::vector<double>{0, 0, 2, 2, 2, 0, 0}));
  const std::vector<double> edge = {3, 6, 9, 0, 0, 0};
  const auto e = centred_moving_average(edge, 5);
  EXPECT_EQ(e[0], 3.0);  // window of 1 at the first sample
  EXPECT_EQ(e[1], 6.0);  // window of 3: (3 + 6 + 9) / 3
  EXPECT_EQ(e[2], (3.0 + 6 + 9 + 0 + 0) / 5);
  std::vector<double> line;
  for (int i = 0; i < 20; ++i) line.push_back(0.5 * i - 2.0);
  const auto l = centred_moving_average(line, 7);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(l[i], line[i], 1e-12);
  EXPECT_EQ(centred_moving_average(v, 1), v);
}

TEST(MovingAverage, WindowFromSettings) {
  const StanceSettings s;
  EXPECT_EQ(smoothing_window(s, 480.0), 5u);
  EXPECT_EQ(smoothing_window(s, 60.0), 1u);
  EXPECT_EQ(smoothing_window(s, 120.0), 1u);
  EXPECT_EQ(smoothing_window(s, 200.0), 3u);    // round(2.08) = 2, made odd
  EXPECT_EQ(smoothing_window(s, 1000.0), 11u);  // round(10.4) = 10, made odd
}

TEST(Criterion, MissingSamplesStayLocal) {
  const StanceSettings s;
  Track a = sample(
      480.0, 100, [](double t) { return 0.5 * t; }, zero, zero);
  const Track b = sample(480.0, 100, zero, zero, zero);
  a.x[50] = NAN;
  auto c = compute_criteria(a.view(), b.view(), 480.0, 1.7, s);
  ASSERT_TRUE(c.ok());
  // Gradient touches frames 49 and 51; the 5-frame mean spreads that to 47..53.
  for (std::size_t i = 47; i <= 53; ++i) EXPECT_TRUE(std::isnan(c->v_left[i])) << i;
  EXPECT_TRUE(std::isfinite(c->v_left[46]));
  EXPECT_TRUE(std::isfinite(c->v_left[54]));
  EXPECT_TRUE(std::isnan(c->c_right[50]));
}

TEST(Criterion, BadInputsAreErrors) {
  const StanceSettings s;
  const Track a = sample(480.0, 10, zero, zero, zero);
  const Track shorter = sample(480.0, 9, zero, zero, zero);
  const Track one = sample(480.0, 1, zero, zero, zero);
  auto mismatch = compute_criteria(a.view(), shorter.view(), 480.0, 1.7, s);
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().reason.find("differ in length"), std::string::npos);
  EXPECT_FALSE(compute_criteria(one.view(), one.view(), 480.0, 1.7, s).ok());
  EXPECT_FALSE(compute_criteria(a.view(), a.view(), 0.0, 1.7, s).ok());
  EXPECT_FALSE(compute_criteria(a.view(), a.view(), 480.0, 0.0, s).ok());
  EXPECT_FALSE(compute_criteria(a.view(), a.view(), 480.0, NAN, s).ok());
}

}  // namespace
}  // namespace holostep::stance
