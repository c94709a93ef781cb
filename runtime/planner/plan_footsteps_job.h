// The footprint planner as an ozz-style job: explicit inputs, Validate(), Run(), output into a
// caller-owned Plan. Run() allocates nothing and does no I/O; it is deterministic for a request
// (bit for bit on one build) and safe to run on many threads over one read-only model.
#pragma once

#include "runtime/model/model_queries.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_request.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_settings.h"

namespace holostep::runtime {

struct PlanFootstepsJob {
  // The stepping model (runtime/model); nullptr plans with the rules alone (no exemplar, rule
  // choices, prior timing).
  const SteppingModel* model = nullptr;
  PlanRequest request;
  HumanLimits limits;  // default_limits(model, subject): the model's fitted limits, or the priors
  PlannerSettings settings;
  Plan* output = nullptr;  // caller-owned; written only when Run() succeeds

  // Checks the request, the options and the limits without planning.
  PlanResult Validate() const;
  // Validates, then plans into *output.
  PlanResult Run() const;
};

// The limits a job should use with a model (the sub-model's fitted support limits:
// limits_from_model), or the priors (HumanLimits's defaults) without one or without limits.
HumanLimits default_limits(const SteppingModel* model, int subject);

// The default start's distance between the feet: the median of the sub-model's
// rest_foot_gap_bh, or the settings' prior without a model, times the body height.
float default_rest_gap_m(const SteppingModel* model, int subject, float body_height_m,
                         const PlannerSettings& settings);

// The default start of the CLI: the pelvis at `pelvis` with the feet side by side, their
// reference points rest_gap_m apart across the pelvis, facing its heading.
RestPose side_by_side_start(const GroundPose& pelvis, float rest_gap_m);

}  // namespace holostep::runtime
