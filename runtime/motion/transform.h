// The two transform types of the motion API. Joint order everywhere is the Character's joint
// index (for a glTF character: the order of skin.joints, never re-sorted).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace holostep::runtime {

// A joint's local transform relative to its parent (glTF node TRS): the value an engine or an
// animation channel takes. Scale is copied from the rest pose (the motion never scales).
struct JointTransform {
  glm::vec3 translation{0.0f, 0.0f, 0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order (w, x, y, z)
  glm::vec3 scale{1.0f, 1.0f, 1.0f};
};

// A model-space transform: p_model = translation + scale * (rotation * p_joint). Model space is
// the character's glTF scene world in metres (+Y up, +Z forward, -X right): a plan's ground
// point (x, y) is (-x, 0, y). A similarity (uniform scale) because that is what joints of a
// humanoid rig carry; the builder refuses non-uniform scale.
struct ModelTransform {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation{0.0f, 0.0f, 0.0f};
  float scale = 1.0f;
};

inline glm::vec3 apply(const ModelTransform& a, const glm::vec3& p) {
  return a.translation + a.scale * (a.rotation * p);
}
// a then b in b's parent: (a * b)(p) = a(b(p)).
inline ModelTransform compose(const ModelTransform& a, const ModelTransform& b) {
  return {a.rotation * b.rotation, apply(a, b.translation), a.scale * b.scale};
}
inline ModelTransform inverse(const ModelTransform& a) {
  const glm::quat r = glm::conjugate(a.rotation);
  const float s = 1.0f / a.scale;
  return {r, -s * (r * a.translation), s};
}
// A joint's local TRS as a similarity (its scale's mean; the builder checked it is uniform).
inline ModelTransform to_model(const JointTransform& local) {
  return {local.rotation, local.translation,
          (local.scale.x + local.scale.y + local.scale.z) * (1.0f / 3.0f)};
}

}  // namespace holostep::runtime
