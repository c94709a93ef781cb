#include "runtime/gltf/bind_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/gltf/body_names.h"
#include "runtime/gltf/rig_tree.h"

namespace holostep::runtime::gltf {
namespace {

// A bind local may deviate from a similarity by this much (float IBMs, products of two).
constexpr double kSimilarityTolerance = 2e-3;
// The standing test of the builder (runtime/motion/character.cpp), in shares of the height.
constexpr double kHipAboveAnkleShare = 0.2;
constexpr double kHipsApartShare = 0.01;

bool to_trs(const glm::dmat4& m, JointTransform* out) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  if (std::abs(m[0][3]) > 1e-6 || std::abs(m[1][3]) > 1e-6 || std::abs(m[2][3]) > 1e-6 ||
      std::abs(m[3][3] - 1.0) > 1e-6) {
    return false;
  }
  const glm::dvec3 axes[3] = {glm::dvec3(m[0]), glm::dvec3(m[1]), glm::dvec3(m[2])};
  const glm::dvec3 s(glm::length(axes[0]), glm::length(axes[1]), glm::length(axes[2]));
  const double mean = (s.x + s.y + s.z) / 3.0;
  if (!(mean > 1e-12)) return false;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(s[k] - mean) > kSimilarityTolerance * mean) return false;
  }
  const glm::dmat3 r(axes[0] / s.x, axes[1] / s.y, axes[2] / s.z);
  if (glm::determinant(r) < 0.0 || std::abs(glm::dot(r[0], r[1])) > kSimilarityTolerance ||
      std::abs(glm::dot(r[0], r[2])) > kSimilarityTolerance ||
      std::abs(glm::dot(r[1], r[2])) > kSimilarityTolerance) {
    return false;
  }
  const glm::dquat q = glm::normalize(glm::quat_cast(r));
  out->translation = glm::vec3(m[3]);
  out->rotation = glm::quat(static_cast<float>(q.w), static_cast<float>(q.x),
                            static_cast<float>(q.y), static_cast<float>(q.z));
  // Uniform by construction: the builder refuses exporters' 1.0000001-style noise otherwise.
  out->scale = glm::vec3(static_cast<float>(mean));
  return true;
}

}  // namespace

glm::dmat4 local_matrix(const JointTransform& t) {
  const glm::dquat q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  return glm::translate(glm::dmat4(1.0), glm::dvec3(t.translation)) * glm::mat4_cast(q) *
         glm::scale(glm::dmat4(1.0), glm::dvec3(t.scale));
}

BindLocals bind_locals(const std::vector<int>& parents, const std::vector<glm::dmat4>& offsets,
                       const std::vector<glm::dmat4>& inverse_bind,
                       const std::vector<JointTransform>& node_locals) {
  BindLocals out;
  const std::size_t n = parents.size();
  if (offsets.size() != n || inverse_bind.size() != n || node_locals.size() != n) {
    out.why_not = "inconsistent joint counts";
    return out;
  }
  out.locals = node_locals;
  for (std::size_t j = 0; j < n; ++j) {
    const int p = parents[j];
    if (p < 0) continue;
    const glm::dmat4 l = glm::inverse(offsets[j]) * inverse_bind[static_cast<std::size_t>(p)] *
                         glm::inverse(inverse_bind[j]);
    if (!to_trs(l, &out.locals[j])) {
      out.locals.clear();
      out.why_not = "the inverse bind matrices of joint " + std::to_string(j) +
                    " and its parent give a sheared, mirrored or non-uniformly scaled local";
      return out;
    }
  }
  out.ok = true;
  return out;
}

std::vector<glm::dmat4> joint_worlds(const std::vector<int>& parents,
                                     const std::vector<glm::dmat4>& offsets,
                                     const std::vector<JointTransform>& locals) {
  const std::size_t n = parents.size();
  std::vector<glm::dmat4> world(n, glm::dmat4(1.0));
  std::vector<char> done(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<int> chain;
    for (int p = static_cast<int>(i);
         p >= 0 && !done[static_cast<std::size_t>(p)] && chain.size() <= n;
         p = parents[static_cast<std::size_t>(p)]) {
      chain.push_back(p);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const auto j = static_cast<std::size_t>(*it);
      const int p = parents[j];
      const glm::dmat4 local = offsets[j] * local_matrix(locals[j]);
      world[j] = p < 0 ? local : world[static_cast<std::size_t>(p)] * local;
      done[j] = 1;
    }
  }
  return world;
}

PoseDifference pose_difference(const std::vector<JointTransform>& a,
                               const std::vector<JointTransform>& b,
                               const std::vector<char>& mask) {
  PoseDifference d;
  for (std::size_t j = 0; j < a.size() && j < b.size() && j < mask.size(); ++j) {
    if (mask[j] == 0) continue;
    const double dot =
        std::min(1.0, static_cast<double>(std::abs(glm::dot(a[j].rotation, b[j].rotation))));
    const double deg = 2.0 * std::acos(dot) * 180.0 / 3.14159265358979323846;
    if (deg > d.rotation_deg) {
      d.rotation_deg = deg;
      d.rotation_joint = static_cast<int>(j);
    }
    const double t = glm::length(glm::dvec3(a[j].translation) - glm::dvec3(b[j].translation));
    if (t > d.translation) {
      d.translation = t;
      d.translation_joint = static_cast<int>(j);
    }
  }
  return d;
}

std::string standing_problem(const std::vector<glm::dvec3>& positions, const FoundRig& rig) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const glm::dvec3& p : positions) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  const double h = hi - lo;
  const auto at = [&positions](int j) { return positions[static_cast<std::size_t>(j)]; };
  for (int side = 0; side < 2; ++side) {
    const LegJoints& l = rig.legs[static_cast<std::size_t>(side)];
    const char* leg = side == 0 ? "the left leg" : "the right leg";
    if (l.hip < 0 || l.knee < 0 || l.ankle < 0) return std::string(leg) + " is incomplete";
    const double hy = at(l.hip).y;
    const double ky = at(l.knee).y;
    const double ay = at(l.ankle).y;
    if (!(hy - ay > kHipAboveAnkleShare * h) || !(ky < hy) || !(ay < ky)) {
      return std::string(leg) + " does not stand (hip above knee above ankle)";
    }
  }
  glm::dvec3 apart = at(rig.legs[1].hip) - at(rig.legs[0].hip);
  apart.y = 0.0;
  if (glm::length(apart) < kHipsApartShare * h) return "the two hips are at the same place";
  return "";
}

std::vector<char> body_mask(const std::vector<int>& parents, const FoundRig& rig) {
  std::vector<char> mask(parents.size(), 0);
  if (rig.pelvis < 0) return mask;
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const int i = static_cast<int>(j);
    mask[j] = i == rig.pelvis || descends(parents, i, rig.pelvis) ||
                      descends(parents, rig.pelvis, i) || in_leg(parents, rig.legs, i)
                  ? 1
                  : 0;
  }
  return mask;
}

}  // namespace holostep::runtime::gltf
