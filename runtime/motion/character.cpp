#include "runtime/motion/character.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/trunk_lead.h"

namespace holostep::runtime {
namespace {

// Scale may differ between axes by this much and still count as uniform (exporters leave
// 1.0000001-style noise).
constexpr float kUniformScaleTolerance = 1e-3f;
// A rest knee bent less than this is "straight": its hinge comes from the foot's direction.
constexpr float kStraightKneeSin = 0.035f;  // ~2 degrees

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

std::string joint_label(const RawCharacter& raw, int j) {
  const std::string& n = raw.joints[static_cast<std::size_t>(j)].name;
  return "joint " + std::to_string(j) + (n.empty() ? std::string() : " '" + n + "'");
}

// A 4x4 affine matrix as a similarity transform, or false if it is not one (shear, non-uniform
// or negative scale, projective row, non-finite).
bool to_similarity(const glm::mat4& m, ModelTransform* out) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  if (std::abs(m[0][3]) > 1e-6f || std::abs(m[1][3]) > 1e-6f || std::abs(m[2][3]) > 1e-6f ||
      std::abs(m[3][3] - 1.0f) > 1e-6f) {
    return false;
  }
  glm::vec3 axis[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  const float s0 = glm::length(axis[0]);
  const float s1 = glm::length(axis[1]);
  const float s2 = glm::length(axis[2]);
  const float s = (s0 + s1 + s2) / 3.0f;
  if (!(s > 1e-8f)) return false;
  if (std::abs(s0 - s) > kUniformScaleTolerance * s ||
      std::abs(s1 - s) > kUniformScaleTolerance * s ||
      std::abs(s2 - s) > kUniformScaleTolerance * s) {
    return false;
  }
  glm::mat3 r(axis[0] / s0, axis[1] / s1, axis[2] / s2);
  if (std::abs(glm::dot(r[0], r[1])) > 1e-3f || std::abs(glm::dot(r[0], r[2])) > 1e-3f ||
      std::abs(glm::dot(r[1], r[2])) > 1e-3f || glm::determinant(r) < 0.0f) {
    return false;
  }
  out->rotation = glm::normalize(glm::quat_cast(r));
  out->translation = glm::vec3(m[3]);
  out->scale = s;
  return true;
}

bool descends_from(const std::vector<std::int16_t>& parents, int joint, int ancestor) {
  for (int j = parents[static_cast<std::size_t>(joint)]; j >= 0;
       j = parents[static_cast<std::size_t>(j)]) {
    if (j == ancestor) return true;
  }
  return false;
}

// Orthonormal frame (a, b', a x b') with b' = b made perpendicular to a, as a rotation.
glm::quat frame_rotation(const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 e1 = glm::normalize(a);
  const glm::vec3 e2 = glm::normalize(b - glm::dot(b, e1) * e1);
  return glm::normalize(glm::quat_cast(glm::mat3(e1, e2, glm::cross(e1, e2))));
}

float yaw_of(const glm::vec3& direction) { return std::atan2(direction.x, direction.z); }

}  // namespace

int Character::find(const std::string& name) const {
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (names[j] == name) return static_cast<int>(j);
  }
  return -1;
}

ModelTransform ground_placement(const GroundPose& pose, float height_m) {
  return {glm::angleAxis(pose.heading_rad, glm::vec3(0.0f, 1.0f, 0.0f)),
          ground_to_model(pose.position, height_m), 1.0f};
}

