// holostep.plan/1 as JSON (docs/formats.md): the writer and its parser. Angles are degrees in the
// JSON and radians in a Plan. The writer's bytes depend only on the Plan (no time stamp, no
// locale): one line, keys in a fixed order, each float in the shortest form that reads back to
// the same float, and a final newline.
#pragma once

#include <string>
#include <string_view>

#include "runtime/planner/plan.h"

namespace holostep::runtime {

inline constexpr const char* kPlanSchema = "holostep.plan/1";

std::string plan_to_json(const Plan& plan);

// Errors are values: `error` names the field and the reason ("footprints[2].x_m: not a finite
// number"); `plan` is left as it was unless ok.
struct PlanParseResult {
  bool ok = false;
  std::string error;
};
PlanParseResult parse_plan_json(std::string_view text, Plan& plan);

}  // namespace holostep::runtime
