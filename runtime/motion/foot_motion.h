// Where a foot is at time t: pinned at its stance pose, or on its swing from one stance to the
// next (smooth horizontal profile, lift profile, yaw interpolation; a pivot turns it on the
// ground about its heel or toe instead of lifting it).
#pragma once

#include "runtime/motion/character.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/motion/plan_timeline.h"

namespace holostep::runtime {

struct FootSample {
  ModelTransform ankle;  // the ankle joint's model transform (its whole foot follows rigidly)
  float yaw_rad = 0.0f;  // the foot's heading (plan convention), for the knee's direction
  bool stance = false;   // pinned at a planned pose
};

// Shape functions on u in [0, 1], with zero velocity and acceleration at both ends.
// Minimum-jerk progress 0 -> 1.
float min_jerk(float u);
// Bump 0 -> 1 (at u = 0.5) -> 0: 64 u^3 (1 - u)^3.
float smooth_bump(float u);

FootSample sample_foot(const LegRig& rig, const FootTimeline& foot, float t_s,
                       const MotionSettings& settings, float body_height_m);

}  // namespace holostep::runtime
