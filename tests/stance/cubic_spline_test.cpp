#include "analysis/stance/cubic_spline.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;

TEST(CubicSpline, MatchesScipyCubicSpline) {
  for (const auto& c : test::scipy_vectors()["spline"]) {
    const auto t = doubles(c["t"]);
    const auto y = doubles(c["y"]);
    const auto tq = doubles(c["tq"]);
    const auto expected = doubles(c["expected"]);
    auto spline = CubicSpline::fit(t, y);
    ASSERT_TRUE(spline.ok()) << spline.error().message();
    const auto got = (*spline)(tq);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      // Only + - * / in scipy's order (no libm, no FMA): the values agree to the bit.
      EXPECT_EQ(got[i], expected[i])
          << c["name"] << " at t=" << tq[i] << ": " << got[i] << " vs " << expected[i];
    }
  }
}

// Independent of scipy: a not-a-knot cubic reproduces any cubic polynomial exactly (the
// polynomial satisfies every condition), so knots and values in between come back.
TEST(CubicSpline, ReproducesACubicExactly) {
  auto f = [](double t) { return 0.5 * t * t * t - 2.0 * t * t + 0.25 * t - 3.0; };
  std::vector<double> t, y;
  for (double v : {-1.0, -0.3, 0.4, 0.9, 2.0, 2.5, 4.0}) {
    t.push_back(v);
    y.push_back(f(v));
  }
  auto spline = CubicSpline::fit(t, y);
  ASSERT_TRUE(spline.ok());
  for (double q = -1.5; q <= 4.5; q += 0.05) EXPECT_NEAR((*spline)(q), f(q), 1e-11) << q;
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_EQ((*spline)(t[i]), y[i]);
}

TEST(CubicSpline, DegenerateSizesGiveLineAndParabola) {
  auto line = CubicSpline::fit(std::vector<double>{1.0, 3.0}, std::vector<double>{2.0, 6.0});
  ASSERT_TRUE(line.ok());
  EXPECT_DOUBLE_EQ((*line)(0.0), 0.0);
  EXPECT_DOUBLE_EQ((*line)(2.0), 4.0);
  EXPECT_DOUBLE_EQ((*line)(5.0), 10.0);
  // Parabola y = t² through t = 0, 1, 3.
  auto parabola =
      CubicSpline::fit(std::vector<double>{0.0, 1.0, 3.0}, std::vector<double>{0.0, 1.0, 9.0});
  ASSERT_TRUE(parabola.ok());
  for (double q : {-1.0, 0.5, 2.0, 4.0}) EXPECT_NEAR((*parabola)(q), q * q, 1e-12) << q;
}

TEST(CubicSpline, RejectsBadKnots) {
  EXPECT_FALSE(CubicSpline::fit(std::vector<double>{1.0}, std::vector<double>{1.0}).ok());
  EXPECT_FALSE(
      CubicSpline::fit(std::vector<double>{0.0, 1.0, 1.0, 2.0}, std::vector<double>{0, 1, 2, 3})
          .ok());
  EXPECT_FALSE(
      CubicSpline::fit(std::vector<double>{0.0, 1.0, 2.0}, std::vector<double>{0, NAN, 2}).ok());
  EXPECT_FALSE(CubicSpline::fit(std::vector<double>{0.0, 1.0}, std::vector<double>{0.0}).ok());
  auto r = CubicSpline::fit(std::vector<double>{0.0, 2.0, 1.0}, std::vector<double>{0, 1, 2});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "knot 2");
  auto ok = CubicSpline::fit(std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0});
  ASSERT_TRUE(ok.ok());
  EXPECT_TRUE(std::isnan((*ok)(NAN)));
}

// A 60 s channel at 480 Hz: the banded solve is linear in the number of knots.
TEST(CubicSpline, FitsA60SecondChannelQuickly) {
  const std::size_t n = 28800;
  std::vector<double> t(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(i) / 480.0;
    y[i] = std::sin(t[i]) + 0.1 * std::cos(7.0 * t[i]);
  }
  const auto start = std::chrono::steady_clock::now();
  auto spline = CubicSpline::fit(t, y);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(spline.ok());
  EXPECT_LT(ms, 200.0);  // O(n²) would take seconds; measured ~1 ms
  EXPECT_NEAR((*spline)(10.0 + 0.5 / 480.0),
              std::sin(10.0 + 0.5 / 480.0) + 0.1 * std::cos(7.0 * (10.0 + 0.5 / 480.0)), 1e-9);
  RecordProperty("fit_28800_ms", std::to_string(ms));
}

}  // namespace
}  // namespace holostep::stance
