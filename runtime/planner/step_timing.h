// When each planned move lifts and lands (docs/planner.md "Time"): the weight shift before the
// first lift, each swing and each double support from the model's timing (functions of the
// move's displacement and turn, runtime/model/timing_model.h) or, without one, its step
// statistics or the settings' priors; the times of exemplar moves when exemplars placed them.
// Internal to the planner.
#pragma once

#include <cstdint>

#include "runtime/model/model_queries.h"
#include "runtime/model/timing_model.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

struct TimingSource {
  const StepStatistics* stats = nullptr;  // nullptr: the settings' priors (medians)
  const TimingModel* timing = nullptr;    // durations as functions of the moves, when fitted
  float variability = 0.0f;
  std::uint64_t seed = 0;
};

// Fills plan.footprints[j].lift_s and land_s for the moves of `seq` (seconds from the request's
// start) and the settling time after the last landing.
void move_times(const PlanContext& ctx, const MoveSequence& seq, const HumanLimits& limits,
                const TimingSource& timing, Plan& plan, float& settle_s);

}  // namespace holostep::runtime::detail
