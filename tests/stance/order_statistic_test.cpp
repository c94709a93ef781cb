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

// Long, smooth time series (foot heights, speeds) take the sampled-bracket route: a stepping
// height profile, a ramp (sorted input, where a strided sample is most regular) and a reversed
// one, with ties and gaps, against sorting at low, middle and high ranks.
TEST(OrderStatistic, MatchesSortingOnLongTimeSeries) {
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.0005);
  std::vector<double> scratch;
  for (std::size_t n : {1024U, 1966U, 4095U, 4096U, 5000U, 28513U, 100000U}) {
    std::vector<double> steps(n);
    std::vector<double> ramp(n);
    std::vector<double> down(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / 480.0;
      const double lift = std::max(0.0, std::sin(2.0 * 3.14159265358979 * t));
      steps[i] = 0.02 + 0.1 * lift * lift + noise(rng);
      const std::size_t triple = i / 3;  // ties in threes
      ramp[i] = static_cast<double>(triple);
      down[i] = -static_cast<double>(i);
    }
    for (std::size_t i = 17; i < n; i += 97) steps[i] = kNaN;
    for (const std::vector<double>* v : {&steps, &ramp, &down}) {
      const std::size_t finite = extent_not_nan(*v).count;
      for (std::size_t k :
           {std::size_t{0}, finite / 50, finite / 2, finite - finite / 50, finite - 1}) {
        EXPECT_EQ(kth_smallest(*v, k, scratch), sorted_kth(*v, k)) << "n " << n << " k " << k;
      }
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
