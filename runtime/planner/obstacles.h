// Obstacles on the ground that a plan keeps clear of (docs/planner.md, "Obstacles";
// holostep.obstacles/1 in docs/formats.md): circles and simple polygons in the request's ground
// frame, and how far each part of a plan keeps from them. Fixed capacity, no heap: an
// ObstacleSet is a plain value, like the request that carries it.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec2.hpp>

namespace holostep::runtime {

// Capacity of one request (a request with more is refused: kBadObstacle, "obstacles.count").
// Sixteen cover what stands within reach of a repositioning (the goal is at most 0.6 body
// heights away); an engine passes the nearest ones.
inline constexpr int kMaxObstacles = 16;
// Vertices of one polygon; a larger outline is given as several polygons.
inline constexpr int kMaxPolygonVertices = 8;

enum class ObstacleShape : std::uint8_t { kCircle = 0, kPolygon = 1 };

struct Obstacle {
  ObstacleShape shape = ObstacleShape::kCircle;
  // kCircle: centre and radius (radius 0: a point, such as a thin pole whose size is negligible).
  glm::vec2 centre_m{0.0f, 0.0f};
  float radius_m = 0.0f;
  // kPolygon: 3 .. kMaxPolygonVertices vertices in either winding, a simple polygon (no two edges
  // cross, no repeated vertex, some area). Its inside is an obstacle as much as its outline.
  int vertex_count = 0;
  std::array<glm::vec2, kMaxPolygonVertices> vertices_m{};
};

struct ObstacleSet {
  int count = 0;  // 0 .. kMaxObstacles
  std::array<Obstacle, kMaxObstacles> items{};
};

// How far a plan keeps from every obstacle, in body heights (the figures). Measured on
// the foot's reference point and on the pelvis's ground point (docs/planner.md says why):
// - a footprint's reference point stays max(footprint_bh, foot_length_bh / 2) away: the disc of
//   half a foot length about the reference point holds the foot's outline whatever its heading,
//   so no part of a planted foot touches an obstacle (0.076 bh with the default foot);
// - a swing path (the straight line from the foot's previous place to its new one) stays
//   swing_bh away: a little more than half the foot's width (0.0275 bh);
// - the pelvis's ground path (the plan's pelvis curve at every time) stays pelvis_bh away:
//   about half the width of the hips.
// An obstacle the start itself stands nearer to keeps the start's distance instead (the plan
// never brings a part nearer to it than it was); a start inside an obstacle is refused.
struct ObstacleClearances {
  float footprint_bh = 0.075f;
  float swing_bh = 0.03f;
  float pelvis_bh = 0.10f;
};

}  // namespace holostep::runtime
