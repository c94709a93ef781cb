#include "runtime/planner/choice_draws.h"

#include <algorithm>
#include <cmath>

namespace holostep::runtime::detail {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double usable(double p) { return p > 0.0 && std::isfinite(p) ? p : 0.0; }

}  // namespace

float uniform01(std::uint64_t seed, std::uint32_t stream) {
  const std::uint64_t bits = splitmix64(splitmix64(seed) ^ (0xD1B54A32D192ED03ull * stream));
  return static_cast<float>(bits >> 40) * (1.0f / 16777216.0f);  // 24 bits: exact in a float
}

int draw_index(std::span<const double> p, float variability, float u) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (usable(p[i]) > 0.0 && (best < 0 || usable(p[i]) > usable(p[best]))) best = i;
  }
  if (best < 0 || !(variability > 0.0f)) return best;
  // Weights p^(1/v) relative to the largest, in the log domain (no underflow to all-zero).
  const double inv_v = 1.0 / std::min(variability, 1.0f);
  const double log_top = std::log(usable(p[best]));
  double sum = 0.0;
  for (const double q : p) {
    if (usable(q) > 0.0) sum += std::exp((std::log(usable(q)) - log_top) * inv_v);
  }
  const double target = static_cast<double>(u) * sum;
  double cdf = 0.0;
  int last = best;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    if (!(usable(p[i]) > 0.0)) continue;
    cdf += std::exp((std::log(usable(p[i])) - log_top) * inv_v);
    last = i;
    if (target < cdf) return i;
  }
  return last;
}

float draw_quantile(const Quantiles& q, float variability, float u) {
  const float v = std::clamp(variability, 0.0f, 1.0f);
  return quantile_at(q, std::clamp(0.5f + v * (u - 0.5f), 0.0f, 1.0f));
}

}  // namespace holostep::runtime::detail
