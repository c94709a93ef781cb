// The planner's refusals as C statuses: HOLOSTEP_PLAN_* = 100 + runtime::PlanStatus, checked
// value by value so the two enumerations cannot drift apart.
#pragma once

#include "holostep/holostep.h"
#include "runtime/planner/plan_status.h"

namespace holostep::plugin {

inline constexpr int kPlanStatusBase = 100;

constexpr int plan_status_code(runtime::PlanStatus s) {
  return s == runtime::PlanStatus::kOk ? HOLOSTEP_OK : kPlanStatusBase + static_cast<int>(s);
}

using runtime::PlanStatus;
static_assert(plan_status_code(PlanStatus::kNonFiniteInput) == HOLOSTEP_PLAN_NON_FINITE_INPUT);
static_assert(plan_status_code(PlanStatus::kBodyHeightNotPositive) ==
              HOLOSTEP_PLAN_BODY_HEIGHT_NOT_POSITIVE);
static_assert(plan_status_code(PlanStatus::kBodyHeightImplausible) ==
              HOLOSTEP_PLAN_BODY_HEIGHT_IMPLAUSIBLE);
static_assert(plan_status_code(PlanStatus::kCoordinateOutOfRange) ==
              HOLOSTEP_PLAN_COORDINATE_OUT_OF_RANGE);
static_assert(plan_status_code(PlanStatus::kFeetCrossed) == HOLOSTEP_PLAN_FEET_CROSSED);
static_assert(plan_status_code(PlanStatus::kFeetOverlapping) == HOLOSTEP_PLAN_FEET_OVERLAPPING);
static_assert(plan_status_code(PlanStatus::kStartOutsideLimits) ==
              HOLOSTEP_PLAN_START_OUTSIDE_LIMITS);
static_assert(plan_status_code(PlanStatus::kGoalTooFar) == HOLOSTEP_PLAN_GOAL_TOO_FAR);
static_assert(plan_status_code(PlanStatus::kBadOption) == HOLOSTEP_PLAN_BAD_OPTION);
static_assert(plan_status_code(PlanStatus::kBadLimits) == HOLOSTEP_PLAN_BAD_LIMITS);
static_assert(plan_status_code(PlanStatus::kNoFeasiblePlan) == HOLOSTEP_PLAN_NO_FEASIBLE_PLAN);
static_assert(plan_status_code(PlanStatus::kNoClearPlan) == HOLOSTEP_PLAN_NO_CLEAR_PLAN);
static_assert(plan_status_code(PlanStatus::kBadObstacle) == HOLOSTEP_PLAN_BAD_OBSTACLE);
static_assert(plan_status_code(PlanStatus::kStartInObstacle) == HOLOSTEP_PLAN_START_IN_OBSTACLE);

}  // namespace holostep::plugin
