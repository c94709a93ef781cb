#include "analysis/stance/order_statistic.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace holostep::stance {
namespace {

// Bins: about one per eight values, 64 to 1024 (zeroing and summing the bins costs too).
constexpr std::size_t kMaxBins = 1024;
constexpr std::size_t kMinBins = 64;
// Below this many values one nth_element is as fast as the extra histogram passes.
constexpr std::size_t kDirectBelow = 256;

}  // namespace

Extent extent_not_nan(std::span<const double> values) {
  Extent e;
  e.lo = std::numeric_limits<double>::infinity();
  e.hi = -e.lo;
  for (double v : values) {
    if (std::isnan(v)) continue;
    ++e.count;
    e.lo = std::min(e.lo, v);
    e.hi = std::max(e.hi, v);
  }
  return e;
}

double kth_smallest_in(std::span<const double> values, const Extent& e, std::size_t k,
                       std::vector<double>& scratch) {
  scratch.clear();
  const auto select = [&](std::size_t kk) {
    std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(kk),
                     scratch.end());
    return scratch[kk];
  };
  if (e.count < kDirectBelow || !(e.hi > e.lo) || !std::isfinite(e.hi - e.lo)) {
    // Few values, all equal, or a range too wide to bin (infinities): partition directly.
    for (double v : values) {
      if (!std::isnan(v)) scratch.push_back(v);
    }
    return select(k);
  }
  // bin(v) = floor((v - lo) * scale) is non-decreasing in v under IEEE rounding, clamped to the
  // last bin, so every value of a lower bin is <= every value of a higher one.
  const double lo = e.lo;
  const std::size_t bins = std::clamp(std::bit_ceil(e.count / 8), kMinBins, kMaxBins);
  const double scale = static_cast<double>(bins) / (e.hi - e.lo);
  const auto bin = [&](double v) {
    const auto b = static_cast<std::size_t>((v - lo) * scale);
    return b < bins ? b : bins - 1;
  };
  // Neighbouring samples of a smooth signal fall in the same bin; four partial histograms keep
  // their increments from waiting on each other.
  std::array<std::array<std::uint32_t, kMaxBins>, 4> partial;
  for (auto& p : partial) std::fill_n(p.begin(), bins, 0U);
  const std::size_t n = values.size();
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    for (std::size_t l = 0; l < 4; ++l) {
      const double v = values[i + l];
      if (!std::isnan(v)) ++partial[l][bin(v)];
    }
  }
  for (; i < n; ++i) {
    if (!std::isnan(values[i])) ++partial[0][bin(values[i])];
  }
  std::array<std::size_t, kMaxBins> counts;
  for (std::size_t b = 0; b < bins; ++b) {
    counts[b] = std::size_t{partial[0][b]} + partial[1][b] + partial[2][b] + partial[3][b];
  }
  std::size_t target = 0;
  std::size_t before = 0;
  while (target + 1 < bins && before + counts[target] <= k) before += counts[target++];
  for (double v : values) {
    if (!std::isnan(v) && bin(v) == target) scratch.push_back(v);
  }
  return select(k - before);
}

double kth_smallest(std::span<const double> values, std::size_t k, std::vector<double>& scratch) {
  return kth_smallest_of(
      values, [k](std::size_t) { return k; }, scratch);
}

}  // namespace holostep::stance
