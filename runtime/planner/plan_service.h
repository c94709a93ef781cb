// One path from a request to a plan and its JSON, shared by `holostep plan` (every mode) and the
// C plugin's holostep_plan_json(), so that both give the same bytes for the same request.
#pragma once

#include <string>
#include <string_view>

#include "runtime/model/model_queries.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_settings.h"
#include "runtime/planner/request_json.h"

namespace holostep::runtime {

struct JsonPlanOutcome {
  bool ok = false;
  std::string json;  // the holostep.plan/1 text when ok
  // kOk with !ok: the request itself did not parse (error says where).
  PlanStatus status = PlanStatus::kOk;
  std::string error;  // "goal_too_far: <message> (goal)" or "request: <field>: <why>"
};

// Resolves a parsed request (the subject in the model, the default start, the limits from the
// model's statistics) and plans it. On failure `error` says why.
PlanResult plan_from_spec(const PlanRequestSpec& spec, const SteppingModel* model,
                          const PlannerSettings& settings, Plan& plan, std::string& error);

// Request JSON -> plan JSON (or the error).
JsonPlanOutcome plan_json_for_request(std::string_view request_json, const SteppingModel* model,
                                      const PlannerSettings& settings = {});

// The text of a planner error: "<status>: <message> (<field>)".
std::string describe(const PlanResult& result);

}  // namespace holostep::runtime
