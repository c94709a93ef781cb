// Re-targeting and chaining (docs/planner.md, "Re-targeting and chaining"): a new goal for a
// character that already follows a plan. The foot in the air at `now_s` keeps its committed
// swing and lands at its planned footprint; from that support state (both feet down, the pelvis
// where the plan has it, moving as the plan moves it) the planner plans to the new goal, and the
// result is the executed plan so far followed by the new part: one Plan the motion reads as any
// other (the same footprints and pelvis curve up to the switch, so a character that switches to
// it mid-motion keeps its feet). A queued goal follows the plan's last touch-down instead of its
// rest. No heap beyond what the planner itself uses; the output fits a Plan's fixed capacity or
// the job says it does not.
#pragma once

#include <string>

#include "runtime/model/model_queries.h"
#include "runtime/planner/plan.h"
#include "runtime/planner/plan_status.h"
#include "runtime/planner/planner_settings.h"
#include "runtime/planner/request_json.h"

namespace holostep::runtime {

struct RetargetPlanJob {
  const Plan* executed = nullptr;  // the plan the character follows (planned, or already chained)
  // When the new goal arrives (seconds of `executed`). Ignored when `queued`.
  float now_s = 0.0f;
  // True: the goal is the next of a queue; its part starts at the executed plan's last
  // touch-down (no settling, no rest in between).
  bool queued = false;
  GroundPose goal;  // pelvis at the end, world frame (the frame of `executed`)
  // The options, body height, subject and obstacles of the new part (its start and goal are
  // ignored: the job sets them).
  PlanRequestSpec request;
  const SteppingModel* model = nullptr;
  PlannerSettings settings;
  Plan* output = nullptr;  // must not be `executed`

  // Returns "" or why the job cannot run (no plan, no output, a time that is not finite).
  std::string Validate() const;
  // Plans and concatenates. On failure `error` says why ("<status>: <message> (<field>)") and
  // `output` is unchanged.
  PlanResult Run(std::string& error) const;
};

// The time the next part of a chain starts when a goal arrives at `now_s`: the land of the swing
// in the air at `now_s`, else `now_s` (clamped at 0).
float retarget_switch_time(const Plan& executed, float now_s);

}  // namespace holostep::runtime
