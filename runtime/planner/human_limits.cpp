#include "runtime/planner/human_limits.h"

#include <cmath>

namespace holostep::runtime {
namespace {

bool in(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

HumanLimits limits_from_model(const SupportLimits& fitted) {
  HumanLimits l;
  if (!fitted.fitted) return l;
  l.max_step_bh = fitted.max_step_bh;
  l.max_step_length_bh = fitted.max_step_length_bh;
  l.max_back_step_length_bh = fitted.max_back_step_length_bh;
  l.max_step_width_bh = fitted.max_step_width_bh;
  l.max_step_turn_deg = fitted.max_step_turn_deg;
  l.min_feet_gap_bh = fitted.min_feet_gap_bh;
  l.max_feet_distance_bh = fitted.max_feet_distance_bh;
  l.max_feet_yaw_deg = fitted.max_feet_yaw_deg;
  l.max_feet_toe_in_deg = fitted.max_feet_toe_in_deg;
  l.max_feet_crossing_bh = fitted.max_feet_crossing_bh;
  l.min_swing_s = fitted.min_swing_s;
  l.min_double_support_s = fitted.min_double_support_s;
  l.foot_length_bh = fitted.foot_length_bh;
  l.foot_width_bh = fitted.foot_width_bh;
  return l;
}

const char* invalid_limit(const HumanLimits& l) {
  if (!in(l.max_step_bh, 0.01f, 2.0f)) return "max_step_bh";
  if (!in(l.max_step_length_bh, 0.01f, 2.0f)) return "max_step_length_bh";
  if (!in(l.max_back_step_length_bh, 0.01f, 2.0f)) return "max_back_step_length_bh";
  if (!in(l.max_step_width_bh, 0.01f, 2.0f)) return "max_step_width_bh";
  if (!in(l.max_step_turn_deg, 1.0f, 180.0f)) return "max_step_turn_deg";
  if (!in(l.min_move_m, 0.0f, 0.1f)) return "min_move_m";
  if (!in(l.min_move_turn_deg, 0.0f, 10.0f)) return "min_move_turn_deg";
  if (!in(l.min_feet_gap_bh, -0.5f, 0.5f)) return "min_feet_gap_bh";
  if (!in(l.max_feet_distance_bh, 0.01f, 2.0f)) return "max_feet_distance_bh";
  if (!in(l.max_feet_yaw_deg, 0.0f, 180.0f)) return "max_feet_yaw_deg";
  if (!in(l.max_feet_toe_in_deg, 0.0f, 180.0f)) return "max_feet_toe_in_deg";
  if (!in(l.max_feet_crossing_bh, -0.5f, 0.5f)) return "max_feet_crossing_bh";
  if (!in(l.foot_length_bh, 0.0f, 0.5f)) return "foot_length_bh";
  if (!in(l.foot_width_bh, 0.0f, l.foot_length_bh)) return "foot_width_bh";
  if (!in(l.min_first_lift_s, 0.0f, 10.0f)) return "min_first_lift_s";
  if (!in(l.min_swing_s, 0.01f, 10.0f)) return "min_swing_s";
  if (!in(l.min_double_support_s, 0.0f, 10.0f)) return "min_double_support_s";
  if (!in(l.max_goal_distance_bh, 0.0f, 5.0f)) return "max_goal_distance_bh";
  if (!in(l.max_foot_pelvis_distance_bh, 0.0f, 5.0f)) return "max_foot_pelvis_distance_bh";
  if (!in(l.min_body_height_m, 0.01f, 10.0f)) return "min_body_height_m";
  if (!in(l.max_body_height_m, l.min_body_height_m, 10.0f)) return "max_body_height_m";
  if (!in(l.max_coordinate_m, 1.0f, 1.0e6f)) return "max_coordinate_m";
  return nullptr;
}

}  // namespace holostep::runtime
