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
// From this many values, a bracket from a sample first (one comparison pass instead of the
// histogram's two binning passes). The sample has about 256 values below 4,096 (one 480 Hz
// trial's 2,000 frames: a larger sample costs more to partition than its narrower bracket saves)
// and 512 from there (callgrind on 101.c3d and the 60 s take).
constexpr std::size_t kBracketFrom = 1024;
constexpr std::size_t sample_size(std::size_t n) { return n < 4096 ? 256 : 512; }

// The k-th smallest through a bracket [t_lo, t_hi] taken from a strided sample around rank k:
// one pass counts the values below t_lo and gathers those inside, and when k falls among the
// gathered ones, it is their (k - below)-th. False when the sample's bracket missed rank k (the
// caller then takes the histogram route); never a wrong answer.
bool kth_by_bracket(std::span<const double> values, const Extent& e, std::size_t k,
                    std::vector<double>& scratch, double& out) {
  const std::size_t n = values.size();
  const std::size_t wanted = sample_size(n);
  const std::size_t stride = n / wanted;
  scratch.clear();
  for (std::size_t i = stride / 2; i < n; i += stride) {
    if (!std::isnan(values[i])) scratch.push_back(values[i]);
  }
  const std::size_t m = scratch.size();
  if (m < wanted / 4) return false;
  // The sample rank of the k-th value spreads like a binomial's: sqrt(q (1 - q) m).
  const double q = (static_cast<double>(k) + 0.5) / static_cast<double>(e.count);
  const double margin = 3.5 * std::sqrt(q * (1.0 - q) * static_cast<double>(m)) + 2.0;
  const double centre = q * static_cast<double>(m);
  const auto below_index = static_cast<std::ptrdiff_t>(std::floor(centre - margin));
  const auto above_index = static_cast<std::ptrdiff_t>(std::ceil(centre + margin));
  double t_lo = -std::numeric_limits<double>::infinity();
  double t_hi = std::numeric_limits<double>::infinity();
  const auto last = static_cast<std::ptrdiff_t>(m) - 1;
  if (below_index > 0) {
    std::nth_element(scratch.begin(), scratch.begin() + below_index, scratch.end());
    t_lo = scratch[static_cast<std::size_t>(below_index)];
  }
  if (above_index < last) {
    const auto from = scratch.begin() + std::max<std::ptrdiff_t>(below_index, 0);
    std::nth_element(from, scratch.begin() + above_index, scratch.end());
    t_hi = scratch[static_cast<std::size_t>(above_index)];
  }
  scratch.clear();
  std::size_t below = 0;
  for (double v : values) {
    if (v < t_lo) {
      ++below;
    } else if (v <= t_hi) {  // NaN fails both tests
      scratch.push_back(v);
    }
  }
  if (k < below || k - below >= scratch.size()) return false;
  const auto at = scratch.begin() + static_cast<std::ptrdiff_t>(k - below);
  std::nth_element(scratch.begin(), at, scratch.end());
  out = *at;
  return true;
}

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
  double bracketed = 0.0;
  if (e.count >= kBracketFrom && kth_by_bracket(values, e, k, scratch, bracketed)) {
    return bracketed;
  }
  scratch.clear();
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
