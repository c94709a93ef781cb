#include "runtime/gltf/vrm_humanoid.h"

#include <cstddef>

namespace holostep::runtime::gltf {
namespace {

// A node index from a JSON number, or -1 (not an integer, negative, absurdly large).
int node_index(const tinygltf::Value& v) {
  if (!v.IsNumber()) return -1;
  const double d = v.GetNumberAsDouble();
  if (!(d >= 0.0 && d < 1e7) || static_cast<double>(static_cast<int>(d)) != d) return -1;
  return static_cast<int>(d);
}

void add_bone(VrmHumanoid* out, const std::string& bone, const tinygltf::Value& node) {
  const int index = node_index(node);
  if (index < 0) {
    out->notes.push_back("VRM humanoid bone '" + bone + "' has no valid node index; ignored");
    return;
  }
  out->bones.emplace_back(bone, index);
}

}  // namespace

VrmHumanoid read_vrm_humanoid(const tinygltf::Model& model) {
  VrmHumanoid out;
  const auto v1 = model.extensions.find("VRMC_vrm");
  const auto v0 = model.extensions.find("VRM");
  if (v1 != model.extensions.end()) {
    out.extension = "VRMC_vrm";
    const tinygltf::Value& root = v1->second;
    if (!root.IsObject() || !root.Has("humanoid") || !root.Get("humanoid").IsObject() ||
        !root.Get("humanoid").Has("humanBones") ||
        !root.Get("humanoid").Get("humanBones").IsObject()) {
      out.notes.push_back("the VRMC_vrm extension has no humanoid.humanBones object; ignored");
      return out;
    }
    const tinygltf::Value& bones = root.Get("humanoid").Get("humanBones");
    for (const std::string& name : bones.Keys()) {
      const tinygltf::Value& b = bones.Get(name);
      if (!b.IsObject() || !b.Has("node")) {
        out.notes.push_back("VRM humanoid bone '" + name + "' has no node; ignored");
        continue;
      }
      add_bone(&out, name, b.Get("node"));
    }
  } else if (v0 != model.extensions.end()) {
    out.extension = "VRM";
    const tinygltf::Value& root = v0->second;
    if (!root.IsObject() || !root.Has("humanoid") || !root.Get("humanoid").IsObject() ||
        !root.Get("humanoid").Has("humanBones") ||
        !root.Get("humanoid").Get("humanBones").IsArray()) {
      out.notes.push_back("the VRM extension has no humanoid.humanBones array; ignored");
      return out;
    }
    const tinygltf::Value& bones = root.Get("humanoid").Get("humanBones");
    for (std::size_t i = 0; i < bones.ArrayLen(); ++i) {
      const tinygltf::Value& b = bones.Get(static_cast<int>(i));
      if (!b.IsObject() || !b.Has("bone") || !b.Get("bone").IsString() || !b.Has("node")) {
        out.notes.push_back("VRM humanBones[" + std::to_string(i) +
                            "] has no bone name or node; ignored");
        continue;
      }
      add_bone(&out, b.Get("bone").Get<std::string>(), b.Get("node"));
    }
  }
  return out;
}

int vrm_bone_node(const VrmHumanoid& vrm, const std::string& bone) {
  for (const auto& [name, node] : vrm.bones) {
    if (name == bone) return node;
  }
  return -1;
}

VrmRig vrm_rig(const VrmHumanoid& vrm, const std::vector<int>& node_joints,
               std::vector<std::string>* notes) {
  VrmRig out;
  const auto joint = [&](const char* bone) {
    const int node = vrm_bone_node(vrm, bone);
    if (node < 0) return -1;
    if (static_cast<std::size_t>(node) >= node_joints.size() ||
        node_joints[static_cast<std::size_t>(node)] < 0) {
      notes->push_back(std::string("VRM humanoid bone '") + bone + "' names node " +
                       std::to_string(node) + ", not a joint of the skin; ignored");
      return -1;
    }
    return node_joints[static_cast<std::size_t>(node)];
  };
  out.rig.pelvis = joint("hips");
  static const char* const kLeg[2][4] = {
      {"leftUpperLeg", "leftLowerLeg", "leftFoot", "leftToes"},
      {"rightUpperLeg", "rightLowerLeg", "rightFoot", "rightToes"}};
  static const char* const kArm[2][4] = {
      {"leftShoulder", "leftUpperArm", "leftLowerArm", "leftHand"},
      {"rightShoulder", "rightUpperArm", "rightLowerArm", "rightHand"}};
  for (std::size_t s = 0; s < 2; ++s) {
    LegJoints& l = out.rig.legs[s];
    l.hip = joint(kLeg[s][0]);
    l.knee = joint(kLeg[s][1]);
    l.ankle = joint(kLeg[s][2]);
    l.toe = joint(kLeg[s][3]);
    ArmJoints& a = out.body.arms[s];
    a.clavicle = joint(kArm[s][0]);
    a.upper = joint(kArm[s][1]);
    a.lower = joint(kArm[s][2]);
    a.hand = joint(kArm[s][3]);
  }
  out.body.neck = joint("neck");
  out.body.head = joint("head");
  out.legs_ok = out.rig.pelvis >= 0;
  for (const LegJoints& l : out.rig.legs) {
    out.legs_ok = out.legs_ok && l.hip >= 0 && l.knee >= 0 && l.ankle >= 0;
  }
  return out;
}

}  // namespace holostep::runtime::gltf
