// The C request struct as the planner's request (checked: sizes, ranges, finite numbers), shared
// by the plan and the re-targeting entry points.
#pragma once

#include "holostep/holostep.h"
#include "runtime/planner/request_json.h"

namespace holostep::plugin {

// Fails (HOLOSTEP_ERROR_*, naming "request->field") on a bad member.
runtime::PlanRequestSpec request_spec_from_c(const holostep_plan_request& r);

}  // namespace holostep::plugin
