#include "runtime/planner/plan_footsteps_job.h"

#include "runtime/planner/planner_core.h"

namespace holostep::runtime {

PlanResult PlanFootstepsJob::Validate() const {
  if (output == nullptr) return {PlanStatus::kNoOutput, "output"};
  return detail::validate_request(request, limits, model != nullptr ? 0 : -1);
}

PlanResult PlanFootstepsJob::Run() const {
  const PlanResult valid = Validate();
  if (!valid.ok()) return valid;
  return detail::plan_footsteps(request, limits, settings, nullptr, *output);
}

RestPose side_by_side_start(const GroundPose& pelvis, float rest_gap_m) {
  RestPose r;
  r.pelvis = pelvis;
  r.left = compose(pelvis, {{-0.5f * rest_gap_m, 0.0f}, 0.0f});
  r.right = compose(pelvis, {{0.5f * rest_gap_m, 0.0f}, 0.0f});
  return r;
}

}  // namespace holostep::runtime
