#include "runtime/planner/obstacle_geometry.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace holostep::runtime {
namespace {

float cross(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

float point_segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

// Which side of the line a-b the point p lies on: +1 left, -1 right, 0 on it.
int side(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
  const float c = cross(b - a, p - a);
  return c > 0.0f ? 1 : c < 0.0f ? -1 : 0;
}

bool on_segment(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// True when the closed segments a0-a1 and b0-b1 share a point (touching counts).
bool segments_meet(glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1) {
  const int d1 = side(b0, b1, a0);
  const int d2 = side(b0, b1, a1);
  const int d3 = side(a0, a1, b0);
  const int d4 = side(a0, a1, b1);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && on_segment(b0, b1, a0)) || (d2 == 0 && on_segment(b0, b1, a1)) ||
         (d3 == 0 && on_segment(a0, a1, b0)) || (d4 == 0 && on_segment(a0, a1, b1));
}

float segment_distance(glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1) {
  if (segments_meet(a0, a1, b0, b1)) return 0.0f;
  return std::min(std::min(point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1)),
                  std::min(point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)));
}

// Crossing-number test (a point on the outline may count either way; the distance is then 0).
bool inside_polygon(const Obstacle& o, glm::vec2 p) {
  bool in = false;
  const int n = o.vertex_count;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const glm::vec2 a = o.vertices_m[i];
    const glm::vec2 b = o.vertices_m[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) {
      in = !in;
    }
  }
  return in;
}

float distance_to_outline(const Obstacle& o, glm::vec2 p) {
  float d = INFINITY;
  const int n = o.vertex_count;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    d = std::min(d, point_segment_distance(p, o.vertices_m[j], o.vertices_m[i]));
  }
  return d;
}

glm::vec2 rotate(glm::vec2 v, float heading_rad) {
  const float c = std::cos(heading_rad);
  const float s = std::sin(heading_rad);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool within(glm::vec2 v, float m) { return std::abs(v.x) <= m && std::abs(v.y) <= m; }

// The smallest area a polygon may have: a tenth of a millimetre squared (a thin wall of one
// centimetre by one metre has 10^-2 m^2).
constexpr float kMinPolygonArea_m2 = 1e-8f;

}  // namespace

float obstacle_distance_m(const Obstacle& o, glm::vec2 p) {
  if (o.shape == ObstacleShape::kCircle) return glm::length(p - o.centre_m) - o.radius_m;
  const float d = distance_to_outline(o, p);
  return inside_polygon(o, p) ? -d : d;
}

float obstacle_segment_distance_m(const Obstacle& o, glm::vec2 a, glm::vec2 b) {
  if (o.shape == ObstacleShape::kCircle) {
    return std::max(point_segment_distance(o.centre_m, a, b) - o.radius_m, 0.0f);
  }
  if (inside_polygon(o, a) || inside_polygon(o, b)) return 0.0f;
  float d = INFINITY;
  const int n = o.vertex_count;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    d = std::min(d, segment_distance(a, b, o.vertices_m[j], o.vertices_m[i]));
    if (d <= 0.0f) return 0.0f;
  }
  return d;
}

glm::vec2 obstacle_normal(const Obstacle& o, glm::vec2 p) {
  glm::vec2 away{0.0f, 0.0f};
  if (o.shape == ObstacleShape::kCircle) {
    away = p - o.centre_m;
  } else {
    // The nearest point of the outline; inside, the way out is toward it.
    float best = INFINITY;
    glm::vec2 nearest = p;
    const int n = o.vertex_count;
    for (int i = 0, j = n - 1; i < n; j = i++) {
      const glm::vec2 a = o.vertices_m[j];
      const glm::vec2 ab = o.vertices_m[i] - a;
      const float len2 = glm::dot(ab, ab);
      const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
      const glm::vec2 q = a + t * ab;
      const float d = glm::length(p - q);
      if (d < best) {
        best = d;
        nearest = q;
      }
    }
    away = inside_polygon(o, p) ? nearest - p : p - nearest;
  }
  const float len = glm::length(away);
  return len > 1e-9f ? away / len : glm::vec2{0.0f, 1.0f};
}

float nearest_on_segment(const Obstacle& o, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  if (!(len2 > 0.0f)) return 0.0f;
  float best_t = 0.0f;
  float best = obstacle_distance_m(o, a);
  const auto offer = [&](float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    const float d = obstacle_distance_m(o, a + t * ab);
    if (d < best) {
      best = d;
      best_t = t;
    }
  };
  offer(1.0f);
  if (o.shape == ObstacleShape::kCircle) {
    offer(glm::dot(o.centre_m - a, ab) / len2);
  } else {
    for (int i = 0; i < o.vertex_count; ++i) offer(glm::dot(o.vertices_m[i] - a, ab) / len2);
  }
  return best_t;
}

