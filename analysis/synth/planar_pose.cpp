#include "analysis/synth/planar_pose.h"

#include <cmath>

namespace holostep::synth {

double wrap_angle(double radians) {
  double w = std::remainder(radians, 2.0 * kPi);  // [-pi, pi]
  if (w <= -kPi) w += 2.0 * kPi;
  return w;
}

double deg_to_rad(double degrees) { return degrees * (kPi / 180.0); }
double rad_to_deg(double radians) { return radians * (180.0 / kPi); }

Vec2 rotate(Vec2 v, double heading_rad) {
  const double c = std::cos(heading_rad);
  const double s = std::sin(heading_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

PlanarPose compose(const PlanarPose& frame, const PlanarPose& local) {
  const Vec2 d = rotate({local.x_m, local.y_m}, frame.heading_rad);
  return {frame.x_m + d.x, frame.y_m + d.y, frame.heading_rad + local.heading_rad};
}

PlanarPose relative(const PlanarPose& frame, const PlanarPose& world) {
  const Vec2 d = rotate({world.x_m - frame.x_m, world.y_m - frame.y_m}, -frame.heading_rad);
  return {d.x, d.y, world.heading_rad - frame.heading_rad};
}

}  // namespace holostep::synth
