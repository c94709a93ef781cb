#include "runtime/planner/human_limits.h"

#include <algorithm>
#include <cmath>

namespace holostep::runtime {
namespace {

// The largest magnitude a distribution reached, or `fallback` when it has no data.
float largest(const Quantiles& q, float fallback) {
  if (q.count <= 0) return fallback;
  const float v = std::max(std::abs(q.values.front()), std::abs(q.values.back()));
  return std::isfinite(v) && v > 0.0f ? v : fallback;
}

bool in(float v, float lo, float hi) { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

HumanLimits limits_from_statistics(const StepStatistics& stats) {
  HumanLimits l;
  const auto kind = [](StepKind k) { return static_cast<int>(k); };
  const Quantiles& forward = stats.length_bh[kind(StepKind::kForward)];
  const Quantiles& back = stats.length_bh[kind(StepKind::kBack)];
  l.max_step_length_bh =
      std::min(l.max_step_length_bh, forward.count > 0 && std::isfinite(forward.values.back()) &&
                                             forward.values.back() > 0.0f
                                         ? forward.values.back()
                                         : l.max_step_length_bh);
  l.max_back_step_length_bh =
      std::min(l.max_back_step_length_bh,
               back.count > 0 && std::isfinite(back.values.front()) && back.values.front() < 0.0f
                   ? -back.values.front()
                   : l.max_back_step_length_bh);
  float width = 0.0f;
  float turn = 0.0f;
  for (int k = 0; k < kStepKindCount; ++k) {
    width = std::max(width, largest(stats.width_bh[k], 0.0f));
    turn = std::max(turn, largest(stats.heading_change_deg[k], 0.0f));
  }
  if (width > 0.0f) l.max_step_width_bh = std::min(l.max_step_width_bh, width);
  if (turn > 0.0f) l.max_step_turn_deg = std::min(l.max_step_turn_deg, turn);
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
  if (!in(l.min_feet_gap_m, -1.0f, 1.0f)) return "min_feet_gap_m";
  if (!in(l.max_feet_distance_bh, 0.01f, 2.0f)) return "max_feet_distance_bh";
  if (!in(l.max_feet_yaw_deg, 0.0f, 180.0f)) return "max_feet_yaw_deg";
  if (!in(l.max_feet_toe_in_deg, 0.0f, 180.0f)) return "max_feet_toe_in_deg";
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
