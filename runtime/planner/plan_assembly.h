// From a chosen sequence of moves to the Plan: the moves' times (step_timing.h), kinds and pivots,
// the pelvis curve, and everything in the request's world frame. Internal to the planner.
#pragma once

#include "runtime/model/model_queries.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/planner_context.h"
#include "runtime/planner/step_timing.h"

namespace holostep::runtime::detail {

// Fills the footprints, times, pelvis curve, final pose and duration of `plan` (the choices,
// probabilities and overrides are the caller's). `start_world` is the request's start.
void assemble_plan(const PlanContext& ctx, const MoveSequence& seq, const RestPose& start_world,
                   const GroundPose& goal_world, const HumanLimits& limits,
                   const TimingSource& timing, Plan& plan);

// The kind of a move `from` -> `to` while the other foot stands at `other`, by the model's rule
// (docs/model-format.md: the displacement in the frame of both feet before the lift), and the
// point a pivot turns about.
StepKind classify_move(const PlannerSettings& settings, float body_height_m, float foot_length_m,
                       const GroundPose& from, const GroundPose& to, const GroundPose& other,
                       Pivot& pivot);

}  // namespace holostep::runtime::detail