BoundingCircle bounding_circle(const Obstacle& o) {
  if (o.shape == ObstacleShape::kCircle) return {o.centre_m, o.radius_m};
  glm::vec2 c{0.0f, 0.0f};
  const int n = std::max(o.vertex_count, 1);
  for (int i = 0; i < o.vertex_count; ++i) c += o.vertices_m[i];
  c /= static_cast<float>(n);
  float r = 0.0f;
  for (int i = 0; i < o.vertex_count; ++i) r = std::max(r, glm::length(o.vertices_m[i] - c));
  // A float's rounding must not let a vertex fall outside.
  return {c, r * (1.0f + 1e-6f) + 1e-6f};
}

Obstacle relative(const GroundPose& frame, const Obstacle& world) {
  Obstacle o = world;
  o.centre_m = rotate(world.centre_m - frame.position, -frame.heading_rad);
  for (int i = 0; i < world.vertex_count && i < kMaxPolygonVertices; ++i) {
    o.vertices_m[i] = rotate(world.vertices_m[i] - frame.position, -frame.heading_rad);
  }
  return o;
}

ObstacleCheck check_obstacle(const Obstacle& o, float max_coordinate_m) {
  using F = ObstacleFault;
  if (o.shape == ObstacleShape::kCircle) {
    if (!finite(o.centre_m)) return {F::kNonFinite, "centre_m"};
    if (!std::isfinite(o.radius_m)) return {F::kNonFinite, "radius_m"};
    if (!within(o.centre_m, max_coordinate_m)) return {F::kCoordinateOutOfRange, "centre_m"};
    if (o.radius_m > max_coordinate_m) return {F::kCoordinateOutOfRange, "radius_m"};
    if (o.radius_m < 0.0f) return {F::kNegativeRadius, "radius_m"};
    return {};
  }
  if (o.shape != ObstacleShape::kPolygon) return {F::kUnknownShape, "shape"};
  const int n = o.vertex_count;
  if (n < 3 || n > kMaxPolygonVertices) return {F::kVertexCount, "vertices_m"};
  for (int i = 0; i < n; ++i) {
    if (!finite(o.vertices_m[i])) return {F::kNonFinite, "vertices_m"};
    if (!within(o.vertices_m[i], max_coordinate_m)) {
      return {F::kCoordinateOutOfRange, "vertices_m"};
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (o.vertices_m[i] == o.vertices_m[j]) return {F::kRepeatedVertex, "vertices_m"};
    }
  }
  double area2 = 0.0;  // shoelace, in double: the coordinates may be far from the origin
  for (int i = 0, j = n - 1; i < n; j = i++) {
    area2 += static_cast<double>(o.vertices_m[j].x) * o.vertices_m[i].y -
             static_cast<double>(o.vertices_m[i].x) * o.vertices_m[j].y;
  }
  if (!(std::abs(area2) > 2.0 * kMinPolygonArea_m2)) return {F::kNoArea, "vertices_m"};
  // Edge k runs from vertex k to vertex k + 1. Edges that are not neighbours must not meet;
  // neighbours meet only at their shared vertex (no fold back along one line).
  for (int a = 0; a < n; ++a) {
    const glm::vec2 a0 = o.vertices_m[a];
    const glm::vec2 a1 = o.vertices_m[(a + 1) % n];
    for (int b = a + 1; b < n; ++b) {
      const glm::vec2 b0 = o.vertices_m[b];
      const glm::vec2 b1 = o.vertices_m[(b + 1) % n];
      const bool neighbours = b == a + 1 || (a == 0 && b == n - 1);
      if (!neighbours) {
        if (segments_meet(a0, a1, b0, b1)) return {F::kEdgesCross, "vertices_m"};
        continue;
      }
      // The shared vertex and the two far ends: folding back puts a far end on the other edge.
      const glm::vec2 shared = b == a + 1 ? a1 : a0;
      const glm::vec2 end_a = b == a + 1 ? a0 : a1;
      const glm::vec2 end_b = b == a + 1 ? b1 : b0;
      if (cross(end_a - shared, end_b - shared) == 0.0f &&
          glm::dot(end_a - shared, end_b - shared) > 0.0f) {
        return {F::kEdgesCross, "vertices_m"};
      }
    }
  }
  return {};
}

const char* fault_message(ObstacleFault fault) {
  switch (fault) {
    case ObstacleFault::kValid:
      return "valid";
    case ObstacleFault::kUnknownShape:
      return "the shape is neither circle nor polygon";
    case ObstacleFault::kNonFinite:
      return "a coordinate or the radius is not a finite number";
    case ObstacleFault::kCoordinateOutOfRange:
      return "a coordinate or the radius is beyond max_coordinate_m";
    case ObstacleFault::kNegativeRadius:
      return "the radius is negative";
    case ObstacleFault::kVertexCount:
      return "a polygon has 3 to 8 vertices (kMaxPolygonVertices)";
    case ObstacleFault::kRepeatedVertex:
      return "a polygon repeats a vertex";
    case ObstacleFault::kNoArea:
      return "a polygon has no area (its vertices lie on one line)";
    case ObstacleFault::kEdgesCross:
      return "a polygon's edges cross (it must be simple)";
  }
  return "unknown";
}

}  // namespace holostep::runtime
