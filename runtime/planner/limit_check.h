// Checking moves against the human limits (human_limits.h). Internal to the planner.
#pragma once

#include "runtime/core/support_pose.h"
#include "runtime/planner/planner_context.h"

namespace holostep::runtime::detail {

StepLimits step_limits(const HumanLimits& limits, float body_height_m, const GroundPose& left,
                       const GroundPose& right);

// The frame of two feet on the ground (runtime/core/support_pose.h).
using runtime::feet_frame;

// The limit (its HumanLimits name) one move breaks: `moving` goes from `from` to `to` while the
// other foot stands at `other`. nullptr when none.
const char* check_move(const StepLimits& limits, Foot moving, const GroundPose& from,
                       const GroundPose& to, const GroundPose& other);

// The limit (its HumanLimits name) two feet standing at `left` and `right` break, or nullptr.
const char* check_stance(const StepLimits& limits, const GroundPose& left, const GroundPose& right);

// The first limit any move of `seq` breaks, or nullptr.
const char* check_sequence(const PlanContext& ctx, const MoveSequence& seq);

// The pelvis of every stance of `seq`: before move j it is pelvis[j]; pelvis[count] at the end.
void stance_pelvises(const PlanContext& ctx, const MoveSequence& seq,
                     std::array<GroundPose, kMaxFootprints + 1>& pelvis);

}  // namespace holostep::runtime::detail
