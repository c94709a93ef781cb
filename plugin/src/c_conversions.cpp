#include "plugin/src/c_conversions.h"

#include <cstddef>
#include <string>

#include <glm/mat3x3.hpp>

#include "plugin/src/arg_checks.h"

namespace holostep::plugin {

// The layouts docs/c-api.md documents (and P/Invoke declarations repeat): no implicit padding.
static_assert(sizeof(holostep_ground_pose) == 12);
static_assert(sizeof(holostep_rest_pose) == 36);
static_assert(sizeof(holostep_plan_request) == 96);
static_assert(offsetof(holostep_plan_request, seed) == 32);
static_assert(offsetof(holostep_plan_request, goal) == 48);
static_assert(offsetof(holostep_plan_request, start) == 60);
static_assert(sizeof(holostep_plan_info) == 216);
static_assert(offsetof(holostep_plan_info, p_left) == 40);
static_assert(offsetof(holostep_plan_info, seed) == 136);
static_assert(offsetof(holostep_plan_info, final_pose) == 180);
static_assert(sizeof(holostep_footprint) == 32);
static_assert(sizeof(holostep_joint_transform) == 40);
static_assert(sizeof(holostep_character_info) == 56);
static_assert(sizeof(holostep_motion_settings) == 52);
static_assert(sizeof(holostep_foot_state) == 32);
static_assert(sizeof(holostep_agent_state) == 100);

holostep_ground_pose to_c(const runtime::GroundPose& p) {
  return {p.position.x, p.position.y, p.heading_rad};
}

holostep_rest_pose to_c(const runtime::RestPose& p) {
  return {to_c(p.pelvis), to_c(p.left), to_c(p.right)};
}

holostep_footprint to_c(const runtime::Footprint& f) {
  return {static_cast<std::int32_t>(f.foot),
          static_cast<std::int32_t>(f.kind),
          static_cast<std::int32_t>(f.pivot),
          to_c(f.pose),
          f.lift_s,
          f.land_s};
}

holostep_joint_transform to_c(const runtime::JointTransform& t) {
  holostep_joint_transform c;
  c.translation[0] = t.translation.x;
  c.translation[1] = t.translation.y;
  c.translation[2] = t.translation.z;
  c.rotation[0] = t.rotation.x;
  c.rotation[1] = t.rotation.y;
  c.rotation[2] = t.rotation.z;
  c.rotation[3] = t.rotation.w;
  c.scale[0] = t.scale.x;
  c.scale[1] = t.scale.y;
  c.scale[2] = t.scale.z;
  return c;
}

void to_c_matrix(const runtime::ModelTransform& t, float* m) {
  const glm::mat3 r = glm::mat3_cast(t.rotation);
  for (int col = 0; col < 3; ++col) {
    for (int row = 0; row < 3; ++row) m[col * 4 + row] = t.scale * r[col][row];
    m[col * 4 + 3] = 0.0f;
  }
  m[12] = t.translation.x;
  m[13] = t.translation.y;
  m[14] = t.translation.z;
  m[15] = 1.0f;
}

runtime::GroundPose from_c(const holostep_ground_pose& p) {
  runtime::GroundPose g;
  g.position = {p.x_m, p.y_m};
  g.heading_rad = p.heading_rad;
  return g;
}

runtime::RestPose from_c(const holostep_rest_pose& p) {
  return {from_c(p.pelvis), from_c(p.left), from_c(p.right)};
}

void require_finite(const holostep_ground_pose& p, const std::string& name) {
  require_finite(p.x_m, (name + ".x_m").c_str());
  require_finite(p.y_m, (name + ".y_m").c_str());
  require_finite(p.heading_rad, (name + ".heading_rad").c_str());
}

}  // namespace holostep::plugin
