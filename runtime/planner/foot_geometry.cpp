#include "runtime/planner/foot_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime::detail {
namespace {

float cross(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

float point_segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

float segment_distance(glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1) {
  const float d1 = cross(a1 - a0, b0 - a0);
  const float d2 = cross(a1 - a0, b1 - a0);
  const float d3 = cross(b1 - b0, a0 - b0);
  const float d4 = cross(b1 - b0, a1 - b0);
  if (((d1 > 0.0f && d2 < 0.0f) || (d1 < 0.0f && d2 > 0.0f)) &&
      ((d3 > 0.0f && d4 < 0.0f) || (d3 < 0.0f && d4 > 0.0f))) {
    return 0.0f;  // the axes cross
  }
  return std::min(std::min(point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1)),
                  std::min(point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)));
}

}  // namespace

glm::vec2 facing(float heading_rad) { return {-std::sin(heading_rad), std::cos(heading_rad)}; }

glm::vec2 rotate(glm::vec2 v, float heading_rad) {
  const float c = std::cos(heading_rad);
  const float s = std::sin(heading_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

float feet_gap_m(const GroundPose& left, const GroundPose& right, float length_m, float width_m) {
  // The capsule's axis is the foot's length less its rounded ends.
  const float half_axis = 0.5f * std::max(length_m - width_m, 0.0f);
  const glm::vec2 fl = facing(left.heading_rad) * half_axis;
  const glm::vec2 fr = facing(right.heading_rad) * half_axis;
  return segment_distance(left.position - fl, left.position + fl, right.position - fr,
                          right.position + fr) -
         width_m;
}

float feet_lateral_m(const GroundPose& left, const GroundPose& right) {
  const glm::vec2 f = facing(left.heading_rad) + facing(right.heading_rad);
  const float n = glm::length(f);
  if (!(n > 1e-6f)) return 0.0f;  // facing opposite ways: no body frame, counted as crossed
  const glm::vec2 right_axis{f.y / n, -f.x / n};
  return glm::dot(right.position - left.position, right_axis);
}

float feet_yaw_rad(const GroundPose& left, const GroundPose& right) {
  return wrap_angle(left.heading_rad - right.heading_rad);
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
