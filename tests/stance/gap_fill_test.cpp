#include "analysis/stance/gap_fill.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/stance/scipy_vectors.h"

namespace holostep::stance {
namespace {

using test::doubles;

// The fixture's expectations were computed by an independent Python implementation of the same
// policy on top of scipy's CubicSpline (tests/tools/make_scipy_vectors.py).
TEST(GapFill, MatchesScipyPolicyReference) {
  for (const auto& c : test::scipy_vectors()["gap_fill"]) {
    const auto y = doubles(c["y"]);
    const auto max_gap = c["max_gap"].get<std::size_t>();
    auto r = c["t"].is_null() ? gap_fill(y, max_gap) : gap_fill(doubles(c["t"]), y, max_gap);
    ASSERT_TRUE(r.ok()) << c["name"] << ": " << r.error().message();
    ASSERT_EQ(r->values.size(), y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (!std::isnan(y[i])) {
        EXPECT_EQ(r->values[i], y[i]) << c["name"] << " frame " << i;
      }
    }
    const auto missing = c["missing"].get<std::vector<std::size_t>>();
    const auto expected = doubles(c["expected_missing"]);
    for (std::size_t k = 0; k < missing.size(); ++k) {
      const double got = r->values[missing[k]];
      if (std::isnan(expected[k])) {
        EXPECT_TRUE(std::isnan(got)) << c["name"] << " frame " << missing[k];
      } else {
        // Bit-identical: the spline uses only + - * / in scipy's order.
        EXPECT_EQ(got, expected[k])
            << c["name"] << " frame " << missing[k] << ": " << got << " vs " << expected[k];
      }
    }
  }
}

TEST(GapFill, ReportsFilledAndUnfilledRuns) {
  std::vector<double> y(40);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = std::sin(0.2 * static_cast<double>(i));
  for (std::size_t i : {0u, 1u, 10u, 11u, 12u, 20u, 21u, 22u, 23u, 24u, 25u, 39u}) y[i] = NAN;
  auto r = gap_fill(y, 3);
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r->filled.size(), 3u);
  EXPECT_EQ(r->filled[0].run, (SampleRun{0, 2}));
  EXPECT_EQ(r->filled[0].method, FillMethod::kHoldNearest);
  EXPECT_EQ(r->filled[1].run, (SampleRun{10, 3}));
  EXPECT_EQ(r->filled[1].method, FillMethod::kSpline);
  EXPECT_EQ(r->filled[2].run, (SampleRun{39, 1}));
  EXPECT_EQ(r->filled[2].method, FillMethod::kHoldNearest);
  ASSERT_EQ(r->unfilled.size(), 1u);
  EXPECT_EQ(r->unfilled[0], (SampleRun{20, 6}));
  EXPECT_EQ(r->values[0], y[2]);
  EXPECT_EQ(r->values[1], y[2]);
  EXPECT_EQ(r->values[39], y[38]);
  for (std::size_t i = 20; i <= 25; ++i) EXPECT_TRUE(std::isnan(r->values[i]));
  // The spline tracks the sine across the short interior gap.
  for (std::size_t i = 10; i <= 12; ++i) {
    EXPECT_NEAR(r->values[i], std::sin(0.2 * static_cast<double>(i)), 2e-3) << i;
  }
}

TEST(GapFill, EdgeGapLongerThanMaxStaysMissing) {
  std::vector<double> y(20, 1.0);
  for (std::size_t i = 0; i < 6; ++i) y[i] = NAN;
  auto r = gap_fill(y, 5);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r->filled.empty());
  ASSERT_EQ(r->unfilled.size(), 1u);
  EXPECT_EQ(r->unfilled[0], (SampleRun{0, 6}));
  EXPECT_TRUE(std::isnan(r->values[5]));
}

TEST(GapFill, FewValidSamples) {
  // One valid sample: edge gaps hold it.
  std::vector<double> one(5, NAN);
  one[2] = 7.0;
  auto r1 = gap_fill(one, 10);
  ASSERT_TRUE(r1.ok());
  for (double v : r1->values) EXPECT_EQ(v, 7.0);
  // Two valid samples: the interior gap is the straight line (scipy's 2-point spline).
  const std::vector<double> two = {NAN, 1.0, NAN, NAN, 4.0};
  auto r2 = gap_fill(two, 10);
  ASSERT_TRUE(r2.ok());
  EXPECT_DOUBLE_EQ(r2->values[2], 2.0);
  EXPECT_DOUBLE_EQ(r2->values[3], 3.0);
  EXPECT_EQ(r2->values[0], 1.0);
  // Three valid samples on y = i²: the parabola.
  const std::vector<double> three = {0.0, NAN, 4.0, NAN, NAN, 25.0};
  auto r3 = gap_fill(three, 10);
  ASSERT_TRUE(r3.ok());
  EXPECT_NEAR(r3->values[1], 1.0, 1e-12);
  EXPECT_NEAR(r3->values[3], 9.0, 1e-12);
  EXPECT_NEAR(r3->values[4], 16.0, 1e-12);
}

TEST(GapFill, ErrorsAreValues) {
  auto all_nan = gap_fill(std::vector<double>(8, NAN), 3);
  ASSERT_FALSE(all_nan.ok());
  EXPECT_EQ(all_nan.error().reason, "all 8 samples are missing");
  auto inf = gap_fill(std::vector<double>{1.0, INFINITY, 2.0}, 3);
  ASSERT_FALSE(inf.ok());
  EXPECT_EQ(inf.error().where, "sample 1");
  auto bad_times = gap_fill(std::vector<double>{0.0, 0.1, 0.1}, std::vector<double>{1, NAN, 3}, 3);
  ASSERT_FALSE(bad_times.ok());
  EXPECT_EQ(bad_times.error().where, "sample 2");
  EXPECT_FALSE(gap_fill(std::vector<double>{0.0}, std::vector<double>{1, 2}, 3).ok());
  auto empty = gap_fill(std::vector<double>{}, 3);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->values.empty());
}

TEST(GapFill, NoGapsIsIdentity) {
  const std::vector<double> y = {1.0, 2.0, 3.0};
  auto r = gap_fill(y, 3);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->values, y);
  EXPECT_TRUE(r->filled.empty());
  EXPECT_TRUE(r->unfilled.empty());
}

TEST(GapFill, MaxGapFromSettings) {
  const StanceSettings s;
  EXPECT_EQ(max_gap_samples(s, 480.0), 120u);
  EXPECT_EQ(max_gap_samples(s, 60.0), 15u);
  EXPECT_EQ(max_gap_samples(s, 100.0), 25u);
}

}  // namespace
}  // namespace holostep::stance
