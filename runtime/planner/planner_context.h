// What every placement of one request shares, in the start pelvis frame (metres, radians): the
// feet at the start and at the goal, the limits in metres, and a candidate sequence of moves.
// Internal to the planner.
#pragma once

#include <array>

#include "runtime/core/ground_pose.h"
#include "runtime/core/stepping_types.h"
#include "runtime/planner/human_limits.h"
#include "runtime/planner/planner_settings.h"

namespace holostep::runtime::detail {

// HumanLimits in metres and radians for one body height, each "both feet" limit widened to what
// the start stance itself shows (the final stance repeats the start's relation, so a start the
// limit does not admit would admit no plan).
struct StepLimits {
  float max_step_m = 0.0f;
  float max_length_m = 0.0f;
  float max_back_m = 0.0f;
  float max_width_m = 0.0f;
  float max_turn_rad = 0.0f;
  float min_move_m = 0.0f;
  float min_move_turn_rad = 0.0f;
  float min_gap_m = 0.0f;
  float min_lateral_m = 0.0f;  // the right foot this far right of the left (negative: crossed)
  float max_feet_distance_m = 0.0f;
  float max_feet_yaw_rad = 0.0f;
  float max_toe_in_rad = 0.0f;
  float foot_length_m = 0.0f;
  float foot_width_m = 0.0f;
};

inline int index(Foot f) { return f == Foot::kLeft ? 0 : 1; }

struct PlanContext {
  float body_height_m = 1.75f;
  std::array<GroundPose, 2> start{};       // each foot at the start, by index(Foot)
  std::array<GroundPose, 2> offset{};      // each foot in the start pelvis frame (== start here)
  std::array<GroundPose, 2> final_pose{};  // each foot at the end: its offset carried to the goal
  GroundPose goal;                         // the pelvis at the end, heading wrapped to (-pi, pi]
  StepLimits limits;
  const PlannerSettings* settings = nullptr;
};

// A candidate plan: the moves' poses in the start pelvis frame and, from an exemplar, their times.
struct MoveSequence {
  Foot first = Foot::kLeft;
  int count = 0;
  std::array<GroundPose, kMaxFootprints> pose{};
  // Times from the exemplars (seconds from the first lift-off), or none (the rule's timing).
  bool timed = false;
  std::array<float, kMaxFootprints> lift_s{};
  std::array<float, kMaxFootprints> land_s{};
  float first_lift_s = 0.0f;
  float settle_s = 0.0f;
  int exemplars_used = 0;
  Strategy label = Strategy::kShortestPath;  // the exemplars' strategy label (kOther possible)
};

inline Foot foot_of_move(Foot first, int j) { return (j % 2 == 0) ? first : other(first); }

}  // namespace holostep::runtime::detail
