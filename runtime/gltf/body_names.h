// Finding the arms, spine, neck and head of a skeleton by its joint names, once the pelvis and
// the legs are known (rig_names.h), across the conventions real rigs use (docs/motion.md lists
// them): Mixamo (LeftShoulder, LeftArm, LeftForeArm, LeftHand; Neck, Head), Unreal (clavicle_l,
// upperarm_l, lowerarm_l, hand_l; neck_01, head), Blender / Rigify / Quaternius / VRM 1.0 names
// (Shoulder.L, UpperArm.L, LowerArm.L, Hand.L; shoulder.L, upper_arm.L, forearm.L, lower_arm.L),
// RiggedFigure (arm_joint_L_1/2/3, neck_joint_1/2), VRM 0.x (J_Bip_L_UpperArm, J_Bip_C_Head),
// 3ds Max Biped (Bip01 L UpperArm, Bip01 L Forearm) and CMU (lhumerus, lradius, lwrist).
// Twist, IK and helper joints (upperarm_twist_01_l, ik_hand_l, HeadTop_End) do not match.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

enum class BodyRole : std::uint8_t { kNone, kClavicle, kUpperArm, kLowerArm, kHand, kNeck, kHead };

// How one joint name reads for the upper body: side (-1 none, 0 left, 1 right) and role. Neck
// and head carry no side (a centre marker such as VRM's `C` is allowed).
struct BodyNameReading {
  int side = -1;
  BodyRole role = BodyRole::kNone;
};
BodyNameReading read_body_name(const std::string& name);

// The spine between the pelvis and the neck (or the head, or, with neither, up to the joint the
// two upper arms hang from, that joint included): every joint on the way, lowest first. Empty
// when there is nothing to go by.
std::vector<int> spine_path(const std::vector<int>& parents, int pelvis, const BodyJoints& body);

// Arms, neck and head by names among the joints below the pelvis outside the legs (each arm
// the chain upper -> lower -> hand with the fewest joints in between, the clavicle the nearest
// clavicle-named ancestor of the upper arm; any part may be missing, -1), and the spine from
// spine_path(). Never fails: what it cannot find stays -1 / empty.
BodyJoints find_body_by_names(const std::vector<std::string>& names,
                              const std::vector<int>& parents, int pelvis,
                              const std::array<LegJoints, 2>& legs);

// True when `joint` belongs to a leg: a hip or below it, or an (IK-style) ankle or below it.
bool in_leg(const std::vector<int>& parents, const std::array<LegJoints, 2>& legs, int joint);

}  // namespace holostep::runtime::gltf
