#include "analysis/stance/take_frame.h"

#include <cmath>

namespace holostep::stance {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

GroundPose TakeFrame::from_lab(double a, double b, double yaw) const {
  // Rotate by -front_yaw so the front lies along +a, then (a, b) -> (x right, y forward):
  // forward = +a, left = +b, so x = -b', y = a'.
  const double da = a - origin_a_;
  const double db = b - origin_b_;
  const double c = cos_front_;
  const double s = sin_front_;
  const double fa = c * da + s * db;
  const double fb = -s * da + c * db;
  return {-fb, fa, wrap_rad_pi(yaw - front_yaw_)};
}

double wrap_deg_open_180(double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d <= -180.0) d += 360.0;
  if (d > 180.0) d -= 360.0;
  return d;
}

double wrap_rad_pi(double radians) {
  double r = std::fmod(radians, 2.0 * kPi);
  if (r <= -kPi) r += 2.0 * kPi;
  if (r > kPi) r -= 2.0 * kPi;
  return r;
}

}  // namespace holostep::stance
