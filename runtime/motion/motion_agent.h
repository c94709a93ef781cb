// The small per-agent state: which plan one character follows, its motion style, the plan's
// precomputed timeline, and the time to evaluate. Plain data (copyable, no heap, about 2.4 KB);
// one per character, owned by the caller. The Plan it points to is caller-owned too and must
// outlive the agent's use (an engine keeps it beside the agent).
#pragma once

#include <string>

#include "runtime/motion/arm_pose.h"
#include "runtime/motion/character.h"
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
};

// Points `agent` at `plan` (checked, timeline built) with `settings`, at time 0. Returns "" or
// why the plan cannot be animated; on failure the agent is left unchanged. No allocation.
std::string start_plan(const Character& character, const Plan& plan, const MotionSettings& settings,
                       MotionAgent* agent);

}  // namespace holostep::runtime