std::string build_character(const RawCharacter& raw, Character* out) {
  const int n = static_cast<int>(raw.joints.size());
  if (n == 0) return "the character has no joints";
  if (n > kMaxCharacterJoints) {
    return "the character has " + std::to_string(n) + " joints, more than the " +
           std::to_string(kMaxCharacterJoints) + " supported";
  }
  Character c;
  c.names.resize(static_cast<std::size_t>(n));
  c.parents.resize(static_cast<std::size_t>(n));
  c.parent_offsets.resize(static_cast<std::size_t>(n));
  c.rest_locals.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const RawJoint& rj = raw.joints[static_cast<std::size_t>(j)];
    const auto u = static_cast<std::size_t>(j);
    c.names[u] = rj.name;
    if (rj.parent < -1 || rj.parent >= n || rj.parent == j) {
      return joint_label(raw, j) + " has an invalid parent index " + std::to_string(rj.parent);
    }
    c.parents[u] = static_cast<std::int16_t>(rj.parent);
    if (!finite(rj.rest.translation) || !finite(rj.rest.rotation) || !finite(rj.rest.scale)) {
      return joint_label(raw, j) + " has a non-finite rest transform";
    }
    const float qn = glm::length(rj.rest.rotation);
    if (std::abs(qn - 1.0f) > 1e-2f) {
      return joint_label(raw, j) + " has a rest rotation that is not a unit quaternion";
    }
    const glm::vec3 sc = rj.rest.scale;
    const float sm = (sc.x + sc.y + sc.z) / 3.0f;
    if (!(sc.x > 0.0f && sc.y > 0.0f && sc.z > 0.0f) ||
        std::abs(sc.x - sm) > kUniformScaleTolerance * sm ||
        std::abs(sc.y - sm) > kUniformScaleTolerance * sm ||
        std::abs(sc.z - sm) > kUniformScaleTolerance * sm) {
      return joint_label(raw, j) + " has a non-uniform or non-positive scale (" +
             std::to_string(sc.x) + ", " + std::to_string(sc.y) + ", " + std::to_string(sc.z) +
             "); only uniform scale is supported";
    }
    c.rest_locals[u] = rj.rest;
    c.rest_locals[u].rotation = rj.rest.rotation / qn;
    if (!to_similarity(rj.parent_offset, &c.parent_offsets[u])) {
      return joint_label(raw, j) +
             ": the nodes between it and its parent (or above it) have a non-finite, sheared, "
             "mirrored or non-uniformly scaled transform";
    }
  }
  // Cycles: a walk up the parents that takes more than n steps never reaches a root.
  for (int j = 0; j < n; ++j) {
    int steps = 0;
    for (int p = c.parents[static_cast<std::size_t>(j)]; p >= 0;
         p = c.parents[static_cast<std::size_t>(p)]) {
      if (++steps > n) return joint_label(raw, j) + " is part of a parent cycle";
    }
  }
  // Parents-first order: depth-first from the roots, children in index order.
  {
    std::vector<std::vector<std::int16_t>> children(static_cast<std::size_t>(n));
    std::vector<std::int16_t> stack;
    for (int j = n - 1; j >= 0; --j) {
      const int p = c.parents[static_cast<std::size_t>(j)];
      if (p >= 0) {
        children[static_cast<std::size_t>(p)].push_back(static_cast<std::int16_t>(j));
      } else {
        stack.push_back(static_cast<std::int16_t>(j));
      }
    }
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      c.eval_order.push_back(static_cast<std::int16_t>(j));
      for (const std::int16_t ch : children[static_cast<std::size_t>(j)]) stack.push_back(ch);
    }
  }
  c.rest_models.resize(static_cast<std::size_t>(n));
  c.rest_in_parent.resize(static_cast<std::size_t>(n));
  c.offset_is_identity.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const ModelTransform& o = c.parent_offsets[u];
    c.rest_in_parent[u] = compose(o, to_model(c.rest_locals[u]));
    c.offset_is_identity[u] = o.translation == glm::vec3(0.0f) && o.scale == 1.0f &&
                              o.rotation == glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
  }
  for (const std::int16_t j : c.eval_order) {
    const auto u = static_cast<std::size_t>(j);
    const int p = c.parents[u];
    const ModelTransform local = compose(c.parent_offsets[u], to_model(c.rest_locals[u]));
    c.rest_models[u] = p < 0 ? local : compose(c.rest_models[static_cast<std::size_t>(p)], local);
    if (!finite(c.rest_models[u].translation) || !finite(c.rest_models[u].rotation)) {
      return joint_label(raw, j) + " has a non-finite rest position";
    }
  }

  // Pelvis and legs.
  const auto valid = [n](int j) { return j >= 0 && j < n; };
  if (!valid(raw.pelvis)) return "no pelvis joint given";
  c.pelvis = raw.pelvis;
  if (!(raw.rest_height_m > 0.0f) || !std::isfinite(raw.rest_height_m) ||
      !std::isfinite(raw.ground_height_m)) {
    return "the character's rest height is not a positive number";
  }
  c.rest_height_m = raw.rest_height_m;
  c.ground_height_m = raw.ground_height_m;
  const float bh = raw.rest_height_m;
  std::vector<int> used;
  for (int side = 0; side < 2; ++side) {
    const LegJoints& l = raw.legs[static_cast<std::size_t>(side)];
    const std::string leg = side == 0 ? "left leg" : "right leg";
    if (!valid(l.hip) || !valid(l.knee) || !valid(l.ankle)) {
      return leg + ": hip, knee and ankle joints are required";
    }
    if (l.toe != -1 && !valid(l.toe)) return leg + ": invalid toe joint index";
    for (const int j : {l.hip, l.knee, l.ankle, l.toe}) {
      if (j < 0) continue;
      if (j == c.pelvis || std::find(used.begin(), used.end(), j) != used.end()) {
        return leg + ": " + joint_label(raw, j) + " is used twice in the rig";
      }
      used.push_back(j);
    }
    if (!descends_from(c.parents, l.hip, c.pelvis)) {
      return leg + ": the hip " + joint_label(raw, l.hip) + " is not below the pelvis " +
             joint_label(raw, c.pelvis);
    }
    if (!descends_from(c.parents, l.knee, l.hip)) {
      return leg + ": the knee " + joint_label(raw, l.knee) + " is not a child of the hip " +
             joint_label(raw, l.hip);
    }
    // An IK-style rig may hang the foot elsewhere (the Quaternius robot: from the root); the
    // motion places it directly. A foot below the thigh but beside the shin is a broken chain.
    if (!descends_from(c.parents, l.ankle, l.knee) && descends_from(c.parents, l.ankle, l.hip)) {
      return leg + ": the ankle " + joint_label(raw, l.ankle) +
             " hangs from the thigh but not "
             "from the shin " +
             joint_label(raw, l.knee);
    }
    if (descends_from(c.parents, c.pelvis, l.ankle) || descends_from(c.parents, c.pelvis, l.hip)) {
      return leg + ": the pelvis is below a leg joint";
    }
    if (l.toe >= 0 && !descends_from(c.parents, l.toe, l.ankle)) {
      return leg + ": the toe " + joint_label(raw, l.toe) + " is not a child of the ankle " +
             joint_label(raw, l.ankle);
    }
  }
  for (int side = 0; side < 2; ++side) {
    const LegJoints& l = raw.legs[static_cast<std::size_t>(side)];
    const LegJoints& o = raw.legs[static_cast<std::size_t>(1 - side)];
    if (descends_from(c.parents, o.hip, l.hip)) {
      return "the other leg's hip hangs from " + joint_label(raw, l.hip);
    }
  }
  const auto pos = [&c](int j) { return c.rest_models[static_cast<std::size_t>(j)].translation; };
  const glm::vec3 hip_l = pos(raw.legs[0].hip);
  const glm::vec3 hip_r = pos(raw.legs[1].hip);
  glm::vec3 right = hip_r - hip_l;
  right.y = 0.0f;
  if (glm::length(right) < 0.01f * bh) {
    return "the two hips are at the same place: cannot tell the character's facing";
  }
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  const glm::vec3 facing = glm::normalize(glm::cross(up, right));
  c.rest_facing_rad = yaw_of(facing);

  for (int side = 0; side < 2; ++side) {
    const LegJoints& l = raw.legs[static_cast<std::size_t>(side)];
    const std::string leg = side == 0 ? "left leg" : "right leg";
    LegRig& rig = c.legs[static_cast<std::size_t>(side)];
    rig.joints = l;
    rig.ankle_below_knee = descends_from(c.parents, l.ankle, l.knee);
    const glm::vec3 h0 = pos(l.hip);
    const glm::vec3 k0 = pos(l.knee);
    const glm::vec3 a0 = pos(l.ankle);
    rig.thigh_length_m = glm::length(k0 - h0);
    rig.shin_length_m = glm::length(a0 - k0);
    if (rig.thigh_length_m < 0.05f * bh || rig.shin_length_m < 0.05f * bh) {
      return leg + ": a leg bone is shorter than 5% of the body height (thigh " +
             std::to_string(rig.thigh_length_m) + " m, shin " + std::to_string(rig.shin_length_m) +
             " m)";
    }
    if (!(h0.y - a0.y > 0.2f * bh) || !(k0.y < h0.y) || !(a0.y < k0.y)) {
      return leg + ": the rest pose is not standing (hip above knee above ankle)";
    }
    // The foot's rest heading and reference point (docs/motion.md, "Feet").
    glm::vec3 ball = a0 + kVirtualBallAheadOfAnkleBh * bh * facing;
    if (l.toe >= 0) {
      ball = pos(l.toe);
    }
    glm::vec3 along = ball - a0;
    along.y = 0.0f;
    if (glm::length(along) < 0.005f * bh) {
      along = facing;  // a toe straight below the ankle: the foot faces as the body does
    }
    if (glm::dot(glm::normalize(along), facing) < 0.0f) {
      return leg + ": the toe is behind the ankle (the foot points backwards)";
    }
    const float foot_yaw = yaw_of(along);
    const glm::vec3 mid = 0.5f * (a0 + ball);
    rig.rest_reference = {model_to_ground(mid), foot_yaw};
    const ModelTransform placement = ground_placement(rig.rest_reference, c.ground_height_m);
    const ModelTransform to_placement = inverse(placement);
    rig.ankle_in_placement =
        compose(to_placement, c.rest_models[static_cast<std::size_t>(l.ankle)]);
    rig.heel_in_placement = apply(to_placement, a0);
    rig.heel_in_placement.y = 0.0f;
    rig.toe_in_placement = apply(to_placement, ball);
    rig.toe_in_placement.y = 0.0f;
    // The knee's hinge: from the rest bend when the knee is bent, else across the plane of the
    // leg and the foot's forward direction. Oriented so that the knee bends toward the pole.
    glm::vec3 hinge = glm::cross(a0 - k0, k0 - h0);
    if (glm::length(hinge) < kStraightKneeSin * rig.thigh_length_m * rig.shin_length_m) {
      const glm::vec3 foot_forward(std::sin(foot_yaw), 0.0f, std::cos(foot_yaw));
      hinge = glm::cross(a0 - h0, foot_forward);
    }
    if (glm::length(hinge) < 1e-6f) return leg + ": cannot tell which way the knee bends";
    hinge = glm::normalize(hinge);
    const glm::quat thigh_r = c.rest_models[static_cast<std::size_t>(l.hip)].rotation;
    const glm::quat shin_r = c.rest_models[static_cast<std::size_t>(l.knee)].rotation;
    rig.thigh_frame =
        frame_rotation(glm::conjugate(thigh_r) * (k0 - h0), glm::conjugate(thigh_r) * hinge);
    rig.shin_frame =
        frame_rotation(glm::conjugate(shin_r) * (a0 - k0), glm::conjugate(shin_r) * hinge);
    rig.hip_in_pelvis = apply(inverse(c.rest_models[static_cast<std::size_t>(c.pelvis)]), h0);
  }

  // The pelvis and the root-motion joint, seen from the character's rest ground placement.
  const glm::vec3 p0 = pos(c.pelvis);
  c.rest_pelvis = {model_to_ground(p0), c.rest_facing_rad};
  const ModelTransform to_rest_placement =
      inverse(ground_placement(c.rest_pelvis, c.ground_height_m));
  c.pelvis_in_placement =
      compose(to_rest_placement, c.rest_models[static_cast<std::size_t>(c.pelvis)]);
  for (int p = c.parents[static_cast<std::size_t>(c.pelvis)]; p >= 0;
       p = c.parents[static_cast<std::size_t>(p)]) {
    c.root_motion = p;
  }
  if (c.root_motion >= 0) {
    c.root_in_placement =
        compose(to_rest_placement, c.rest_models[static_cast<std::size_t>(c.root_motion)]);
  }

  // The upper body (optional: a joint the loader did not find is -1).
  const auto valid_or_absent = [n](int j) { return j == -1 || (j >= 0 && j < n); };
  for (const ArmJoints& a : raw.body.arms) {
    for (const int j : {a.clavicle, a.upper, a.lower, a.hand}) {
      if (!valid_or_absent(j)) return "an arm joint index is out of range";
    }
  }
  for (const int j : raw.body.spine) {
    if (!valid(j)) return "a spine joint index is out of range";
  }
  if (!valid_or_absent(raw.body.neck) || !valid_or_absent(raw.body.head)) {
    return "the neck or head joint index is out of range";
  }
  c.body = raw.body;
  for (int side = 0; side < 2; ++side) {
    build_arm_rig(c, side, raw.body.arms[static_cast<std::size_t>(side)],
                  &c.arms[static_cast<std::size_t>(side)]);
  }
  yaw_lead_shares(raw.body, n, &c.trunk_yaw_share, &c.head_yaw_share);

  // Roles. Layered: below the pelvis, outside the legs and off the pelvis -> hip paths.
  c.roles.assign(static_cast<std::size_t>(n), JointRole::kRest);
  c.leg_of.assign(static_cast<std::size_t>(n), -1);
  const bool layered = !raw.layer_rotations.empty();
  if (layered) {
    if (!(raw.layer_rate_hz > 0.0f) || !std::isfinite(raw.layer_rate_hz) ||
        raw.layer_rotations.size() % static_cast<std::size_t>(n) != 0) {
      return "the layered clip '" + raw.layer_name + "' has no valid rate or frame layout";
    }
    for (const glm::quat& q : raw.layer_rotations) {
      if (!finite(q) || std::abs(glm::length(q) - 1.0f) > 1e-2f) {
        return "the layered clip '" + raw.layer_name + "' has a non-finite or non-unit rotation";
      }
    }
    c.layer_rotations = raw.layer_rotations;
    c.layer_rate_hz = raw.layer_rate_hz;
    c.layer_frame_count =
        static_cast<int>(raw.layer_rotations.size() / static_cast<std::size_t>(n));
    c.layer_name = raw.layer_name;
    for (ArmRig& arm : c.arms) curl_hand_from_layer(c, &arm);
  }
  for (int j = 0; j < n; ++j) {
    if (!layered || !descends_from(c.parents, j, c.pelvis)) continue;
    bool in_leg = false;
    for (const LegRig& rig : c.legs) {
      in_leg = in_leg || j == rig.joints.hip || descends_from(c.parents, j, rig.joints.hip) ||
               descends_from(c.parents, rig.joints.hip, j) || j == rig.joints.ankle ||
               descends_from(c.parents, j, rig.joints.ankle);
    }
    if (!in_leg) c.roles[static_cast<std::size_t>(j)] = JointRole::kLayered;
  }
  // The upper body the motion poses (over the layer where there is one): the spine, neck and
  // head turn ahead of the pelvis; the arms hang, swing and clear the thighs. Only joints above
  // the legs and below the pelvis (a rig map naming a leg joint as an arm changes nothing).
  const auto upper_body = [&c, &raw](int j) {
    if (j < 0 || !descends_from(c.parents, j, c.pelvis)) return false;
    for (const LegJoints& l : raw.legs) {
      if (j == l.hip || descends_from(c.parents, j, l.hip) || descends_from(c.parents, l.hip, j) ||
          j == l.ankle || descends_from(c.parents, j, l.ankle)) {
        return false;
      }
    }
    return true;
  };
  for (int j = 0; j < n; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if ((c.trunk_yaw_share[u] != 0.0f || c.head_yaw_share[u] != 0.0f) && upper_body(j)) {
      c.roles[u] = JointRole::kTwist;
    }
  }
  for (ArmRig& arm : c.arms) {
    if (!arm.posed || !upper_body(arm.joints.upper) || !upper_body(arm.joints.lower) ||
        c.roles[static_cast<std::size_t>(arm.joints.upper)] == JointRole::kTwist) {
      arm.posed = false;
      continue;
    }
    c.roles[static_cast<std::size_t>(arm.joints.upper)] = JointRole::kUpperArm;
    c.roles[static_cast<std::size_t>(arm.joints.lower)] = JointRole::kLowerArm;
  }
  if (c.root_motion >= 0) c.roles[static_cast<std::size_t>(c.root_motion)] = JointRole::kRootMotion;
  c.roles[static_cast<std::size_t>(c.pelvis)] = JointRole::kPelvis;
  for (int side = 0; side < 2; ++side) {
    const LegJoints& l = c.legs[static_cast<std::size_t>(side)].joints;
    c.roles[static_cast<std::size_t>(l.hip)] = JointRole::kHip;
    c.roles[static_cast<std::size_t>(l.knee)] = JointRole::kKnee;
    c.roles[static_cast<std::size_t>(l.ankle)] = JointRole::kAnkle;
    for (const int j : {l.hip, l.knee, l.ankle}) {
      c.leg_of[static_cast<std::size_t>(j)] = static_cast<std::int16_t>(side);
    }
  }
  for (const std::int16_t j : c.eval_order) {
    if (c.roles[static_cast<std::size_t>(j)] != JointRole::kRest) c.driven.push_back(j);
  }
  // The evaluation needs a thigh's model transform before its IK: the hip must come after the
  // pelvis and the ankle after the knee in eval order (true of any parents-first order unless
  // the ankle hangs outside the leg; then it must still follow the knee).
  for (const LegRig& rig : c.legs) {
    const auto at = [&c](int j) {
      return std::find(c.eval_order.begin(), c.eval_order.end(), j) - c.eval_order.begin();
    };
    if (at(rig.joints.ankle) < at(rig.joints.knee)) {
      // Move the ankle's subtree after the knee: stable, explicit, documented.
      std::vector<std::int16_t> order;
      std::vector<std::int16_t> moved;
      for (const std::int16_t j : c.eval_order) {
        const bool in_foot = j == rig.joints.ankle || descends_from(c.parents, j, rig.joints.ankle);
        (in_foot ? moved : order).push_back(j);
      }
      const auto knee_at =
          std::find(order.begin(), order.end(), static_cast<std::int16_t>(rig.joints.knee));
      order.insert(knee_at + 1, moved.begin(), moved.end());
      c.eval_order = order;
      c.driven.clear();
      for (const std::int16_t j : c.eval_order) {
        if (c.roles[static_cast<std::size_t>(j)] != JointRole::kRest) c.driven.push_back(j);
      }
    }
  }
  *out = std::move(c);
  return "";
}

}  // namespace holostep::runtime
