// A pose on the ground plane in double precision: the generator's foot, support and pelvis poses.
// Same convention as runtime::GroundPose (x right, y forward, heading counter-clockwise from +y
// seen from above, Z up), kept separate because the generator must not depend on the runtime
// and needs doubles to stay bit-exact across sampling rates.
#pragma once

namespace holostep::synth {

inline constexpr double kPi = 3.14159265358979323846;

struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;  // unwrapped: a foot that turned 200 degrees keeps 200, not -160
};

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

// Wraps to (-pi, pi].
double wrap_angle(double radians);
double deg_to_rad(double degrees);
double rad_to_deg(double radians);

// Rotates a vector by `heading_rad` (counter-clockwise).
Vec2 rotate(Vec2 v, double heading_rad);
// `local` expressed in `frame` -> world. Headings add (no wrapping).
PlanarPose compose(const PlanarPose& frame, const PlanarPose& local);
// `world` expressed in `frame`. Headings subtract (no wrapping).
PlanarPose relative(const PlanarPose& frame, const PlanarPose& world);

}  // namespace holostep::synth
