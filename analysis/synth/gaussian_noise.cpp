#include "analysis/synth/gaussian_noise.h"

#include <cmath>

#include "analysis/synth/planar_pose.h"

namespace holostep::synth {

double GaussianNoise::uniform_open0() {
  // Top 53 bits -> [0, 1) with the full double mantissa, then flipped to (0, 1].
  const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  return 1.0 - u;
}

double GaussianNoise::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double r = std::sqrt(-2.0 * std::log(uniform_open0()));
  const double a = 2.0 * kPi * uniform_open0();
  spare_ = r * std::sin(a);
  has_spare_ = true;
  return r * std::cos(a);
}

}  // namespace holostep::synth
