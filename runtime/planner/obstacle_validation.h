// The checks a request's obstacles pass before planning (docs/planner.md, status table): the
// clearances, the count, each obstacle's geometry, and a start that stands clear. Internal to
// the planner.
#pragma once

#include "runtime/planner/human_limits.h"
#include "runtime/planner/plan_request.h"
#include "runtime/planner/plan_status.h"

namespace holostep::runtime::detail {

// kOk, or the first problem: kBadObstacle (a clearance outside [0, kMaxClearanceBh], a count
// outside 0 .. kMaxObstacles, a radius below 0, a polygon that is not simple or has no area or
// too few / many vertices), kNonFiniteInput, kCoordinateOutOfRange, or kStartInObstacle (the
// start pelvis or a start foot within kStartSlack_m of an obstacle, or inside it).
PlanResult validate_obstacles(const PlanRequest& request, const HumanLimits& limits);

// The largest clearance a request may ask for, body heights.
inline constexpr float kMaxClearanceBh = 1.0f;

}  // namespace holostep::runtime::detail
