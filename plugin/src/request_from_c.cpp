#include "plugin/src/request_from_c.h"

#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"

namespace holostep::plugin {

namespace rt = holostep::runtime;

// The request struct as the planner's request (the same one `holostep plan` builds from JSON).
rt::PlanRequestSpec request_spec_from_c(const holostep_plan_request& r) {
  require_size(r.size, sizeof(holostep_plan_request), "request", "holostep_plan_request");
  require_range(r.starting_foot, HOLOSTEP_FOOT_OPTION_AUTO, HOLOSTEP_FOOT_OPTION_RIGHT,
                "request->starting_foot");
  require_range(r.step_count, HOLOSTEP_AUTO_STEP_COUNT, HOLOSTEP_MAX_FOOTPRINTS,
                "request->step_count");
  require_range(r.strategy, HOLOSTEP_STRATEGY_OPTION_AUTO, HOLOSTEP_STRATEGY_OPTION_SHORTEST_PATH,
                "request->strategy");
  require_range(r.placement, HOLOSTEP_PLACEMENT_OPTION_AUTO, HOLOSTEP_PLACEMENT_OPTION_RULE,
                "request->placement");
  require_range(r.goal_frame, HOLOSTEP_GOAL_IN_START_PELVIS_FRAME, HOLOSTEP_GOAL_IN_WORLD_FRAME,
                "request->goal_frame");
  require_range(r.has_start, 0, 1, "request->has_start");
  require_finite(r.variability, "request->variability");
  require_finite(r.body_height_m, "request->body_height_m");
  require_finite(r.goal, "request->goal");
  if (r.has_start != 0) {
    require_finite(r.start.pelvis, "request->start.pelvis");
    require_finite(r.start.left, "request->start.left");
    require_finite(r.start.right, "request->start.right");
  }
  rt::PlanRequestSpec spec;
  rt::PlanRequest& q = spec.request;
  q.options.starting_foot = static_cast<rt::FootOption>(r.starting_foot);
  q.options.step_count = r.step_count;
  q.options.strategy = static_cast<rt::StrategyOption>(r.strategy);
  q.options.placement = static_cast<rt::PlacementOption>(r.placement);
  q.options.subject = r.subject;  // the planner checks it against the model
  q.options.seed = r.seed;
  q.options.variability = r.variability;
  q.body_height_m = r.body_height_m;
  q.goal = from_c(r.goal);
  q.goal_frame = static_cast<rt::GoalFrame>(r.goal_frame);
  spec.has_start = r.has_start != 0;
  if (spec.has_start) q.start = from_c(r.start);
  return spec;
}

}  // namespace holostep::plugin
