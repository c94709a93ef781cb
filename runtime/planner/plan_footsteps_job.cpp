#include "runtime/planner/plan_footsteps_job.h"

#include <cmath>

#include "runtime/model/stepping_model.h"
#include "runtime/planner/model_answers.h"
#include "runtime/planner/planner_core.h"

namespace holostep::runtime {

PlanResult PlanFootstepsJob::Validate() const {
  if (output == nullptr) return {PlanStatus::kNoOutput, "output"};
  return detail::validate_request(request, limits, model != nullptr ? model->subject_count() : 0);
}

PlanResult PlanFootstepsJob::Run() const {
  const PlanResult valid = Validate();
  if (!valid.ok()) return valid;
  if (model == nullptr) return detail::plan_footsteps(request, limits, settings, nullptr, *output);
  detail::ModelAnswers answers;
  detail::ask_model(*model, request.options.subject, detail::request_target(request), answers);
  return detail::plan_footsteps(request, limits, settings, &answers, *output);
}

HumanLimits default_limits(const SteppingModel* model, int subject) {
  if (model == nullptr) return HumanLimits{};
  return limits_from_model(
      support_limits(*model, subject == kPopulationSubject ? kPopulation : subject));
}

float default_rest_gap_m(const SteppingModel* model, int subject, float body_height_m,
                         const PlannerSettings& settings) {
  float gap_bh = settings.prior_rest_gap_bh;
  if (model != nullptr) {
    const Quantiles& q =
        step_statistics(*model, subject == kPopulationSubject ? kPopulation : subject)
            .rest_foot_gap_bh;
    const float median = quantile_at(q, 0.5f);
    if (std::isfinite(median) && median > 0.05f && median < 0.4f) gap_bh = median;
  }
  return gap_bh * body_height_m;
}

RestPose side_by_side_start(const GroundPose& pelvis, float rest_gap_m) {
  RestPose r;
  r.pelvis = pelvis;
  r.left = compose(pelvis, {{-0.5f * rest_gap_m, 0.0f}, 0.0f});
  r.right = compose(pelvis, {{0.5f * rest_gap_m, 0.0f}, 0.0f});
  return r;
}

}  // namespace holostep::runtime
