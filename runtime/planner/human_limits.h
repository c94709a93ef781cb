// The human limits every planned step respects (docs/planner.md gives each one with the data it
// comes from). Each tunable carries its unit in its name: _bh body heights, _m metres, _deg
// degrees, _s seconds.
#pragma once

#include "runtime/model/model_queries.h"

namespace holostep::runtime {

struct HumanLimits {
  // One foot move, measured on the foot's reference point in the frame of both feet before the
  // lift (their midpoint, their mean heading), as the model measures moves: length along that
  // heading (positive forward), width across it.
  float max_step_bh = 0.5f;              // displacement of one move
  float max_step_length_bh = 0.5f;       // forward part of a move
  float max_back_step_length_bh = 0.5f;  // backward part of a move
  float max_step_width_bh = 0.5f;        // sideways part of a move
  float max_step_turn_deg = 180.0f;      // heading change of one move
  // A move moves its foot farther than min_move_m or turns it more than min_move_turn_deg: a
  // footprint that leaves the foot where it stood is no step (docs/planner.md: the one exception).
  float min_move_m = 0.001f;
  float min_move_turn_deg = 0.5f;

  // Both feet on the ground (after every move). The feet are capsules foot_length_bh long and
  // foot_width_bh wide about their reference points; "body frame" is the feet's mean heading.
  float min_feet_gap_m = 0.06f;       // clearance between the two foot outlines
  float max_feet_distance_bh = 0.5f;  // between the reference points
  float max_feet_yaw_deg = 120.0f;    // |left heading - right heading|, toes turned apart
  float max_feet_toe_in_deg = 80.0f;  // right heading - left heading, toes turned together
  // No crossing is not a tunable: the left foot's reference point stays strictly left of the
  // right foot's in the body frame. Alternation is structural: the feet move in turn.
  float foot_length_bh = 0.152f;  // Drillis & Contini's foot length, 0.152 of the body height
  float foot_width_bh = 0.055f;   // and foot breadth, 0.055

  // Timing.
  float min_first_lift_s = 0.3f;       // weight shift before the first foot-off
  float min_swing_s = 0.2f;            // lift-off to touch-down
  float min_double_support_s = 0.02f;  // touch-down of one foot to lift-off of the other

  // The request. Farther goals are locomotion, not repositioning.
  float max_goal_distance_bh = 0.6f;
  float max_foot_pelvis_distance_bh = 0.5f;  // each start foot from the start pelvis
  float min_body_height_m = 0.5f;
  float max_body_height_m = 2.5f;
  // Coordinates beyond this lose millimetres to float rounding (ulp(1e4 m) ~ 1 mm).
  float max_coordinate_m = 1.0e4f;
};

// The defaults of HumanLimits with the step lengths, widths and turns narrowed to the largest a
// model's statistics have seen (never beyond the defaults).
HumanLimits limits_from_statistics(const StepStatistics& stats);

// Name of the first limit that is not a finite value in its range (or min above max), or nullptr.
const char* invalid_limit(const HumanLimits& limits);

}  // namespace holostep::runtime
