#include "runtime/planner/request_json.h"

#include <cmath>
#include <cstdint>
#include <exception>
#include <string>

#include <nlohmann/json.hpp>

#include "runtime/planner/obstacle_json_items.h"

namespace holostep::runtime {
namespace {

using nlohmann::json;

constexpr double kPiD = 3.14159265358979323846;

bool fail(RequestParseResult& r, const std::string& field, const std::string& why) {
  r.error = field + ": " + why;
  return false;
}

// [x_m, y_m, heading_deg] as a GroundPose (heading in radians).
bool triple(const json& j, const std::string& field, GroundPose& p, RequestParseResult& r) {
  if (!j.is_array() || j.size() != 3) return fail(r, field, "expected [x_m, y_m, heading_deg]");
  double v[3];
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) return fail(r, field, "expected [x_m, y_m, heading_deg]");
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i]) || std::abs(v[i]) > 3.0e38) {
      return fail(r, field + "[" + std::to_string(i) + "]", "not a finite number");
    }
  }
  p.position = {static_cast<float>(v[0]), static_cast<float>(v[1])};
  p.heading_rad = static_cast<float>(v[2] * (kPiD / 180.0));
  return true;
}

// A finite number that fits a float (a larger double converted to float is undefined).
bool finite_number(const json& j, const std::string& field, double& v, RequestParseResult& r) {
  if (!j.is_number()) return fail(r, field, "expected a number");
  v = j.get<double>();
  if (!std::isfinite(v) || std::abs(v) > 3.0e38) return fail(r, field, "not a finite number");
  return true;
}

bool parse_into(const json& doc, PlanRequestSpec& spec, RequestParseResult& r) {
  if (!doc.is_object()) return fail(r, "request", "expected a JSON object");
  PlanRequest& q = spec.request;
  bool has_goal = false;
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "to" || k == "to_world") {
      if (has_goal) return fail(r, k, "give one of \"to\" and \"to_world\"");
      if (!triple(v, k, q.goal, r)) return false;
      q.goal_frame = k == "to" ? GoalFrame::kStartPelvis : GoalFrame::kWorld;
      has_goal = true;
    } else if (k == "from") {
      if (!v.is_object())
        return fail(r, k, "expected {\"pelvis\": [...], \"left\": [...], \"right\": [...]}");
      for (auto f = v.begin(); f != v.end(); ++f) {
        if (f.key() != "pelvis" && f.key() != "left" && f.key() != "right") {
          return fail(r, "from." + f.key(), "unknown key (pelvis, left, right)");
        }
      }
      const char* parts[3] = {"pelvis", "left", "right"};
      GroundPose* poses[3] = {&q.start.pelvis, &q.start.left, &q.start.right};
      for (int i = 0; i < 3; ++i) {
        const auto f = v.find(parts[i]);
        if (f == v.end()) return fail(r, std::string("from.") + parts[i], "missing");
        if (!triple(*f, std::string("from.") + parts[i], *poses[i], r)) return false;
      }
      spec.has_start = true;
    } else if (k == "body_height_m") {
      double h = 0.0;
      if (!finite_number(v, k, h, r)) return false;
      q.body_height_m = static_cast<float>(h);
    } else if (k == "foot") {
      const std::string s = v.is_string() ? v.get<std::string>() : "";
      if (s == "auto")
        q.options.starting_foot = FootOption::kAuto;
      else if (s == "left")
        q.options.starting_foot = FootOption::kLeft;
      else if (s == "right")
        q.options.starting_foot = FootOption::kRight;
      else
        return fail(r, k, "expected \"auto\", \"left\" or \"right\"");
    } else if (k == "steps") {
      if (v.is_string() && v.get<std::string>() == "auto") {
        q.options.step_count = kAutoStepCount;
      } else if (v.is_number_integer() && v.get<std::int64_t>() >= 0 &&
                 v.get<std::int64_t>() <= kMaxFootprints) {
        q.options.step_count = static_cast<int>(v.get<std::int64_t>());
      } else {
        return fail(r, k, "expected \"auto\" or an integer 0.." + std::to_string(kMaxFootprints));
      }
    } else if (k == "strategy") {
      const std::string s = v.is_string() ? v.get<std::string>() : "";
      if (s == "auto")
        q.options.strategy = StrategyOption::kAuto;
      else if (s == "line_of_sight")
        q.options.strategy = StrategyOption::kLineOfSight;
      else if (s == "shortest_path")
        q.options.strategy = StrategyOption::kShortestPath;
      else
        return fail(r, k, "expected \"auto\", \"line_of_sight\" or \"shortest_path\"");
    } else if (k == "placement") {
      const std::string s = v.is_string() ? v.get<std::string>() : "";
      if (s == "auto")
        q.options.placement = PlacementOption::kAuto;
      else if (s == "rule")
        q.options.placement = PlacementOption::kRule;
      else
        return fail(r, k, "expected \"auto\" or \"rule\"");
    } else if (k == "subject") {
      if (!v.is_string()) return fail(r, k, "expected a subject id string or \"population\"");
      spec.subject = v.get<std::string>();
    } else if (k == "seed") {
      if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
        return fail(r, k, "expected an integer 0..18446744073709551615");
      }
      q.options.seed = v.get<std::uint64_t>();
    } else if (k == "variability") {
      double x = 0.0;
      if (!finite_number(v, k, x, r)) return false;
      if (!(x >= 0.0 && x <= 1.0)) return fail(r, k, "expected a number in [0, 1]");
      q.options.variability = static_cast<float>(x);
    } else if (k == "obstacles") {
      if (!detail::read_obstacle_items(v, k, q.obstacles, r.error)) return false;
    } else {
      return fail(r, k,
                  "unknown key (to, to_world, from, body_height_m, foot, steps, strategy, "
                  "placement, subject, seed, variability, obstacles)");
    }
  }
  if (!has_goal) return fail(r, "to", "missing (or give \"to_world\")");
  return true;
}

}  // namespace

RequestParseResult parse_plan_request_json(std::string_view text, PlanRequestSpec& spec) {
  RequestParseResult r;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const std::exception& e) {
    r.error = std::string("not JSON: ") + e.what();
    return r;
  }
  PlanRequestSpec parsed;
  if (!parse_into(doc, parsed, r)) return r;
  spec = parsed;
  r.ok = true;
  return r;
}

}  // namespace holostep::runtime
