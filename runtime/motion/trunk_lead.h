// The trunk and the head turn ahead of the pelvis, as people do (stepping.md items 9 and 11): each
// takes the heading the plan's pelvis curve will have a little later. The lead times come from
// the seed trials' head, trunk and pelvis markers (docs/motion.md, "Upper body";
// tests/motion/captured_body_figures.py measures them). Spine joints share the trunk's lead, the
// neck and the head the rest of the head's.
#pragma once

#include <vector>

#include "runtime/motion/character.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/planner/plan.h"

namespace holostep::runtime {

// Yaw of the trunk (the top of the spine) and of the head ahead of the pelvis, radians (+ =
// counter-clockwise seen from above, as headings).
struct YawLead {
  float trunk_rad = 0.0f;
  float head_rad = 0.0f;
};

// The lead of a segment `lead_s` ahead: heading(t + a(t)) - heading(t) on the plan's curve,
// where the advance a(t) grows from 0 at t = 0 to lead_s at t = 2 lead_s (smoothstep: the plan
// starts at rest, so nothing may be turned yet at t = 0), limited smoothly to
// max_head_yaw_lead_deg (the neck's range).
YawLead sample_yaw_lead(const Plan& plan, float t_s, const MotionSettings& settings);
// The same with the curve's heading at t_s already known (the pose job has it).
YawLead sample_yaw_lead(const Plan& plan, float t_s, float heading_now_rad,
                        const MotionSettings& settings);

// Per joint (joint_count entries): its share of the trunk's lead and of the head's lead beyond
// the trunk's (a joint turns by trunk share * trunk lead + head share * (head lead - trunk
// lead)). Spine joints 1 / spine count each of the trunk's; the neck and the head half each of
// the rest (all of it for whichever is present alone), and of the trunk's too when there is no
// spine.
void yaw_lead_shares(const BodyJoints& body, int joint_count, std::vector<float>* trunk,
                     std::vector<float>* head);

}  // namespace holostep::runtime
