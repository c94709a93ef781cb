#include "runtime/planner/plan_service.h"

#include "runtime/planner/plan_footsteps_job.h"
#include "runtime/planner/plan_json.h"

namespace holostep::runtime {

std::string describe(const PlanResult& result) {
  std::string s = std::string(to_string(result.status)) + ": " + message(result.status);
  if (result.field != nullptr && result.field[0] != '\0')
    s += std::string(" (") + result.field + ")";
  return s;
}

PlanResult plan_from_spec(const PlanRequestSpec& spec, const SteppingModel* model,
                          const PlannerSettings& settings, Plan& plan, std::string& error) {
  PlanFootstepsJob job;
  job.model = model;
  job.request = spec.request;
  job.settings = settings;
  if (!spec.subject.empty() && spec.subject != "population") {
    if (model == nullptr) {
      error = "bad_option: a subject needs a model (subject " + spec.subject + ")";
      return {PlanStatus::kBadOption, "subject"};
    }
    const int s = find_subject(*model, spec.subject);
    if (s == kPopulation) {
      error = "bad_option: the model has no subject " + spec.subject;
      return {PlanStatus::kBadOption, "subject"};
    }
    job.request.options.subject = s;
  }
  const int subject = job.request.options.subject;
  job.limits = default_limits(model, subject);
  if (!spec.has_start) {
    job.request.start = side_by_side_start(
        GroundPose{}, default_rest_gap_m(model, subject, spec.request.body_height_m, settings));
  }
  job.output = &plan;
  const PlanResult r = job.Run();
  if (!r.ok()) error = describe(r);
  return r;
}

JsonPlanOutcome plan_json_for_request(std::string_view request_json, const SteppingModel* model,
                                      const PlannerSettings& settings) {
  JsonPlanOutcome out;
  PlanRequestSpec spec;
  const RequestParseResult parsed = parse_plan_request_json(request_json, spec);
  if (!parsed.ok) {
    out.error = "request: " + parsed.error;
    return out;
  }
  Plan plan;
  const PlanResult r = plan_from_spec(spec, model, settings, plan, out.error);
  out.status = r.status;
  if (!r.ok()) return out;
  out.json = plan_to_json(plan);
  out.ok = true;
  return out;
}

}  // namespace holostep::runtime
