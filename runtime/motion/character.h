// The immutable, shareable description of one rigged character that the motion drives: its joint
// hierarchy and rest pose, which joints are the pelvis and the two legs, and everything about
// them the pose evaluation needs precomputed (ozz's RawSkeleton -> SkeletonBuilder -> Skeleton:
// RawCharacter -> build_character() -> Character). Any number of agents share one Character
// read-only, on any number of threads.
//
// Joint order is the caller's (for glTF: skin.joints), never re-sorted; `eval_order` is the
// explicit parents-first order the evaluation walks.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "runtime/core/ground_pose.h"
#include "runtime/core/stepping_types.h"
#include "runtime/motion/transform.h"

namespace holostep::runtime {

inline constexpr int kMaxCharacterJoints = 1024;
// For a leg without a toe joint: the virtual ball of the foot, this far ahead of the ankle along
// the character's rest facing (about 0.55 of a foot length of 0.15 body heights).
inline constexpr float kVirtualBallAheadOfAnkleBh = 0.08f;

// Joint indices of one leg. `toe` (the ball of the foot) may be absent (-1): the foot's
// reference point then uses a virtual ball `virtual_ball_ahead_of_ankle_bh` ahead of the ankle
// along the character's rest facing (docs/motion.md).
struct LegJoints {
  int hip = -1;    // thigh joint, at the hip
  int knee = -1;   // shin joint, at the knee
  int ankle = -1;  // foot joint, at the ankle
  int toe = -1;    // ball / toe joint, or -1
};

// Joints of one arm; any may be -1 when the rig has none (a robot without clavicles).
struct ArmJoints {
  int clavicle = -1;  // shoulder / clavicle joint, the parent side of the upper arm
  int upper = -1;     // upper arm, at the shoulder
  int lower = -1;     // forearm, at the elbow
  int hand = -1;      // hand, at the wrist
};

// The upper body the motion poses beside the legs: arms (index = Foot value: 0 left, 1 right),
// the spine from the pelvis up (pelvis excluded, lowest first), the neck and the head. The
// loader fills it (VRM humanoid map, rig map, names, then structure); a joint it cannot find is
// -1 and the motion then leaves that part at its rest pose or layer.
struct BodyJoints {
  std::array<ArmJoints, 2> arms{};
  std::vector<int> spine;  // e.g. spine_01, spine_02, spine_03 (chest last)
  int neck = -1;
  int head = -1;
};

struct RawJoint {
  std::string name;
  int parent = -1;  // joint index, or -1 for a root of the joint forest
  // Fixed transform between the parent joint's frame and this joint's local frame: the product
  // of the non-joint nodes in between (identity when the parent node is the joint itself). For a
  // root joint: the world transform of its non-joint ancestors, unit scale included.
  glm::mat4 parent_offset{1.0f};
  JointTransform rest;  // the joint's own local TRS in the rest pose
};

// A character as a loader hands it to the builder. Positions in metres after parent_offset,
// model space = glTF scene world (+Y up).
struct RawCharacter {
  std::vector<RawJoint> joints;
  int pelvis = -1;
  std::array<LegJoints, 2> legs{};  // index = Foot value (left 0, right 1)
  BodyJoints body;                  // arms, spine, neck, head (optional, see BodyJoints)
  // Height of the ground under the rest pose in model space (the lowest skinned vertex, or the
  // loader's estimate), and the standing height above it (top of the head).
  float ground_height_m = 0.0f;
  float rest_height_m = 0.0f;
  // Optional clip layered on the upper body (joints above the legs, below the pelvis): local
  // rotations sampled at `layer_rate_hz`, frame-major (frame * joint_count + joint), looped.
  std::vector<glm::quat> layer_rotations;
  float layer_rate_hz = 0.0f;
  std::string layer_name;
};

// What the evaluation does with a joint.
enum class JointRole : std::uint8_t {
  kRest = 0,        // rest local, forward kinematics only
  kLayered = 1,     // local rotation from the layered clip (upper body)
  kRootMotion = 2,  // the topmost joint above the pelvis: carries the plan's ground trajectory
  kPelvis = 3,
  kHip = 4,
  kKnee = 5,
  kAnkle = 6,
  kTwist = 7,     // spine, neck, head: the rest or layer local turned by its share of the lead
  kUpperArm = 8,  // the hang (or the layer), the counter-swing and the thigh clearance
  kLowerArm = 9,  // the hang's bent elbow or the layer's forearm, off the thigh
};

// One leg, precomputed.
struct LegRig {
  LegJoints joints;
  float thigh_length_m = 0.0f;  // hip -> knee
  float shin_length_m = 0.0f;   // knee -> ankle
  // Rest bone direction and knee hinge axis in the thigh's and the shin's own frames, as the
  // rotation of the frame (bone, hinge, bone x hinge): the IK rebuilds each bone's model
  // rotation from its new direction and hinge (docs/motion.md, "Legs").
  glm::quat thigh_frame{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat shin_frame{1.0f, 0.0f, 0.0f, 0.0f};
  // The hip in the pelvis joint's frame (rigid: the joints in between keep their rest locals).
  glm::vec3 hip_in_pelvis{0.0f};
  // The ankle joint's rest model transform seen from the foot's rest ground placement (the
  // reference point at the ground, yawed to the foot's rest heading; glTF axes: +Z forward).
  ModelTransform ankle_in_placement;
  // Ground points of the foot in the same frame: heel = under the ankle, toe = under the ball.
  glm::vec3 heel_in_placement{0.0f};
  glm::vec3 toe_in_placement{0.0f};
  GroundPose rest_reference;  // the foot's rest reference point (plan axes)
  // False for an IK-style rig whose foot hangs elsewhere than below the shin: the evaluation
  // then puts the foot at the chain's end itself.
  bool ankle_below_knee = true;
};

// One arm, precomputed for arm_pose.h (settings-free geometry; model space = rest pose).
struct ArmRig {
  ArmJoints joints;
  bool posed = false;  // upper and lower joints found, the forearm hanging below the upper arm
  glm::quat upper_frame_rest{1.0f, 0.0f, 0.0f, 0.0f};  // the upper arm's parent frame, rest
  glm::quat lower_frame_rest{1.0f, 0.0f, 0.0f, 0.0f};  // the forearm's parent frame, rest
  glm::quat upper_model_rest{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat lower_model_rest{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 shoulder_rest{0.0f};  // upper arm joint
  glm::vec3 elbow_rest{0.0f};     // forearm joint
  glm::vec3 wrist_rest{0.0f};     // hand joint (or estimated: 0.9 of the upper arm past the elbow)
  glm::vec3 tip_rest{0.0f};       // end of the hand: its farthest descendant, or 0.1 bh on
  glm::vec3 thumb_rest{0.0f};     // the hand's descendant farthest from wrist -> tip (or tip)
  glm::vec3 edge_rest{0.0f};      // the farthest on the other side (or tip)
  glm::vec3 hip_rest{0.0f};       // the thigh of the same side: hip and knee joints
  glm::vec3 knee_rest{0.0f};
  // The body's axes at rest: forward (the rest facing), lateral (to the character's right) and
  // this arm's outward side.
  glm::vec3 forward{0.0f, 0.0f, 1.0f};
  glm::vec3 right{-1.0f, 0.0f, 0.0f};
  glm::vec3 outward{1.0f, 0.0f, 0.0f};
  // The swing axis (the body's lateral axis: + brings the hand forward) and the abduction axis
  // (+ takes the arm outward), both in the upper arm's parent frame.
  glm::vec3 swing_axis_local{1.0f, 0.0f, 0.0f};
  glm::vec3 abduction_axis_local{0.0f, 0.0f, 1.0f};
  // The chain below the upper arm (rigid between the two joints), for the hand's position: the
  // forearm's frame in the upper arm's joint frame, the elbow there, and the wrist, the end of
  // the hand and its two edges in the forearm joint's frame.
  glm::quat lower_frame_in_upper{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 elbow_in_upper{0.0f};
  glm::vec3 wrist_in_lower{0.0f};
  glm::vec3 tip_in_lower{0.0f};
  glm::vec3 thumb_in_lower{0.0f};
  glm::vec3 edge_in_lower{0.0f};
  float hand_reach_in_lower = 0.0f;  // farthest of the three from the wrist (forearm frame)
  // The hand joint's parent frame in the forearm joint's frame (rigid between) and its rest
  // local rotation: a layered clip's wrist turns the three points about the wrist.
  glm::quat hand_frame_in_lower{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat hand_rest_local{1.0f, 0.0f, 0.0f, 0.0f};
  bool hand_found = false;  // joints.hand is below the forearm (else the hand never turns)
  // The joints the end of the hand and its two edges are at (-1: estimated, no joint).
  int tip_joint = -1;
  int thumb_joint = -1;
  int edge_joint = -1;
  float upper_scale = 1.0f;  // rest model scales (the motion never scales)
  float lower_scale = 1.0f;
};

struct Character {
  // Per joint, in joint index order.
  std::vector<std::string> names;
  std::vector<std::int16_t> parents;
  std::vector<ModelTransform> parent_offsets;  // RawJoint::parent_offset as a similarity
  std::vector<JointTransform> rest_locals;
  std::vector<ModelTransform> rest_models;  // rest pose, model space
  // parent_offset composed with the rest local: a rest joint's model is its parent's model
  // composed with this (one composition per joint per frame instead of two).
  std::vector<ModelTransform> rest_in_parent;
  std::vector<std::uint8_t> offset_is_identity;  // 1 when parent_offset is the identity
  std::vector<JointRole> roles;
  std::vector<std::int16_t> leg_of;      // Foot value of a leg joint's leg, or -1
  std::vector<std::int16_t> eval_order;  // parents before children
  std::vector<std::int16_t> driven;      // joints whose locals the motion changes, in eval order

  int pelvis = -1;
  int root_motion = -1;  // joint carrying the ground trajectory, or -1 (pelvis is a root)
  std::array<LegRig, 2> legs{};
  BodyJoints body;               // RawCharacter::body, checked (every index valid or -1)
  std::array<ArmRig, 2> arms{};  // index = Foot value (left 0, right 1)
  // Per joint: its share of the trunk's and of the head's yaw lead over the pelvis (trunk_lead.h;
  // spine joints share the trunk's, the neck and head the rest of the head's). 0 elsewhere.
  std::vector<float> trunk_yaw_share;
  std::vector<float> head_yaw_share;

  float ground_height_m = 0.0f;
  float rest_height_m = 0.0f;
  float rest_facing_rad = 0.0f;  // rest heading (plan convention: 0 = glTF +Z)
  // The pelvis joint seen from the rest ground placement of the character (pelvis ground point,
  // rest facing): its height above the ground is translation.y.
  ModelTransform pelvis_in_placement;
  ModelTransform root_in_placement;  // same for the root-motion joint (if any)
  GroundPose rest_pelvis;            // plan axes

  // Layered clip (empty when none).
  std::vector<glm::quat> layer_rotations;
  float layer_rate_hz = 0.0f;
  int layer_frame_count = 0;
  std::string layer_name;

  int joint_count() const { return static_cast<int>(parents.size()); }
  // Joint index by exact name, or -1.
  int find(const std::string& name) const;
};

// Checks and packs a raw character. Returns "" on success, else the reason (what is wrong, with
// the joint's name). Never throws.
std::string build_character(const RawCharacter& raw, Character* out);

// Plan ground (x right, y forward, heading CCW) <-> glTF model space (+Y up, +Z forward).
inline glm::vec3 ground_to_model(glm::vec2 p, float height_m = 0.0f) {
  return {-p.x, height_m, p.y};
}
inline glm::vec2 model_to_ground(const glm::vec3& p) { return {-p.x, p.z}; }
// The rigid transform that puts a body's ground frame (origin on the ground, +Z forward) at a
// ground pose.
ModelTransform ground_placement(const GroundPose& pose, float height_m = 0.0f);

}  // namespace holostep::runtime
