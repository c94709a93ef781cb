// The skin's bind pose, the pose its mesh was bound in, read from the inverse bind matrices, and
// the choice between it and the node pose as the character's rest pose (docs/motion.md, "Rest
// pose"). Exporters leave the nodes in whatever pose the scene was saved in (Quaternius
// RobotExpressive: arms hanging in the nodes, a T-pose bind), so the nodes are taken as the rest
// only when they stand and agree with the bind pose.
//
// A joint whose parent is a joint gets the bind local offset^-1 * IBM_parent * IBM_joint^-1
// (offset: the non-joint nodes in between); a root joint keeps its node local, so the bind pose
// hangs where the nodes put the skeleton.
#pragma once

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/gltf/rig_names.h"
#include "runtime/motion/transform.h"

namespace holostep::runtime::gltf {

// The node pose is taken as it is when no body joint turns more than this against the bind pose
// (local rotations), or stands further than this share of the joints' height extent from where
// the bind pose puts it (world positions).
inline constexpr double kBindAgreesDeg = 1.0;
inline constexpr double kBindAgreesShare = 0.002;

struct BindLocals {
  bool ok = false;
  std::string why_not;                 // when !ok: which joint's bind local is not a similarity
  std::vector<JointTransform> locals;  // per joint
};
// `offsets`: per joint, the non-joint nodes between it and its parent joint (for a root: its
// ancestors' world, unused here).
BindLocals bind_locals(const std::vector<int>& parents, const std::vector<glm::dmat4>& offsets,
                       const std::vector<glm::dmat4>& inverse_bind,
                       const std::vector<JointTransform>& node_locals);

// World transforms of the joints for some locals (`offsets` as above, a root's = its ancestors').
std::vector<glm::dmat4> joint_worlds(const std::vector<int>& parents,
                                     const std::vector<glm::dmat4>& offsets,
                                     const std::vector<JointTransform>& locals);
glm::dmat4 local_matrix(const JointTransform& t);

// The largest difference between two sets of locals over the joints of `mask`.
struct PoseDifference {
  double rotation_deg = 0.0;
  int rotation_joint = -1;
  double translation = 0.0;  // of the local translations, in each parent's units
  int translation_joint = -1;
};
PoseDifference pose_difference(const std::vector<JointTransform>& a,
                               const std::vector<JointTransform>& b, const std::vector<char>& mask);

// "" when the legs stand in these positions (hip above knee above ankle, hip well above the
// ankle, the hips apart), else what is wrong.
std::string standing_problem(const std::vector<glm::dvec3>& positions, const FoundRig& rig);

// The joints the motion treats as the body: the pelvis, everything below it, the legs (an
// IK-style foot hung elsewhere included) and the pelvis's ancestors. The rest (IK targets,
// poles, props hung from the root) are left alone.
std::vector<char> body_mask(const std::vector<int>& parents, const FoundRig& rig);

}  // namespace holostep::runtime::gltf
