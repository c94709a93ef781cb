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
    case PlanStatus::kNoClearPlan:
      return "no_clear_plan";
    case PlanStatus::kBadObstacle:
      return "bad_obstacle";
    case PlanStatus::kStartInObstacle:
      return "start_in_obstacle";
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
    case PlanStatus::kNoClearPlan:
      return "no plan the planner tried keeps clear of the obstacles (footprints 0.075 body"
             " heights, swing paths 0.03, the pelvis 0.10); the field names the obstacle nearest"
             " to the model's choice and the part it is too near";
    case PlanStatus::kBadObstacle:
      return "an obstacle is not valid (a circle of radius >= 0, or a simple polygon of 3 to 8"
             " vertices with some area), there are more than 16, or a clearance is not in"
             " [0, 1] body heights";
    case PlanStatus::kStartInObstacle:
      return "the start pelvis or a start foot stands inside an obstacle (or within a"
             " millimetre of it)";
  }
  return "unknown status";
}

}  // namespace holostep::runtime
