// `--obstacles OBS.json` of `holostep plan` and `holostep step`: a holostep.obstacles/1 file
// (docs/formats.md) read and checked as the planner will (runtime/planner/obstacle_json.h), its
// obstacles as the "obstacles" value of a plan request.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace holostep::cli {

// The file's "obstacles" array into `items`; false with `error` naming the file and the field
// ("OBS.json: obstacles[2].radius_m: the radius is negative").
bool read_obstacles_file(const std::string& path, nlohmann::json& items, std::string& error);

// Sets req["obstacles"] = items; false when the request already has its own (a request file).
bool add_obstacles(nlohmann::json& req, const nlohmann::json& items, std::string& error);

}  // namespace holostep::cli
