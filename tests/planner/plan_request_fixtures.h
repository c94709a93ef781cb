// Requests the planner tests share: the CLI's default start and a start with the offsets the
// EPFL captures show (feet ahead of and right of the pelvis, toes out).
#pragma once

#include <cmath>

#include "runtime/planner/plan_footsteps_job.h"

namespace holostep::test {

inline runtime::PlanRequest request_to(float dx_m, float dy_m, float gamma_deg,
                                       float body_height_m = 1.75f) {
  runtime::PlanRequest r;
  r.body_height_m = body_height_m;
  r.start = runtime::side_by_side_start({}, 0.136f * body_height_m);
  r.goal = {{dx_m, dy_m}, gamma_deg * 3.14159265f / 180.0f};
  r.goal_frame = runtime::GoalFrame::kStartPelvis;
  return r;
}

// A start away from the origin, turned, with the captures' foot offsets (per body height: feet
// centre 0.017 right and 0.077 ahead of the pelvis, 0.136 apart, toes out 7.4 degrees).
inline runtime::PlanRequest request_from_offset_start(float dx_m, float dy_m, float gamma_deg,
                                                      float body_height_m = 1.86f) {
  runtime::PlanRequest r = request_to(dx_m, dy_m, gamma_deg, body_height_m);
  const runtime::GroundPose pelvis{{1.5f, -2.0f}, 0.6f};
  const float bh = body_height_m;
  const float toe_out = 7.4f * 3.14159265f / 180.0f;
  r.start.pelvis = pelvis;
  r.start.left = runtime::compose(pelvis, {{(0.017f - 0.068f) * bh, 0.077f * bh}, toe_out});
  r.start.right = runtime::compose(pelvis, {{(0.017f + 0.068f) * bh, 0.077f * bh}, -toe_out});
  return r;
}

}  // namespace holostep::test
