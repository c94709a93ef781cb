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

float normal_quantile(float u) {
  // Acklam (2003): a rational approximation in the central region, another in the tails.
  constexpr double a[6] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                           1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[5] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                           6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[6] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                           -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[4] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                           3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  const double p = std::clamp(static_cast<double>(u), 1e-7, 1.0 - 1e-7);
  if (p < kLow || p > 1.0 - kLow) {
    const double q = std::sqrt(-2.0 * std::log(p < kLow ? p : 1.0 - p));
    const double x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
                     ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
    return static_cast<float>(p < kLow ? x : -x);
  }
  const double q = p - 0.5;
  const double r = q * q;
  return static_cast<float>((((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) *
                            q /
                            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0));
}

float draw_quantile(const Quantiles& q, float variability, float u) {
  const float v = std::clamp(variability, 0.0f, 1.0f);
  return quantile_at(q, std::clamp(0.5f + v * (u - 0.5f), 0.0f, 1.0f));
}

}  // namespace holostep::runtime::detail
