#include "runtime/planner/plan_status.h"

namespace holostep::runtime {

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kNoOutput:
      return "no_output";
    case PlanStatus::kNonFiniteInput:
      return "non_finite_input";
    case PlanStatus::kBodyHeightNotPositive:
      return "body_height_not_positive";
    case PlanStatus::kBodyHeightImplausible:
      return "body_height_implausible";
    case PlanStatus::kCoordinateOutOfRange:
      return "coordinate_out_of_range";
    case PlanStatus::kFeetCrossed:
      return "feet_crossed";
    case PlanStatus::kFeetOverlapping:
      return "feet_overlapping";
    case PlanStatus::kStartOutsideLimits:
      return "start_outside_limits";
    case PlanStatus::kGoalTooFar:
      return "goal_too_far";
    case PlanStatus::kBadOption:
      return "bad_option";
    case PlanStatus::kBadLimits:
      return "bad_limits";
    case PlanStatus::kNoFeasiblePlan:
      return "no_feasible_plan";
  }
  return "unknown";
}

const char* message(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "planned";
    case PlanStatus::kNoOutput:
      return "no output plan was given to the job";
    case PlanStatus::kNonFiniteInput:
      return "the request holds a NaN or infinite number";
    case PlanStatus::kBodyHeightNotPositive:
      return "the body height must be positive";
    case PlanStatus::kBodyHeightImplausible:
      return "the body height is outside the limits' [min_body_height_m, max_body_height_m]";
    case PlanStatus::kCoordinateOutOfRange:
      return "a coordinate is beyond max_coordinate_m, where float rounding exceeds a millimetre;"
             " plan in a frame nearer the character";
    case PlanStatus::kFeetCrossed:
      return "the feet are crossed at the start: the left foot must stand left of the right foot";
    case PlanStatus::kFeetOverlapping:
      return "the feet overlap at the start";
    case PlanStatus::kStartOutsideLimits:
      return "the start is not a rest stance: feet too far apart, turned beyond the feet's yaw"
             " limits, or far from the pelvis";
    case PlanStatus::kGoalTooFar:
      return "the goal is farther than max_goal_distance_bh: this is locomotion, not stepping";
    case PlanStatus::kBadOption:
      return "an option is out of range (step count 0..16 or auto, variability in [0, 1], known"
             " foot / strategy / placement, a subject of the model)";
    case PlanStatus::kBadLimits:
      return "a human limit is not finite or not in its range";
    case PlanStatus::kNoFeasiblePlan:
      return "no plan of at most 16 moves respects the human limits";
  }
  return "unknown status";
}

}  // namespace holostep::runtime
