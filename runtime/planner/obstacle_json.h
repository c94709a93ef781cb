// Obstacles as JSON (docs/formats.md, holostep.obstacles/1): the document `holostep plan
// --obstacles` reads, and the array of obstacles a plan request carries under "obstacles". Every
// error names the field: "obstacles[2].radius_m: expected a number >= 0". Reading allocates (it
// is not a plan call).
#pragma once

#include <string>
#include <string_view>

#include "runtime/planner/obstacles.h"

namespace holostep::runtime {

inline constexpr const char* kObstaclesSchema = "holostep.obstacles/1";

struct ObstacleParseResult {
  bool ok = false;
  std::string error;
};

// {"schema": "holostep.obstacles/1", "obstacles": [...]}: at most kMaxObstacles obstacles, each
// {"shape": "circle", "centre_m": [x, y], "radius_m": r} or {"shape": "polygon", "vertices_m":
// [[x, y], ...]} (3 .. kMaxPolygonVertices vertices, a simple polygon with some area); unknown
// keys are errors. `out` is written only when the whole document reads.
ObstacleParseResult parse_obstacles_json(std::string_view text, ObstacleSet& out);

// The document for a set (one line and a final newline; numbers in their shortest round-trip
// form), which parse_obstacles_json reads back to the same set.
std::string obstacles_to_json(const ObstacleSet& obstacles);

}  // namespace holostep::runtime
