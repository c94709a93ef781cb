// A plan request as a JSON object (docs/formats.md, "plan request"): what `holostep plan` builds
// from its options, what each CSV row of `--requests` becomes and what the C plugin's
// holostep_plan_json() takes. Parsing allocates (it is not a plan call).
#pragma once

#include <string>
#include <string_view>

#include "runtime/planner/plan_request.h"

namespace holostep::runtime {

struct PlanRequestSpec {
  PlanRequest request;     // goal, options, body height; start only when has_start
  bool has_start = false;  // "from" given; else the default side-by-side start at the origin
  std::string subject;     // "" or "population": the population model
};

struct RequestParseResult {
  bool ok = false;
  std::string error;  // names the field: "steps: expected \"auto\" or an integer 0..16"
};

// Reads {"to": [dx_m, dy_m, gamma_deg] | "to_world": [x_m, y_m, heading_deg], "from": {"pelvis":
// [x_m, y_m, heading_deg], "left": [...], "right": [...]}, "body_height_m", "foot", "steps",
// "strategy", "placement", "subject", "seed", "variability", "obstacles": [...]} (the obstacles
// as in holostep.obstacles/1, obstacle_json.h); every key but "to"/"to_world" is optional, an
// unknown key is an error.
RequestParseResult parse_plan_request_json(std::string_view text, PlanRequestSpec& spec);

}  // namespace holostep::runtime
