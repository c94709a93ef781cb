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

void apply_detour(const DetourWay& way, const Detour& detour,
                  const std::array<GroundPose, 2>& start, const MoveSequence& placed,
                  MoveSequence& out) {
  out = placed;
  const int n = placed.count;
  if (n < 3) return;  // only goal footprints
  const float inv = way.length_m > 0.0f ? 1.0f / way.length_m : 0.0f;
  // The direction of the shift, and the foot on that side (it leads out, the other back).
  const glm::vec2 dir = way.has_way ? (detour.shift_m >= 0.0f ? way.left : -way.left) : detour.away;
  const float amount = std::abs(detour.shift_m);
  const glm::vec2 centre = 0.5f * (start[0].position + start[1].position);
  const int lead = glm::dot(start[0].position - centre, dir) >= 0.0f ? 0 : 1;
  // The shares, in order: the leading foot's at least the other's at every stance.
  std::array<float, kMaxFootprints> share{};
  std::array<float, 2> current = {0.0f, 0.0f};
  for (int j = 0; j < n - 2; ++j) {
    const int f = index(foot_of_move(placed.first, j));
    float w = 1.0f;
    if (way.has_way) {
      w = shift_share(detour, glm::dot(placed.pose[j].position - way.from, way.along) * inv);
    }
    if (detour.ordered) w = f == lead ? std::max(w, current[1 - f]) : std::min(w, current[1 - f]);
    share[j] = w;
    current[f] = w;
  }
  // The closing moves take both feet back to the goal: the other foot must go first, so when
  // the leading foot closes first, the other foot's last move before comes back already.
  if (detour.ordered && index(foot_of_move(placed.first, n - 2)) == lead) {
    for (int j = n - 3; j >= 0; --j) {
      if (index(foot_of_move(placed.first, j)) != lead) {
        share[j] = 0.0f;
        break;
      }
    }
  }
  for (int j = 0; j < n - 2; ++j) out.pose[j].position += dir * (amount * share[j]);
}

}  // namespace holostep::runtime::detail
