// The arms while the legs step: from a T- or A-pose rest (or the layered clip's pose) each upper
// arm hangs at the side, slightly forward and out, the elbow a little bent; it swings a little
// against the stepping leg; and it moves out of the way when the hand would reach into the thigh
// (docs/motion.md, "Upper body").
//
//  * build_arm_rig (Character build): the settings-free geometry of one arm.
//  * hang_arm (start_plan): the hanging locals for the agent's MotionSettings.
//  * pose_upper_arm (per frame): the upper arm's local with the swing and the thigh clearance.
//  * pose_lower_arm (per frame): the forearm's local, turned off the thigh where the upper arm's
//    limit from hanging left the hand in it.
#pragma once

#include <string>

#include "runtime/motion/character.h"
#include "runtime/motion/motion_settings.h"

namespace holostep::runtime {

// The arm's hanging pose for one MotionSettings (plain data, in the MotionAgent).
struct ArmHang {
  glm::quat upper_local{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat lower_local{1.0f, 0.0f, 0.0f, 0.0f};
};

// Fills `rig` for arm `side` of a character whose rest models, parents, offsets and facing are
// built. An arm without an upper or lower joint, or whose forearm does not hang below its upper
// arm, is left unposed (rig.posed false: its joints keep the rest pose or the layer).
void build_arm_rig(const Character& c, int side, const ArmJoints& joints, ArmRig* rig);

// With a layered clip: the hand's three points (the end of the hand, its two edges) as the
// clip's fingers hold them (their mean over its frames; the hand joint itself at rest, its turn
// comes per frame from ArmFrame::hand_turn). A curled finger of a palm that faces the thigh
// reaches 3 cm nearer it than a flat hand's (the Mixamo Soldier's Idle).
void curl_hand_from_layer(const Character& c, ArmRig* rig);

// The locals that make arm `rig` hang as `settings` say, from its rest pose: out by
// arm_abduction_deg, or further where the standing hand would come within 1.25 times the thigh
// clearance of the rest thigh's axis.
ArmHang hang_arm(const ArmRig& rig, const MotionSettings& settings, float body_height_m);

// What one frame's arm pose depends on beyond the rig.
struct ArmFrame {
  ModelTransform frame;    // the upper arm's parent frame now (parent model and fixed offset)
  glm::quat upper_base;    // the upper arm's local before the swing: the hang, or the layer's
  glm::quat lower_base;    // the forearm's local: the hang, or the layer's
  float swing_rad = 0.0f;  // + brings the hand forward
  glm::vec3 hip{0.0f};     // the thigh of the same side now: hip and knee (model space)
  glm::vec3 knee{0.0f};
  float clearance_m = 0.0f;  // thigh radius + hand radius: the least hand-to-thigh-axis distance
  float max_from_hanging_rad = 0.0f;  // arm_max_from_hanging_deg (0: no limit)
  // The hand's turn about the wrist from its rest, in the forearm joint's frame (a layered
  // clip's wrist: hand_turn_in_lower; identity otherwise).
  glm::quat hand_turn{1.0f, 0.0f, 0.0f, 0.0f};
};

// The hand's turn (forearm joint frame) when its joint's local rotation is `hand_local`.
glm::quat hand_turn_in_lower(const ArmRig& rig, const glm::quat& hand_local);

// The upper arm's local rotation for this frame: the base turned by the swing about the body's
// lateral axis; then about the shoulder just enough to keep the hand `clearance_m` from the
// thigh's axis (a smooth function of the pose: no corner where the clearance starts to act);
// then back within `max_from_hanging_rad` of straight down (a smooth limit). Where that limit
// brings the hand back to the thigh, pose_lower_arm takes it off.
glm::quat pose_upper_arm(const ArmRig& rig, const ArmFrame& f, const JointTransform& upper_rest);

// What one frame's forearm pose depends on beyond the rig.
struct ForearmFrame {
  ModelTransform frame;  // the forearm's parent frame now (the posed upper arm's model, offset)
  glm::quat lower_base;  // the forearm's local: the hang, or the layer's
  glm::vec3 hip{0.0f};   // the thigh of the same side now (model space)
  glm::vec3 knee{0.0f};
  float clearance_m = 0.0f;                     // as ArmFrame's
  glm::quat hand_turn{1.0f, 0.0f, 0.0f, 0.0f};  // as ArmFrame's
};

// The forearm's local rotation for this frame: the base, turned about the elbow just enough to
// keep the hand `clearance_m` from the thigh's axis where the upper arm could not (its limit
// from hanging held it: a layered clip whose elbow bends the hand in toward the thigh, as the
// Mixamo Soldier's Idle does). A smooth function of the pose, like pose_upper_arm.
glm::quat pose_lower_arm(const ArmRig& rig, const ForearmFrame& f,
                         const JointTransform& lower_rest);

// The counter-swing angle (radians, + = hand forward) of the arm on `side` from where the feet
// are: proportional to how far the other foot is ahead of this side's foot along the pelvis's
// heading, limited smoothly to arm_swing_max_deg.
float arm_swing_rad(int side, const glm::vec3& left_ankle, const glm::vec3& right_ankle,
                    float pelvis_heading_rad, const MotionSettings& settings, float body_height_m);

}  // namespace holostep::runtime
