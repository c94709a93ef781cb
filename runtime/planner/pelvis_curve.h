// Evaluating a plan's pelvis curve (plan.h: C1 piecewise cubic Hermite through the knots).
#pragma once

#include "runtime/planner/plan.h"

namespace holostep::runtime {

struct PelvisSample {
  GroundPose pose;  // heading unwrapped as along the curve
  glm::vec2 velocity_mps{0.0f, 0.0f};
  float yaw_rate_radps = 0.0f;
};

// The pelvis at time t. Holds the first knot before it and the last after it (zero velocity);
// a curve with no knot gives the identity pose. No allocation; O(log keys).
PelvisSample evaluate_pelvis(const PelvisCurve& curve, float t_s);

}  // namespace holostep::runtime
