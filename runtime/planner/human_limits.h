// The human limits every planned step respects (docs/planner.md gives each one with the data it
// comes from). Each tunable carries its unit in its name: _bh body heights, _m metres, _deg
// degrees, _s seconds.
#pragma once

#include "runtime/model/support_limits.h"

namespace holostep::runtime {

// The defaults are the priors for rule-only planning and for a model without a `limits` section:
// the reach of a leg from Drillis & Contini's segment proportions (leg length, the greater
// trochanter's height, 0.530 of the body height; foot 0.152 long, 0.055 wide) and the hip's
// ranges of motion (AAOS: extension 30 degrees, internal and external rotation 45 each), and
// stepping.md's items where it gives one (7: no cross-over steps). A model's fitted limits
// (its `limits` section: the extremes of the captured support poses) replace them
// (limits_from_model; docs/planner.md gives each derivation).
struct HumanLimits {
  // One foot move, measured on the foot's reference point in the frame of both feet before the
  // lift (their midpoint, their mean heading), as the model measures moves: length along that
  // heading (positive forward), width across it. A move from feet together to the widest stance
  // below: the leg length.
  float max_step_bh = 0.530f;              // displacement of one move
  float max_step_length_bh = 0.530f;       // forward part of a move
  float max_back_step_length_bh = 0.530f;  // backward part (stepping.md 15 gives no ratio)
  float max_step_width_bh = 0.530f;        // sideways part (the stance below bounds it first)
  float max_step_turn_deg = 180.0f;        // heading change of one move (180: unbounded)
  // A move moves its foot farther than min_move_m or turns it more than min_move_turn_deg: a
  // footprint that leaves the foot where it stood is no step (docs/planner.md: the one exception).
  float min_move_m = 0.001f;
  float min_move_turn_deg = 0.5f;

  // Both feet on the ground (after every move). The feet are capsules foot_length_bh long and
  // foot_width_bh wide about their reference points; "body frame" is the feet's mean heading.
  float min_feet_gap_bh = 0.0f;  // clearance between the two foot outlines (0: they may touch)
  // Between the reference points: each leg 30 degrees from the vertical (the hip's extension
  // range), 2 * 0.530 * sin 30 = 0.530.
  float max_feet_distance_bh = 0.530f;
  float max_feet_yaw_deg = 90.0f;     // left - right heading, toes apart: 2 x external rotation
  float max_feet_toe_in_deg = 90.0f;  // right - left heading, toes together: 2 x internal rotation
  // How far the right foot's reference point may lie left of the left one's across the body
  // frame (0: never crossed, stepping.md item 7). Alternation is structural: the feet move in turn.
  float max_feet_crossing_bh = 0.0f;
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

// The defaults of HumanLimits with every move and support-pose limit replaced by a model's fitted
// ones (runtime/model/support_limits.h); the defaults when `fitted` is empty.
HumanLimits limits_from_model(const SupportLimits& fitted);

// Name of the first limit that is not a finite value in its range (or min above max), or nullptr.
const char* invalid_limit(const HumanLimits& limits);

}  // namespace holostep::runtime
