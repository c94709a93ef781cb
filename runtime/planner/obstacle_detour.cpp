#include "runtime/planner/obstacle_detour.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime::detail {
namespace {

// The share of the plateau's shift a footprint at progress s takes.
float shift_share(const Detour& d, float s) {
  const float a = std::clamp(d.plateau_from_s, 0.0f, 1.0f);
  const float b = std::clamp(d.plateau_to_s, a, 1.0f);
  s = std::clamp(s, 0.0f, 1.0f);
  if (s < a) return s / a;
  if (s > b) return (1.0f - s) / (1.0f - b);
  return 1.0f;
}

}  // namespace

DetourWay detour_way(const PlanContext& ctx) {
  DetourWay w;
  w.from = 0.5f * (ctx.start[0].position + ctx.start[1].position);
  const glm::vec2 to = 0.5f * (ctx.final_pose[0].position + ctx.final_pose[1].position);
  w.length_m = glm::length(to - w.from);
  w.has_way = w.length_m >= kMinDetourWayBh * ctx.body_height_m;
  if (w.has_way) {
    w.along = (to - w.from) / w.length_m;
    w.left = {-w.along.y, w.along.x};
  }
  return w;
}

ObstacleSpan obstacle_span(const DetourWay& way, const Obstacle& o) {
  ObstacleSpan span;
  const float inv = way.length_m > 0.0f ? 1.0f / way.length_m : 0.0f;
  const auto lateral = [&](glm::vec2 p) { return glm::dot(p - way.from, way.left); };
  const auto progress = [&](glm::vec2 p) { return glm::dot(p - way.from, way.along) * inv; };
  if (o.shape == ObstacleShape::kCircle) {
    const float e = lateral(o.centre_m);
    const float s = progress(o.centre_m);
    return {e + o.radius_m, e - o.radius_m, s - o.radius_m * inv, s + o.radius_m * inv};
  }
  span = {-INFINITY, INFINITY, INFINITY, -INFINITY};
  for (int i = 0; i < o.vertex_count; ++i) {
    const float e = lateral(o.vertices_m[i]);
    const float s = progress(o.vertices_m[i]);
    span.left_m = std::max(span.left_m, e);
    span.right_m = std::min(span.right_m, e);
    span.from_s = std::min(span.from_s, s);
    span.to_s = std::max(span.to_s, s);
  }
  return span;
}

void apply_detour(const DetourWay& way, const Detour& detour, const MoveSequence& placed,
                  MoveSequence& out) {
  out = placed;
  const float inv = way.length_m > 0.0f ? 1.0f / way.length_m : 0.0f;
  // Each foot's last move is its goal footprint: the moves from count - 2 on.
  for (int j = 0; j < placed.count - 2; ++j) {
    glm::vec2& p = out.pose[j].position;
    if (!way.has_way) {
      p += detour.away * detour.shift_m;
      continue;
    }
    const float s = glm::dot(placed.pose[j].position - way.from, way.along) * inv;
    p += way.left * (detour.shift_m * shift_share(detour, s));
  }
}

}  // namespace holostep::runtime::detail
