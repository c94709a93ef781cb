// The runtime's own plan for the request a C struct stands for, built here from the struct's
// fields (independently of the plugin's conversion), for the tests that compare the two.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "holostep/holostep.h"
#include "runtime/planner/plan_service.h"

namespace holostep::test {

inline runtime::Plan runtime_plan(const runtime::SteppingModel* model,
                                  const holostep_plan_request& c) {
  namespace rt = holostep::runtime;
  rt::PlanRequestSpec spec;
  rt::PlanRequest& q = spec.request;
  q.options.starting_foot = static_cast<rt::FootOption>(c.starting_foot);
  q.options.step_count = c.step_count;
  q.options.strategy = static_cast<rt::StrategyOption>(c.strategy);
  q.options.placement = static_cast<rt::PlacementOption>(c.placement);
  q.options.seed = c.seed;
  q.options.variability = c.variability;
  q.body_height_m = c.body_height_m;
  q.goal.position = {c.goal.x_m, c.goal.y_m};
  q.goal.heading_rad = c.goal.heading_rad;
  q.goal_frame = static_cast<rt::GoalFrame>(c.goal_frame);
  spec.has_start = c.has_start != 0;
  const holostep_ground_pose* parts[3] = {&c.start.pelvis, &c.start.left, &c.start.right};
  rt::GroundPose* into[3] = {&q.start.pelvis, &q.start.left, &q.start.right};
  for (int i = 0; i < 3; ++i) {
    into[i]->position = {parts[i]->x_m, parts[i]->y_m};
    into[i]->heading_rad = parts[i]->heading_rad;
  }
  rt::Plan plan;
  std::string error;
  const rt::PlanResult r = rt::plan_from_spec(spec, model, rt::PlannerSettings{}, plan, error);
  EXPECT_TRUE(r.ok()) << error;
  return plan;
}

}  // namespace holostep::test
