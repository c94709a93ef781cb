#include "runtime/core/support_pose.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

glm::vec2 facing(float heading_rad) { return {-std::sin(heading_rad), std::cos(heading_rad)}; }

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

float feet_gap(const GroundPose& left, const GroundPose& right, float length, float width) {
  // The capsule's axis is the foot's length less its rounded ends.
  const float half_axis = 0.5f * std::max(length - width, 0.0f);
  const glm::vec2 fl = facing(left.heading_rad) * half_axis;
  const glm::vec2 fr = facing(right.heading_rad) * half_axis;
  return segment_distance(left.position - fl, left.position + fl, right.position - fr,
                          right.position + fr) -
         width;
}

float feet_lateral(const GroundPose& left, const GroundPose& right) {
  const glm::vec2 f = facing(left.heading_rad) + facing(right.heading_rad);
  const float n = glm::length(f);
  if (!(n > 1e-6f)) return 0.0f;  // facing opposite ways: no body frame, counted as crossed
  const glm::vec2 right_axis{f.y / n, -f.x / n};
  return glm::dot(right.position - left.position, right_axis);
}

float feet_yaw_rad(const GroundPose& left, const GroundPose& right) {
  return wrap_angle(left.heading_rad - right.heading_rad);
}

GroundPose feet_frame(const GroundPose& a, const GroundPose& b) {
  return {0.5f * (a.position + b.position),
          a.heading_rad + 0.5f * wrap_angle(b.heading_rad - a.heading_rad)};
}

MoveMeasures measure_move(const GroundPose& from, const GroundPose& to, const GroundPose& other) {
  const float h = feet_frame(from, other).heading_rad;
  const glm::vec2 v = to.position - from.position;
  const float c = std::cos(h);
  const float s = std::sin(h);
  MoveMeasures m;
  m.across = c * v.x + s * v.y;
  m.along = -s * v.x + c * v.y;
  m.displacement = std::sqrt(m.along * m.along + m.across * m.across);
  m.turn_rad = wrap_angle(to.heading_rad - from.heading_rad);
  return m;
}

}  // namespace holostep::runtime
