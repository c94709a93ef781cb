// The human limits a sub-model's data keeps (holostep.model/1 `limits`, docs/model-format.md):
// the extremes of every captured support pose (both feet on the ground) and foot move of the
// fitted episodes, each widened by a margin so that the captured poses themselves pass the
// planner's check. The planner takes them as its limits (runtime/planner/human_limits.h
// limits_from_model); without them it uses its priors. Measures as runtime/core/support_pose.h
// defines them; distances in body heights, angles in degrees.
#pragma once

namespace holostep::runtime {

class SteppingModel;

struct SupportLimits {
  bool fitted = false;    // false: the file has no limits (the planner's priors apply)
  int support_poses = 0;  // double supports measured (the rest stance and one after each move)
  int moves = 0;          // foot moves measured
  // Moves, in the frame of both feet before the lift.
  float max_step_bh = 0.0f;
  float max_step_length_bh = 0.0f;
  float max_back_step_length_bh = 0.0f;
  float max_step_width_bh = 0.0f;
  float max_step_turn_deg = 0.0f;
  // Support poses.
  float min_feet_gap_bh = 0.0f;
  float max_feet_distance_bh = 0.0f;
  float max_feet_yaw_deg = 0.0f;
  float max_feet_toe_in_deg = 0.0f;
  float max_feet_crossing_bh = 0.0f;
  // Timing: the shortest swing and double support (a landing to the other foot's lift-off).
  float min_swing_s = 0.0f;
  float min_double_support_s = 0.0f;
  // The capsules the gap was measured between (the planner's foot outline takes them).
  float foot_length_bh = 0.152f;
  float foot_width_bh = 0.055f;
};

// The limits of a sub-model (subject index or kPopulation; a subject without its own answers
// with the population's).
const SupportLimits& support_limits(const SteppingModel& model, int subject);

}  // namespace holostep::runtime
