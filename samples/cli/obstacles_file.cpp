#include "samples/cli/obstacles_file.h"

#include <fstream>
#include <sstream>

#include "runtime/planner/obstacle_json.h"

namespace holostep::cli {

bool read_obstacles_file(const std::string& path, nlohmann::json& items, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  runtime::ObstacleSet set;
  const runtime::ObstacleParseResult r = runtime::parse_obstacles_json(text, set);
  if (!r.ok) {
    error = path + ": " + r.error;
    return false;
  }
  // It read as a whole, so it is JSON with an "obstacles" array.
  items = nlohmann::json::parse(text)["obstacles"];
  return true;
}

bool add_obstacles(nlohmann::json& req, const nlohmann::json& items, std::string& error) {
  if (req.is_object() && req.contains("obstacles")) {
    error = "the request has obstacles of its own: give them there or with --obstacles, not both";
    return false;
  }
  req["obstacles"] = items;
  return true;
}

}  // namespace holostep::cli
