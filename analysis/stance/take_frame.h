// The take frame: origin at the pelvis at calibration, +y the body's front, +x its right. Stance
// poses, the target and γ are all reported in it, so takes recorded anywhere in any lab compare.
#pragma once

#include <cmath>

#include "analysis/stance/registration.h"
#include "analysis/stance/take.h"

namespace holostep::stance {

class TakeFrame {
 public:
  // The front's cosine and sine once: from_lab runs for every frame of the pelvis path.
  explicit TakeFrame(const RegisteredBody& body)
      : front_yaw_(body.front_yaw),
        origin_a_(body.origin_a),
        origin_b_(body.origin_b),
        cos_front_(std::cos(body.front_yaw)),
        sin_front_(std::sin(body.front_yaw)) {}

  // Lab ground (a, b, yaw counter-clockwise from +a) -> take frame.
  GroundPose from_lab(double a, double b, double yaw) const;

 private:
  double front_yaw_;
  double origin_a_;
  double origin_b_;
  double cos_front_;
  double sin_front_;
};

// Wraps to (-180, 180] degrees (γ's range).
double wrap_deg_open_180(double degrees);
// Wraps to (-π, π].
double wrap_rad_pi(double radians);

}  // namespace holostep::stance
