// Re-targeting and chaining agents: a new agent on the executed plan extended to a new goal
// (runtime/planner/retarget_plan.h), and the plan an agent follows.
#include <memory>
#include <string>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "plugin/src/c_conversions.h"
#include "plugin/src/plan_codes.h"
#include "plugin/src/request_from_c.h"
#include "runtime/motion/motion_layer.h"
#include "runtime/planner/retarget_plan.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;

namespace {

// Both entry points: `queued` or a switch at now_s.
void retarget(const holostep_agent* agent, const holostep_model* model,
              const holostep_plan_request* request, const holostep_ground_pose& goal, bool queued,
              float now_s, holostep_agent** out) {
  const auto a = lookup(agent, "agent");
  std::shared_ptr<const ModelObject> m;
  if (model != nullptr) m = lookup(model, "model");
  require_finite(goal, "goal");
  if (!queued) require_finite(now_s, "now_s");
  require_pointer(out, "out");
  rt::RetargetPlanJob job;
  if (request != nullptr) {
    job.request = request_spec_from_c(*request);
  } else {
    job.request.request.body_height_m = a->plan.body_height_m;
  }
  job.executed = &a->plan;
  job.now_s = now_s;
  job.queued = queued;
  job.goal = from_c(goal);
  job.model = m == nullptr ? nullptr : m->model.get();
  auto object = std::make_shared<AgentObject>();
  object->character = a->character;
  job.output = &object->plan;
  std::string error;
  const rt::PlanResult r = job.Run(error);
  if (!r.ok()) fail(plan_status_code(r.status), error);
  const rt::Character& character = object->character->character;
  std::string bad = rt::start_plan(character, object->plan, a->agent.settings, &object->agent);
  if (!bad.empty()) {
    fail(HOLOSTEP_ERROR_CANNOT_ANIMATE,
         "goal: the chained plan cannot drive " + object->character->source + ": " + bad);
  }
  // A re-targeted agent takes over at now_s, keeping the old agent's pose and velocity there
  // (runtime/motion/motion_handover.h). A queued goal has no swap time: no handover.
  if (!queued) {
    bad = rt::hand_over(character, a->agent, now_s, &object->agent);
    if (!bad.empty()) fail(HOLOSTEP_ERROR_CANNOT_ANIMATE, "now_s: " + bad);
  }
  issue<holostep_agent>(std::move(object), out);
}

}  // namespace

int holostep_agent_retarget(const holostep_agent* agent, const holostep_model* model,
                            const holostep_plan_request* request, holostep_ground_pose goal,
                            float now_s, holostep_agent** out) noexcept {
  return guarded("holostep_agent_retarget",
                 [&] { retarget(agent, model, request, goal, false, now_s, out); });
}

int holostep_agent_queue_goal(const holostep_agent* agent, const holostep_model* model,
                              const holostep_plan_request* request, holostep_ground_pose goal,
                              holostep_agent** out) noexcept {
  return guarded("holostep_agent_queue_goal",
                 [&] { retarget(agent, model, request, goal, true, 0.0f, out); });
}

int holostep_agent_plan(const holostep_agent* agent, holostep_plan** out) noexcept {
  return guarded("holostep_agent_plan", [&] {
    const auto a = lookup(agent, "agent");
    require_pointer(out, "out");
    auto object = std::make_shared<PlanObject>();
    object->plan = a->plan;
    issue<holostep_plan>(std::move(object), out);
  });
}
