#include "analysis/stance/order_statistic.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace holostep::stance {
namespace {

constexpr std::size_t kBins = 1024;
// Below this many values one nth_element is as fast as the extra histogram passes.
constexpr std::size_t kDirectBelow = 256;

}  // namespace

std::size_t count_not_nan(std::span<const double> values) {
  std::size_t n = 0;
  for (double v : values) n += std::isnan(v) ? 0 : 1;
  return n;
}

double kth_smallest_not_nan(std::span<const double> values, std::size_t count, std::size_t k,
                            std::vector<double>& scratch) {
  scratch.clear();
  if (count < kDirectBelow) {
    for (double v : values) {
      if (!std::isnan(v)) scratch.push_back(v);
    }
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch.end());
    return scratch[k];
  }
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (double v : values) {
    if (std::isnan(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(hi > lo) || !std::isfinite(hi - lo)) {
    // All equal, or a range too wide to bin (infinities): partition directly.
    for (double v : values) {
      if (!std::isnan(v)) scratch.push_back(v);
    }
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(k),
                     scratch.end());
    return scratch[k];
  }
  // bin(v) = floor((v - lo) * scale) is non-decreasing in v under IEEE rounding, clamped to the
  // last bin, so every value of a lower bin is <= every value of a higher one.
  const double scale = static_cast<double>(kBins) / (hi - lo);
  const auto bin = [&](double v) {
    const auto b = static_cast<std::size_t>((v - lo) * scale);
    return b < kBins ? b : kBins - 1;
  };
  std::array<std::size_t, kBins> counts{};
  for (double v : values) {
    if (!std::isnan(v)) ++counts[bin(v)];
  }
  std::size_t target = 0;
  std::size_t before = 0;
  while (target + 1 < kBins && before + counts[target] <= k) before += counts[target++];
  for (double v : values) {
    if (!std::isnan(v) && bin(v) == target) scratch.push_back(v);
  }
  const std::size_t kk = k - before;
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(kk),
                   scratch.end());
  return scratch[kk];
}

double kth_smallest(std::span<const double> values, std::size_t k, std::vector<double>& scratch) {
  return kth_smallest_of_finite(
      values, [k](std::size_t) { return k; }, scratch);
}

}  // namespace holostep::stance
