// Treadmill trials: the stance foot moves with the belt, so a lab-frame speed criterion finds no
// stance. While a foot is at its lowest it should be still; if it moves at a steady velocity in
// one direction instead, a belt carries it. belt_compensation.h uses the same rule to undo the
// belt before the analysis; check_treadmill applies it to the registered feet afterwards, so a
// belt that was not (or not fully) compensated is still reported rather than invented stances.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "analysis/stance/body_markers.h"
#include "analysis/stance/registration.h"

namespace holostep::stance {

// Lowest marker height of the foot per frame (NaN where none is usable).
std::vector<double> foot_height(const Segment& foot, int up, std::size_t frames);

// The foot's low level (2nd percentile of `height`, so a few glitched samples do not set it) plus
// the "at its lowest" band: frames below the returned value count as low. NaN when fewer than 3
// heights are known.
double low_foot_limit(const std::vector<double>& height);

// Both feet's heights and low limits (left, right). The belt compensation moves markers only on
// the ground axes, so one computation serves the estimate before it and the check after it.
struct LowFeet {
  std::vector<double> height[2];
  double limit[2] = {0.0, 0.0};
};
LowFeet low_feet(const BodyMarkers& body);

// Velocity samples (m/s on the ground axes) of the feet while low, and the belt rule on them:
// the median speed is above a foot at rest and the mean velocity keeps one direction.
struct LowFootMotion {
  std::vector<double> va, vb;  // one sample per low frame of either foot
  bool looks_like_belt(double& median_speed_mps, double& steadiness) const;
};

struct TreadmillCheck {
  bool suspected = false;
  double belt_a_mps = 0.0;  // estimated belt velocity in lab ground axes
  double belt_b_mps = 0.0;
  std::string message;
};

TreadmillCheck check_treadmill(const BodyMarkers& body, const RegisteredBody& reg, double rate_hz,
                               const LowFeet& low);

}  // namespace holostep::stance
