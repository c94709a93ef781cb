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
static_assert(sizeof(holostep_obstacle) == 84);
static_assert(offsetof(holostep_obstacle, vertices_m) == 20);
static_assert(HOLOSTEP_MAX_OBSTACLES == runtime::kMaxObstacles);
static_assert(HOLOSTEP_MAX_POLYGON_VERTICES == runtime::kMaxPolygonVertices);
static_assert(HOLOSTEP_OBSTACLE_CIRCLE == static_cast<int>(runtime::ObstacleShape::kCircle));
static_assert(HOLOSTEP_OBSTACLE_POLYGON == static_cast<int>(runtime::ObstacleShape::kPolygon));
static_assert(HOLOSTEP_OVERRIDE_OBSTACLE_DETOUR ==
              static_cast<int>(runtime::Override::kObstacleDetour));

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

runtime::ObstacleSet obstacles_from_c(const holostep_obstacle* obstacles, std::size_t count) {
  if (count > static_cast<std::size_t>(runtime::kMaxObstacles)) {
    fail(HOLOSTEP_ERROR_INVALID_ARGUMENT,
         "obstacle_count: " + std::to_string(count) + " is more than HOLOSTEP_MAX_OBSTACLES (" +
             std::to_string(runtime::kMaxObstacles) + "): pass the nearest");
  }
  if (obstacles == nullptr && count > 0) {
    fail(HOLOSTEP_ERROR_NULL_POINTER,
         "obstacles: NULL with obstacle_count " + std::to_string(count));
  }
  runtime::ObstacleSet set;
  set.count = static_cast<int>(count);
  for (std::size_t i = 0; i < count; ++i) {
    const holostep_obstacle& c = obstacles[i];
    const std::string name = "obstacles[" + std::to_string(i) + "]";
    require_range(c.shape, HOLOSTEP_OBSTACLE_CIRCLE, HOLOSTEP_OBSTACLE_POLYGON,
                  (name + ".shape").c_str());
    runtime::Obstacle& o = set.items[i];
    if (c.shape == HOLOSTEP_OBSTACLE_CIRCLE) {
      require_finite(c.x_m, (name + ".x_m").c_str());
      require_finite(c.y_m, (name + ".y_m").c_str());
      require_finite(c.radius_m, (name + ".radius_m").c_str());
      o.shape = runtime::ObstacleShape::kCircle;
      o.centre_m = {c.x_m, c.y_m};
      o.radius_m = c.radius_m;
      continue;
    }
    require_range(c.vertex_count, 3, HOLOSTEP_MAX_POLYGON_VERTICES,
                  (name + ".vertex_count").c_str());
    o.shape = runtime::ObstacleShape::kPolygon;
    o.vertex_count = c.vertex_count;
    for (int k = 0; k < c.vertex_count; ++k) {
      const std::string v = name + ".vertices_m[" + std::to_string(k) + "]";
      require_finite(c.vertices_m[k][0], (v + "[0]").c_str());
      require_finite(c.vertices_m[k][1], (v + "[1]").c_str());
      o.vertices_m[k] = {c.vertices_m[k][0], c.vertices_m[k][1]};
    }
  }
  return set;
}

void require_finite(const holostep_ground_pose& p, const std::string& name) {
  require_finite(p.x_m, (name + ".x_m").c_str());
  require_finite(p.y_m, (name + ".y_m").c_str());
  require_finite(p.heading_rad, (name + ".heading_rad").c_str());
}

}  // namespace holostep::plugin
