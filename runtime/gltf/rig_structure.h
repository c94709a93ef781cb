// Finding the pelvis, legs, spine, neck, head and arms of a skeleton from its shape alone, for
// rigs whose joint names say nothing (Khronos CesiumMan: 19 unnamed joints). Works on the rest
// pose's joint positions in the scene's world (+Y up, any unit: every threshold is a share of the
// joints' height extent H).
//
// Legs: below a joint P, the chains that go down to the ground (at each joint, the child whose
// subtree reaches lowest): the ankle is the first joint of the chain within kAnkleHeightShare of
// the ground, the toe the next one if it goes forward rather than down, the knee the nearest
// joint above the ankle at least kLongBoneShare away, the hip likewise above the knee. The pelvis
// is the joint nearest the root with two such legs whose hips are apart. Left and right follow
// from the facing: the feet's ankle -> toe direction, else the knees' bend, else glTF's +Z front.
//
// Upper body: from the pelvis, the chain that goes up (the child whose subtree reaches highest);
// the arms are the two longest side branches of it (left and right of the facing), each read
// as [clavicle] upper lower [hand] by its two longest consecutive bones; the joint they branch
// from ends the spine, the next joint up is the neck and the one after the head (a single joint
// above it is the head).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/gltf/rig_names.h"
#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

// A foot at or below this share of H above the lowest joint is on the ground.
inline constexpr double kAnkleHeightShare = 0.15;
// Thigh and shin are each at least this share of H (a human's are ~0.245).
inline constexpr double kLongBoneShare = 0.15;
// An arm branch reaches at least this far from the spine (a human arm is ~0.35 H long).
inline constexpr double kArmReachShare = 0.2;

struct StructureRig {
  FoundRig rig;             // pelvis and legs
  glm::dvec3 facing{0.0};   // the rig's front on the ground (unit), as found
  std::string facing_from;  // "the toes", "the knees" or "glTF's +Z front"
};

// Pelvis and legs from the shape. `positions` are the joints' rest world positions. Returns ""
// or what could not be found.
std::string find_legs_by_structure(const std::vector<int>& parents,
                                   const std::vector<glm::dvec3>& positions, StructureRig* out);

// Spine, neck, head and arms from the shape, given the pelvis and legs (from any source) and
// the facing (forward on the ground). Never fails: what it cannot find stays -1 / empty.
BodyJoints find_body_by_structure(const std::vector<int>& parents,
                                  const std::vector<glm::dvec3>& positions, int pelvis,
                                  const std::array<LegJoints, 2>& legs, const glm::dvec3& facing);

}  // namespace holostep::runtime::gltf
