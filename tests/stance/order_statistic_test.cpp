#include "analysis/stance/order_statistic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace holostep::stance {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The reference: sort the non-NaN values.
double sorted_kth(std::vector<double> v, std::size_t k) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  std::sort(v.begin(), v.end());
  return v[std::min(k, v.size() - 1)];
}

TEST(OrderStatistic, MatchesSortingOnHeightsWithTiesGapsAndOutliers) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.05, 0.02);
  std::vector<double> scratch;
  for (std::size_t n : {1U, 3U, 100U, 255U, 256U, 1000U, 28513U}) {
    std::vector<double> v(n);
    for (double& x : v) x = noise(rng);
    for (std::size_t i = 0; i < n; i += 7) v[i] = 0.05;   // ties
    for (std::size_t i = 3; i < n; i += 11) v[i] = kNaN;  // gaps
    if (n > 10) v[5] = -40.0;                             // one glitch far below the rest
    const std::size_t finite = extent_not_nan(v).count;
    if (finite == 0) continue;
    for (std::size_t k : {std::size_t{0}, finite / 50, finite / 2, finite - 1, finite + 5}) {
      EXPECT_EQ(kth_smallest(v, k, scratch), sorted_kth(v, k)) << "n " << n << " k " << k;
    }
  }
}

TEST(OrderStatistic, ConstantAndEmptyInputs) {
  std::vector<double> scratch;
  const std::vector<double> same(5000, 0.25);
  EXPECT_EQ(kth_smallest(same, 100, scratch), 0.25);
  const std::vector<double> none(400, kNaN);
  EXPECT_TRUE(std::isnan(kth_smallest(none, 0, scratch)));
  EXPECT_TRUE(std::isnan(kth_smallest({}, 0, scratch)));
  std::vector<double> inf(1000, 1.0);
  inf[3] = std::numeric_limits<double>::infinity();
  inf[4] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(kth_smallest(inf, 0, scratch), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(kth_smallest(inf, 999, scratch), std::numeric_limits<double>::infinity());
  EXPECT_EQ(kth_smallest(inf, 500, scratch), 1.0);
}

}  // namespace
}  // namespace holostep::stance
