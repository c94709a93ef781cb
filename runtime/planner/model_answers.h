// The model's answers for one request's target (model_queries.h), gathered once per plan call.
// Internal to the planner.
#pragma once

#include "runtime/planner/planner_core.h"

namespace holostep::runtime::detail {

void ask_model(const SteppingModel& model, int subject, const ModelTarget& target,
               ModelAnswers& answers);

}  // namespace holostep::runtime::detail
