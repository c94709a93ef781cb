// The small per-agent state: which plan one character follows, its motion style, the plan's
// precomputed timeline, and the time to evaluate. Plain data (copyable, no heap, about 2.4 KB);
// one per character, owned by the caller. The Plan it points to is caller-owned too and must
// outlive the agent's use (an engine keeps it beside the agent).
#pragma once

#include <string>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/character.h"
#include "runtime/motion/motion_handover.h"
#include "runtime/motion/motion_settings.h"
#include "runtime/motion/pelvis_height.h"
#include "runtime/motion/plan_timeline.h"

namespace holostep::runtime {

struct MotionAgent {
  const Plan* plan = nullptr;
  MotionSettings settings;
  PlanTimeline timeline;
  HeightSchedule height;              // the pelvis height's smooth limit along the plan
  std::array<ArmHang, 2> arm_hang{};  // the arms' hanging locals for these settings
  float time_s = 0.0f;                // plan time to evaluate (clamped to [0, duration])
  MotionHandover handover;            // from the agent it took over from (hand_over), or none
};

// Points `agent` at `plan` (checked, timeline built) with `settings`, at time 0. Returns "" or
// why the plan cannot be animated; on failure the agent is left unchanged. No allocation.
std::string start_plan(const Character& character, const Plan& plan, const MotionSettings& settings,
                       MotionAgent* agent);

// Makes `to` (started on the chained plan of a re-target or a queued goal) take over from
// `from` at agent time `now_s` (motion_handover.h): the pose of `to` at now_s is that of `from`,
// with the same velocity, and `to` eases into its own motion over
// to->settings.handover_blend_s. Sets to->time_s = now_s. Returns "" or why not (no plan, a time
// that is not finite). Both agents must be of `character`. No allocation.
std::string hand_over(const Character& character, const MotionAgent& from, float now_s,
                      MotionAgent* to);

}  // namespace holostep::runtime
