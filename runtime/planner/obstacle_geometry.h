// Planar geometry of one obstacle (obstacles.h): distances from points and segments, a bounding
// circle for quick rejection, the obstacle in another frame, and what makes one invalid. Pure
// functions, no allocation; any frame, as long as the obstacle and the query share it.
#pragma once

#include <glm/vec2.hpp>

#include "runtime/core/ground_pose.h"
#include "runtime/planner/obstacles.h"

namespace holostep::runtime {

// Signed distance from p to the obstacle: positive outside, negative inside (minus the distance
// to the outline), metres.
float obstacle_distance_m(const Obstacle& obstacle, glm::vec2 p);

// Distance from the segment a-b to the obstacle: 0 when they touch or the segment enters it.
float obstacle_segment_distance_m(const Obstacle& obstacle, glm::vec2 a, glm::vec2 b);

// The unit direction in which the distance from the obstacle grows fastest at p (away from its
// nearest outline point; outward from the centre at the centre of a circle: +y by convention).
glm::vec2 obstacle_normal(const Obstacle& obstacle, glm::vec2 p);

// The point of the segment a-b nearest to the obstacle, as its parameter t in [0, 1] (a at 0):
// among the ends and the feet of the polygon's vertices on the segment, which hold the nearest
// point whenever the two do not meet.
float nearest_on_segment(const Obstacle& obstacle, glm::vec2 a, glm::vec2 b);

// A circle holding the whole obstacle (a circle: itself; a polygon: about its vertices' mean).
struct BoundingCircle {
  glm::vec2 centre_m{0.0f, 0.0f};
  float radius_m = 0.0f;
};
BoundingCircle bounding_circle(const Obstacle& obstacle);

// `world` expressed in the frame `frame` (as relative() for poses).
Obstacle relative(const GroundPose& frame, const Obstacle& world);

// Why one obstacle is invalid, or kValid: the shape is unknown, a number is not finite or
// beyond max_coordinate_m, a radius is negative, a polygon has fewer than 3 or more than
// kMaxPolygonVertices vertices, a repeated vertex, no area, or two edges that cross.
enum class ObstacleFault : std::uint8_t {
  kValid = 0,
  kUnknownShape,
  kNonFinite,
  kCoordinateOutOfRange,
  kNegativeRadius,
  kVertexCount,
  kRepeatedVertex,
  kNoArea,
  kEdgesCross,
};
struct ObstacleCheck {
  ObstacleFault fault = ObstacleFault::kValid;
  const char* member = "";  // the member at fault, as holostep.obstacles/1 names it: "radius_m"
  bool ok() const { return fault == ObstacleFault::kValid; }
};
ObstacleCheck check_obstacle(const Obstacle& obstacle, float max_coordinate_m);
// A sentence for a fault ("a polygon's edges cross").
const char* fault_message(ObstacleFault fault);

}  // namespace holostep::runtime
