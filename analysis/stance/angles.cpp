#include "analysis/stance/angles.h"

#include <cmath>
#include <numbers>

namespace holostep::stance {

namespace {

// numpy's float `mod` (npy_divmod): the result takes the sign of the divisor.
double python_mod(double a, double b) {
  double m = std::fmod(a, b);
  if (m != 0.0) {
    if ((b < 0.0) != (m < 0.0)) {
      m += b;
    }
  } else {
    m = std::copysign(0.0, b);
  }
  return m;
}

}  // namespace

std::vector<double> unwrap(std::span<const double> p) {
  std::vector<double> up(p.begin(), p.end());
  const double period = 2.0 * std::numbers::pi;
  const double high = period / 2.0;
  const double low = -high;
  const double discont = period / 2.0;
  // Same operation order as numpy: per-step correction, then a running (sequential) cumsum.
  double cumulative = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double dd = p[i] - p[i - 1];
    if (std::abs(dd) < discont) {  // no correction: most steps of a heading track
      cumulative += 0.0;
      up[i] = p[i] + cumulative;
      continue;
    }
    double ddmod = python_mod(dd - low, period) + low;
    if (ddmod == low && dd > 0.0) {
      ddmod = high;  // a jump of exactly +π stays +π
    }
    cumulative += ddmod - dd;
    up[i] = p[i] + cumulative;
  }
  return up;
}

double wrap_deg_180(double degrees) {
  double w = std::fmod(degrees + 180.0, 360.0);
  if (w < 0.0) {
    w += 360.0;
  }
  // fmod of a value just below a multiple of 360 can round up to 360 after the shift.
  if (w >= 360.0) {
    w -= 360.0;
  }
  return w - 180.0;
}

double to_degrees(double radians) { return radians * (180.0 / std::numbers::pi); }
double to_radians(double degrees) { return degrees * (std::numbers::pi / 180.0); }

}  // namespace holostep::stance
