// A VRM file's humanoid bone map: `VRMC_vrm` (VRM 1.0: humanoid.humanBones.<bone>.node) or `VRM`
// (VRM 0.x: humanoid.humanBones[] = {bone, node}). It names the hips, legs, spine, neck, head and
// arms outright, so the loader takes it before any name rule (a --rig-map still overrides it).
// Malformed entries are skipped with a note, never trusted: a fuzzed file gives a named error or
// a result.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <tiny_gltf.h>

#include "runtime/gltf/rig_names.h"
#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

struct VrmHumanoid {
  std::string extension;                           // "VRMC_vrm", "VRM" or "" (not a VRM file)
  std::vector<std::pair<std::string, int>> bones;  // humanoid bone name -> node index
  std::vector<std::string> notes;                  // entries skipped, and why
};
VrmHumanoid read_vrm_humanoid(const tinygltf::Model& model);

// The node of a humanoid bone, or -1.
int vrm_bone_node(const VrmHumanoid& vrm, const std::string& bone);

// The pelvis, legs and upper body the map gives, as joint indices (`node_joints`: node -> joint
// or -1). Bones on nodes that are not joints of the skin are left out with a note. `legs_ok` is
// set when hips, both upper legs, lower legs and feet are all joints.
struct VrmRig {
  FoundRig rig;
  BodyJoints body;
  bool legs_ok = false;
};
VrmRig vrm_rig(const VrmHumanoid& vrm, const std::vector<int>& node_joints,
               std::vector<std::string>* notes);

}  // namespace holostep::runtime::gltf
