// The planner below the job: a request planned from a model's answers for its target, or from the
// rules alone. The job (plan_footsteps_job.h) asks the model and calls this; tests call it with
// answers of their own to check how choices follow probabilities. Internal to the planner.
#pragma once

#include <array>
#include <span>

#include "runtime/model/model_queries.h"
#include "runtime/model/stepping_model.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_request.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_settings.h"

namespace holostep::runtime::detail {

// What the model says about one target (model_queries.h).
struct ModelAnswers {
  double p_left = 0.5;
  std::array<double, kMaxStepCount + 1> p_count{};
  std::array<double, kStrategyCount> p_strategy{};
  bool covered = true;
  const StepStatistics* stats = nullptr;  // timing distributions; nullptr: the settings' priors
  std::span<const Exemplar> exemplars;
  std::span<const KnnPoint> exemplar_keys;    // beside exemplars (SteppingModel::exemplar_keys)
  const PlacementModel* placement = nullptr;  // the aggregate placement, when fitted
  const TimingModel* timing = nullptr;        // durations as functions of the moves
};

// The request's problems, in a fixed order (docs/planner.md), or kOk. `subject_count` is the
// model's number of subjects (-1: no model, only the population is valid).
PlanResult validate_request(const PlanRequest& request, const HumanLimits& limits,
                            int subject_count);

// The target of a valid request as the model indexes it (start pelvis frame, body heights).
ModelTarget request_target(const PlanRequest& request);

// Plans a validated request. answers == nullptr: rule-only (no model).
PlanResult plan_footsteps(const PlanRequest& request, const HumanLimits& limits,
                          const PlannerSettings& settings, const ModelAnswers* answers, Plan& plan);

}  // namespace holostep::runtime::detail
