// The motion's additions to the plan at one time, before the legs: the pelvis's placement (curve
// plus sway), its height before the per-frame reach limits (rest height, bob and crouch under the
// plan's height schedule) and the trunk's and head's yaw leads, with the agent's handover (if it
// took over from another agent) added. The pose job builds on it; hand_over() compares two
// agents' layers.
#pragma once

#include "runtime/motion/motion_agent.h"
#include "runtime/motion/pelvis_motion.h"
#include "runtime/motion/trunk_lead.h"

namespace holostep::runtime {

struct MotionLayer {
  PelvisMotion pelvis;         // `swayed` carries the handover's sway offset
  float nominal_height_m = 0;  // pelvis model y before the legs' exact reach limits
  YawLead lead;
};

// `t_s` is taken as given (the pose job clamps it to the plan first).
MotionLayer sample_motion_layer(const Character& character, const MotionAgent& agent, float t_s);

}  // namespace holostep::runtime
