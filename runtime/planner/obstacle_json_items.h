// The obstacle array shared by holostep.obstacles/1 and the plan request's "obstacles" key
// (obstacle_json.h). Internal to the planner's readers: only .cpp files that already use
// nlohmann-json include it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "runtime/planner/obstacles.h"

namespace holostep::runtime::detail {

// Reads the JSON array `items` (its field name `field`, e.g. "obstacles") into `out`; false with
// `error` naming the field on the first problem (a type, a count, a key, or a geometry fault of
// obstacle_geometry.h).
bool read_obstacle_items(const nlohmann::json& items, const std::string& field, ObstacleSet& out,
                         std::string& error);

}  // namespace holostep::runtime::detail
