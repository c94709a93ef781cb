#include "runtime/planner/limit_check.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "runtime/core/support_pose.h"
#include "runtime/planner/foot_geometry.h"

namespace holostep::runtime::detail {
namespace {

// The planner keeps this far inside every limit, so that a plan checked again by anyone (in
// double precision, after a JSON round trip) still passes.
constexpr float kInsideM = 1e-4f;
constexpr float kInsideRad = 1e-4f;

}  // namespace

StepLimits step_limits(const HumanLimits& limits, float body_height_m, const GroundPose& left,
                       const GroundPose& right) {
  const float bh = body_height_m;
  const float rad = 1.0f / kDegPerRad;
  StepLimits s;
  s.max_step_m = limits.max_step_bh * bh - kInsideM;
  s.max_length_m = limits.max_step_length_bh * bh - kInsideM;
  s.max_back_m = limits.max_back_step_length_bh * bh - kInsideM;
  s.max_width_m = limits.max_step_width_bh * bh - kInsideM;
  s.max_turn_rad = limits.max_step_turn_deg * rad - kInsideRad;
  s.min_move_m = limits.min_move_m + kInsideM;
  s.min_move_turn_rad = limits.min_move_turn_deg * rad + kInsideRad;
  s.foot_length_m = limits.foot_length_bh * bh;
  s.foot_width_m = limits.foot_width_bh * bh;
  // The start's own relation is admitted (it is also the end's).
  const float gap = feet_gap_m(left, right, s.foot_length_m, s.foot_width_m);
  const float yaw = feet_yaw_rad(left, right);
  const float distance = glm::length(right.position - left.position);
  const float lateral = feet_lateral_m(left, right);
  s.min_gap_m = std::min(limits.min_feet_gap_bh * bh + kInsideM, gap - kInsideM);
  s.min_lateral_m = std::min(-limits.max_feet_crossing_bh * bh + kInsideM, lateral - kInsideM);
  s.max_feet_distance_m =
      std::max(limits.max_feet_distance_bh * bh - kInsideM, distance + kInsideM);
  s.max_feet_yaw_rad = std::max(limits.max_feet_yaw_deg * rad - kInsideRad, yaw + kInsideRad);
  s.max_toe_in_rad = std::max(limits.max_feet_toe_in_deg * rad - kInsideRad, -yaw + kInsideRad);
  return s;
}

const char* check_move(const StepLimits& limits, Foot moving, const GroundPose& from,
                       const GroundPose& to, const GroundPose& other) {
  const MoveMeasures d = measure_move(from, to, other);
  if (!(d.displacement <= limits.max_step_m)) return "max_step_bh";
  if (!(d.along <= limits.max_length_m)) return "max_step_length_bh";
  if (!(-d.along <= limits.max_back_m)) return "max_back_step_length_bh";
  if (!(std::abs(d.across) <= limits.max_width_m)) return "max_step_width_bh";
  const float turn = std::abs(d.turn_rad);
  if (!(turn <= limits.max_turn_rad)) return "max_step_turn_deg";
  if (!(glm::length(to.position - from.position) > limits.min_move_m ||
        turn > limits.min_move_turn_rad)) {
    return "min_move_m";
  }
  return moving == Foot::kLeft ? check_stance(limits, to, other) : check_stance(limits, other, to);
}

const char* check_stance(const StepLimits& limits, const GroundPose& left,
                         const GroundPose& right) {
  const float yaw = feet_yaw_rad(left, right);
  if (!(yaw <= limits.max_feet_yaw_rad)) return "max_feet_yaw_deg";
  if (!(-yaw <= limits.max_toe_in_rad)) return "max_feet_toe_in_deg";
  if (!(glm::length(right.position - left.position) <= limits.max_feet_distance_m)) {
    return "max_feet_distance_bh";
  }
  if (!(feet_lateral_m(left, right) >= limits.min_lateral_m)) return "max_feet_crossing_bh";
  if (!(feet_gap_m(left, right, limits.foot_length_m, limits.foot_width_m) >= limits.min_gap_m)) {
    return "min_feet_gap_bh";
  }
  return nullptr;
}

void stance_pelvises(const PlanContext& ctx, const MoveSequence& seq,
                     std::array<GroundPose, kMaxFootprints + 1>& pelvis) {
  std::array<GroundPose, 2> feet = ctx.start;
  pelvis[0] = GroundPose{};  // the start pelvis is the frame's origin
  for (int j = 0; j < seq.count; ++j) {
    feet[index(foot_of_move(seq.first, j))] = seq.pose[j];
    pelvis[j + 1] =
        pelvis_from_feet(feet[0], feet[1], ctx.offset[0], ctx.offset[1], pelvis[j].heading_rad);
  }
}

const char* check_sequence(const PlanContext& ctx, const MoveSequence& seq) {
  std::array<GroundPose, 2> feet = ctx.start;
  for (int j = 0; j < seq.count; ++j) {
    const Foot f = foot_of_move(seq.first, j);
    const char* broken = check_move(ctx.limits, f, feet[index(f)], seq.pose[j], feet[1 - index(f)]);
    if (broken != nullptr) return broken;
    feet[index(f)] = seq.pose[j];
  }
  return nullptr;
}

}  // namespace holostep::runtime::detail
