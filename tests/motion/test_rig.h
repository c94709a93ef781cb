// A small humanoid RawCharacter built in code (no glTF): pelvis, two three-joint spines, two legs
// with toes; with `arm_rest_deg` >= 0 also two arms (clavicle, upper arm, forearm, hand, a
// fingertip) held that far from hanging straight down (90: a T pose, 45: an A pose) and the body
// joints filled (spine, head, arms). Joint frames are deliberately not aligned with the world (each
// joint carries a rest rotation, and the root sits under a Z-up parent offset like RiggedFigure's),
// so the tests exercise the frame handling, not only an axis-aligned rig.
#pragma once

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/motion/character.h"

namespace holostep::test {

inline runtime::RawCharacter make_test_rig(bool z_up_root = true, float arm_rest_deg = -1.0f) {
  using runtime::RawJoint;
  runtime::RawCharacter raw;
  // World rest positions (glTF axes, metres), then each joint's local from its parent.
  struct Spec {
    const char* name;
    int parent;
    glm::vec3 world;
    float twist_rad;  // rest rotation about the bone's own axis, to scramble the frames
  };
  // Arm joints at the end (indices 12..21), so the first twelve stay as older tests know them.
  const float a = arm_rest_deg * 3.14159265f / 180.0f;
  const auto arm = [a](float side, float along) {  // side +1 left (+x), -1 right
    return glm::vec3(side * (0.17f + along * std::sin(a)), 1.40f - along * std::cos(a), 0.0f);
  };
  const Spec all[] = {
      {"hips", -1, {0.0f, 0.98f, 0.0f}, 0.3f},          // 0
      {"spine", 0, {0.0f, 1.20f, -0.01f}, -0.2f},       // 1
      {"chest", 1, {0.0f, 1.42f, 0.0f}, 0.1f},          // 2
      {"head", 2, {0.0f, 1.60f, 0.01f}, 0.0f},          // 3
      {"thigh_l", 0, {0.09f, 0.92f, 0.0f}, 0.7f},       // 4
      {"calf_l", 4, {0.09f, 0.50f, 0.02f}, -0.4f},      // 5
      {"foot_l", 5, {0.09f, 0.09f, 0.0f}, 1.1f},        // 6
      {"ball_l", 6, {0.10f, 0.025f, 0.13f}, 0.2f},      // 7
      {"thigh_r", 0, {-0.09f, 0.92f, 0.0f}, -0.6f},     // 8
      {"calf_r", 8, {-0.09f, 0.50f, 0.02f}, 0.5f},      // 9
      {"foot_r", 9, {-0.09f, 0.09f, 0.0f}, -1.0f},      // 10
      {"ball_r", 10, {-0.10f, 0.025f, 0.13f}, 0.3f},    // 11
      {"clavicle_l", 2, {0.03f, 1.42f, 0.0f}, 0.4f},    // 12
      {"upperarm_l", 12, arm(1.0f, 0.0f), -0.5f},       // 13
      {"lowerarm_l", 13, arm(1.0f, 0.28f), 0.8f},       // 14
      {"hand_l", 14, arm(1.0f, 0.54f), -0.3f},          // 15
      {"finger_l", 15, arm(1.0f, 0.72f), 0.2f},         // 16
      {"clavicle_r", 2, {-0.03f, 1.42f, 0.0f}, -0.4f},  // 17
      {"upperarm_r", 17, arm(-1.0f, 0.0f), 0.6f},       // 18
      {"lowerarm_r", 18, arm(-1.0f, 0.28f), -0.7f},     // 19
      {"hand_r", 19, arm(-1.0f, 0.54f), 0.3f},          // 20
      {"finger_r", 20, arm(-1.0f, 0.72f), -0.2f},       // 21
  };
  const int count = arm_rest_deg >= 0.0f ? 22 : 12;
  const Spec* specs = all;
  // Rest model rotations: a twist about a tilted axis per joint.
  glm::quat model_rot[22];
  for (int j = 0; j < count; ++j) {
    model_rot[j] = glm::angleAxis(specs[j].twist_rad, glm::normalize(glm::vec3(0.3f, 1.0f, 0.2f)));
  }
  // The root's parent offset: a Z-up -> Y-up matrix (its inverse is applied to the root's
  // local so the world stays as specified).
  const glm::mat4 offset =
      z_up_root ? glm::rotate(glm::mat4(1.0f), -1.5707963f, glm::vec3(1, 0, 0)) : glm::mat4(1.0f);
  const glm::quat offset_rot = glm::quat_cast(glm::mat3(offset));
  for (int j = 0; j < count; ++j) {
    RawJoint rj;
    rj.name = specs[j].name;
    rj.parent = specs[j].parent;
    if (rj.parent < 0) {
      rj.parent_offset = offset;
      rj.rest.rotation = glm::conjugate(offset_rot) * model_rot[j];
      rj.rest.translation = glm::conjugate(offset_rot) * specs[j].world;
    } else {
      const glm::quat pr = model_rot[rj.parent];
      rj.rest.rotation = glm::conjugate(pr) * model_rot[j];
      rj.rest.translation = glm::conjugate(pr) * (specs[j].world - specs[rj.parent].world);
    }
    raw.joints.push_back(rj);
  }
  raw.pelvis = 0;
  raw.legs[0] = {4, 5, 6, 7};
  raw.legs[1] = {8, 9, 10, 11};
  if (count > 12) {
    raw.body.spine = {1, 2};
    raw.body.head = 3;
    raw.body.arms[0] = {12, 13, 14, 15};
    raw.body.arms[1] = {17, 18, 19, 20};
  }
  raw.ground_height_m = 0.0f;
  raw.rest_height_m = 1.75f;
  return raw;
}

}  // namespace holostep::test
