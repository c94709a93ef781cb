// The pelvis at time t before the legs constrain its height: the plan's curve (the trajectory
// the root carries), the sway toward the stance foot on top, and the height changes of stepping.
#pragma once

#include "runtime/motion/motion_settings.h"
#include "runtime/motion/plan_timeline.h"

namespace holostep::runtime {

struct PelvisMotion {
  GroundPose trajectory;         // the plan's pelvis curve (root motion)
  GroundPose swayed;             // trajectory + weight shift: where the pelvis joint goes
  float height_offset_m = 0.0f;  // bob minus stepping crouch, added to the rest height
};

// Smooth 0 -> 1 over [a, b] (a step when a >= b).
float smooth_ramp(float t, float a, float b);

PelvisMotion sample_pelvis(const Plan& plan, const PlanTimeline& timeline, float t_s,
                           const MotionSettings& settings, float body_height_m);

}  // namespace holostep::runtime
