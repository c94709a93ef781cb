// Finding the pelvis and the legs of a skeleton by its joint names, across the naming
// conventions real rigs use (docs/motion.md lists them): Mixamo (mixamorig:LeftUpLeg, LeftLeg,
// LeftFoot, LeftToeBase), Unreal (thigh_l, calf_l, foot_l, ball_l), Blender / Rigify / Quaternius
// (UpperLeg.L, LowerLeg.L, Foot.L, thigh.L, shin.L, toe.L), RiggedFigure (leg_joint_L_1/2/3/5),
// CMU BVH (LeftUpLeg.. or lfemur, ltibia, lfoot, ltoes), 3ds Max Biped (Bip01 L Thigh, Calf,
// Foot, Toe0), VRM (J_Bip_L_UpperLeg ..), and generic Hip / Knee / Ankle / Toe.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/gltf/rig_tree.h"
#include "runtime/motion/character.h"

namespace holostep::runtime::gltf {

enum class LegRole : std::uint8_t { kNone, kHip, kKnee, kAnkle, kToe };

// How one joint name reads: its side (-1 none, 0 left, 1 right) and leg role.
struct NameReading {
  int side = -1;
  LegRole role = LegRole::kNone;
};
NameReading read_joint_name(const std::string& name);

// A joint name as lower-case alphanumeric tokens, namespaces ("mixamorig:", "Armature|") and rig
// prefixes (DEF-, ORG-, MCH-, Bip01, J_Bip ...) dropped: "mixamorig:LeftUpLeg" -> {"leftupleg"},
// "J_Bip_L_UpperArm" -> {"l", "upperarm"}.
std::vector<std::string> name_tokens(const std::string& name);

// The side a joint name carries (-1 none, 0 left, 1 right) and the role `role_of` reads in the
// rest of it (0 = none): a whole l/r/left/right token anywhere (thigh_l, UpperArm.L, Bip01 L
// Thigh), else a glued prefix (LeftUpLeg, lfemur), else a glued suffix (thighL). Returns the side
// and sets *role (0 when nothing matched).
int read_side_and_role(const std::vector<std::string>& tokens, int (*role_of)(const std::string&),
                       int* role);

struct FoundRig {
  int pelvis = -1;
  std::array<LegJoints, 2> legs{};
};

// Legs from names (each chain hip -> knee -> ankle [-> toe] along the parents; an ankle that
// does not hang below its knee is accepted, IK-style), pelvis = the lowest common ancestor of the
// two hips. `parents` are joint indices (-1 root). Returns "" or what could not be found.
std::string find_rig_by_names(const std::vector<std::string>& names,
                              const std::vector<int>& parents, FoundRig* out);

}  // namespace holostep::runtime::gltf
