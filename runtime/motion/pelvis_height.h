// How high the pelvis may be so that both legs reach their feet: per frame the exact limit (the
// reach limit of docs/motion.md, "Pelvis"), and per plan a smooth schedule below it, so that the
// pelvis lowers ahead of a wide stance and rises after it at a person's pace instead of jumping
// up when a rear foot lifts (the limit itself can rise by centimetres within a tenth of a second).
#pragma once

#include <array>

#include "runtime/motion/character.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/motion/plan_timeline.h"

namespace holostep::runtime {

inline constexpr int kHeightScheduleSamples = 256;

// The smoothed limit of the pelvis height over a plan (model space y, metres), sampled every
// `dt_s` from t = 0: a minimum filter over +-height_window_s, then a raised-cosine average of the
// same half width, so each sample is at most the lowest limit within the window (never above the
// limit) and the result has no corner. Plain data, built once per plan (start_plan).
struct HeightSchedule {
  int count = 0;  // 0: no schedule (the per-frame limit alone applies)
  float dt_s = 0.0f;
  std::array<float, kHeightScheduleSamples> limit_m{};
};

// The highest pelvis (model y) at which a leg reaches `ankle_target` with at most `reach` of
// its length, the pelvis's horizontal placement being `pelvis` (its height is ignored); the
// hip at the target's height when even that cannot.
float pelvis_height_limit(const ModelTransform& pelvis, const LegRig& rig,
                          const glm::vec3& ankle_target, float reach);
// The same with the hip's offset from the pelvis joint in model space given (scale * (rotation *
// hip_in_pelvis)), for a caller that needs the offset itself too (evaluate_pose.cpp).
float pelvis_height_limit(const ModelTransform& pelvis, const glm::vec3& hip_offset,
                          const LegRig& rig, const glm::vec3& ankle_target, float reach);

// Samples both legs' limits along the plan (feet from the timeline, pelvis from the plan's curve
// and the sway) and smooths them as above. No allocation.
void build_height_schedule(const Character& character, const Plan& plan,
                           const PlanTimeline& timeline, const MotionSettings& settings,
                           HeightSchedule* out);

// The schedule at t (C1: Catmull-Rom through the samples; held outside them).
float schedule_at(const HeightSchedule& schedule, float t_s);

}  // namespace holostep::runtime
