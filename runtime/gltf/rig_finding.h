// Which joints are the pelvis, the legs, the arms, the spine, the neck and the head, from every
// source a file offers, in order: a --rig-map (the user's word), the file's VRM humanoid map,
// the joint names, then the skeleton's shape. Legs come whole from the first source that gives
// both; each upper-body part (each arm, the neck and head, the spine) from the first that gives
// it, so a rig map naming only the legs still gets its arms from the names.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "runtime/gltf/rig_names.h"
#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

// One source's answer (any part may be missing: -1 / empty).
struct RigCandidate {
  std::string label;  // "rig map", "VRM humanoid (VRMC_vrm)", ...
  bool has_legs = false;
  FoundRig rig;
  BodyJoints body;  // body.spine non-empty only when the source lists it (a rig map)
};

struct RigFinding {
  FoundRig rig;
  BodyJoints body;
  glm::dvec3 facing{0.0, 0.0, 1.0};  // the rig's front on the ground, in the positions' frame
  // Where each part came from: "rig map", "VRM humanoid (VRMC_vrm)", "joint names",
  // "the skeleton's shape (facing from the toes)", or "not found".
  std::string legs_from, arms_from, spine_from, head_from;
};

// `given`: the rig map's and the VRM map's answers (in that order; either may be absent).
// `positions`: the joints' rest world positions (+Y up, any unit). Returns "" or why no legs were
// found by any source; notes get what was skipped and why.
std::string find_rig(const std::vector<std::string>& names, const std::vector<int>& parents,
                     const std::vector<glm::dvec3>& positions,
                     const std::vector<RigCandidate>& given, RigFinding* out,
                     std::vector<std::string>* notes);

}  // namespace holostep::runtime::gltf
