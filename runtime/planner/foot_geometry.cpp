#include "runtime/planner/foot_geometry.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/core/support_pose.h"

namespace holostep::runtime::detail {

glm::vec2 facing(float heading_rad) { return {-std::sin(heading_rad), std::cos(heading_rad)}; }

glm::vec2 rotate(glm::vec2 v, float heading_rad) {
  const float c = std::cos(heading_rad);
  const float s = std::sin(heading_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

float feet_gap_m(const GroundPose& left, const GroundPose& right, float length_m, float width_m) {
  return feet_gap(left, right, length_m, width_m);
}

float feet_lateral_m(const GroundPose& left, const GroundPose& right) {
  return feet_lateral(left, right);
}

GroundPose pelvis_from_feet(const GroundPose& left, const GroundPose& right,
                            const GroundPose& left_offset, const GroundPose& right_offset,
                            float near_heading) {
  const float hl =
      near_heading + wrap_angle(left.heading_rad - left_offset.heading_rad - near_heading);
  const float hr =
      near_heading + wrap_angle(right.heading_rad - right_offset.heading_rad - near_heading);
  GroundPose p;
  p.heading_rad = 0.5f * (hl + hr);
  p.position = 0.5f * ((left.position - rotate(left_offset.position, p.heading_rad)) +
                       (right.position - rotate(right_offset.position, p.heading_rad)));
  return p;
}

}  // namespace holostep::runtime::detail
