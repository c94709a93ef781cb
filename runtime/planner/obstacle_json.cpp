#include "runtime/planner/obstacle_json.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "runtime/planner/human_limits.h"
#include "runtime/planner/json_number.h"
#include "runtime/planner/obstacle_geometry.h"
#include "runtime/planner/obstacle_json_items.h"

namespace holostep::runtime {
namespace detail {
namespace {

using nlohmann::json;

bool fail(std::string& error, const std::string& field, const std::string& why) {
  error = field + ": " + why;
  return false;
}

// A finite number that fits a float (a larger double converted to float is undefined).
bool number(const json& j, const std::string& field, float& v, std::string& error) {
  if (!j.is_number()) return fail(error, field, "expected a number");
  const double d = j.get<double>();
  if (!std::isfinite(d) || std::abs(d) > 3.0e38) return fail(error, field, "not a finite number");
  v = static_cast<float>(d);
  return true;
}

bool point(const json& j, const std::string& field, glm::vec2& p, std::string& error) {
  if (!j.is_array() || j.size() != 2) return fail(error, field, "expected [x_m, y_m]");
  return number(j[0], field + "[0]", p.x, error) && number(j[1], field + "[1]", p.y, error);
}

bool read_item(const json& j, const std::string& field, Obstacle& o, std::string& error) {
  if (!j.is_object()) return fail(error, field, "expected an object with \"shape\"");
  const auto shape = j.find("shape");
  if (shape == j.end()) return fail(error, field + ".shape", "missing (\"circle\" or \"polygon\")");
  const std::string s = shape->is_string() ? shape->get<std::string>() : "";
  if (s == "circle") {
    o.shape = ObstacleShape::kCircle;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() != "shape" && it.key() != "centre_m" && it.key() != "radius_m") {
        return fail(error, field + "." + it.key(), "unknown key of a circle (centre_m, radius_m)");
      }
    }
    const auto c = j.find("centre_m");
    if (c == j.end()) return fail(error, field + ".centre_m", "missing");
    if (!point(*c, field + ".centre_m", o.centre_m, error)) return false;
    const auto r = j.find("radius_m");
    if (r == j.end()) return fail(error, field + ".radius_m", "missing");
    if (!number(*r, field + ".radius_m", o.radius_m, error)) return false;
  } else if (s == "polygon") {
    o.shape = ObstacleShape::kPolygon;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() != "shape" && it.key() != "vertices_m") {
        return fail(error, field + "." + it.key(), "unknown key of a polygon (vertices_m)");
      }
    }
    const auto v = j.find("vertices_m");
    if (v == j.end()) return fail(error, field + ".vertices_m", "missing");
    if (!v->is_array() || v->size() < 3 || v->size() > kMaxPolygonVertices) {
      return fail(error, field + ".vertices_m",
                  "expected 3 to " + std::to_string(kMaxPolygonVertices) + " [x_m, y_m] vertices");
    }
    o.vertex_count = static_cast<int>(v->size());
    for (int i = 0; i < o.vertex_count; ++i) {
      if (!point((*v)[i], field + ".vertices_m[" + std::to_string(i) + "]", o.vertices_m[i],
                 error)) {
        return false;
      }
    }
  } else {
    return fail(error, field + ".shape", "expected \"circle\" or \"polygon\"");
  }
  const ObstacleCheck check = check_obstacle(o, HumanLimits{}.max_coordinate_m);
  if (!check.ok()) return fail(error, field + "." + check.member, fault_message(check.fault));
  return true;
}

void append_point(std::string& out, glm::vec2 p) {
  out += '[';
  append_number(out, p.x);
  out += ", ";
  append_number(out, p.y);
  out += ']';
}

}  // namespace

bool read_obstacle_items(const json& items, const std::string& field, ObstacleSet& out,
                         std::string& error) {
  if (!items.is_array()) return fail(error, field, "expected an array of obstacles");
  if (items.size() > kMaxObstacles) {
    return fail(error, field,
                std::to_string(items.size()) + " obstacles; at most " +
                    std::to_string(kMaxObstacles) + " (kMaxObstacles): pass the nearest");
  }
  ObstacleSet set;
  set.count = static_cast<int>(items.size());
  for (int i = 0; i < set.count; ++i) {
    if (!read_item(items[i], field + "[" + std::to_string(i) + "]", set.items[i], error)) {
      return false;
    }
  }
  out = set;
  return true;
}

}  // namespace detail

ObstacleParseResult parse_obstacles_json(std::string_view text, ObstacleSet& out) {
  using nlohmann::json;
  ObstacleParseResult r;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const std::exception& e) {
    r.error = std::string("not JSON: ") + e.what();
    return r;
  }
  if (!doc.is_object()) {
    r.error = "expected a JSON object {\"schema\": \"holostep.obstacles/1\", \"obstacles\": [...]}";
    return r;
  }
  // The schema first: another kind of file is named as such, not by its first unknown key.
  const auto schema = doc.find("schema");
  if (schema == doc.end() || !schema->is_string() ||
      schema->get<std::string>() != kObstaclesSchema) {
    r.error = std::string("schema: expected \"") + kObstaclesSchema + "\"";
    return r;
  }
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    if (it.key() != "schema" && it.key() != "obstacles") {
      r.error = it.key() + ": unknown key (schema, obstacles)";
      return r;
    }
  }
  const auto items = doc.find("obstacles");
  if (items == doc.end()) {
    r.error = "obstacles: missing";
    return r;
  }
  ObstacleSet set;
  if (!detail::read_obstacle_items(*items, "obstacles", set, r.error)) return r;
  out = set;
  r.ok = true;
  return r;
}

std::string obstacles_to_json(const ObstacleSet& obstacles) {
  std::string out = std::string("{\"schema\": \"") + kObstaclesSchema + "\", \"obstacles\": [";
  const int n = obstacles.count < 0 ? 0 : std::min(obstacles.count, kMaxObstacles);
  for (int i = 0; i < n; ++i) {
    const Obstacle& o = obstacles.items[i];
    if (i > 0) out += ", ";
    if (o.shape == ObstacleShape::kCircle) {
      out += "{\"shape\": \"circle\", \"centre_m\": ";
      detail::append_point(out, o.centre_m);
      out += ", \"radius_m\": ";
      detail::append_number(out, o.radius_m);
      out += '}';
    } else {
      out += "{\"shape\": \"polygon\", \"vertices_m\": [";
      const int m = o.vertex_count < 0 ? 0 : std::min(o.vertex_count, kMaxPolygonVertices);
      for (int k = 0; k < m; ++k) {
        if (k > 0) out += ", ";
        detail::append_point(out, o.vertices_m[k]);
      }
      out += "]}";
    }
  }
  out += "]}\n";
  return out;
}

}  // namespace holostep::runtime
