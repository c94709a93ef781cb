// The seed's eight re-orientation bins (docs/model-format.md §Bins): centres 0, 45, 90, 135, 180,
// -135, -90, -45 degrees; bin b holds gamma in [centre - 22.5, centre + 22.5), so the 180 bin
// holds [157.5, 180] and (-180, -157.5).
#pragma once

#include <array>
#include <cmath>

namespace holostep::runtime {

inline constexpr int kGammaBinCount = 8;
inline constexpr double kGammaBinWidthDeg = 45.0;
inline constexpr std::array<double, kGammaBinCount> kGammaBinCentreDeg = {0,   45,   90,  135,
                                                                          180, -135, -90, -45};

// Bin of gamma (degrees, any value; NaN gives bin 0).
inline int gamma_bin(double gamma_deg) {
  if (!std::isfinite(gamma_deg)) return 0;
  const double k = std::floor((gamma_deg + 0.5 * kGammaBinWidthDeg) / kGammaBinWidthDeg);
  const double m = std::fmod(k, static_cast<double>(kGammaBinCount));
  return static_cast<int>(m < 0.0 ? m + kGammaBinCount : m);
}

}  // namespace holostep::runtime
